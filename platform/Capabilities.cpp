#include "Capabilities.h"

#include <algorithm>
#include <sstream>

#include "gl.h"

namespace td::platform {

std::string canonicalExtensionName(std::string name) {
  if (name.rfind("GL_", 0) == 0) name.erase(0, 3);
  return name;
}

bool Capabilities::has(const std::string& extension) const {
  return extensions.count(canonicalExtensionName(extension)) != 0;
}

static bool isDisabled(const Capabilities& caps, const std::string& name) {
  return std::find(caps.disabledExtensions.begin(), caps.disabledExtensions.end(), name) !=
         caps.disabledExtensions.end();
}

void deriveFeatures(Capabilities& caps) {
  const bool core = caps.api == Api::GL;
  // Float colour targets: core in desktop GL 3.0+; an extension on GLES 3.0 and WebGL2.
  // Disabling EXT_color_buffer_float also forces the fallback on desktop GL, so the fallback
  // path can be tested on a machine that does not need it.
  if (isDisabled(caps, "EXT_color_buffer_float")) {
    caps.colorBufferFloat = {false, "EXT_color_buffer_float disabled by option"};
  } else if (core) {
    caps.colorBufferFloat = {true, "core in OpenGL 3.0+"};
  } else if (caps.has("EXT_color_buffer_float")) {
    caps.colorBufferFloat = {true, "EXT_color_buffer_float"};
  } else {
    caps.colorBufferFloat = {false, "EXT_color_buffer_float missing"};
  }

  if (caps.colorBufferFloat.available) {
    caps.colorBufferHalfFloat = {true, "implied by float colour buffers"};
  } else if (isDisabled(caps, "EXT_color_buffer_half_float")) {
    caps.colorBufferHalfFloat = {false, "EXT_color_buffer_half_float disabled by option"};
  } else if (core) {
    // Desktop GL renders half floats since 3.0 and lists no EXT_ name for it, so a context
    // with float targets switched off still has them (as a GLES 3.0 device with the extension).
    caps.colorBufferHalfFloat = {true, "core in OpenGL 3.0+"};
  } else if (caps.has("EXT_color_buffer_half_float")) {
    caps.colorBufferHalfFloat = {true, "EXT_color_buffer_half_float"};
  } else {
    caps.colorBufferHalfFloat = {false, "EXT_color_buffer_half_float missing"};
  }

  if (core) {
    caps.gpuTimerQuery = isDisabled(caps, "ARB_timer_query")
                             ? Capabilities::Feature{false, "ARB_timer_query disabled by option"}
                             : Capabilities::Feature{true, "core in OpenGL 3.3+"};
  } else if (caps.has("EXT_disjoint_timer_query_webgl2")) {
    caps.gpuTimerQuery = {true, "EXT_disjoint_timer_query_webgl2"};
  } else if (caps.has("EXT_disjoint_timer_query")) {
    caps.gpuTimerQuery = {true, "EXT_disjoint_timer_query"};
  } else {
    caps.gpuTimerQuery = {false, "no timer query extension; CPU timing only"};
  }

  // Occlusion queries are core everywhere; the conservative kind (may answer "visible" for
  // hidden samples, never the reverse, and may skip per-sample work) is GLES 3.0 / WebGL 2
  // core but needs GL 4.3 or ARB_ES3_compatibility on desktop GL 4.2.
  if (!core) {
    caps.occlusionQueryConservative = {true, "core in OpenGL ES 3.0 / WebGL 2"};
  } else if (isDisabled(caps, "ARB_ES3_compatibility")) {
    caps.occlusionQueryConservative = {false, "ARB_ES3_compatibility disabled by option; exact queries"};
  } else if (caps.has("ARB_ES3_compatibility")) {
    caps.occlusionQueryConservative = {true, "ARB_ES3_compatibility"};
  } else {
    caps.occlusionQueryConservative = {false, "ARB_ES3_compatibility missing; exact queries"};
  }

  caps.frameErrorChecks =
      caps.api == Api::WebGL2
          ? Capabilities::Feature{false, "WebGL: getError() waits for the GPU process; checked on resource changes"}
          : Capabilities::Feature{true, "native: glGetError() reads driver state"};

  if (caps.has("EXT_texture_filter_anisotropic") || caps.has("ARB_texture_filter_anisotropic")) {
    caps.textureFilterAnisotropic = {true, "EXT/ARB_texture_filter_anisotropic"};
  } else {
    caps.textureFilterAnisotropic = {false, "EXT_texture_filter_anisotropic missing"};
  }

  // S3TC: an extension everywhere (patents kept it out of core); WebGL names it its own way.
  if (caps.has("EXT_texture_compression_s3tc")) {
    caps.textureS3tc = {true, "EXT_texture_compression_s3tc"};
  } else if (caps.has("WEBGL_compressed_texture_s3tc")) {
    caps.textureS3tc = {true, "WEBGL_compressed_texture_s3tc"};
  } else {
    caps.textureS3tc = {false, "EXT_texture_compression_s3tc missing"};
  }
  if (!caps.textureS3tc.available) {
    caps.textureS3tcSrgb = {false, "no S3TC"};
  } else if (core ? caps.has("EXT_texture_sRGB") : caps.has("EXT_texture_compression_s3tc_srgb")) {
    caps.textureS3tcSrgb = {true, core ? "EXT_texture_sRGB" : "EXT_texture_compression_s3tc_srgb"};
  } else if (caps.has("WEBGL_compressed_texture_s3tc_srgb")) {
    caps.textureS3tcSrgb = {true, "WEBGL_compressed_texture_s3tc_srgb"};
  } else {
    caps.textureS3tcSrgb = {false, "no sRGB S3TC extension"};
  }

  // Clip control. Disabling ARB_clip_control (or EXT_clip_control) turns it off even where it
  // is core, so the standard-depth fallback can be tested anywhere.
  if (isDisabled(caps, "ARB_clip_control") || isDisabled(caps, "EXT_clip_control")) {
    caps.clipControl = {false, "clip control disabled by option"};
  } else if (core && (caps.versionMajor > 4 || (caps.versionMajor == 4 && caps.versionMinor >= 5))) {
    caps.clipControl = {true, "core in OpenGL 4.5"};
  } else if (core && caps.has("ARB_clip_control")) {
    caps.clipControl = {true, "ARB_clip_control"};
  } else if (!core && caps.has("EXT_clip_control")) {
    caps.clipControl = {true, "EXT_clip_control"};
  } else {
    caps.clipControl = {false, core ? "ARB_clip_control missing (OpenGL before 4.5)" : "EXT_clip_control missing"};
  }

  // RGBA32UI is colour-renderable in every GLES 3.0 context, so packed G-buffer data always
  // has a home; positions need float targets, else the 16-bit fallback.
  // Without even half floats, floats are stored as bits (floatBitsToUint).
  caps.formats.gbufferPosition =
      firstRenderable({TextureFormat::RGBA32F, TextureFormat::RGBA16F, TextureFormat::RGBA32UI}, caps);
}

static int getInt(GLenum e) {
  GLint v = 0;
  glGetIntegerv(e, &v);
  return v;
}

static std::string getString(GLenum e) {
  const GLubyte* s = glGetString(e);
  return s ? reinterpret_cast<const char*>(s) : "";
}

Capabilities queryCapabilities(Api api, const std::vector<std::string>& disabled,
                               ErrorChecks errorChecks) {
  Capabilities caps;
  caps.api = api;
  for (const auto& d : disabled) caps.disabledExtensions.push_back(canonicalExtensionName(d));
  caps.version = getString(GL_VERSION);
  caps.renderer = getString(GL_RENDERER);
  caps.vendor = getString(GL_VENDOR);
  caps.shadingLanguage = getString(GL_SHADING_LANGUAGE_VERSION);
  caps.versionMajor = getInt(GL_MAJOR_VERSION);
  caps.versionMinor = getInt(GL_MINOR_VERSION);

  auto& l = caps.limits;
  l.maxTextureSize = getInt(GL_MAX_TEXTURE_SIZE);
  l.maxRenderbufferSize = getInt(GL_MAX_RENDERBUFFER_SIZE);
  GLint vp[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, vp);
  l.maxViewportWidth = vp[0];
  l.maxViewportHeight = vp[1];
  l.maxDrawBuffers = getInt(GL_MAX_DRAW_BUFFERS);
  l.maxColorAttachments = getInt(GL_MAX_COLOR_ATTACHMENTS);
  l.maxVertexAttribs = getInt(GL_MAX_VERTEX_ATTRIBS);
  l.maxCombinedTextureUnits = getInt(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS);
  l.maxUniformBlockSize = getInt(GL_MAX_UNIFORM_BLOCK_SIZE);
  l.maxUniformBufferBindings = getInt(GL_MAX_UNIFORM_BUFFER_BINDINGS);
  l.maxSamples = getInt(GL_MAX_SAMPLES);

  const int count = getInt(GL_NUM_EXTENSIONS);
  for (int i = 0; i < count; ++i) {
    const GLubyte* s = glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i));
    if (!s) continue;
    std::string name = canonicalExtensionName(reinterpret_cast<const char*>(s));
    if (std::find(caps.disabledExtensions.begin(), caps.disabledExtensions.end(), name) ==
        caps.disabledExtensions.end())
      caps.extensions.insert(name);
  }
  while (glGetError() != GL_NO_ERROR) {
  }  // a limit unknown to this flavour must not leak an error into the first frame
  deriveFeatures(caps);
  if (caps.textureFilterAnisotropic.available) {
    glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &l.maxTextureAnisotropy);
    while (glGetError() != GL_NO_ERROR) {
    }  // listed but the query refused: the limit stays 1 and no error reaches a frame
  }
  if (errorChecks == ErrorChecks::EveryFrame)
    caps.frameErrorChecks = {true, "forced by TEARDROP_GL_ERROR_CHECKS=every-frame"};
  else if (errorChecks == ErrorChecks::OnChange)
    caps.frameErrorChecks = {false, "forced by TEARDROP_GL_ERROR_CHECKS=on-change"};
  return caps;
}

