#include <cmath>

#include <cstring>

#include <gtest/gtest.h>

#include "scene/Camera.h"
#include "scene/GameObject.h"

namespace td {
namespace {

TEST(Camera, OriginalDefaults) {
  GameObject o;
  Camera* c = o.addComponent<Camera>();
  EXPECT_FLOAT_EQ(c->fieldOfView(), 45.0f);
  EXPECT_FLOAT_EQ(c->nearPlane(), 0.1f);
  EXPECT_FLOAT_EQ(c->farPlane(), 1000.0f);
  EXPECT_FLOAT_EQ(c->aspect(), 16.0f / 9.0f);
  EXPECT_TRUE(c->enabled());
}

TEST(Camera, AspectFollowsTargetAndIgnoresEmptyTargets) {
  GameObject o;
  Camera* c = o.addComponent<Camera>();
  c->setAspectFromSize(800, 600);
  EXPECT_FLOAT_EQ(c->aspect(), 800.0f / 600.0f);
  c->setAspectFromSize(0, 0);
  c->setAspectFromSize(640, 0);
  EXPECT_FLOAT_EQ(c->aspect(), 800.0f / 600.0f);
  const glm::mat4 p = c->projectionMatrix();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_TRUE(std::isfinite(p[i][j]));
}

// Reversed depth: the near plane at clip depth 1, the far plane at 0, x and y as standard; and
// its float precision: two surfaces 10^-4 of 2000 units apart stay apart in a 32-bit float,
// where the standard mapping's window depths round to the same float.
TEST(Camera, ReversedProjectionPutsNearAtOneAndFarAtZero) {
  GameObject o;
  Camera* c = o.addComponent<Camera>();
  c->setClipPlanes(0.05f, 5000.0f);
  const glm::mat4 r = c->projectionMatrix(true), p = c->projectionMatrix(false);
  const glm::vec4 n = r * glm::vec4(0, 0, -0.05f, 1), f = r * glm::vec4(0, 0, -5000.0f, 1);
  EXPECT_NEAR(n.z / n.w, 1.0f, 1e-6f);
  EXPECT_NEAR(f.z / f.w, 0.0f, 1e-6f);
  const glm::vec4 a = r * glm::vec4(3, -2, -7, 1), b = p * glm::vec4(3, -2, -7, 1);
  EXPECT_NEAR(a.x / a.w, b.x / b.w, 1e-6f);
  EXPECT_NEAR(a.y / a.w, b.y / b.w, 1e-6f);
  auto windowDepth = [](const glm::mat4& m, float distance, bool reversed) {
    const glm::vec4 q = m * glm::vec4(0, 0, -distance, 1);
    return reversed ? q.z / q.w : 0.5f * (q.z / q.w) + 0.5f;
  };
  // Floats between the two depths (the bits of positive floats order as the floats do).
  auto ulps = [](float x, float y) {
    int32_t a = 0, b = 0;
    std::memcpy(&a, &x, 4);
    std::memcpy(&b, &y, 4);
    return std::abs(int64_t(a) - int64_t(b));
  };
  EXPECT_GE(ulps(windowDepth(r, 2000.0f, true), windowDepth(r, 2000.2f, true)), 100);
  EXPECT_LE(ulps(windowDepth(p, 2000.0f, false), windowDepth(p, 2000.2f, false)), 2);
}

// Without a far plane: reversed, depth is near / distance (so 10^9 units is still above the
// cleared 0); standard, every distance stays below window depth 1, the GL_LESS clear value.
// x and y are those of the finite projections.
TEST(Camera, InfiniteFarProjectionsClipNothingForDistance) {
  GameObject o;
  Camera* c = o.addComponent<Camera>();
  c->setClipPlanes(0.05f, 100.0f);
  const glm::mat4 r = c->projectionMatrix(true, true), s = c->projectionMatrix(false, true);
  const glm::mat4 finite = c->projectionMatrix(false, false);
  for (float d : {0.05f, 1.0f, 100.0f, 1e4f, 1e9f}) {
    const glm::vec4 q = r * glm::vec4(0.3f, -0.2f, -d, 1), p = s * glm::vec4(0.3f, -0.2f, -d, 1);
    EXPECT_FLOAT_EQ(q.z / q.w, 0.05f / d) << d;
    EXPECT_GT(q.z / q.w, 0.0f) << d;
    EXPECT_LT(0.5f * (p.z / p.w) + 0.5f, 1.0f) << d;
    EXPECT_GE(p.z / p.w, -1.0f - 1e-6f) << d;
    const glm::vec4 f = finite * glm::vec4(0.3f, -0.2f, -d, 1);
    EXPECT_FLOAT_EQ(q.x / q.w, f.x / f.w) << d;
    EXPECT_FLOAT_EQ(q.y / q.w, f.y / f.w) << d;
  }
  const glm::vec4 n = r * glm::vec4(0, 0, -0.05f, 1);
  EXPECT_FLOAT_EQ(n.z / n.w, 1.0f);
}

// Points on the near and far planes map to NDC depth -1 and +1.
TEST(Camera, ProjectionMapsClipPlanesToNdc) {
  GameObject o;
  Camera* c = o.addComponent<Camera>();
  const glm::mat4 p = c->projectionMatrix();
  glm::vec4 n = p * glm::vec4(0, 0, -0.1f, 1), f = p * glm::vec4(0, 0, -1000.0f, 1);
  EXPECT_NEAR(n.z / n.w, -1.0f, 1e-4f);
  EXPECT_NEAR(f.z / f.w, 1.0f, 1e-4f);
  // The top of the 45-degree frustum at distance 1 is tan(22.5 deg) above the axis.
  glm::vec4 top = p * glm::vec4(0, std::tan(glm::radians(22.5f)), -1, 1);
  EXPECT_NEAR(top.y / top.w, 1.0f, 1e-5f);
}

TEST(Camera, ViewMatrixIsInverseOfPlacementWithoutScale) {
  GameObject o;
  Camera* c = o.addComponent<Camera>();
  o.transform().setPosition(3, 4, 5);
  o.transform().lookAt({3, 4, 0});
  o.transform().setScale({5, 5, 5});  // must not shrink the world
  const glm::vec4 target = c->viewMatrix() * glm::vec4(3, 4, 0, 1);
  EXPECT_NEAR(target.x, 0, 1e-5f);
  EXPECT_NEAR(target.y, 0, 1e-5f);
  EXPECT_NEAR(target.z, -5, 1e-5f);
}

TEST(Camera, ClipPlanesStayOrdered) {
  GameObject o;
  Camera* c = o.addComponent<Camera>();
  c->setClipPlanes(-1.0f, -5.0f);
  EXPECT_GT(c->nearPlane(), 0.0f);
  EXPECT_GT(c->farPlane(), c->nearPlane());
  const glm::mat4 p = c->projectionMatrix();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_TRUE(std::isfinite(p[i][j]));
}

TEST(Camera, ChildCameraFollowsParent) {
  GameObject rig("rig"), eye("eye");
  Camera* c = eye.addComponent<Camera>();
  eye.transform().setParent(&rig.transform());
  rig.transform().setPosition(0, 0, 10);
  const glm::vec4 origin = c->viewMatrix() * glm::vec4(0, 0, 0, 1);
  EXPECT_NEAR(origin.z, -10.0f, 1e-5f);
}

}  // namespace
}  // namespace td
