#include "TextureFormat.h"

#include "Capabilities.h"
#include "gl.h"

namespace td::platform {

namespace {
using N = TextureFormatInfo::Needs;
// GLES 3.0 makes RGBA8, R8 and RGBA32UI colour-renderable everywhere; float formats need
// EXT_color_buffer_float (core in GL 3.0+), half floats EXT_color_buffer_half_float or that.
const TextureFormatInfo kFormats[] = {
    {TextureFormat::RGBA8, "RGBA8", GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, 4, false, N::Nothing},
    {TextureFormat::R8, "R8", GL_R8, GL_RED, GL_UNSIGNED_BYTE, 1, false, N::Nothing},
    {TextureFormat::R16F, "R16F", GL_R16F, GL_RED, GL_HALF_FLOAT, 2, false, N::HalfFloatTargets},
    {TextureFormat::RGBA16F, "RGBA16F", GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT, 8, false, N::HalfFloatTargets},
    {TextureFormat::RGBA32F, "RGBA32F", GL_RGBA32F, GL_RGBA, GL_FLOAT, 16, false, N::FloatTargets},
    {TextureFormat::RGBA32UI, "RGBA32UI", GL_RGBA32UI, GL_RGBA_INTEGER, GL_UNSIGNED_INT, 16, false, N::Nothing},
    {TextureFormat::Depth24, "DEPTH_COMPONENT24", GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, 4,
     true, N::Nothing},
    // Depth-renderable in every GLES 3.0 / WebGL2 context, as in GL 3.0+.
    {TextureFormat::Depth32F, "DEPTH_COMPONENT32F", GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT, 4, true,
     N::Nothing},
};
}  // namespace

const TextureFormatInfo& formatInfo(TextureFormat f) {
  for (const TextureFormatInfo& i : kFormats)
    if (i.format == f) return i;
  return kFormats[0];  // unreachable: every enumerator has a row (TextureFormat test)
}

const char* formatName(TextureFormat f) { return formatInfo(f).name; }

bool renderable(TextureFormat f, const Capabilities& caps) {
  switch (formatInfo(f).needs) {
    case N::Nothing: return true;
    case N::HalfFloatTargets: return caps.colorBufferHalfFloat.available || caps.colorBufferFloat.available;
    case N::FloatTargets: return caps.colorBufferFloat.available;
  }
  return false;
}

TextureFormat firstRenderable(std::initializer_list<TextureFormat> preference, const Capabilities& caps) {
  TextureFormat last = TextureFormat::RGBA8;
  for (TextureFormat f : preference) {
    if (renderable(f, caps)) return f;
    last = f;
  }
  return last;
}

}  // namespace td::platform
