#include <cstdlib>

#include <set>

#include <gtest/gtest.h>

#include "render/CapabilitiesJson.h"
#include "core/JsonReader.h"
#include "platform/Capabilities.h"
#include "platform/ContextOptions.h"

namespace td::platform {
namespace {

// The environment is part of the input; each test states it.
struct CleanEnv {
  CleanEnv() {
    unsetenv("TEARDROP_API");
    unsetenv("TEARDROP_DISABLE_EXTENSIONS");
    unsetenv("TEARDROP_GL_ERROR_CHECKS");
  }
  ~CleanEnv() {
    unsetenv("TEARDROP_API");
    unsetenv("TEARDROP_DISABLE_EXTENSIONS");
    unsetenv("TEARDROP_GL_ERROR_CHECKS");
  }
};

TEST(PlatformOptions, FlagsSelectApiAndDisabledExtensions) {
  CleanEnv env;
  ContextOptions o;
  std::vector<std::string> args = {"--size", "8x8", "--api", "gles",
                                   "--disable-extensions=GL_EXT_color_buffer_float,OES_foo"};
  std::string error;
  ASSERT_TRUE(applyPlatformOptions(o, args, error)) << error;
  EXPECT_EQ(o.api, Api::GLES);
  EXPECT_EQ(o.disabledExtensions,
            (std::vector<std::string>{"GL_EXT_color_buffer_float", "OES_foo"}));
  EXPECT_EQ(args, (std::vector<std::string>{"--size", "8x8"}));  // the rest is left alone
}

TEST(PlatformOptions, EnvironmentAppliesAndFlagsWin) {
  CleanEnv env;
  setenv("TEARDROP_API", "gles", 1);
  setenv("TEARDROP_DISABLE_EXTENSIONS", "EXT_a, EXT_b", 1);
  ContextOptions o;
  std::vector<std::string> none;
  std::string error;
  ASSERT_TRUE(applyPlatformOptions(o, none, error)) << error;
  EXPECT_EQ(o.api, Api::GLES);
  EXPECT_EQ(o.disabledExtensions, (std::vector<std::string>{"EXT_a", "EXT_b"}));
  std::vector<std::string> args = {"--api=gl"};
  ASSERT_TRUE(applyPlatformOptions(o, args, error)) << error;
  EXPECT_EQ(o.api, Api::GL);
}

TEST(PlatformOptions, BadValuesAreErrorsNamingTheSource) {
  CleanEnv env;
  ContextOptions o;
  std::string error;
  std::vector<std::string> args = {"--api", "vulkan"};
  EXPECT_FALSE(applyPlatformOptions(o, args, error));
  EXPECT_NE(error.find("--api"), std::string::npos) << error;
  EXPECT_NE(error.find("vulkan"), std::string::npos) << error;
  std::vector<std::string> dangling = {"--api"};
  EXPECT_FALSE(applyPlatformOptions(o, dangling, error));
  setenv("TEARDROP_API", "dx12", 1);
  std::vector<std::string> none;
  EXPECT_FALSE(applyPlatformOptions(o, none, error));
  EXPECT_NE(error.find("TEARDROP_API"), std::string::npos) << error;
}

TEST(PlatformOptions, GlErrorCheckPolicyComesFromTheEnvironment) {
  CleanEnv env;
  ContextOptions o;
  std::vector<std::string> none;
  std::string error;
  ASSERT_TRUE(applyPlatformOptions(o, none, error)) << error;
  EXPECT_EQ(o.errorChecks, ErrorChecks::Auto);
  setenv("TEARDROP_GL_ERROR_CHECKS", "on-change", 1);
  ASSERT_TRUE(applyPlatformOptions(o, none, error)) << error;
  EXPECT_EQ(o.errorChecks, ErrorChecks::OnChange);
  setenv("TEARDROP_GL_ERROR_CHECKS", "every-frame", 1);
  ASSERT_TRUE(applyPlatformOptions(o, none, error)) << error;
  EXPECT_EQ(o.errorChecks, ErrorChecks::EveryFrame);
  setenv("TEARDROP_GL_ERROR_CHECKS", "sometimes", 1);
  EXPECT_FALSE(applyPlatformOptions(o, none, error));
  EXPECT_NE(error.find("TEARDROP_GL_ERROR_CHECKS"), std::string::npos) << error;
  EXPECT_NE(error.find("sometimes"), std::string::npos) << error;
}

TEST(Capabilities, GlErrorsAreCheckedEveryFrameNativelyOnly) {
  // In a browser getError() waits for the GPU process: not after every frame there.
  for (Api api : {Api::GL, Api::GLES, Api::WebGL2}) {
    Capabilities caps;
    caps.api = api;
    deriveFeatures(caps);
    EXPECT_EQ(caps.frameErrorChecks.available, api != Api::WebGL2) << apiName(api);
    EXPECT_FALSE(caps.frameErrorChecks.reason.empty());
  }
}

TEST(Capabilities, ExtensionNamesAreCanonical) {
  EXPECT_EQ(canonicalExtensionName("GL_EXT_color_buffer_float"), "EXT_color_buffer_float");
  EXPECT_EQ(canonicalExtensionName("EXT_color_buffer_float"), "EXT_color_buffer_float");
  Capabilities c;
  c.extensions = {"EXT_color_buffer_float"};
  EXPECT_TRUE(c.has("GL_EXT_color_buffer_float"));
  EXPECT_FALSE(c.has("OES_texture_float_linear"));
}

TEST(Capabilities, FloatTargetsAreCoreOnDesktopAndAnExtensionOnEs) {
  Capabilities gl;
  gl.api = Api::GL;
  deriveFeatures(gl);
  EXPECT_TRUE(gl.colorBufferFloat.available);
  EXPECT_EQ(gl.formats.gbufferPosition, TextureFormat::RGBA32F);
  EXPECT_TRUE(gl.gpuTimerQuery.available);

  Capabilities es;
  es.api = Api::GLES;
  deriveFeatures(es);
  EXPECT_FALSE(es.colorBufferFloat.available);
  EXPECT_EQ(es.formats.gbufferPosition, TextureFormat::RGBA32UI);  // not even half floats
  EXPECT_EQ(es.formats.gbufferPacked, TextureFormat::RGBA32UI);
  EXPECT_FALSE(es.gpuTimerQuery.available);

  es.extensions = {"EXT_color_buffer_half_float"};
  deriveFeatures(es);
  EXPECT_EQ(es.formats.gbufferPosition, TextureFormat::RGBA16F);

  Capabilities web;
  web.api = Api::WebGL2;
  web.extensions = {"EXT_color_buffer_float", "EXT_disjoint_timer_query_webgl2"};
  deriveFeatures(web);
  EXPECT_TRUE(web.colorBufferFloat.available);
  EXPECT_EQ(web.formats.gbufferPosition, TextureFormat::RGBA32F);
  EXPECT_TRUE(web.gpuTimerQuery.available);
}

// Clip control (reversed depth): core from GL 4.5, ARB_clip_control before it, EXT_clip_control
// on GLES and WebGL2; disabling either name turns it off, core or not.
TEST(Capabilities, ClipControlIsCoreInGl45AndAnExtensionElsewhere) {
  Capabilities gl;
  gl.api = Api::GL;
  gl.versionMajor = 4, gl.versionMinor = 5;
  deriveFeatures(gl);
  EXPECT_TRUE(gl.clipControl.available);
  EXPECT_EQ(gl.formats.sceneDepth, TextureFormat::Depth32F);
  gl.versionMinor = 2;
  deriveFeatures(gl);
  EXPECT_FALSE(gl.clipControl.available);
  gl.extensions = {"ARB_clip_control"};
  deriveFeatures(gl);
  EXPECT_TRUE(gl.clipControl.available);
  gl.versionMinor = 6;
  gl.disabledExtensions = {"ARB_clip_control"};
  deriveFeatures(gl);
  EXPECT_FALSE(gl.clipControl.available);
  EXPECT_EQ(gl.clipControl.reason, "clip control disabled by option");

  Capabilities es;
  es.api = Api::GLES;
  deriveFeatures(es);
  EXPECT_FALSE(es.clipControl.available);
  EXPECT_EQ(es.clipControl.reason, "EXT_clip_control missing");
  es.extensions = {"EXT_clip_control"};
  deriveFeatures(es);
  EXPECT_TRUE(es.clipControl.available);
  Capabilities web;
  web.api = Api::WebGL2;
  web.extensions = {"EXT_clip_control"};
  deriveFeatures(web);
  EXPECT_TRUE(web.clipControl.available);
}

// Disabling an extension forces its fallback even where the feature is core.
TEST(Capabilities, DisablingColorBufferFloatForcesTheFallbackEverywhere) {
  Capabilities gl;
  gl.api = Api::GL;
  gl.disabledExtensions = {"EXT_color_buffer_float"};
  deriveFeatures(gl);
  EXPECT_FALSE(gl.colorBufferFloat.available);
  EXPECT_NE(gl.colorBufferFloat.reason.find("disabled"), std::string::npos);
  EXPECT_NE(gl.formats.gbufferPosition, TextureFormat::RGBA32F);
}

TEST(Capabilities, JsonNamesFormatsAndFeatures) {
  Capabilities c;
  c.api = Api::GLES;
  c.renderer = "llvmpipe \"quoted\"";
  c.extensions = {"EXT_color_buffer_float"};
  deriveFeatures(c);
  const std::string j = capabilitiesJson(c);
  // Read back as JSON, so the test checks fields and values, not substrings of the text.
  JsonValue v;
  std::string error;
  ASSERT_TRUE(parseJson(j, v, error)) << error << "\n" << j;
  EXPECT_EQ(v.get("api").asString(), "gles") << j;
  EXPECT_EQ(v.get("formats").get("gbuffer_position").asString(), "RGBA32F") << j;
  EXPECT_EQ(v.get("renderer").asString(), "llvmpipe \"quoted\"") << j;  // escaped and back
  bool listed = false;
  for (const JsonValue& e : v.get("extensions").items()) listed |= e.asString() == "EXT_color_buffer_float";
  EXPECT_TRUE(listed) << j;
  EXPECT_TRUE(v.get("features").get("color_buffer_float").get("available").asBool()) << j;
}

// One table serves the log and the JSON: every limit, feature and format in it is in both.
TEST(Capabilities, TheLogAndTheJsonListEveryEntryOfTheTables) {
  Capabilities c;
  c.api = Api::GL;
  c.limits.maxSamples = 4;
  deriveFeatures(c);
  const std::string log = c.describe();
  JsonValue v;
  std::string error;
  ASSERT_TRUE(parseJson(capabilitiesJson(c), v, error)) << error;
  for (const LimitEntry& l : limitTable()) {
    EXPECT_TRUE(v.get("limits").has(l.key)) << l.key;
    EXPECT_NE(log.find(std::string(l.label) + " "), std::string::npos) << l.label << "\n" << log;
  }
  EXPECT_EQ(v.get("limits").get("max_samples").asNumber(), 4.0);
  for (const FeatureEntry& f : featureTable()) {
    EXPECT_TRUE(v.get("features").has(f.key)) << f.key;
    EXPECT_NE(log.find(std::string("  ") + f.label + ": "), std::string::npos) << f.label << "\n" << log;
  }
  for (const FormatEntry& f : formatTable()) {
    EXPECT_EQ(v.get("formats").get(f.key).asString(), formatName(c.formats.*f.format)) << f.key;
    EXPECT_NE(log.find(std::string(f.label) + " " + formatName(c.formats.*f.format)), std::string::npos) << f.label;
  }
  EXPECT_EQ(featureTable().size(), 9u);  // a Feature member added to Capabilities must be added to the table
}

// One table of render-target formats: every format has its own row and name, and the fallback
// chains pick by what the context renders.
TEST(TextureFormats, EveryFormatHasItsRowAndTheFallbacksFollowTheContext) {
  std::set<std::string> names;
  for (TextureFormat f : {TextureFormat::RGBA8, TextureFormat::R8, TextureFormat::R16F, TextureFormat::RGBA16F,
                          TextureFormat::RGBA32F, TextureFormat::RGBA32UI, TextureFormat::Depth24,
                          TextureFormat::Depth32F}) {
    EXPECT_EQ(formatInfo(f).format, f) << formatName(f);
    EXPECT_GT(formatInfo(f).bytes, 0) << formatName(f);
    names.insert(formatName(f));
  }
  EXPECT_EQ(names.size(), 8u);
  EXPECT_STREQ(formatName(TextureFormat::Depth24), "DEPTH_COMPONENT24");
  EXPECT_TRUE(formatInfo(TextureFormat::Depth24).depth);
  EXPECT_STREQ(formatName(TextureFormat::Depth32F), "DEPTH_COMPONENT32F");
  EXPECT_TRUE(formatInfo(TextureFormat::Depth32F).depth);
  Capabilities none;  // GLES without float or half-float targets
  none.api = Api::GLES;
  deriveFeatures(none);
  EXPECT_FALSE(renderable(TextureFormat::R16F, none));
  EXPECT_TRUE(renderable(TextureFormat::RGBA32UI, none));
  EXPECT_EQ(firstRenderable({TextureFormat::R16F, TextureFormat::R8}, none), TextureFormat::R8);
  Capabilities half = none;
  half.colorBufferHalfFloat = {true, "test"};
  EXPECT_EQ(firstRenderable({TextureFormat::RGBA32F, TextureFormat::RGBA16F, TextureFormat::RGBA32UI}, half),
            TextureFormat::RGBA16F);
  Capabilities gl;
  gl.api = Api::GL;
  deriveFeatures(gl);
  EXPECT_EQ(firstRenderable({TextureFormat::R16F, TextureFormat::R8}, gl), TextureFormat::R16F);
}

}  // namespace
}  // namespace td::platform
