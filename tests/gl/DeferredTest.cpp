// The deferred renderer through the API under test (and, in the gles-nofloat run, with the
// RGBA16F position fallback): goldens per visualisation, agreement with forward, statistics.
#include <cmath>

#include <gtest/gtest.h>

#include "GlTestSupport.h"
#include "assets/Primitives.h"
#include "scene/MeshRenderer.h"
#include "scene/Camera.h"
#include "scene/Light.h"
#include "scene/Mesh.h"
#include "builders/BuiltinScenes.h"

namespace td {
namespace {

// 4/255 and 0.3% as for forward goldens (last bits, silhouettes). The RGBA16F fallback stores
// positions with 11-bit mantissas (~0.004 at 8 units): lighting moves by less than 4/255, and
// the positions view, banded at 4 units, moves only pixels at the band edges.
const ImageTolerance kGoldenTolerance{4, 0.003};

void buildPrimitives(Scene& s) {
  std::string error;
  ASSERT_TRUE(buildBuiltinScene("primitives", s, error)) << error;
}

EngineOptions deferred(VisMode vis, int w = 320, int h = 180, int frames = 3) {
  EngineOptions o = test::optionsUnderTest(w, h, frames);
  o.renderPath = RenderPath::Deferred;
  o.visMode = vis;
  return o;
}

class DeferredVis : public ::testing::TestWithParam<VisMode> {};

TEST_P(DeferredVis, PrimitivesMatchTheirGolden) {
  const test::Capture c = test::runHeadless(deferred(GetParam()), buildPrimitives);
  ASSERT_EQ(c.exitCode, 0) << c.error;
  EXPECT_EQ(c.stats.lastFrame.passes, (std::vector<std::string>{"gbuffer", "lighting"}));
  EXPECT_TRUE(test::matchesGolden(c.image,
                                  std::string("deferred_") + visModeName(GetParam()),
                                  kGoldenTolerance));
}

INSTANTIATE_TEST_SUITE_P(Modes, DeferredVis,
                         ::testing::Values(VisMode::Lit, VisMode::Normals, VisMode::Positions,
                                           VisMode::Albedo, VisMode::Material),
                         [](const auto& info) { return std::string(visModeName(info.param)); });

// Phong-only scene: the two renderers run the same lighting code, so their pictures agree.
// Deferred keeps a scalar specular and ambient factor 1: the scene uses grey specular and
// ambient 1, so nothing is lost. Half floats in the packed albedo/normal cost at most 1-2 steps.
TEST(Deferred, AgreesWithForwardOnPhong) {
  auto build = [](Scene& s) {
    s.background = srgb(0.1f, 0.1f, 0.12f);
    const float x[3] = {-1.3f, 0.0f, 1.3f};
    for (int i = 0; i < 3; ++i) {
      GameObject& o = s.createObject("ball");
      o.addComponent<Mesh>()->setData(primitives::single(primitives::uvSphere(0.55f, 40, 20)));
      o.addComponent<MeshRenderer>()->setMaterial(
          Material::phong(srgb(0.8f, 0.3f + 0.2f * float(i), 0.2f), glm::vec3(0.6f), 16.0f * float(i + 1)));
      o.transform().setPosition(x[i], 0, 0);
    }
    GameObject& sun = s.createObject("sun");
    sun.addComponent<Light>()->ambient = glm::vec3(0.05f);
    sun.transform().lookAt({-0.5f, -0.6f, -1.0f});
    GameObject& lamp = s.createObject("lamp");
    Light* l = lamp.addComponent<Light>();
    l->type = Light::Type::Point;
    l->range = 4.0f;
    l->intensity = 2.0f;
    lamp.transform().setPosition(0.6f, 0.8f, 1.2f);
    s.createObject("camera").addComponent<Camera>();
    placeCamera(s, {0, 0.5f, 4.0f}, {0, 0, 0});
  };
  EngineOptions f = test::optionsUnderTest(200, 100, 1);
  const test::Capture forward = test::runHeadless(f, build);
  const test::Capture def = test::runHeadless(deferred(VisMode::Lit, 200, 100, 1), build);
  ASSERT_EQ(forward.exitCode, 0) << forward.error;
  ASSERT_EQ(def.exitCode, 0) << def.error;
  const ImageTolerance t{3, 0.002};
  const ImageComparison cmp = compareImages(forward.image, def.image, t);
  EXPECT_TRUE(cmp.passes(t)) << cmp.describe();
}

bool hasTarget(const FrameStats& f, const std::string& prefix) {
  for (const auto& t : f.renderTargets)
    if (t.name.rfind(prefix, 0) == 0) return true;
  return false;
}

TEST(Deferred, ForwardAllocatesNoGBuffer) {
  const test::Capture c = test::renderHeadless(buildPrimitives, 64, 32);
  ASSERT_EQ(c.exitCode, 0) << c.error;
  EXPECT_FALSE(hasTarget(c.stats.lastFrame, "gbuffer."));
  EXPECT_EQ(c.stats.lastFrame.gbufferBytesPerPixel, 0);
}

TEST(Deferred, GBufferFormatsFollowTheCapabilities) {
  const test::Capture c = test::runHeadless(deferred(VisMode::Lit, 64, 32, 1), buildPrimitives);
  ASSERT_EQ(c.exitCode, 0) << c.error;
  const FrameStats& f = c.stats.lastFrame;
  std::map<std::string, std::string> formats;
  for (const auto& t : f.renderTargets) formats[t.name] = t.format;
  EXPECT_EQ(formats["gbuffer.packed"], "RGBA32UI");
  EXPECT_EQ(formats["gbuffer.depth"], "DEPTH_COMPONENT32F");  // Capabilities::formats.sceneDepth
  const bool floatDisabled = test::disabledUnderTest("EXT_color_buffer_float");
  const bool halfDisabled = floatDisabled && test::disabledUnderTest("EXT_color_buffer_half_float");
  // GL core and GLES with float targets: RGBA32F; without them the RGBA16F fallback; without
  // half floats either, the float bits in RGBA32UI.
  EXPECT_EQ(formats["gbuffer.position"], halfDisabled ? "RGBA32UI" : floatDisabled ? "RGBA16F" : "RGBA32F");
  EXPECT_EQ(f.gbufferBytesPerPixel, halfDisabled ? 16 + 16 + 4 : floatDisabled ? 16 + 8 + 4 : 16 + 16 + 4);
  EXPECT_EQ(c.stats.path, "deferred");
}

// Every light of the frame in one pass, at distance -> 0 and intensity 1e6: finite.
TEST(Deferred, SixtyFourExtremeLightsStayFinite) {
  if (!test::floatOutputUnderTest())
    GTEST_SKIP() << "float and half-float colour targets are disabled here: no float readback (the other runs cover it)";
  EngineOptions o = deferred(VisMode::Lit, 64, 48, 1);
  o.context.floatOutput = true;
  // Unclamped where the output is RGBA32F: NaN and Inf would show (NumericHardCases.TheChecker...).
  o.unclampedLinearOutput = !test::disabledUnderTest("EXT_color_buffer_float");
  const test::Capture c = test::runHeadless(o, [](Scene& s) {
    GameObject& b = s.createObject("ball");
    b.addComponent<Mesh>()->setData(primitives::single(primitives::uvSphere(0.6f, 32, 16)));
    b.addComponent<MeshRenderer>()->setMaterial(Material::phong({0.8f, 0.8f, 0.8f}, glm::vec3(1), 0.0f));
    for (int i = 0; i < 64; ++i) {
      Light* l = s.createObject("spark").addComponent<Light>();
      l->type = Light::Type::Point;
      l->intensity = 1e6f;
      l->range = 1.0f;
      const float a = float(i) * 0.9f;
      l->owner().transform().setPosition(0.6f * glm::normalize(glm::vec3(std::cos(a), std::sin(a), 0.8f)));
    }
    s.createObject("camera").addComponent<Camera>();
    placeCamera(s, {0, 0, 2.5f}, {0, 0, 0});
  });
  ASSERT_EQ(c.exitCode, 0) << c.error;
  size_t bad = 0;
  for (float v : c.floatPixels) bad += std::isfinite(v) ? 0 : 1;
  EXPECT_EQ(bad, 0u);
  EXPECT_GT(*std::max_element(c.floatPixels.begin(), c.floatPixels.end()), 1000.0f);
}

// A camera can choose its own renderer and view; the engine's stay the default.
TEST(Deferred, TheCurrentCameraMayChooseTheRenderer) {
  const test::Capture c = test::renderHeadless(
      [](Scene& s) {
        buildPrimitives(s);
        Camera* cam = s.currentCamera();
        cam->renderPath = RenderPath::Deferred;
        cam->visMode = VisMode::Normals;
      },
      320, 180, 3);
  ASSERT_EQ(c.exitCode, 0) << c.error;
  EXPECT_EQ(c.stats.path, "deferred");
  EXPECT_EQ(c.stats.lastFrame.passes, (std::vector<std::string>{"gbuffer", "lighting"}));
  EXPECT_TRUE(test::matchesGolden(c.image, "deferred_normals", kGoldenTolerance));
}

TEST(Deferred, ResizeReallocatesTheGBuffer) {
  std::vector<std::pair<int, int>> packedSizes;
  const test::Capture c = test::runHeadless(
      deferred(VisMode::Lit, 32, 32, 3), buildPrimitives, [&](Engine& e, int frame) {
        for (const auto& t : e.stats().lastFrame.renderTargets)
          if (t.name == "gbuffer.packed") packedSizes.push_back({t.width, t.height});
        std::string error;
        if (frame == 0) ASSERT_TRUE(e.context()->resize(48, 20, error)) << error;
      });
  ASSERT_EQ(c.exitCode, 0) << c.error;
  ASSERT_EQ(packedSizes.size(), 3u);
  EXPECT_EQ(packedSizes[0], std::make_pair(32, 32));
  EXPECT_EQ(packedSizes[1], std::make_pair(48, 20));
}

}  // namespace
}  // namespace td
