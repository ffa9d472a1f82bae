// Rendering edge cases through the API under test.
#include <cmath>

#include <gtest/gtest.h>

#include "render/CapabilitiesJson.h"
#include "core/ErrorId.h"
#include "GlTestSupport.h"
#include "assets/Primitives.h"
#include "scene/MeshRenderer.h"
#include "render/Shader.h"
#include "scene/Camera.h"
#include "scene/Light.h"
#include "scene/Mesh.h"
#include "scene/Script.h"
#include "builders/BuiltinScenes.h"

namespace td {
namespace {

void primitives(Scene& s) {
  std::string error;
  ASSERT_TRUE(buildBuiltinScene("primitives", s, error)) << error;
}

TEST(Context, ReportsTheRequestedApiAndHonoursDisabledExtensions) {
  const test::Capture c = test::renderHeadless([](Scene&) {}, 4, 4);
  ASSERT_EQ(c.exitCode, 0);
  const platform::Capabilities& caps = c.capabilities;
  EXPECT_EQ(platform::apiName(caps.api), test::apiUnderTest());
  const platform::ContextOptions o = test::contextUnderTest(4, 4);
  for (const std::string& ext : o.disabledExtensions) {
    const std::string name = platform::canonicalExtensionName(ext);
    // Listed as disabled, absent from the extension set.
    EXPECT_NE(std::find(caps.disabledExtensions.begin(), caps.disabledExtensions.end(), name),
              caps.disabledExtensions.end())
        << name << " in " << capabilitiesJson(caps);
    EXPECT_EQ(caps.extensions.count(name), 0u) << name;
  }
  if (std::find(o.disabledExtensions.begin(), o.disabledExtensions.end(),
                "EXT_color_buffer_float") != o.disabledExtensions.end()) {
    EXPECT_FALSE(caps.colorBufferFloat.available) << capabilitiesJson(caps);
    EXPECT_NE(caps.formats.gbufferPosition, platform::TextureFormat::RGBA32F);
  }
}

TEST(HardCases, ZeroByZeroTargetRendersWithoutError) {
  const test::Capture c = test::renderHeadless(primitives, 0, 0);
  ASSERT_EQ(c.exitCode, 0);
  EXPECT_TRUE(c.stats.lastFrame.passes.empty());
  EXPECT_EQ(c.stats.lastFrame.culledPasses, std::vector<std::string>{"forward"});
  EXPECT_EQ(c.stats.lastFrame.drawCalls, 0);
  EXPECT_TRUE(c.image.pixels.empty());
}

TEST(HardCases, OneByOneTargetRenders) {
  const test::Capture c = test::renderHeadless(primitives, 1, 1);
  ASSERT_EQ(c.exitCode, 0);
  EXPECT_EQ(c.stats.lastFrame.passes, std::vector<std::string>{"forward"});
  ASSERT_EQ(c.image.pixels.size(), 4u);
  EXPECT_EQ(c.image.pixels[3], 255);
  // FXAA on a picture of one pixel: every neighbour it reads is that pixel (clamped).
  EngineOptions o = test::optionsUnderTest(1, 1, 1);
  o.output.aa = EffectMode::On;
  const test::Capture aa = test::runHeadless(o, primitives);
  ASSERT_EQ(aa.exitCode, 0) << aa.error;
  EXPECT_EQ(aa.stats.lastFrame.passes, (std::vector<std::string>{"forward", "fxaa"}));
  ASSERT_EQ(aa.image.pixels.size(), 4u);
  EXPECT_EQ(aa.image.pixels[3], 255);
}

TEST(HardCases, EmptySceneIsTheBackgroundEverywhere) {
  const test::Capture c = test::renderHeadless(
      [](Scene& s) {
        std::string error;
        ASSERT_TRUE(buildBuiltinScene("empty", s, error)) << error;
      },
      16, 8);
  ASSERT_EQ(c.exitCode, 0);
  EXPECT_EQ(c.stats.lastFrame.drawCalls, 0);
  // Background sRGB(0.12, 0.14, 0.18) -> bytes 31, 36, 46.
  for (size_t i = 0; i < c.image.pixels.size(); i += 4) {
    ASSERT_NEAR(c.image.pixels[i], 31, 1);
    ASSERT_NEAR(c.image.pixels[i + 1], 36, 1);
    ASSERT_NEAR(c.image.pixels[i + 2], 46, 1);
  }
}

TEST(HardCases, SceneWithoutCameraClearsOnly) {
  const test::Capture c = test::renderHeadless(
      [](Scene& s) {
        GameObject& o = s.createObject("lonely");
        o.addComponent<Mesh>()->setData(primitives::single(primitives::cube()));
        o.addComponent<MeshRenderer>();
      },
      8, 8);
  ASSERT_EQ(c.exitCode, 0);
  EXPECT_EQ(c.stats.lastFrame.drawCalls, 0);
}

// A point light inside a surface, a zero-length normal and a NaN normal: every pixel stays a
// finite, in-range colour (the shader's guards), and the lit sphere is not black.
TEST(HardCases, DegenerateNormalsAndZeroDistanceLightsStayFinite) {
  const test::Capture c = test::renderHeadless(
      [](Scene& s) {
        MeshShape quad = primitives::plane(2, 2);
        quad.vertices[0].normal = glm::vec3(0.0f);
        quad.vertices[1].normal = glm::vec3(NAN, 0.0f, 0.0f);
        GameObject& floor = s.createObject("floor");
        floor.addComponent<Mesh>()->setData(primitives::single(quad));
        floor.addComponent<MeshRenderer>()->setMaterial(Material::phong({0.8f, 0.8f, 0.8f}, {1, 1, 1}, 0.0f));
        GameObject& lamp = s.createObject("lamp");
        Light* l = lamp.addComponent<Light>();
        l->type = Light::Type::Point;
        l->intensity = 1e6f;
        lamp.transform().setPosition(0, 0, 0);  // on the surface: distance 0
        GameObject& cam = s.createObject("camera");
        cam.addComponent<Camera>();
        placeCamera(s, {0, 2, 2}, {0, 0, 0});
      },
      64, 64);
  ASSERT_EQ(c.exitCode, 0);
  EXPECT_EQ(c.stats.lastFrame.drawCalls, 1);
  int lit = 0;
  for (size_t i = 0; i < c.image.pixels.size(); i += 4)
    if (c.image.pixels[i] > 40) ++lit;
  EXPECT_GT(lit, 100);
}

class FrameCounter : public Script {
 public:
  FrameCounter(GameObject& o, int& setups, int& updates, int& cleans, double& dt)
      : Script(o), setups_(setups), updates_(updates), cleans_(cleans), dt_(dt) {}
  void setup() override { ++setups_; }
  void update() override {
    ++updates_;
    dt_ = deltaTime();
  }
  void clean() override { ++cleans_; }

