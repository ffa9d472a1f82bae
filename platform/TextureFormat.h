#pragma once
#include <initializer_list>

namespace td::platform {

struct Capabilities;

// The formats the engine's render targets use. One table (TextureFormat.cpp) holds each one's
// spec name, its GL/GLES/WebGL2 upload triple and size, and what the context must have for it
// to be colour-renderable; renderers name formats by this enum, never by string.
enum class TextureFormat { RGBA8, R8, R16F, RGBA16F, RGBA32F, RGBA32UI, Depth24, Depth32F };

struct TextureFormatInfo {
  TextureFormat format;
  const char* name;  // the spec's name ("RGBA32F", "DEPTH_COMPONENT24"): logs, statistics
  unsigned internalFormat, pixelFormat, type;  // glTexImage2D's
  int bytes;    // per texel
  bool depth;   // a depth format (depth attachments, comparison sampling)
  enum class Needs { Nothing, HalfFloatTargets, FloatTargets } needs;  // to be rendered into
};

const TextureFormatInfo& formatInfo(TextureFormat f);
const char* formatName(TextureFormat f);
// Whether the context can render into `f` (Capabilities::colorBufferFloat / HalfFloat).
bool renderable(TextureFormat f, const Capabilities& caps);
// The first of `preference` the context can render into; the last one when none can (each
// list ends with a format every GLES 3.0 context renders).
TextureFormat firstRenderable(std::initializer_list<TextureFormat> preference, const Capabilities& caps);

}  // namespace td::platform
