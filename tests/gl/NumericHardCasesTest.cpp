// Input that would poison a frame with NaN or Inf, or divide by zero: a camera's fov of 0, 180 or
// NaN, clip planes that are equal or not finite, an SSAO radius of 0, 10^9, Inf or NaN, NaN or
// Inf in a transform, a scale of 0, and a 0x0 output mid-run on every path. Each is refused or
// clamped where it enters, so the picture stays finite and the frame never fails.
#include <algorithm>
#include <cmath>

#include "GlTestSupport.h"
#include "builders/BuiltinScenes.h"
#include "scene/Camera.h"
#include "scene/GameObject.h"
#include "render/Material.h"
#include "scene/Mesh.h"
#include "scene/MeshRenderer.h"

namespace td {
namespace {

void primitives(Scene& s) {
  std::string error;
  ASSERT_TRUE(buildBuiltinScene("primitives", s, error)) << error;
}

// Float output where the context has one, so NaN and Inf are seen as they are (without float
// targets, the gles-fallbacks run, the 8-bit picture: the frame must still succeed and draw).
EngineOptions floatOptions(RenderPath path) {
  EngineOptions o = test::optionsUnderTest(96, 54, 2);
  o.context.floatOutput = test::floatOutputUnderTest();
  o.renderPath = path;
  return o;
}

int nonFinite(const test::Capture& c) {
  int bad = 0;
  for (float v : c.floatPixels) bad += std::isfinite(v) ? 0 : 1;
  return bad;
}

// Drawn something besides the background: some pixel differs from the top-left one.
bool drewSomething(const test::Capture& c) {
  const auto& p = c.image.pixels;
  for (size_t i = 4; i + 3 < p.size(); i += 4)
    if (p[i] != p[0] || p[i + 1] != p[1] || p[i + 2] != p[2]) return true;
  const auto& f = c.floatPixels;
  for (size_t i = 4; i + 3 < f.size(); i += 4)
    if (f[i] != f[0] || f[i + 1] != f[1] || f[i + 2] != f[2]) return true;
  return false;
}

TEST(NumericHardCases, FieldOfViewOfZeroOneEightyOrNaNKeepsTheFrameFinite) {
  for (float fov : {0.0f, 180.0f, NAN, INFINITY, -30.0f}) {
    SCOPED_TRACE(fov);
    const test::Capture c = test::runHeadless(floatOptions(RenderPath::Forward), [&](Scene& s) {
      primitives(s);
      s.currentCamera()->setFieldOfView(fov);
    });
    ASSERT_EQ(c.exitCode, 0) << c.error;
    EXPECT_EQ(nonFinite(c), 0);
  }
  // A NaN fov is refused: the camera keeps the one it had, and draws the scene.
  GameObject o;
  Camera* cam = o.addComponent<Camera>();
  const float before = cam->fieldOfView();
  cam->setFieldOfView(NAN);
  EXPECT_EQ(cam->fieldOfView(), before);
  const glm::mat4 p = cam->projectionMatrix(true);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_TRUE(std::isfinite(p[i][j]));
}

TEST(NumericHardCases, EqualOrNonFiniteClipPlanesKeepTheFrameFinite) {
  struct Planes {
    float nearPlane, farPlane;
  };
  for (Planes pl : {Planes{1, 1}, Planes{0, 0}, Planes{NAN, 100}, Planes{0.1f, NAN}, Planes{0.1f, INFINITY},
                    Planes{-1, -5}}) {
    SCOPED_TRACE(std::to_string(pl.nearPlane) + " " + std::to_string(pl.farPlane));
    for (bool reversed : {false, true}) {
      EngineOptions o = floatOptions(RenderPath::Forward);
      o.depth = reversed ? DepthMode::Auto : DepthMode::Standard;
      const test::Capture c = test::runHeadless(o, [&](Scene& s) {
        primitives(s);
        s.currentCamera()->setClipPlanes(pl.nearPlane, pl.farPlane);
      });
      ASSERT_EQ(c.exitCode, 0) << c.error;
      EXPECT_EQ(nonFinite(c), 0);
    }
  }
  GameObject o;
  Camera* cam = o.addComponent<Camera>();
  cam->setClipPlanes(0.5f, 50.0f);
  cam->setClipPlanes(NAN, INFINITY);  // refused: the planes stay as they were
  EXPECT_EQ(cam->nearPlane(), 0.5f);
  EXPECT_EQ(cam->farPlane(), 50.0f);
}

TEST(NumericHardCases, AnyAoRadiusKeepsTheFrameFinite) {
  for (float radius : {0.0f, 1e9f, INFINITY, NAN, -1.0f}) {
    SCOPED_TRACE(radius);
    for (AoEstimator estimator : {AoEstimator::Hemisphere, AoEstimator::Horizon}) {
      EngineOptions o = floatOptions(RenderPath::DeferredSsao);
      o.ssao.mode = EffectMode::On;
      o.ssao.radius = radius;
      o.ssao.estimator = estimator;
      const test::Capture c = test::runHeadless(o, primitives);
      ASSERT_EQ(c.exitCode, 0) << c.error;
      EXPECT_EQ(nonFinite(c), 0) << aoEstimatorName(estimator);
      EXPECT_TRUE(drewSomething(c));
      EXPECT_TRUE(std::isfinite(c.stats.lastFrame.ssaoRadius)) << c.stats.lastFrame.ssaoRadius;
    }
  }
}

// NaN or Inf in a position, scale or rotation is refused where it enters (the object keeps
// what it had, and a warning names it); a scale of 0 is kept, and its object draws nothing
// wrong (its normals have no inverse-transpose).
TEST(NumericHardCases, NonFiniteTransformsAreRefusedAndAZeroScaleStaysFinite) {
  GameObject o("lamp post");
  o.transform().setPosition(1, 2, 3);
  o.transform().setPosition(NAN, 0, 0);
  o.transform().setPosition(0, INFINITY, 0);
  EXPECT_EQ(o.transform().position(), glm::vec3(1, 2, 3));
  o.transform().setScale(glm::vec3(2));
  o.transform().setScale(glm::vec3(1, NAN, 1));
  o.transform().setScale(-INFINITY);
  EXPECT_EQ(o.transform().scale(), glm::vec3(2));
  o.transform().translate(glm::vec3(INFINITY, 0, 0));
  EXPECT_EQ(o.transform().position(), glm::vec3(1, 2, 3));
  const glm::quat before = o.transform().rotation();
  o.transform().setRotation(glm::quat(NAN, 0, 0, 0));
  o.transform().rotate(NAN, 0, 0);
  EXPECT_EQ(o.transform().rotation(), before);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_TRUE(std::isfinite(o.transform().worldMatrix()[i][j]));

  for (RenderPath path : {RenderPath::Forward, RenderPath::Deferred, RenderPath::DeferredSsao}) {
    SCOPED_TRACE(renderPathName(path));
    const test::Capture c = test::runHeadless(floatOptions(path), [](Scene& s) {
      primitives(s);
      int k = 0;
      for (const auto& object : s.objects()) {
        if (!object->getComponent<Mesh>()) continue;
        // One flattened to a plane, one to nothing, one given NaN (refused).
        if (k == 0) object->transform().setScale(glm::vec3(1, 0, 1));
        if (k == 1) object->transform().setScale(0.0f);
        if (k == 2) object->transform().setPosition(NAN, NAN, NAN);
        ++k;
      }
    });
    ASSERT_EQ(c.exitCode, 0) << c.error;
    EXPECT_EQ(nonFinite(c), 0);
    EXPECT_TRUE(drewSomething(c));
  }
}

// The NaN/Inf checker itself: a material that writes NaN, and one that writes Inf, into an
// unclamped RGBA32F output are caught; through the clamped linear output the Inf is 65504 and
// could never be seen. (The lighting hard cases then run unclamped: MaterialsTest.)
TEST(NumericHardCases, TheCheckerCatchesInjectedNaNAndInf) {
  if (!test::floatOutputUnderTest() || test::disabledUnderTest("EXT_color_buffer_float"))
    GTEST_SKIP() << "no RGBA32F output here: the unclamped path needs 32-bit float targets (the gl and gles runs have them)";
  auto withColour = [](glm::vec3 colour, bool unclamped) {
    EngineOptions o = test::optionsUnderTest(32, 32, 1);
    o.context.floatOutput = true;
    o.unclampedLinearOutput = unclamped;
    return test::runHeadless(o, [colour](Scene& s) {
      primitives(s);
      for (const auto& object : s.objects())
        if (MeshRenderer* r = object->getComponent<MeshRenderer>()) r->setMaterial(Material::basic(colour));
    });
  };
  const test::Capture nan = withColour(glm::vec3(NAN), true);
  const test::Capture inf = withColour(glm::vec3(INFINITY), true);
  const test::Capture clamped = withColour(glm::vec3(INFINITY), false);
  for (const test::Capture* c : {&nan, &inf, &clamped}) ASSERT_EQ(c->exitCode, 0) << c->error;
  int nans = 0, infs = 0;
  for (float v : nan.floatPixels) nans += std::isnan(v) ? 1 : 0;
  for (float v : inf.floatPixels) infs += std::isinf(v) ? 1 : 0;
  EXPECT_GT(nans, 30);
  EXPECT_GT(infs, 30);
  EXPECT_EQ(nonFinite(clamped), 0);
  EXPECT_EQ(*std::max_element(clamped.floatPixels.begin(), clamped.floatPixels.end()), 65504.0f);
}

// A 0x0 output mid-run (a minimised window) and back, on every path: the frames in between
// draw nothing and fail nothing, and the last frame is the picture a fresh run draws.
TEST(NumericHardCases, ResizingToZeroAndBackMidRunOnEveryPath) {
  for (RenderPath path : {RenderPath::Forward, RenderPath::Deferred, RenderPath::DeferredSsao}) {
    SCOPED_TRACE(renderPathName(path));
    EngineOptions o = test::optionsUnderTest(64, 36, 4);
    o.renderPath = path;
    const test::Capture fresh = test::runHeadless(o, primitives);
    ASSERT_EQ(fresh.exitCode, 0) << fresh.error;
    std::vector<std::string> passesAtZero;
    const test::Capture c = test::runHeadless(o, primitives, [&](Engine& e, int frame) {
      std::string error;
      if (frame == 0) ASSERT_TRUE(e.context()->resize(0, 0, error)) << error;
      if (frame == 1) {
        passesAtZero = e.stats().lastFrame.passes;
        ASSERT_TRUE(e.context()->resize(64, 36, error)) << error;
      }
    });
    ASSERT_EQ(c.exitCode, 0) << c.error;
    EXPECT_TRUE(passesAtZero.empty());
    const ImageTolerance exact{0, 0.0};
    const ImageComparison d = compareImages(c.image, fresh.image, exact);
    EXPECT_TRUE(d.passes(exact)) << d.describe();
  }
}

}  // namespace
}  // namespace td
