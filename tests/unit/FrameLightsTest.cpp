// Which lights a frame keeps (render/FrameLights): dark lights and out-of-view point lights
// without ambient are left out before the light variant is chosen; everything else is kept in
// scene order, up to the block's capacity.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "render/FrameLights.h"

namespace td {
namespace {

FrameLightChoice choose(const std::vector<GpuLight>& lights, const Frustum& f, bool rangeCulling) {
  FrameLightChoice c;
  c.dark = 99;  // refilled, not added to
  chooseFrameLights(lights, f, rangeCulling, c);
  return c;
}

// A camera at the origin looking down -z, 90 degrees, near 0.1, far 100.
Frustum view() {
  const glm::mat4 projection = glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 100.0f);
  return Frustum(projection);
}

GpuLight point(glm::vec3 at, float range, float ambient = 0.0f, float intensity = 1.0f) {
  GpuLight l{};
  l.position = glm::vec4(at, 1.0f);
  l.diffuse = glm::vec4(glm::vec3(intensity), range);
  l.specular = glm::vec4(0.0f);
  l.ambient = glm::vec4(glm::vec3(ambient), 0.0f);
  return l;
}

GpuLight sun(float intensity) {
  GpuLight l{};
  l.position = glm::vec4(0.0f, 1.0f, 0.0f, 0.0f);
  l.diffuse = glm::vec4(glm::vec3(intensity), 1.0f);
  return l;
}

TEST(FrameLights, DarkLightsAreLeftOut) {
  const FrameLightChoice c = choose({sun(0.0f), point({0, 0, -5}, 2, 0, 0), sun(1.0f)}, view(), true);
  EXPECT_EQ(c.dark, 2);
  ASSERT_EQ(c.kept.size(), 1u);
  EXPECT_EQ(c.kept[0].diffuse.r, 1.0f);
}

TEST(FrameLights, PointLightsWhoseRangeMissesTheViewAreLeftOutOnlyWithoutAmbient) {
  const GpuLight behind = point({0, 0, 10}, 2);             // behind the camera, range 2
  const GpuLight touching = point({0, 0, 1.5f}, 2);         // behind, but its sphere reaches the near plane
  const GpuLight inFront = point({0, 0, -5}, 1);
  const GpuLight behindWithAmbient = point({0, 0, 10}, 2, 0.1f);
  const FrameLightChoice c = choose({behind, touching, inFront, behindWithAmbient}, view(), true);
  EXPECT_EQ(c.outOfView, 1);
  EXPECT_EQ(c.kept.size(), 3u);
  // Without range culling every light reaches every pixel: nothing is left out for its range.
  const FrameLightChoice all = choose({behind, touching, inFront, behindWithAmbient}, view(), false);
  EXPECT_EQ(all.outOfView, 0);
  EXPECT_EQ(all.kept.size(), 4u);
}

TEST(FrameLights, NonFiniteBoundsAreNeverLeftOutForTheirRange) {
  EXPECT_FALSE(sphereOutside(view(), glm::vec3(NAN, 0, 0), 1.0f));
  EXPECT_FALSE(sphereOutside(view(), glm::vec3(0, 0, 10), INFINITY));
  EXPECT_TRUE(sphereOutside(view(), glm::vec3(0, 0, 10), 1.0f));
  EXPECT_FALSE(sphereOutside(view(), glm::vec3(0, 0, -10), 1.0f));
}

TEST(FrameLights, CapacityCountsOnlyTheLightsThatMatter) {
  std::vector<GpuLight> lights;
  for (int i = 0; i < 10; ++i) lights.push_back(sun(0.0f));  // dark first: they take no slot
  for (int i = 0; i < kMaxLights + 3; ++i) lights.push_back(sun(1.0f));
  const FrameLightChoice c = choose(lights, view(), true);
  EXPECT_EQ(c.dark, 10);
  EXPECT_EQ(int(c.kept.size()), kMaxLights);
  EXPECT_EQ(c.overCapacity, 3);
}

}  // namespace
}  // namespace td
