// Keyframe animation (scene/NodeAnimation.h): the interpolation formulas of glTF 2.0 Appendix C
// against hand-computed values, and the player's clock (time-based, looping, clamping, speed,
// seek). Values are exact where the arithmetic is: keys, times and weights chosen as short
// binary fractions, evaluated in double and rounded once to float. Rotations carry the
// tolerance their trigonometry needs (1e-6: sin and cos of 45 degrees rounded to float).
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "scene/NodeAnimation.h"
#include "scene/Scene.h"

namespace td {
namespace {

constexpr float kTrig = 1e-6f;

AnimationTrack track(AnimatedProperty property, AnimationInterpolation interpolation, std::vector<float> times,
                     std::vector<glm::vec4> values, size_t target = 0) {
  AnimationTrack t;
  t.target = target;
  t.property = property;
  t.interpolation = interpolation;
  t.times = std::move(times);
  t.values = std::move(values);
  return t;
}

// A quaternion (x, y, z, w) turning `degrees` about +Y.
glm::vec4 aboutY(double degrees) {
  const double h = glm::radians(degrees) / 2.0;
  return glm::vec4(0.0f, float(std::sin(h)), 0.0f, float(std::cos(h)));
}

TEST(NodeAnimationInterpolation, LinearAtTheMidpointIsTheExactMean) {
  const AnimationTrack t = track(AnimatedProperty::Position, AnimationInterpolation::Linear, {1.0f, 3.0f},
                                 {{1, 2, -3, 0}, {3, 7, 5, 0}});
  EXPECT_EQ(sampleTrack(t, 2.0), glm::vec4(2, 4.5f, 1, 0));
  EXPECT_EQ(sampleTrack(t, 1.5), glm::vec4(1.5f, 3.25f, -1, 0));  // a quarter of the way
  EXPECT_EQ(sampleTrack(t, 1.0), glm::vec4(1, 2, -3, 0));         // on a key: the key
  EXPECT_EQ(sampleTrack(t, 3.0), glm::vec4(3, 7, 5, 0));
}

TEST(NodeAnimationInterpolation, SlerpOfZeroAndNinetyDegreesAboutYIsFortyFiveAtTheMidpoint) {
  const AnimationTrack t =
      track(AnimatedProperty::Rotation, AnimationInterpolation::Linear, {0.0f, 1.0f}, {aboutY(0), aboutY(90)});
  const glm::vec4 q = sampleTrack(t, 0.5), expected = aboutY(45);
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(q[c], expected[c], kTrig) << c;
  // Each quarter is a quarter of the angle (slerp is uniform in angle, lerp is not).
  const glm::vec4 quarter = sampleTrack(t, 0.25), expectedQuarter = aboutY(22.5);
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(quarter[c], expectedQuarter[c], kTrig) << c;
}

TEST(NodeAnimationInterpolation, SlerpTakesTheShorterArc) {
  // 350 degrees stored as the negated quaternion of -10 degrees: halfway from 0 is -5, not 175.
  const glm::vec4 far = -aboutY(-10);
  const AnimationTrack t =
      track(AnimatedProperty::Rotation, AnimationInterpolation::Linear, {0.0f, 1.0f}, {aboutY(0), far});
  const glm::vec4 q = sampleTrack(t, 0.5), expected = aboutY(-5);
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(q[c], expected[c], kTrig) << c;
}

TEST(NodeAnimationInterpolation, StepHoldsThePreviousKeyUntilTheNext) {
  const AnimationTrack t = track(AnimatedProperty::Scale, AnimationInterpolation::Step, {0.0f, 1.0f, 2.0f},
                                 {{1, 1, 1, 0}, {2, 2, 2, 0}, {4, 4, 4, 0}});
  EXPECT_EQ(sampleTrack(t, 0.0), glm::vec4(1, 1, 1, 0));
  EXPECT_EQ(sampleTrack(t, 0.999), glm::vec4(1, 1, 1, 0));
  EXPECT_EQ(sampleTrack(t, 1.0), glm::vec4(2, 2, 2, 0));
  EXPECT_EQ(sampleTrack(t, 1.5), glm::vec4(2, 2, 2, 0));
  EXPECT_EQ(sampleTrack(t, 2.0), glm::vec4(4, 4, 4, 0));
}

// Hermite basis with zero tangents is smoothstep: p = v0 + (v1 - v0)(3u^2 - 2u^3).
TEST(NodeAnimationInterpolation, CubicSplineWithZeroTangentsIsSmoothstep) {
  const glm::vec4 zero(0.0f);
  const AnimationTrack t = track(AnimatedProperty::Position, AnimationInterpolation::CubicSpline, {0.0f, 1.0f},
                                 {zero, {0, 0, 0, 0}, zero, zero, {1, 2, 4, 0}, zero});
  EXPECT_EQ(sampleTrack(t, 0.5), glm::vec4(0.5f, 1.0f, 2.0f, 0));
  // u = 1/4: 3/16 - 2/64 = 0.15625.
  EXPECT_EQ(sampleTrack(t, 0.25), glm::vec4(0.15625f, 0.3125f, 0.625f, 0));
  // u = 3/4: 27/16 - 54/64 = 0.84375.
  EXPECT_EQ(sampleTrack(t, 0.75), glm::vec4(0.84375f, 1.6875f, 3.375f, 0));
}

// Keys at t = 1 and 3 (td = 2): v0 = 1 with out-tangent b0 = 2, v1 = 5 with in-tangent a1 = -1.
// p(u) = (2u^3 - 3u^2 + 1) v0 + td (u^3 - 2u^2 + u) b0 + (-2u^3 + 3u^2) v1 + td (u^3 - u^2) a1:
//   u = 1/2 (t = 2):   0.5 + 0.125*2*2 + 0.5*5 + (-0.125)*2*(-1)                 = 3.75
//   u = 1/4 (t = 1.5): 0.84375 + 0.140625*2*2 + 0.15625*5 + (-0.046875)*2*(-1) = 2.28125
// The in-tangent of the first key and the out-tangent of the last are never used (99).
TEST(NodeAnimationInterpolation, CubicSplineWithTangentsIsTheHermiteFormulaScaledByTheInterval) {
  const AnimationTrack t =
      track(AnimatedProperty::Position, AnimationInterpolation::CubicSpline, {1.0f, 3.0f},
            {{99, 99, 99, 0}, {1, 0, 0, 0}, {2, 0, 0, 0}, {-1, 0, 0, 0}, {5, 0, 0, 0}, {99, 99, 99, 0}});
  EXPECT_EQ(sampleTrack(t, 2.0).x, 3.75f);
  EXPECT_EQ(sampleTrack(t, 1.5).x, 2.28125f);
  EXPECT_EQ(sampleTrack(t, 1.0), glm::vec4(1, 0, 0, 0));  // the keys' values, not the tangents
  EXPECT_EQ(sampleTrack(t, 3.0), glm::vec4(5, 0, 0, 0));
}

TEST(NodeAnimationInterpolation, CubicSplineRotationsAreNormalized) {
  const glm::vec4 zero(0.0f);
  const AnimationTrack t = track(AnimatedProperty::Rotation, AnimationInterpolation::CubicSpline, {0.0f, 1.0f},
                                 {zero, aboutY(0), zero, zero, aboutY(90), zero});
  const glm::vec4 q = sampleTrack(t, 0.5);
  EXPECT_NEAR(glm::length(q), 1.0f, kTrig);
  // The midpoint of a symmetric spline lies on the bisector: 45 degrees once normalized.
  const glm::vec4 expected = aboutY(45);
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(q[c], expected[c], kTrig) << c;
}

TEST(NodeAnimationInterpolation, BeforeTheFirstAndAfterTheLastKeyTheEndKeysHold) {
  for (AnimationInterpolation i : {AnimationInterpolation::Step, AnimationInterpolation::Linear}) {
    const AnimationTrack t =
        track(AnimatedProperty::Position, i, {1.0f, 2.0f}, {{1, 1, 1, 0}, {3, 3, 3, 0}});
    EXPECT_EQ(sampleTrack(t, 0.0), glm::vec4(1, 1, 1, 0));
    EXPECT_EQ(sampleTrack(t, -5.0), glm::vec4(1, 1, 1, 0));
    EXPECT_EQ(sampleTrack(t, 2.5), glm::vec4(3, 3, 3, 0));
    EXPECT_EQ(sampleTrack(t, 1e9), glm::vec4(3, 3, 3, 0));
  }
}

// One object moved by a clip: x from 0 to 2 over 2 s (linear), a turn of 90 degrees about Y
// over 2 s, a scale stepping from 1 to 3 at 1.5 s.
struct Rig {
  Scene scene;
  GameObject& object = scene.createObject("animated");
  std::shared_ptr<AnimationClip> clip = makeClip();
  NodeAnimation& player = *object.addComponent<NodeAnimation>(clip, std::vector<Transform*>{&object.transform()});

