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
  ASSERT_TRUE(fitShadowCascades(v, kSun, kTown, box({-5, 0, -5}, {5, 2, 5}), ShadowSettings{}, 3, c));
  // The receivers' farthest corner is about 25 units along the view, the far plane 200: the
  // cascades end at the next eighth of an octave above it.
  const glm::vec3 eye(v.cameraWorld[3]), dir = -glm::vec3(v.cameraWorld[2]);
  const float farthest = glm::dot(glm::vec3(5, 0, -5) - eye, dir);
  EXPECT_EQ(c[2].splitFar, quantizedShadowEnd(farthest));
  EXPECT_GE(c[2].splitFar, farthest);
  EXPECT_LT(c[2].splitFar, farthest * 1.091f);
  // The town reaches past the far plane: the far plane ends them.
  ShadowView shorter = v;
  shorter.farPlane = 100.0f;
  ASSERT_TRUE(fitShadowCascades(shorter, kSun, kTown, kTown, ShadowSettings{}, 3, c));
  EXPECT_EQ(c[2].splitFar, 100.0f);
  ShadowSettings near;
  near.distance = 50.0f;
  ASSERT_TRUE(fitShadowCascades(v, kSun, kTown, kTown, near, 3, c));
  EXPECT_EQ(c[2].splitFar, 50.0f);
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
  ASSERT_TRUE(fitShadowCascades(viewFrom({0, 5, 20}, {0, 0, 0}, 100.0f), kSun, kTown, kTown, s, 3, a));
  for (float step : {0.013f, 0.2f, 1.37f}) {
    SCOPED_TRACE(step);
    const glm::vec3 d(step, 0.0f, -0.5f * step);
    ASSERT_TRUE(fitShadowCascades(viewFrom(glm::vec3(0, 5, 20) + d, d, 100.0f), kSun, kTown, kTown, s, 3, b));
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
  ASSERT_TRUE(fitShadowCascades(viewFrom({0, 5, 20}, {0, 0, 0}), kSun, kTown, kTown, ShadowSettings{}, 3, a));
  ASSERT_TRUE(fitShadowCascades(viewFrom({0, 5, 20}, {30, 8, 15}), kSun, kTown, kTown, ShadowSettings{}, 3, b));
  for (int i = 0; i < 3; ++i) {
    EXPECT_FLOAT_EQ(a[i].texelWorld, b[i].texelWorld);
    if (i > 0) EXPECT_GT(a[i].texelWorld, a[i - 1].texelWorld);  // farther cascades are coarser
  }
}

TEST(ShadowCascades, EachCascadeHoldsItsSliceAndTheCastersTowardsTheSun) {
  ShadowCascade c[3];
  const ShadowView v = viewFrom({0, 5, 20}, {0, 0, 0});
  ASSERT_TRUE(fitShadowCascades(v, kSun, kTown, kTown, ShadowSettings{}, 3, c));
  const glm::vec3 eye(v.cameraWorld[3]), dir = -glm::vec3(v.cameraWorld[2]);
  for (int i = 0; i < 3; ++i) {
    // A point on the view axis inside the slice is inside the cascade's volume.
    const float mid = 0.5f * ((i == 0 ? v.nearPlane : c[i - 1].splitFar) + c[i].splitFar);
    const glm::vec4 q = c[i].viewProjection * glm::vec4(eye + dir * mid, 1.0f);
    for (int a = 0; a < 3; ++a) EXPECT_LE(std::abs(q[a]), 1.0f) << i << " axis " << a;
    // The casters' corner nearest the sun is inside the depth range, on the near side.
    const glm::vec3 top(-100, 30, -100);
    EXPECT_GE((c[i].viewProjection * glm::vec4(top, 1.0f)).z, -1.0001f) << i;
  }
}

TEST(ShadowCascades, NothingIsFittedToANonFiniteViewOrSun) {
  ShadowCascade c[3];
  ShadowView v = viewFrom({0, 5, 20}, {0, 0, 0});
  EXPECT_FALSE(fitShadowCascades(v, glm::vec3(NAN), kTown, kTown, ShadowSettings{}, 3, c));
  EXPECT_FALSE(fitShadowCascades(v, glm::vec3(0.0f), kTown, kTown, ShadowSettings{}, 3, c));
  v.cameraWorld[3] = glm::vec4(INFINITY, 0, 0, 1);
  EXPECT_FALSE(fitShadowCascades(v, kSun, kTown, kTown, ShadowSettings{}, 3, c));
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