const std::vector<LimitEntry>& limitTable() {
  using L = Capabilities::Limits;
  static const std::vector<LimitEntry> table = {
      {"max_texture_size", "texture", &L::maxTextureSize},
      {"max_renderbuffer_size", "renderbuffer", &L::maxRenderbufferSize},
      {"max_viewport_width", "viewport width", &L::maxViewportWidth},
      {"max_viewport_height", "viewport height", &L::maxViewportHeight},
      {"max_draw_buffers", "draw buffers", &L::maxDrawBuffers},
      {"max_color_attachments", "colour attachments", &L::maxColorAttachments},
      {"max_vertex_attribs", "vertex attributes", &L::maxVertexAttribs},
      {"max_combined_texture_units", "texture units", &L::maxCombinedTextureUnits},
      {"max_uniform_block_size", "uniform block bytes", &L::maxUniformBlockSize},
      {"max_uniform_buffer_bindings", "uniform buffer bindings", &L::maxUniformBufferBindings},
      {"max_samples", "samples", &L::maxSamples},
  };
  return table;
}

const std::vector<FeatureEntry>& featureTable() {
  using C = Capabilities;
  static const std::vector<FeatureEntry> table = {
      {"color_buffer_float", "float colour targets", &C::colorBufferFloat, "yes", "no"},
      {"color_buffer_half_float", "half-float colour targets", &C::colorBufferHalfFloat, "yes", "no"},
      {"gpu_timer_query", "gpu timer", &C::gpuTimerQuery, "yes", "no"},
      {"occlusion_query_conservative", "occlusion queries", &C::occlusionQueryConservative, "conservative", "exact"},
      {"texture_filter_anisotropic", "anisotropic filtering", &C::textureFilterAnisotropic, "yes", "no"},
      {"texture_s3tc", "BC1-3 textures", &C::textureS3tc, "yes", "no"},
      {"texture_s3tc_srgb", "sRGB BC1-3 textures", &C::textureS3tcSrgb, "yes", "no"},
      {"frame_error_checks", "gl errors checked every frame", &C::frameErrorChecks, "yes", "no"},
      {"clip_control", "clip control", &C::clipControl, "yes", "no"},
  };
  return table;
}

