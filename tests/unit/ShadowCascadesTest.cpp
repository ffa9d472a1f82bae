// Sun shadows on the CPU: split distances, cascades fitted to the view (stable size, snapped
// to whole texels so edges do not shimmer), and which light casts (render/FrameLights).
#include <cmath>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "render/FrameLights.h"
#include "render/ShadowCascades.h"

namespace td {
namespace {

ShadowView viewFrom(const glm::vec3& eye, const glm::vec3& target, float farPlane = 200.0f) {
  ShadowView v;
  v.cameraWorld = glm::inverse(glm::lookAt(eye, target, glm::vec3(0, 1, 0)));
  v.fovYRadians = glm::radians(60.0f);
  v.aspect = 16.0f / 9.0f;
  v.nearPlane = 0.1f;
  v.farPlane = farPlane;
  return v;
}

Bounds box(const glm::vec3& lo, const glm::vec3& hi) {
  Bounds b;
  b.expand(lo);
  b.expand(hi);
  return b;
}

const glm::vec3 kSun = glm::normalize(glm::vec3(-1.0f, 1.2f, -0.5f));
const Bounds kTown = box({-100, 0, -100}, {100, 30, 100});

ReceiverDepths depthsOf(const ShadowView& v, const Bounds& b) {
  ReceiverDepths d;
  d.add(v, b);
  return d;
}

TEST(ShadowCascades, SplitsRiseToTheEndBetweenUniformAndLogarithmic) {
  float s[4];
  shadowSplits(0.1f, 100.0f, 4, 0.75f, s);
  for (int i = 1; i < 4; ++i) EXPECT_GT(s[i], s[i - 1]);
  EXPECT_EQ(s[3], 100.0f);
  float uniform[4], logarithmic[4];
  shadowSplits(0.1f, 100.0f, 4, 0.0f, uniform);
  shadowSplits(0.1f, 100.0f, 4, 1.0f, logarithmic);
  EXPECT_NEAR(uniform[0], 0.1f + 99.9f / 4, 1e-3f);
  EXPECT_NEAR(logarithmic[0], 0.1f * std::pow(1000.0f, 0.25f), 1e-3f);
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(s[i], logarithmic[i]);
    EXPECT_LT(s[i], uniform[i]);
  }
}

TEST(ShadowCascades, EndAtTheLastReceiverBeforeTheFarPlane) {
  ShadowCascade c[3];
  const ShadowView v = viewFrom({0, 5, 20}, {0, 0, 0});
  ASSERT_TRUE(fitShadowCascades(v, kSun, kTown, depthsOf(v, box({-5, 0, -5}, {5, 2, 5})), ShadowSettings{}, 3, c));
  // The receivers' farthest corner is about 25 units from the eye, the far plane 200: the
  // cascades end at the next eighth of an octave above it.
  const glm::vec3 eye(v.cameraWorld[3]);
  const float farthest = glm::length(glm::vec3(5, 0, -5) - eye);  // the farthest corner
  EXPECT_EQ(c[2].splitFar, quantizedShadowEnd(farthest));
  EXPECT_GE(c[2].splitFar, farthest);
  EXPECT_LT(c[2].splitFar, farthest * 1.091f);
  // The town reaches past the far plane: the far plane ends them.
  ShadowView shorter = v;
  shorter.farPlane = 100.0f;
  ASSERT_TRUE(fitShadowCascades(shorter, kSun, kTown, depthsOf(shorter, kTown), ShadowSettings{}, 3, c));
  EXPECT_EQ(c[2].splitFar, 100.0f);
  ShadowSettings near;
  near.distance = 50.0f;
  ASSERT_TRUE(fitShadowCascades(v, kSun, kTown, depthsOf(v, kTown), near, 3, c));
  EXPECT_EQ(c[2].splitFar, 50.0f);
}

TEST(ShadowCascades, BeginAtTheNearestReceiverPastTheNearPlane) {
  // A town 40 units ahead: the first cascade starts there, not at the near plane, so seen
  // from afar it is not all in the last cascade.
  ShadowCascade c[3];
  const ShadowView v = viewFrom({0, 5, 60}, {0, 0, 0});
  ReceiverDepths d;
  d.nearest = 40.0f, d.farthest = 80.0f;
  ASSERT_TRUE(fitShadowCascades(v, kSun, kTown, d, ShadowSettings{}, 3, c));
  // 40 units away lies at least 40 cos(a) along the view (a: to the frustum's corner).
  const float k = std::tan(v.fovYRadians * 0.5f), cosA = 1.0f / std::sqrt(1.0f + k * k * (1.0f + v.aspect * v.aspect));
  EXPECT_GT(c[0].splitFar, 40.0f * cosA);
  EXPECT_LT(c[0].splitFar, 55.0f);
  EXPECT_EQ(c[2].splitFar, quantizedShadowEnd(80.0f));
  EXPECT_FLOAT_EQ(quantizedShadowStart(40.0f), std::exp2(std::floor(std::log2(40.0f) * 8.0f) / 8.0f));
  EXPECT_LE(quantizedShadowStart(40.0f), 40.0f);
  // A receiver at the eye (its nearest depth behind the near plane): the near plane stands.
  ReceiverDepths around;
  around.nearest = -5.0f, around.farthest = 80.0f;
  ShadowCascade a[3];
  ASSERT_TRUE(fitShadowCascades(v, kSun, kTown, around, ShadowSettings{}, 3, a));
  EXPECT_LT(a[0].splitFar, c[0].splitFar);
}

TEST(ShadowCascades, TheEndMovesInEighthsOfAnOctave) {
  EXPECT_FLOAT_EQ(quantizedShadowEnd(16.0f), 16.0f);
  EXPECT_FLOAT_EQ(quantizedShadowEnd(16.01f), std::exp2(4.125f));
  EXPECT_FLOAT_EQ(quantizedShadowEnd(17.0f), std::exp2(4.125f));
  // Walking 3 units towards a receiver 40 units away changes the end once at most.
  int changes = 0;
  float last = quantizedShadowEnd(40.0f);
  for (float d = 40.0f; d > 37.0f; d -= 0.01f) {
    changes += quantizedShadowEnd(d) != last;
    last = quantizedShadowEnd(d);
  }
  EXPECT_LE(changes, 1);
}

// Where a world point lands in cascade `c`'s map, in texels.
glm::vec2 texelOf(const ShadowCascade& c, const glm::vec3& p, int resolution) {
  const glm::vec4 q = c.viewProjection * glm::vec4(p, 1.0f);
  return (glm::vec2(q) * 0.5f + 0.5f) * float(resolution);
}

TEST(ShadowCascades, MovingTheCameraMovesTheMapsInWholeTexelsOnly) {
  const ShadowSettings s;
  const glm::vec3 p(3.3f, 1.7f, -2.1f);  // a fixed point of the world
  ShadowCascade a[3], b[3];
  // The far plane (100) ends the cascades before the town's far side does.
  ASSERT_TRUE(fitShadowCascades(viewFrom({0, 5, 20}, {0, 0, 0}, 100.0f), kSun, kTown, ReceiverDepths{}, s, 3, a));
  for (float step : {0.013f, 0.2f, 1.37f}) {
    SCOPED_TRACE(step);
    const glm::vec3 d(step, 0.0f, -0.5f * step);
    ASSERT_TRUE(fitShadowCascades(viewFrom(glm::vec3(0, 5, 20) + d, d, 100.0f), kSun, kTown, ReceiverDepths{}, s, 3, b));
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(a[i].texelWorld, b[i].texelWorld, 1e-6f * a[i].texelWorld);
      const glm::vec2 moved = texelOf(b[i], p, s.resolution) - texelOf(a[i], p, s.resolution);
      EXPECT_NEAR(moved.x, std::round(moved.x), 2e-3f) << i;
      EXPECT_NEAR(moved.y, std::round(moved.y), 2e-3f) << i;
    }
  }
}

