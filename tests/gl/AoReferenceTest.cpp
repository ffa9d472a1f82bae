// SSAO against the ray-traced reference (Embree, bench/reference/AoReference.h): the reference
// itself behaves (an open floor is unoccluded, a crease is dark), and Teardrop's AO follows it
// pixel for pixel: strongly correlated, and within a stated error once its strength is fitted.
// docs/ao-reference.md has the same measurement on the city and the peers'.
#include <gtest/gtest.h>

#include "GlTestSupport.h"
#include "assets/Primitives.h"
#include "reference/AoReference.h"
#include "scene/MeshRenderer.h"
#include "scene/Camera.h"
#include "scene/Mesh.h"
#include "builders/BuiltinScenes.h"
#include "builders/HardCaseScenes.h"

namespace td {
namespace {

constexpr int kW = 160, kH = 90;

// The floor and wall of HardCaseScenes (a crease at x = 0), seen from above and to the side.
void floorScene(Scene& s, bool wall) {
  addFloorAndWall(s, wall);
  s.createObject("camera").addComponent<Camera>();
  placeCamera(s, {-2.5f, 3.0f, 2.5f}, {0.0f, 0.0f, 0.0f});
}

AoReferenceImage reference(bool wall, float radius) {
  Scene s;
  floorScene(s, wall);
  Camera* cam = s.currentCamera();
  cam->setAspectFromSize(kW, kH);
  AoReferenceOptions o;
  o.width = kW;
  o.height = kH;
  o.viewProjection = cam->projectionMatrix() * cam->viewMatrix();
  o.radius = radius;
  o.rays = 256;
  AoReferenceImage img;
  std::string error;
  EXPECT_TRUE(traceAmbientOcclusion(soupFromScene(s), o, img, error)) << error;
  return img;
}

TEST(AoReference, OpenFloorIsUnoccludedAndACreaseIsDark) {
  const AoReferenceImage open = reference(false, 1.0f);
  ASSERT_EQ(open.ao.size(), size_t(kW * kH));
  size_t hits = 0;
  for (size_t k = 0; k < open.ao.size(); ++k)
    if (open.hit[k]) {
      ++hits;
      EXPECT_EQ(open.ao[k], 1.0f) << k;
    }
  EXPECT_GT(hits, size_t(kW * kH / 2));
  const AoReferenceImage crease = reference(true, 1.0f);
  float darkest = 1.0f;
  for (size_t k = 0; k < crease.ao.size(); ++k) darkest = std::min(darkest, crease.hit[k] ? crease.ao[k] : 1.0f);
  // At the foot of a wall a quarter of the cosine-weighted hemisphere or more is blocked.
  EXPECT_LT(darkest, 0.75f);
  EXPECT_GE(darkest, 0.0f);
}

// The AO-only view at the reference's radius, the options every comparison starts from.
EngineOptions aoView() {
  EngineOptions o = test::optionsUnderTest(kW, kH, 1);
  o.renderPath = RenderPath::DeferredSsao;
  o.visMode = VisMode::Ao;
  o.ssao.radius = 1.0f;
  return o;
}

TEST(AoReference, SsaoFollowsTheRayTracedReference) {
  const AoReferenceImage ref = reference(true, 1.0f);
  for (int samples : {16, 64}) {
    SCOPED_TRACE(samples);
    EngineOptions o = aoView();
    o.ssao.samples = samples;
    const test::Capture c = test::runHeadless(o, [](Scene& s) { floorScene(s, true); });
    ASSERT_EQ(c.exitCode, 0) << c.error;
    const AoError e = compareAo(ref, c.image.pixels, c.image.width, c.image.height);
    std::printf("SSAO %d samples vs ray-traced: mean |AO - ref| %.4f, p95 %.4f; fitted %.3f + %.3f AO: "
                "mean %.4f, correlation %.3f\n",
                samples, e.meanAbs, e.p95Abs, e.fitA, e.fitB, e.fittedMeanAbs, e.correlation);
    EXPECT_GT(e.pixels, size_t(kW * kH / 2));
    // Measured on llvmpipe, GL and GLES alike, at the default intensity 2: raw error
    // 0.031 (16 samples) / 0.037 (64), correlation 0.91 / 0.89, fitted error 0.042 / 0.049,
    // fitted slope 0.94 / 0.90 (at intensity 1 the raw error was 0.054-0.057, the slope 1.8-1.9:
    // docs/ao-reference.md). The bounds leave room for rasteriser differences, not for a
    // strength that drifts from the reference's or a kernel, blur or G-buffer read that stops
    // following the geometry.
    EXPECT_GT(e.correlation, 0.8);
    EXPECT_LT(e.fittedMeanAbs, 0.07);
    EXPECT_LT(e.meanAbs, 0.05);
    EXPECT_NEAR(e.fitB, 1.0, 0.25);
  }
}

// The horizon estimator against the same reference: closer than the hemisphere estimator's
// default, raw and after the best affine fit, at its default slices and steps.
TEST(AoReference, HorizonEstimatorIsCloserThanTheHemisphere) {
  const AoReferenceImage ref = reference(true, 1.0f);
  AoError errors[2];
  for (AoEstimator estimator : {AoEstimator::Hemisphere, AoEstimator::Horizon}) {
    EngineOptions o = aoView();
    o.ssao.estimator = estimator;
    const test::Capture c = test::runHeadless(o, [](Scene& s) { floorScene(s, true); });
    ASSERT_EQ(c.exitCode, 0) << c.error;
    AoError& e = errors[estimator == AoEstimator::Horizon];
    e = compareAo(ref, c.image.pixels, c.image.width, c.image.height);
    std::printf("%s vs ray-traced: mean |AO - ref| %.4f, p95 %.4f; fitted %.3f + %.3f AO: mean %.4f, "
                "correlation %.3f\n",
                aoEstimatorName(estimator), e.meanAbs, e.p95Abs, e.fitA, e.fitB, e.fittedMeanAbs, e.correlation);
  }
  EXPECT_LT(errors[1].meanAbs, errors[0].meanAbs);
  EXPECT_LT(errors[1].fittedMeanAbs, errors[0].fittedMeanAbs);
  EXPECT_GT(errors[1].correlation, 0.9);
}

}  // namespace
}  // namespace td
