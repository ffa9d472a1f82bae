#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "scene/GameObject.h"

namespace td {
namespace {

constexpr float kEps = 1e-5f;

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void expectNear(const glm::vec3& a, const glm::vec3& b, float eps = kEps) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

// Right, up and -forward must be unit length and mutually perpendicular.
void expectOrthonormal(const Transform& t) {
  const glm::vec3 r = t.right(), u = t.up(), f = t.forward();
  ASSERT_TRUE(finite(r) && finite(u) && finite(f));
  EXPECT_NEAR(glm::length(r), 1.0f, kEps);
  EXPECT_NEAR(glm::length(u), 1.0f, kEps);
  EXPECT_NEAR(glm::length(f), 1.0f, kEps);
  EXPECT_NEAR(glm::dot(r, u), 0.0f, kEps);
  EXPECT_NEAR(glm::dot(r, f), 0.0f, kEps);
  EXPECT_NEAR(glm::dot(u, f), 0.0f, kEps);
  expectNear(glm::cross(r, u), -f);  // right-handed
}

TEST(Transform, DefaultsLookDownNegativeZ) {
  GameObject o;
  const Transform& t = o.transform();
  expectNear(t.position(), glm::vec3(0));
  expectNear(t.scale(), glm::vec3(1));
  expectNear(t.forward(), {0, 0, -1});
  expectNear(t.up(), {0, 1, 0});
  EXPECT_EQ(t.localMatrix(), glm::mat4(1.0f));
}

TEST(Transform, TranslateAndLocalTranslate) {
  GameObject o;
  Transform& t = o.transform();
  t.translate(1, 2, 3);
  expectNear(t.position(), {1, 2, 3});
  t.yaw(90);  // now facing -X
  expectNear(t.forward(), {-1, 0, 0});
  t.translateLocal({0, 0, -2});  // two units forward
  expectNear(t.position(), {-1, 2, 3});
}

TEST(Transform, RotateUsesDegreesAboutLocalAxes) {
  GameObject o;
  Transform& t = o.transform();
  t.rotate(0, 90, 0);
  expectNear(t.forward(), {-1, 0, 0});
  t.rotate(90, 0, 0);  // pitch up about the (new) local X
  expectNear(t.forward(), {0, 1, 0});
  expectOrthonormal(t);
}

TEST(Transform, ModelMatrixIsTranslateRotateScale) {
  GameObject o;
  Transform& t = o.transform();
  t.setPosition(5, 0, 0);
  t.rotate(0, 90, 0);
  t.setScale({2, 3, 4});
  const glm::mat4 expected = glm::translate(glm::mat4(1), {5, 0, 0}) *
                             glm::rotate(glm::mat4(1), glm::radians(90.0f), {0, 1, 0}) *
                             glm::scale(glm::mat4(1), {2, 3, 4});
  const glm::mat4 m = t.localMatrix();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(m[c][r], expected[c][r], kEps) << c << "," << r;
}

TEST(Transform, LookAtPointsForwardAtTarget) {
  GameObject o;
  Transform& t = o.transform();
  t.setPosition(1, 2, 3);
  t.lookAt({4, -2, 3});
  expectNear(t.forward(), glm::normalize(glm::vec3(3, -4, 0)));
  expectOrthonormal(t);
  EXPECT_GT(t.up().y, 0.0f);  // up stays on the side of the hint
}

TEST(Transform, LookAtAlongUpGivesFiniteOrthonormalFrame) {
  for (float dir : {1.0f, -1.0f}) {
    GameObject o;
    Transform& t = o.transform();
    t.lookAt({0, dir * 10, 0}, {0, 1, 0});  // view direction parallel / antiparallel to up
    expectOrthonormal(t);
    expectNear(t.forward(), {0, dir, 0});
  }
}

TEST(Transform, LookAtWithZeroOrNaNUpStaysValid) {
  GameObject o;
  Transform& t = o.transform();
  t.lookAt({3, 0, 0}, {0, 0, 0});
  expectOrthonormal(t);
  expectNear(t.forward(), {1, 0, 0});
  t.lookAt({0, 0, 7}, {NAN, 0, 0});
  expectOrthonormal(t);
}

TEST(Transform, LookAtEyeEqualsTargetKeepsRotation) {
  GameObject o;
  Transform& t = o.transform();
  t.setPosition(2, 2, 2);
  t.yaw(30);
  const glm::quat before = t.rotation();
  t.lookAt({2, 2, 2});
  EXPECT_EQ(t.rotation(), before);
  expectOrthonormal(t);
  t.lookAt({NAN, 0, 0});  // a non-finite target is degenerate too
  EXPECT_EQ(t.rotation(), before);
}

// Pitching in 1-degree steps through +-90 and on around the circle: the view direction moves by
// exactly one degree per step (no jump, no flip) and never becomes NaN.
TEST(Transform, PitchThroughNinetyAndBeyondIsContinuous) {
  for (float step : {1.0f, -1.0f}) {
    GameObject o;
    Transform& t = o.transform();
    t.yaw(37);
    glm::vec3 prev = t.forward();
    for (int i = 0; i < 720; ++i) {
      t.pitch(step);
      const glm::vec3 f = t.forward();
      ASSERT_TRUE(finite(f)) << "step " << i;
      const float angle = glm::degrees(std::acos(std::clamp(glm::dot(prev, f), -1.0f, 1.0f)));
      ASSERT_NEAR(angle, 1.0f, 0.02f) << "step " << i;
      prev = f;
    }
    expectOrthonormal(t);
  }
}

TEST(Transform, PitchOfExactlyNinetyLooksStraightUp) {
  GameObject o;
  Transform& t = o.transform();
  t.pitch(90);
  expectNear(t.forward(), {0, 1, 0});
  t.pitch(90);
  expectNear(t.forward(), {0, 0, 1});
  expectOrthonormal(t);
}

TEST(Transform, QuaternionStaysUnitAfterAMillionIncrementalRotations) {
  GameObject o;
  Transform& t = o.transform();
  for (int i = 0; i < 1000000; ++i) {
    t.rotate(0.013f, 0.021f, 0.007f);
    t.yaw(0.011f);
  }
  EXPECT_NEAR(glm::length(t.rotation()), 1.0f, 1e-6f);
  expectOrthonormal(t);
}

TEST(Transform, NonFiniteInputIsIgnored) {
  GameObject o;
  Transform& t = o.transform();
  t.rotateAround({0, 1, 0}, NAN);
  t.rotateAround({0, 0, 0}, 45);
  t.yaw(INFINITY);
  t.setRotation(glm::quat(0, 0, 0, 0));
  EXPECT_EQ(t.rotation(), glm::quat(1, 0, 0, 0));
}

TEST(Transform, WorldIsParentTimesLocal) {
  GameObject parent("parent"), child("child");
  parent.transform().setPosition(10, 0, 0);
  parent.transform().rotate(0, 90, 0);
  parent.transform().setScale(2.0f);
  child.transform().setPosition(0, 0, -1);  // one unit in front of the parent
  ASSERT_TRUE(child.transform().setParent(&parent.transform()));
  const glm::mat4 expected = parent.transform().worldMatrix() * child.transform().localMatrix();
  EXPECT_EQ(child.transform().worldMatrix(), expected);
  // In front of a parent facing -X, scaled by 2: two units along -X.
  expectNear(child.transform().worldPosition(), {8, 0, 0});
  ASSERT_EQ(parent.transform().children().size(), 1u);
  EXPECT_EQ(parent.transform().children()[0], &child.transform());
}

TEST(Transform, HierarchyRefusesCyclesAndDetachesCleanly) {
  GameObject a("a"), b("b"), c("c");
  ASSERT_TRUE(b.transform().setParent(&a.transform()));
  ASSERT_TRUE(c.transform().setParent(&b.transform()));
  EXPECT_FALSE(a.transform().setParent(&c.transform()));
  EXPECT_FALSE(a.transform().setParent(&a.transform()));
  EXPECT_EQ(a.transform().parent(), nullptr);
  ASSERT_TRUE(c.transform().setParent(nullptr));
  EXPECT_TRUE(b.transform().children().empty());
}

TEST(Transform, DestroyingAParentOrphansItsChildren) {
  GameObject child("child");
  child.transform().setPosition(1, 0, 0);
  {
    GameObject parent("parent");
    parent.transform().setPosition(5, 0, 0);
    child.transform().setParent(&parent.transform());
    expectNear(child.transform().worldPosition(), {6, 0, 0});
  }
  EXPECT_EQ(child.transform().parent(), nullptr);
  expectNear(child.transform().worldPosition(), {1, 0, 0});
}

// World matrices are cached and recomputed root first without recursion: a chain 100000
// deep, every world matrix asked for, is linear. Recursing (as worldMatrix did) cost the
// square of the depth, 5e9 matrix products (the issue measured 19 s at this depth in a scene
// file), and ran 100000 calls deep. Also set up top down in linear time: setParent skips its
// cycle walk for a leaf.
TEST(Transform, AChainAHundredThousandDeepCostsLinearTime) {
  constexpr int kDepth = 100000;
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::unique_ptr<GameObject>> chain;
  chain.reserve(kDepth);
  for (int i = 0; i < kDepth; ++i) {
    chain.push_back(std::make_unique<GameObject>("o"));
    Transform& t = chain.back()->transform();
    t.setPosition(float(i % 7), 1.0f, 0.0f);  // world y of object i is i + 1
    if (i > 0) {
      ASSERT_TRUE(t.setParent(&chain[size_t(i) - 1]->transform()));
    }
  }
  double sumY = 0;
  for (const auto& o : chain) sumY += double(o->transform().worldPosition().y);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_DOUBLE_EQ(sumY, double(kDepth) * (kDepth + 1) / 2);  // 1 + 2 + ... + kDepth
  double sumX = 0;
  for (int i = 0; i < kDepth; ++i) sumX += i % 7;
  EXPECT_NEAR(chain.back()->transform().worldPosition().x, sumX, 1e-3 * sumX);
  // Moving the root moves every descendant, once recomputed.
  chain.front()->transform().translate(0, 0, 2);
  EXPECT_FLOAT_EQ(chain.back()->transform().worldPosition().z, 2.0f);
  EXPECT_FLOAT_EQ(chain[kDepth / 2]->transform().worldPosition().z, 2.0f);
  // Linear here is milliseconds; the quadratic way was minutes.
  EXPECT_LT(seconds, 2.0);
  // Destroyed from the leaf up: no recursion there either.
  while (!chain.empty()) chain.pop_back();
}

TEST(Transform, CachedWorldMatricesFollowEveryChange) {
  GameObject a("a"), b("b"), c("c");
  b.transform().setParent(&a.transform());
  c.transform().setParent(&b.transform());
  c.transform().setPosition(1, 0, 0);
  expectNear(c.transform().worldPosition(), {1, 0, 0});  // cached from here
  a.transform().setPosition(0, 5, 0);
  expectNear(c.transform().worldPosition(), {1, 5, 0});
  b.transform().yaw(90);  // c's +X turns to -Z
  expectNear(c.transform().worldPosition(), {0, 5, -1});
  b.transform().setScale(2);
  expectNear(c.transform().worldPosition(), {0, 5, -2});
  c.transform().setParent(&a.transform());
  expectNear(c.transform().worldPosition(), {1, 5, 0});
  a.transform().lookAt({0, 5, -1});  // a faces -Z already: unchanged
  expectNear(c.transform().worldPosition(), {1, 5, 0});
  a.transform().rotate(0, 180, 0);
  expectNear(c.transform().worldPosition(), {-1, 5, 0});
  c.transform().translateLocal({1, 0, 0});
  expectNear(c.transform().worldPosition(), {-2, 5, 0});
}

}  // namespace
}  // namespace td
