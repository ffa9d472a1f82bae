#pragma once
#include <set>
#include <string>
#include <vector>

#include "Api.h"
#include "ContextOptions.h"
#include "TextureFormat.h"

namespace td::platform {

// Everything the engine may branch on about the GL context, filled once when the context is
// created. Renderers ask this object; they never ask which platform they run on.
struct Capabilities {
  Api api = Api::GL;
  int versionMajor = 0, versionMinor = 0;
  std::string version, renderer, vendor, shadingLanguage;

  struct Limits {
    int maxTextureSize = 0;
    int maxRenderbufferSize = 0;
    int maxViewportWidth = 0, maxViewportHeight = 0;
    int maxDrawBuffers = 0;
    int maxColorAttachments = 0;
    int maxVertexAttribs = 0;
    int maxCombinedTextureUnits = 0;
    int maxUniformBlockSize = 0;
    int maxUniformBufferBindings = 0;
    int maxSamples = 0;
    float maxTextureAnisotropy = 1.0f;  // 1 without EXT_texture_filter_anisotropic
  } limits;

  // Extension names as the specs spell them, without the "GL_" prefix (EXT_color_buffer_float),
  // which is also how WebGL names them. Extensions the user disabled are not in this set.
  std::set<std::string> extensions;
  std::vector<std::string> disabledExtensions;

  // Derived features, each with the reason it is on or off (printed at start-up).
  struct Feature {
    bool available = false;
    std::string reason;
  };
  Feature colorBufferFloat;   // RGBA32F/RGBA16F colour-renderable
  Feature colorBufferHalfFloat;
  Feature gpuTimerQuery;      // GL_TIME_ELAPSED queries
  Feature occlusionQueryConservative;  // GL_ANY_SAMPLES_PASSED_CONSERVATIVE (else the exact kind)
  Feature textureFilterAnisotropic;
  Feature textureS3tc;      // BC1-3 (DXT1/3/5) compressed textures
  Feature textureS3tcSrgb;  // their sRGB variants
  // glClipControl: clip-space depth in [0, 1] (reversed-Z's precision with a float depth
  // buffer). Core in GL 4.5, ARB_clip_control before it, EXT_clip_control in GLES and WebGL2.
  Feature clipControl;
  // Whether the renderer calls glGetError() after every frame. Natively it reads driver
  // state; in a browser it is a synchronous round trip to the GPU process that waits for
  // every queued command (at the city's scale, seconds per frame under SwiftShader). Where
  // it is off, errors are checked after frames that created or resized GPU resources and
  // every kErrorCheckInterval frames. TEARDROP_GL_ERROR_CHECKS forces either way.
  Feature frameErrorChecks;

  // Formats chosen for render targets (deriveFeatures(), TextureFormat.h's table).
  struct Formats {
    TextureFormat outputColor = TextureFormat::RGBA8;
    TextureFormat depth = TextureFormat::Depth24;  // the sun's shadow atlas
    // The scene's depth buffers (the offscreen output's, the graph's scene.depth and
    // gbuffer.depth): 32-bit float, the format reversed-Z needs, core in GLES 3.0.
    TextureFormat sceneDepth = TextureFormat::Depth32F;
    TextureFormat gbufferPacked = TextureFormat::RGBA32UI;  // renderable in every GLES 3.0 context
    // RGBA32F; RGBA16F without float targets; RGBA32UI (float bits) without half floats either.
    TextureFormat gbufferPosition = TextureFormat::RGBA32F;
  } formats;

  bool has(const std::string& extension) const;
  bool isEs() const { return platform::isEs(api); }

  // Multi-line, for start-up logs: every limit, feature and format of the tables below.
  // (The JSON form is the engine's: capabilitiesJson() in engine/render/CapabilitiesJson.h.)
  std::string describe() const;
};

// The one list of what Capabilities holds, read by describe() and by the JSON writer, so that
// a limit or feature added here is printed and serialised everywhere.
struct LimitEntry {
  const char* key;    // JSON name
  const char* label;  // start-up log name
  int Capabilities::Limits::*value;
};
struct FeatureEntry {
  const char* key;
  const char* label;
  Capabilities::Feature Capabilities::*feature;
  const char* on;   // what the log says when available ("yes", "conservative")
  const char* off;  // ... and when not
};
struct FormatEntry {
  const char* key;
  const char* label;
  TextureFormat Capabilities::Formats::*format;
};
const std::vector<LimitEntry>& limitTable();
const std::vector<FeatureEntry>& featureTable();
const std::vector<FormatEntry>& formatTable();

// Normalises "GL_EXT_foo" and "EXT_foo" to "EXT_foo".
std::string canonicalExtensionName(std::string name);

// Reads the current context. `disabled` names extensions to treat as absent.
Capabilities queryCapabilities(Api api, const std::vector<std::string>& disabled,
                               ErrorChecks errorChecks = ErrorChecks::Auto);

// Derives features and formats from api + extensions; separate from the GL queries so the
// decision logic is unit-tested without a context.
void deriveFeatures(Capabilities& caps);

}  // namespace td::platform
