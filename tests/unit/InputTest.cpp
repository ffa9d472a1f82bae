#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "scene/Input.h"

namespace td {
namespace {

TEST(Input, PressedAndReleasedLastExactlyOneFrame) {
  Input in;
  in.beginFrame();
  in.apply(InputEvent::keyDown(Key::W));
  EXPECT_TRUE(in.down(Key::W));
  EXPECT_TRUE(in.pressed(Key::W));
  EXPECT_FALSE(in.released(Key::W));

  for (int frame = 0; frame < 3; ++frame) {  // held: down, no new edges
    in.beginFrame();
    EXPECT_TRUE(in.down(Key::W));
    EXPECT_FALSE(in.pressed(Key::W));
    EXPECT_FALSE(in.released(Key::W));
  }

  in.beginFrame();
  in.apply(InputEvent::keyUp(Key::W));
  EXPECT_FALSE(in.down(Key::W));
  EXPECT_FALSE(in.pressed(Key::W));
  EXPECT_TRUE(in.released(Key::W));

  in.beginFrame();
  EXPECT_FALSE(in.released(Key::W));
  EXPECT_FALSE(in.down(Key::W));
}

TEST(Input, TapWithinOneFrameIsStillSeen) {
  Input in;
  in.beginFrame();
  in.apply(InputEvent::keyDown(Key::Space));
  in.apply(InputEvent::keyUp(Key::Space));
  EXPECT_TRUE(in.pressed(Key::Space));
  EXPECT_TRUE(in.released(Key::Space));
  EXPECT_FALSE(in.down(Key::Space));
}

TEST(Input, RepeatedDownIsNotANewPress) {
  Input in;
  in.beginFrame();
  in.apply(InputEvent::keyDown(Key::A));
  in.beginFrame();
  in.apply(InputEvent::keyDown(Key::A));  // a browser's auto-repeat arrives as another keydown
  EXPECT_TRUE(in.down(Key::A));
  EXPECT_FALSE(in.pressed(Key::A));
  in.apply(InputEvent::keyUp(Key::B));  // up without down: nothing to release
  EXPECT_FALSE(in.released(Key::B));
}

TEST(Input, KeysAreIndependentAndUnknownIsIgnored) {
  Input in;
  in.beginFrame();
  in.apply(InputEvent::keyDown(Key::LeftShift));
  in.apply(InputEvent::keyDown(Key::Unknown));
  in.apply(InputEvent::keyDown(Key::Count));  // out of range: dropped, no crash
  EXPECT_TRUE(in.shiftDown());
  EXPECT_FALSE(in.down(Key::RightShift));
  EXPECT_FALSE(in.down(Key::Unknown));
  EXPECT_FALSE(in.down(Key::Count));
  in.apply(InputEvent::keyDown(Key::RightShift));
  in.apply(InputEvent::keyUp(Key::LeftShift));
  EXPECT_TRUE(in.shiftDown());  // the other Shift is still held
  EXPECT_FALSE(in.ctrlDown());
}

TEST(Input, MouseButtonsHaveTheSameEdges) {
  Input in;
  in.beginFrame();
  in.apply(InputEvent::buttonDown(MouseButton::Right));
  EXPECT_TRUE(in.down(MouseButton::Right));
  EXPECT_TRUE(in.pressed(MouseButton::Right));
  EXPECT_FALSE(in.down(MouseButton::Left));
  in.beginFrame();
  EXPECT_FALSE(in.pressed(MouseButton::Right));
  in.apply(InputEvent::buttonUp(MouseButton::Right));
  EXPECT_TRUE(in.released(MouseButton::Right));
  EXPECT_FALSE(in.down(MouseButton::Right));
}

TEST(Input, CursorDeltaSumsWithinAFrameAndResets) {
  Input in;
  in.beginFrame();
  in.apply(InputEvent::cursorMoved(100, 50));  // the first position: no motion yet
  EXPECT_EQ(in.cursorDelta(), glm::vec2(0.0f));
  EXPECT_EQ(in.cursorPosition(), glm::vec2(100.0f, 50.0f));
  in.apply(InputEvent::cursorMoved(110, 45));
  in.apply(InputEvent::cursorMoved(113, 40));
  EXPECT_EQ(in.cursorDelta(), glm::vec2(13.0f, -10.0f));

  in.beginFrame();
  EXPECT_EQ(in.cursorDelta(), glm::vec2(0.0f));
  EXPECT_EQ(in.cursorPosition(), glm::vec2(113.0f, 40.0f));  // the position stays
  in.apply(InputEvent::cursorMoved(112, 40));
  EXPECT_EQ(in.cursorDelta(), glm::vec2(-1.0f, 0.0f));
}

TEST(Input, DeltaStaysExactFarFromTheOrigin) {
  // A locked cursor's virtual position keeps growing as the user turns round and round.
  Input in;
  in.beginFrame();
  in.apply(InputEvent::cursorMoved(5e8, -5e8));
  in.beginFrame();
  in.apply(InputEvent::cursorMoved(5e8 + 0.5, -5e8 - 0.25));
  EXPECT_EQ(in.cursorDelta(), glm::vec2(0.5f, -0.25f));
}

TEST(Input, NonFiniteCursorAndScrollAreIgnored) {
  Input in;
  in.beginFrame();
  in.apply(InputEvent::cursorMoved(10, 10));
  in.apply(InputEvent::cursorMoved(std::numeric_limits<double>::quiet_NaN(), 0));
  in.apply(InputEvent::cursorMoved(std::numeric_limits<double>::infinity(), 0));
  in.apply(InputEvent::scrolled(0, std::numeric_limits<double>::quiet_NaN()));
  in.apply(InputEvent::cursorMoved(12, 10));
  EXPECT_EQ(in.cursorDelta(), glm::vec2(2.0f, 0.0f));
  EXPECT_EQ(in.scroll(), glm::vec2(0.0f));
}

TEST(Input, ScrollSumsAndResets) {
  Input in;
  in.beginFrame();
  in.apply(InputEvent::scrolled(0, 1));
  in.apply(InputEvent::scrolled(0.5, 2));
  EXPECT_EQ(in.scroll(), glm::vec2(0.5f, 3.0f));
  in.beginFrame();
  EXPECT_EQ(in.scroll(), glm::vec2(0.0f));
}

TEST(Input, LockIsWhatThePlatformReports) {
  Input in;
  EXPECT_FALSE(in.locked());
  EXPECT_FALSE(in.takeCursorLockRequest().has_value());
  in.requestCursorLock(true);
  EXPECT_FALSE(in.locked());  // asked, not granted
  EXPECT_EQ(in.takeCursorLockRequest(), std::optional<bool>(true));
  EXPECT_FALSE(in.takeCursorLockRequest().has_value());  // taken once

  in.beginFrame();
  in.apply(InputEvent::cursorLockChanged(true));
  EXPECT_TRUE(in.locked());
  in.beginFrame();
  EXPECT_TRUE(in.locked());  // a state, not an edge

  in.requestCursorLock(true);
  in.requestCursorLock(false);  // the latest request wins
  EXPECT_EQ(in.takeCursorLockRequest(), std::optional<bool>(false));
  in.apply(InputEvent::cursorLockChanged(false));  // or the browser ended it on Escape
  EXPECT_FALSE(in.locked());
}

TEST(Input, LockChangeDoesNotTurnTheWarpIntoMotion) {
  Input in;
  in.beginFrame();
  in.apply(InputEvent::cursorMoved(10, 10));
  in.apply(InputEvent::cursorLockChanged(true));
  in.apply(InputEvent::cursorMoved(640, 360));  // GLFW centres a cursor it locks
  EXPECT_EQ(in.cursorDelta(), glm::vec2(0.0f));
  in.apply(InputEvent::cursorMoved(643, 360));
  EXPECT_EQ(in.cursorDelta(), glm::vec2(3.0f, 0.0f));
}

TEST(Input, FocusLossReleasesEverythingHeld) {
  Input in;
  in.beginFrame();
  in.apply(InputEvent::keyDown(Key::W));
  in.apply(InputEvent::buttonDown(MouseButton::Left));
  in.beginFrame();
  in.apply(InputEvent::focusLost());  // the key-up went to another window
  EXPECT_FALSE(in.down(Key::W));
  EXPECT_TRUE(in.released(Key::W));
  EXPECT_FALSE(in.down(MouseButton::Left));
  EXPECT_TRUE(in.released(MouseButton::Left));
  EXPECT_FALSE(in.released(Key::S));  // was not held
}

}  // namespace

TEST(InputEnabled, DisabledIgnoresKeysAndReleasesHeldOnes) {
  Input in;
  in.beginFrame();
  in.apply(InputEvent::keyDown(Key::W));
  EXPECT_TRUE(in.down(Key::W));
  in.setEnabled(false);
  EXPECT_FALSE(in.down(Key::W));
  in.beginFrame();
  in.apply(InputEvent::keyDown(Key::A));
  EXPECT_FALSE(in.down(Key::A));
  in.setEnabled(true);
  in.apply(InputEvent::keyDown(Key::A));
  EXPECT_TRUE(in.down(Key::A));
}

}  // namespace td