 private:
  int &setups_, &updates_, &cleans_;
  double& dt_;
};

TEST(EngineLoop, RunsSetupOnceUpdateEveryFrameCleanOnce) {
  int setups = 0, updates = 0, cleans = 0;
  double dt = 0;
  const test::Capture c = test::renderHeadless(
      [&](Scene& s) {
        s.createObject("counter").addComponent<FrameCounter>(setups, updates, cleans, dt);
      },
      8, 8, 5);
  ASSERT_EQ(c.exitCode, 0);
  EXPECT_EQ(setups, 1);
  EXPECT_EQ(updates, 5);
  EXPECT_EQ(cleans, 1);
  EXPECT_DOUBLE_EQ(dt, 1.0 / 60.0);
  EXPECT_EQ(c.stats.frames, 5);
  EXPECT_EQ(c.stats.frameMs.size(), 5u);
}

TEST(EngineLoop, StatisticsCountGpuMemoryAndTargets) {
  const test::Capture c = test::renderHeadless(primitives, 64, 32);
  ASSERT_EQ(c.exitCode, 0);
  const FrameStats& f = c.stats.lastFrame;
  EXPECT_GT(f.memory.bufferBytes, 0);
  EXPECT_GT(f.memory.textureBytes, 0);
  EXPECT_EQ(f.memory.renderTargetBytes, 64 * 32 * 8);  // RGBA8 + DEPTH24 (stored as 32 bits)
  ASSERT_EQ(f.renderTargets.size(), 2u);
  EXPECT_EQ(f.renderTargets[0].format, "RGBA8");
  EXPECT_EQ(f.renderTargets[0].width, 64);
  // Only the variants the scene uses were compiled: the lit ones for its three lights (all
  // reach every object, so they are read in frame order; the first is the point lamp: mask
  // 1; the fill light has no specular: mask 3); basic has no light loop.
  EXPECT_EQ(f.programs, (std::vector<std::string>{
                            "basic", "basic+TD_DIFFUSE_MAP",
                            "phong+TD_DIFFUSE_MAP+TD_LIGHT_COUNT=3+TD_LIGHT_POINT_MASK=1+TD_LIGHT_SPECULAR_MASK=3+TD_LIGHTS_IN_ORDER",
                            "phong+TD_LIGHT_COUNT=3+TD_LIGHT_POINT_MASK=1+TD_LIGHT_SPECULAR_MASK=3+TD_LIGHTS_IN_ORDER"}));
}

// With post AA the forward pass draws the picture into FXAA's input and a depth target of its
// own, and the material programs stop before the encode where that input holds light.
TEST(EngineLoop, PostAaAddsItsTargetsAndPrograms) {
  EngineOptions o = test::optionsUnderTest(64, 32, 1);
  o.output.aa = EffectMode::On;
  const test::Capture c = test::runHeadless(o, primitives);
  ASSERT_EQ(c.exitCode, 0) << c.error;
  const FrameStats& f = c.stats.lastFrame;
  EXPECT_EQ(f.passes, (std::vector<std::string>{"forward", "fxaa"}));
  // The output's RGBA8 + DEPTH24, FXAA's input (the picture's light, RGBA16F, where half
  // floats render; else the encoded picture, RGBA8) and the forward pass's DEPTH24.
  const bool halfFloats = platform::renderable(platform::TextureFormat::RGBA16F, c.capabilities);
  EXPECT_EQ(f.memory.renderTargetBytes, 64 * 32 * (8 + (halfFloats ? 8 : 4) + 4));
  ASSERT_EQ(f.renderTargets.size(), 4u);
  std::string pictureFormat, depthFormat;
  for (const auto& t : f.renderTargets) {
    if (t.name == "post.picture") pictureFormat = t.format;
    if (t.name == "scene.depth") depthFormat = t.format;
  }
  EXPECT_EQ(pictureFormat, halfFloats ? "RGBA16F" : "RGBA8");
  EXPECT_EQ(depthFormat, "DEPTH_COMPONENT32F");
  const std::string out = halfFloats ? "+TD_OUTPUT_DISPLAY_LINEAR" : "";
  const std::string lights = "+TD_LIGHT_COUNT=3+TD_LIGHT_POINT_MASK=1+TD_LIGHT_SPECULAR_MASK=3+TD_LIGHTS_IN_ORDER";
  std::vector<std::string> programs{"basic" + out, "basic+TD_DIFFUSE_MAP" + out,
                                    halfFloats ? "fxaa" : "fxaa+TD_FXAA_ENCODED_INPUT",
                                    "phong+TD_DIFFUSE_MAP" + out + lights, "phong" + out + lights};
  std::sort(programs.begin(), programs.end());  // the statistics list them by name
  EXPECT_EQ(f.programs, programs);
}

// An engine app that resizes its headless output between frames.
class ResizeApp final : public Engine {
 public:
  using Engine::Engine;
  std::vector<std::pair<int, int>> sizes;

