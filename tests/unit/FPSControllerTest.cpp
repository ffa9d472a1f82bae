#include <cmath>
#include <initializer_list>

#include <gtest/gtest.h>

#include "scene/FPSController.h"
#include "scene/Input.h"
#include "scene/Scene.h"

namespace td {
namespace {

// A camera object with a controller, driven the way the engine drives it: each frame the
// Input starts a new frame, takes that frame's events, and then the scripts run.
struct Rig {
  Scene scene;
  Input input;
  GameObject& camera = scene.createObject("camera");
  FPSController& fps = *camera.addComponent<FPSController>(input);

  void frame(double dt, std::initializer_list<InputEvent> events = {}) {
    input.beginFrame();
    for (const InputEvent& e : events) input.apply(e);
    scene.updateScripts(dt);
  }
  // Runs `seconds` of frames at `fps` frames per second; the events arrive in the first one.
  void run(double seconds, int fps, std::initializer_list<InputEvent> events = {}) {
    const int frames = int(std::lround(seconds * fps));
    for (int i = 0; i < frames; ++i) {
      frame(1.0 / fps, i == 0 ? events : std::initializer_list<InputEvent>{});
    }
  }
  glm::vec3 position() const { return camera.transform().position(); }
  glm::vec3 forward() const { return camera.transform().forward(); }
  // The platform granted the lock and reported where the (virtual) cursor starts.
  void lock() {
    frame(0.0, {InputEvent::cursorLockChanged(true), InputEvent::cursorMoved(0, 0)});
  }
};

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// From rest, dv/dt = (vmax - v) k with k = acceleration / maxSpeed: the distance after T.
double heldDistance(const FPSController& c, double seconds) {
  const double k = c.acceleration / c.maxSpeed;
  return c.maxSpeed * (seconds - (1.0 - std::exp(-k * seconds)) / k);
}

TEST(FPSController, HeldForwardCoversTheSameDistanceAtAnyFrameRate) {
  double reference = -1.0;
  for (int fps : {30, 60, 144, 240}) {
    Rig rig;
    rig.run(1.0, fps, {InputEvent::keyDown(Key::W)});
    const glm::vec3 p = rig.position();
    // Straight ahead is -Z; nothing leaks sideways or up.
    EXPECT_NEAR(p.x, 0.0f, 1e-5f) << fps << " fps";
    EXPECT_NEAR(p.y, 0.0f, 1e-5f) << fps << " fps";
    const double distance = -p.z;
    EXPECT_NEAR(distance, heldDistance(rig.fps, 1.0), 0.01 * heldDistance(rig.fps, 1.0))
        << fps << " fps";
    if (reference < 0) reference = distance;
    EXPECT_NEAR(distance, reference, 0.01 * reference) << fps << " fps vs 30 fps";
  }
}

TEST(FPSController, ReleasingStopsWithinABoundedDistance) {
  for (int fps : {30, 240}) {
    Rig rig;
    rig.run(3.0, fps, {InputEvent::keyDown(Key::W)});  // at top speed by now
    EXPECT_NEAR(glm::length(rig.fps.velocity()), rig.fps.maxSpeed, 0.01f);
    const float before = rig.position().z;
    rig.run(3.0, fps, {InputEvent::keyUp(Key::W)});
    const float coasted = before - rig.position().z;
    // The integral of v0 e^(-damping t): v0 / damping however long it coasts.
    EXPECT_GT(coasted, 0.0f);
    EXPECT_LE(coasted, rig.fps.maxSpeed / rig.fps.damping * 1.001f) << fps << " fps";
    EXPECT_EQ(glm::length(rig.fps.velocity()), 0.0f) << "comes to rest, not a denormal tail";
  }
}

TEST(FPSController, ALongFrameMovesNoMoreThanTheCap) {
  Rig normal, stalled;
  normal.frame(0.1, {InputEvent::keyDown(Key::W)});
  stalled.frame(5.0, {InputEvent::keyDown(Key::W)});  // a tab switch
  EXPECT_GT(-normal.position().z, 0.0f);
  EXPECT_LE(-stalled.position().z, -normal.position().z + 1e-6f);
  EXPECT_LE(-stalled.position().z, stalled.fps.maxSpeed * 0.1f);
}

TEST(FPSController, ZeroNegativeAndNaNFramesAreHarmless) {
  Rig rig;
  rig.frame(0.0, {InputEvent::keyDown(Key::W)});
  rig.frame(-1.0);
  rig.frame(std::nan(""));
  EXPECT_EQ(rig.position(), glm::vec3(0.0f));
  EXPECT_EQ(rig.fps.velocity(), glm::vec3(0.0f));
  rig.frame(1.0 / 60);
  EXPECT_TRUE(finite(rig.position()));
  EXPECT_LT(rig.position().z, 0.0f);  // and it still works afterwards
}

TEST(FPSController, ShiftRunsFaster) {
  Rig walk, run;
  walk.run(1.0, 60, {InputEvent::keyDown(Key::W)});
  run.run(1.0, 60, {InputEvent::keyDown(Key::W), InputEvent::keyDown(Key::LeftShift)});
  EXPECT_GT(-run.position().z, 1.5f * -walk.position().z);
  run.run(3.0, 60);
  EXPECT_NEAR(glm::length(run.fps.velocity()), run.fps.maxSpeed * run.fps.boostFactor, 0.05f);
}

TEST(FPSController, DiagonalIsNoFasterThanStraight) {
  Rig straight, diagonal, threeWay;
  straight.run(1.0, 60, {InputEvent::keyDown(Key::W)});
  diagonal.run(1.0, 60, {InputEvent::keyDown(Key::W), InputEvent::keyDown(Key::D)});
  threeWay.run(1.0, 60, {InputEvent::keyDown(Key::W), InputEvent::keyDown(Key::D),
                         InputEvent::keyDown(Key::Space)});
  const float d = glm::length(straight.position());
  EXPECT_NEAR(glm::length(diagonal.position()), d, 1e-4f * d);
  EXPECT_NEAR(glm::length(threeWay.position()), d, 1e-4f * d);
  EXPECT_GT(diagonal.position().x, 0.0f);  // D is to the right (+X when looking down -Z)
  EXPECT_NEAR(diagonal.position().x, -diagonal.position().z, 1e-4f);
}

TEST(FPSController, KeysMapToTheirDirections) {
  struct Case {
    Key key;
    glm::vec3 direction;
  };
  for (const Case& c : {Case{Key::S, {0, 0, 1}}, Case{Key::A, {-1, 0, 0}},
                        Case{Key::E, {0, 1, 0}}, Case{Key::Space, {0, 1, 0}},
                        Case{Key::C, {0, -1, 0}}, Case{Key::Q, {0, -1, 0}}}) {
    Rig rig;
    rig.run(0.5, 60, {InputEvent::keyDown(c.key)});
    const glm::vec3 p = rig.position();
    EXPECT_GT(glm::dot(glm::normalize(p), c.direction), 0.9999f) << int(c.key);
  }
}

TEST(FPSController, LooksOnlyWhileLockedOrRightButtonHeld) {
  Rig rig;
  rig.frame(1.0 / 60, {InputEvent::cursorMoved(0, 0)});
  rig.run(0.5, 60, {InputEvent::cursorMoved(300, 0)});  // a free cursor moving over the window
  EXPECT_EQ(rig.fps.yaw(), 0.0);

  rig.run(0.5, 60, {InputEvent::buttonDown(MouseButton::Right), InputEvent::cursorMoved(400, 0)});
  EXPECT_NEAR(rig.fps.yaw(), -100 * rig.fps.mouseSensitivity, 1e-3);  // right turns right
  EXPECT_GT(rig.forward().x, 0.0f);  // looking to the right of -Z: +X

  rig.run(0.5, 60, {InputEvent::buttonUp(MouseButton::Right), InputEvent::cursorMoved(0, 0)});
  EXPECT_NEAR(rig.fps.yaw(), -10.0, 1e-3);  // released: ignored again
}

TEST(FPSController, ClickLocksAndEscapeUnlocks) {
  Rig rig;
  rig.frame(1.0 / 60, {InputEvent::keyDown(Key::Escape)});  // not locked: not ours to handle
  EXPECT_FALSE(rig.input.takeCursorLockRequest().has_value());
  rig.frame(1.0 / 60, {InputEvent::buttonDown(MouseButton::Left)});
  EXPECT_EQ(rig.input.takeCursorLockRequest(), std::optional<bool>(true));
  rig.frame(1.0 / 60, {InputEvent::cursorLockChanged(true)});  // the platform granted it
  rig.frame(1.0 / 60, {InputEvent::buttonUp(MouseButton::Left), InputEvent::keyUp(Key::Escape)});
  EXPECT_FALSE(rig.input.takeCursorLockRequest().has_value());
  rig.frame(1.0 / 60, {InputEvent::buttonDown(MouseButton::Left)});  // clicking while locked
  EXPECT_FALSE(rig.input.takeCursorLockRequest().has_value());
  rig.frame(1.0 / 60, {InputEvent::keyDown(Key::Escape)});
  EXPECT_EQ(rig.input.takeCursorLockRequest(), std::optional<bool>(false));

  rig.fps.setEnabled(false);  // a disabled controller leaves the cursor to others
  rig.frame(1.0 / 60,
            {InputEvent::cursorLockChanged(false), InputEvent::buttonUp(MouseButton::Left)});
  rig.frame(1.0 / 60, {InputEvent::buttonDown(MouseButton::Left)});
  EXPECT_FALSE(rig.input.takeCursorLockRequest().has_value());
}

TEST(FPSController, PitchClampsAtTheLimitsWithHugeDeltas) {
  Rig rig;
  rig.lock();
  rig.run(1.0, 60, {InputEvent::cursorMoved(0, -1e12)});  // far up
  EXPECT_NEAR(rig.fps.pitch(), 89.0, 1e-6);
  EXPECT_NEAR(rig.forward().y, std::sin(glm::radians(89.0f)), 1e-5f);
  rig.run(1.0, 60, {InputEvent::cursorMoved(0, 1e12)});  // far down
  EXPECT_NEAR(rig.fps.pitch(), -89.0, 1e-6);
  rig.run(1.0, 60, {InputEvent::cursorMoved(1e300, -1e300)});  // absurd, and inf once summed
  rig.run(1.0, 60, {InputEvent::cursorMoved(-1e300, 1e300)});
  EXPECT_TRUE(std::isfinite(rig.fps.yaw()));
  EXPECT_TRUE(std::isfinite(rig.fps.pitch()));
  EXPECT_LE(std::abs(rig.fps.pitch()), 89.0);
  EXPECT_LE(std::abs(rig.fps.yaw()), 180.0);
  EXPECT_TRUE(finite(rig.forward()));
  EXPECT_NEAR(glm::length(rig.forward()), 1.0f, 1e-5f);

  rig.run(0.5, 60, {InputEvent::keyDown(Key::W)});  // moving at the limit stays finite
  EXPECT_TRUE(finite(rig.position()));
}

TEST(FPSController, YawWrapsWithoutDrift) {
  Rig rig;
  rig.lock();
  const glm::vec3 start = rig.forward();
  // 50 full turns in 1-pixel steps of 0.1 degree: 180,000 frames of accumulated small turns.
  double x = 0;
  for (int turn = 0; turn < 50; ++turn) {
    for (int step = 0; step < 3600; ++step) {
      x += 1.0;
      rig.frame(1.0 / 240, {InputEvent::cursorMoved(x, 0)});
      ASSERT_LE(std::abs(rig.fps.yaw()), 180.0);
    }
  }
  rig.run(1.0, 60);  // let the smoothing settle
  // Exactly what the mouse asked for: the float sensitivity is 0.1 only to 1.5e-9, which over
  // 180,000 pixels is a genuine 2.7e-4 degrees.
  const double asked = std::remainder(-x * double(rig.fps.mouseSensitivity), 360.0);
  EXPECT_NEAR(rig.fps.yaw(), asked, 1e-9);
  EXPECT_NEAR(std::abs(asked), 0.0, 1e-3);  // 50 turns: back where it started
  EXPECT_NEAR(glm::distance(rig.forward(), start), 0.0f, 1e-5f);
}

// 10^7 frames (11.6 hours at 240 fps) of turning and walking: yaw stays wrapped and exactly
// what the mouse asked for, and the distance walked is the held-key law's.
TEST(FPSController, TenMillionFramesKeepYawAndPositionExact) {
  Rig rig;
  rig.lock();
  const double dt = 1.0 / 240;
  const int frames = 10000000;
  double x = 0;
  // Turning: a pixel a frame for the first half.
  for (int i = 0; i < frames / 2; ++i) {
    x += 1.0;
    rig.frame(dt, {InputEvent::cursorMoved(x, 0)});
  }
  ASSERT_LE(std::abs(rig.fps.yaw()), 180.0);
  rig.run(1.0, 240);  // the smoothing settles
  const double asked = std::remainder(-x * double(rig.fps.mouseSensitivity), 360.0);
  EXPECT_NEAR(rig.fps.yaw(), asked, 1e-6);
  // Walking: W held for the second half.
  const glm::vec3 start = rig.position();
  rig.frame(dt, {InputEvent::keyDown(Key::W)});
  for (int i = 1; i < frames / 2; ++i) rig.frame(dt);
  const double walked = glm::distance(glm::dvec3(rig.position()), glm::dvec3(start));
  const double expected = heldDistance(rig.fps, (frames / 2) * dt);
  std::printf("10^7 frames: walked %.3f of %.3f units (error %.3g), yaw %.9f asked %.9f\n", walked, expected,
              walked - expected, rig.fps.yaw(), asked);
  EXPECT_NEAR(walked, expected, 0.01);  // within 0.01 units after 104 km (float32 position: 3.6 km short)
}

TEST(FPSController, LookSmoothingIsTheSameAtAnyFrameRate) {
  double reference = 0;
  for (int fps : {30, 60, 144, 240}) {
    Rig rig;
    rig.lock();
    // 1/6 s: a whole number of frames at each rate, about five time constants.
    rig.run(1.0 / 6, fps, {InputEvent::cursorMoved(200, 0)});
    if (fps == 30) reference = rig.fps.yaw();
    EXPECT_NEAR(rig.fps.yaw(), reference, 1e-3) << fps << " fps";
    EXPECT_GT(rig.fps.yaw(), -20.0);  // still catching up with the target
  }
}

TEST(FPSController, AdoptsTheCameraViewAndLaterChanges) {
  Rig rig;
  rig.camera.transform().setPosition(0, 0, 5);
  rig.camera.transform().lookAt({5, 0, 5});  // facing +X: yaw -90
  rig.frame(1.0 / 60);
  EXPECT_NEAR(rig.fps.yaw(), -90.0, 1e-4);
  EXPECT_NEAR(rig.forward().x, 1.0f, 1e-5f);

  rig.camera.transform().lookAt({0, 5, 0});  // someone else turns it: up and ahead
  rig.frame(1.0 / 60);
  EXPECT_NEAR(rig.fps.pitch(), 45.0, 1e-3);
  EXPECT_NEAR(rig.fps.yaw(), 0.0, 1e-3);
}

}  // namespace
}  // namespace td