const std::vector<FormatEntry>& formatTable() {
  using F = Capabilities::Formats;
  static const std::vector<FormatEntry> table = {
      {"output_color", "output", &F::outputColor},
      {"depth", "depth", &F::depth},
      {"scene_depth", "scene depth", &F::sceneDepth},
      {"gbuffer_packed", "gbuffer packed", &F::gbufferPacked},
      {"gbuffer_position", "gbuffer position", &F::gbufferPosition},
  };
  return table;
}

std::string Capabilities::describe() const {
  std::ostringstream o;
  o << "teardrop: context " << apiName(api) << " " << versionMajor << "." << versionMinor
    << " | " << version << "\n"
    << "  renderer: " << renderer << " (" << vendor << ")\n"
    << "  glsl: " << shadingLanguage << "\n  limits:";
  const char* sep = " ";
  for (const LimitEntry& l : limitTable()) o << sep << l.label << " " << limits.*l.value, sep = ", ";
  o << ", anisotropy " << limits.maxTextureAnisotropy << "\n";
  for (const FeatureEntry& f : featureTable()) {
    const Feature& v = this->*f.feature;
    o << "  " << f.label << ": " << (v.available ? f.on : f.off) << " (" << v.reason << ")\n";
  }
  o << "  formats:";
  sep = " ";
  for (const FormatEntry& f : formatTable()) o << sep << f.label << " " << formatName(formats.*f.format), sep = ", ";
  o << "\n  extensions: " << extensions.size();
  if (!disabledExtensions.empty()) {
    o << " (disabled:";
    for (const auto& d : disabledExtensions) o << " " << d;
    o << ")";
  }
  return o.str();
}

}  // namespace td::platform