TEST(ShadowCascades, TurningTheCameraKeepsEachCascadesSize) {
  ShadowCascade a[3], b[3];
  ASSERT_TRUE(fitShadowCascades(viewFrom({0, 5, 20}, {0, 0, 0}), kSun, kTown, ReceiverDepths{}, ShadowSettings{}, 3, a));
  ASSERT_TRUE(fitShadowCascades(viewFrom({0, 5, 20}, {30, 8, 15}), kSun, kTown, ReceiverDepths{}, ShadowSettings{}, 3, b));
  for (int i = 0; i < 3; ++i) {
    EXPECT_FLOAT_EQ(a[i].texelWorld, b[i].texelWorld);
    if (i > 0) EXPECT_GT(a[i].texelWorld, a[i - 1].texelWorld);  // farther cascades are coarser
  }
}

TEST(ShadowCascades, EachCascadeHoldsItsSliceAndTheCastersTowardsTheSun) {
  ShadowCascade c[3];
  const ShadowView v = viewFrom({0, 5, 20}, {0, 0, 0});
  ASSERT_TRUE(fitShadowCascades(v, kSun, kTown, ReceiverDepths{}, ShadowSettings{}, 3, c));
  const glm::vec3 eye(v.cameraWorld[3]), dir = -glm::vec3(v.cameraWorld[2]);
  for (int i = 0; i < 3; ++i) {
    // Every corner of the slice lies inside the cascade's square, with room for the filter's
    // taps (half of 3, plus the texel snapping may shift): inside [-1, 1] by 2 texels.
    const float n = i == 0 ? v.nearPlane : c[i - 1].splitFar, f = c[i].splitFar;
    const glm::vec3 right(v.cameraWorld[0]), up(v.cameraWorld[1]);
    const float k = std::tan(v.fovYRadians * 0.5f);
    const float inside = 1.0f - 2.0f * 2.0f / float(ShadowSettings{}.resolution);
    for (float z : {n, f})
      for (float sx : {-1.0f, 1.0f})
        for (float sy : {-1.0f, 1.0f}) {
          const glm::vec3 corner = eye + dir * z + right * (sx * z * k * v.aspect) + up * (sy * z * k);
          const glm::vec4 q = c[i].viewProjection * glm::vec4(corner, 1.0f);
          EXPECT_LE(std::abs(q.x), inside) << i;
          EXPECT_LE(std::abs(q.y), inside) << i;
          EXPECT_LE(std::abs(q.z), 1.0f) << i;
        }
    // The casters' corner nearest the sun is inside the depth range, on the near side.
    const glm::vec3 top(-100, 30, -100);
    EXPECT_GE((c[i].viewProjection * glm::vec4(top, 1.0f)).z, -1.0001f) << i;
  }
}