  static std::shared_ptr<AnimationClip> makeClip() {
    auto c = std::make_shared<AnimationClip>();
    c->name = "walk";
    c->tracks.push_back(track(AnimatedProperty::Position, AnimationInterpolation::Linear, {0.0f, 2.0f},
                              {{0, 0, 0, 0}, {2, 0, 0, 0}}));
    c->tracks.push_back(track(AnimatedProperty::Rotation, AnimationInterpolation::Linear, {0.0f, 2.0f},
                              {aboutY(0), aboutY(90)}));
    c->tracks.push_back(track(AnimatedProperty::Scale, AnimationInterpolation::Step, {0.0f, 1.5f},
                              {{1, 1, 1, 0}, {3, 3, 3, 0}}));
    return c;
  }
  void run(int frames, double dt) {
    for (int i = 0; i < frames; ++i) scene.updateScripts(dt);
  }
  const Transform& t() const { return object.transform(); }
};

void expectNear(const glm::quat& a, const glm::quat& b, float tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
  EXPECT_NEAR(a.w, b.w, tolerance);
}

glm::quat quatAboutY(double degrees) {
  const glm::vec4 q = aboutY(degrees);
  return glm::quat(q.w, q.x, q.y, q.z);
}

// The frame's delta time drives the clock: sixty frames of 1/60 s and ten of 1/10 s both end
// at 1 s with the same pose (1e-6: the sums of 1/60 and 1/10 in double are 1 within 2e-16 s).
TEST(NodeAnimation, TheSamePoseAtTheSameElapsedTimeWhateverTheFrameRate) {
  Rig a, b;
  a.run(60, 1.0 / 60.0);
  b.run(10, 1.0 / 10.0);
  EXPECT_NEAR(a.player.time(), 1.0, 1e-12);
  EXPECT_NEAR(b.player.time(), 1.0, 1e-12);
  for (const Rig* r : {&a, &b}) {
    EXPECT_NEAR(r->t().position().x, 1.0f, 1e-6f);
    expectNear(r->t().rotation(), quatAboutY(45), kTrig);
    EXPECT_EQ(r->t().scale(), glm::vec3(1.0f));
  }
  EXPECT_NEAR(a.t().position().x, b.t().position().x, 1e-6f);
  expectNear(a.t().rotation(), b.t().rotation(), kTrig);
}

TEST(NodeAnimation, LoopingWrapsTheClockAndClampingHoldsTheEnds) {
  Rig r;
  EXPECT_EQ(r.player.duration(), 2.0);
  EXPECT_TRUE(r.player.playing() && r.player.looping());
  r.run(1, 2.5);  // one long frame: 2.5 s wraps to 0.5 s
  EXPECT_DOUBLE_EQ(r.player.time(), 0.5);
  EXPECT_EQ(r.t().position(), glm::vec3(0.5f, 0, 0));
  r.run(1, 3.5);  // 4 s wraps to 0
  EXPECT_DOUBLE_EQ(r.player.time(), 0.0);
  EXPECT_EQ(r.t().position(), glm::vec3(0.0f));

  r.player.setLooping(false);
  r.run(1, 5.0);  // clamped at the end: the last keys
  EXPECT_DOUBLE_EQ(r.player.time(), 2.0);
  EXPECT_EQ(r.t().position(), glm::vec3(2, 0, 0));
  expectNear(r.t().rotation(), quatAboutY(90), kTrig);
  EXPECT_EQ(r.t().scale(), glm::vec3(3.0f));
  r.player.setSpeed(-1.0);  // backwards, clamped at the start: the first keys
  r.run(1, 7.0);
  EXPECT_DOUBLE_EQ(r.player.time(), 0.0);
  EXPECT_EQ(r.t().position(), glm::vec3(0.0f));
  EXPECT_EQ(r.t().scale(), glm::vec3(1.0f));

  r.player.setLooping(true);
  r.run(1, 0.5);  // backwards from 0 wraps to 1.5: the scale's step key
  EXPECT_DOUBLE_EQ(r.player.time(), 1.5);
  EXPECT_EQ(r.t().position(), glm::vec3(1.5f, 0, 0));
  EXPECT_EQ(r.t().scale(), glm::vec3(3.0f));
}

TEST(NodeAnimation, PauseSeekAndSpeed) {
  Rig r;
  r.player.setSpeed(2.0);
  r.run(1, 0.25);
  EXPECT_DOUBLE_EQ(r.player.time(), 0.5);
  EXPECT_EQ(r.t().position(), glm::vec3(0.5f, 0, 0));
  r.player.pause();
  r.object.transform().setPosition(7, 7, 7);  // paused, the player leaves the object alone
  r.run(10, 0.1);
  EXPECT_DOUBLE_EQ(r.player.time(), 0.5);
  EXPECT_EQ(r.t().position(), glm::vec3(7, 7, 7));
  r.player.seek(1.5);  // seeking sets the pose, paused or not
  EXPECT_EQ(r.t().position(), glm::vec3(1.5f, 0, 0));
  EXPECT_EQ(r.t().scale(), glm::vec3(3.0f));
  r.player.play();
  r.player.setSpeed(std::nan(""));  // ignored
  EXPECT_EQ(r.player.speed(), 2.0);
  r.run(1, 0.125);
  EXPECT_DOUBLE_EQ(r.player.time(), 1.75);
  EXPECT_EQ(r.t().position(), glm::vec3(1.75f, 0, 0));
}

TEST(NodeAnimation, TracksThatDoNotAgreeOrNameNoTargetAreNotPlayed) {
  Scene scene;
  GameObject& o = scene.createObject("o");
  auto clip = std::make_shared<AnimationClip>();
  clip->tracks.push_back(track(AnimatedProperty::Position, AnimationInterpolation::Linear, {0.0f, 1.0f},
                               {{1, 0, 0, 0}}));  // one value for two keys
  clip->tracks.push_back(track(AnimatedProperty::Position, AnimationInterpolation::CubicSpline, {0.0f},
                               {{0, 0, 0, 0}, {1, 0, 0, 0}, {0, 0, 0, 0}}));  // one cubic key
  clip->tracks.push_back(track(AnimatedProperty::Position, AnimationInterpolation::Linear, {0.0f}, {{1, 0, 0, 0}},
                               5));  // no target 5
  clip->tracks.push_back(track(AnimatedProperty::Scale, AnimationInterpolation::Linear, {0.0f, 4.0f},
                               {{1, 1, 1, 0}, {5, 5, 5, 0}}));
  NodeAnimation& player = *o.addComponent<NodeAnimation>(clip, std::vector<Transform*>{&o.transform()});
  EXPECT_EQ(player.trackCount(), 1u);
  EXPECT_EQ(player.duration(), 4.0);
  scene.updateScripts(1.0);
  EXPECT_EQ(o.transform().position(), glm::vec3(0.0f));
  EXPECT_EQ(o.transform().scale(), glm::vec3(2.0f));
}

}  // namespace
}  // namespace td