 protected:
  void setup() override {
    std::string error;
    buildBuiltinScene("primitives", scene(), error);
  }
  void update() override {
    std::string error;
    if (frameCount() == 1 && !context()->resize(48, 20, error)) fail(error);
    sizes.push_back({context()->width(), context()->height()});
  }
  void clean() override {
    lastTargets = stats().lastFrame.renderTargets;
  }

 public:
  std::vector<RenderTargetStat> lastTargets;
};

TEST(EngineLoop, ResizeReallocatesTheOutput) {
  EngineOptions o;
  o.context = test::contextUnderTest(32, 32);
  o.maxFrames = 3;
  ResizeApp app(o);
  ASSERT_EQ(app.run(), 0);
  ASSERT_EQ(app.sizes.size(), 3u);
  EXPECT_EQ(app.sizes[0], std::make_pair(32, 32));
  EXPECT_EQ(app.sizes[2], std::make_pair(48, 20));
  ASSERT_FALSE(app.lastTargets.empty());
  EXPECT_EQ(app.lastTargets[0].width, 48);
  EXPECT_EQ(app.lastTargets[0].height, 20);
}

// A shader typo fails the frame with the stage, the program and the numbered line: never a
// silent fallback.
class BrokenShaderApp final : public Engine {
 public:
  using Engine::Engine;
  std::string error;

 protected:
  void setup() override {
    auto shader = Shader::fromSources(context()->capabilities().api, "typo",
                                      "layout(location = 0) in vec3 a_position;\n"
                                      "void main() { gl_Position = vec4(a_position, 1.0); }\n",
                                      "layout(location = 0) out vec4 o_color;\n"
                                      "void main() {\n  o_color = vec4(1.0) * undefinedThing;\n}\n",
                                      {}, error);
    EXPECT_EQ(shader, nullptr);
    quit();
  }
};

TEST(Shaders, TypoReportsStageProgramAndLine) {
  EngineOptions o;
  o.context = test::contextUnderTest(4, 4);
  BrokenShaderApp app(o);
  EXPECT_EQ(app.run(), 0);
  EXPECT_EQ(errorIdOf(app.error), ErrorId::ShaderCompile) << app.error;
  EXPECT_NE(app.error.find("shader 'typo': fragment stage"), std::string::npos) << app.error;
  EXPECT_NE(app.error.find("undefinedThing"), std::string::npos) << app.error;
  EXPECT_NE(app.error.find(">   3 |   o_color = vec4(1.0) * undefinedThing;"), std::string::npos)
      << app.error;
}

}  // namespace
}  // namespace td