TEST(ShadowCascades, NothingIsFittedToANonFiniteViewOrSun) {
  ShadowCascade c[3];
  ShadowView v = viewFrom({0, 5, 20}, {0, 0, 0});
  EXPECT_FALSE(fitShadowCascades(v, glm::vec3(NAN), kTown, ReceiverDepths{}, ShadowSettings{}, 3, c));
  EXPECT_FALSE(fitShadowCascades(v, glm::vec3(0.0f), kTown, ReceiverDepths{}, ShadowSettings{}, 3, c));
  v.cameraWorld[3] = glm::vec4(INFINITY, 0, 0, 1);
  EXPECT_FALSE(fitShadowCascades(v, kSun, kTown, ReceiverDepths{}, ShadowSettings{}, 3, c));
}

GpuLight sun(float intensity, bool asks) {
  GpuLight l{};
  l.position = glm::vec4(kSun, 0.0f);
  l.diffuse = glm::vec4(glm::vec3(intensity), 1.0f);
  l.specular = glm::vec4(glm::vec3(intensity), asks ? 1.0f : 0.0f);
  return l;
}

GpuLight lamp(float intensity) {
  GpuLight l{};
  l.position = glm::vec4(0, 3, 0, 1);
  l.diffuse = glm::vec4(glm::vec3(intensity), 10.0f);
  return l;
}

TEST(ShadowLight, AutoCastsFromTheOneStrongSunThatAsks) {
  std::string why;
  EXPECT_EQ(chooseShadowLight({lamp(0.2f), sun(1.0f, true)}, ShadowMode::Auto, why), 1);
  EXPECT_NE(why.find("asks for shadows and gives 0.83"), std::string::npos) << why;
  EXPECT_EQ(chooseShadowLight({sun(1.0f, false)}, ShadowMode::Auto, why), -1);
  EXPECT_EQ(why, "no light casts shadows");
  EXPECT_EQ(chooseShadowLight({sun(0.4f, true), sun(1.0f, false)}, ShadowMode::Auto, why), -1);
  EXPECT_NE(why.find("gives 0.29 of the direct light < 0.50"), std::string::npos) << why;
  EXPECT_EQ(chooseShadowLight({lamp(1.0f)}, ShadowMode::Auto, why), -1);
  EXPECT_EQ(chooseShadowLight({}, ShadowMode::Auto, why), -1);
}

TEST(ShadowLight, OnCastsFromTheBrightestSunAndOffFromNone) {
  std::string why;
  EXPECT_EQ(chooseShadowLight({sun(0.3f, false), sun(0.9f, false), lamp(5.0f)}, ShadowMode::On, why), 1);
  EXPECT_EQ(chooseShadowLight({lamp(5.0f)}, ShadowMode::On, why), -1);
  EXPECT_EQ(why, "on, but the frame has no directional light");
  EXPECT_EQ(chooseShadowLight({sun(1.0f, true)}, ShadowMode::Off, why), -1);
  EXPECT_EQ(why, "off (the setting)");
  // A non-finite colour counts as no light, never as the brightest.
  EXPECT_EQ(chooseShadowLight({sun(NAN, true), sun(0.5f, true)}, ShadowMode::Auto, why), 1);
}

TEST(ShadowMode, NamesRoundTrip) {
  for (ShadowMode m : {ShadowMode::Auto, ShadowMode::On, ShadowMode::Off}) {
    ShadowMode back = ShadowMode::Off;
    ASSERT_TRUE(parseShadowMode(shadowModeName(m), back));
    EXPECT_EQ(back, m);
  }
  ShadowMode m;
  EXPECT_FALSE(parseShadowMode("yes", m));
}

}  // namespace
}  // namespace td
