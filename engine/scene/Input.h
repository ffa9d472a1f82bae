#pragma once
#include <array>
#include <cstddef>
#include <optional>

#include <glm/glm.hpp>

#include "platform/Context.h"

namespace td {

// The platform's input vocabulary (keys, buttons, events), used unqualified in the engine.
using platform::InputEvent;
using platform::Key;
using platform::MouseButton;

// Keyboard and mouse state for one frame, fed by events rather than read
// from a window: the engine owns one, and each frame calls beginFrame() and then apply() for
// every event the platform gathered; tests do the same with synthetic events, no window needed.
//   down(k):     held now
//   pressed(k):  went down during this frame (true for exactly one frame per press)
//   released(k): went up during this frame
// A tap that goes down and up between two frames is both pressed and released, never lost.
class Input {
 public:
  // Starts a new frame: clears the pressed/released edges, the cursor delta and the scroll.
  void beginFrame();
  void apply(const InputEvent& event);
  // Off: key and button events are ignored and everything held is released (a page with
  // several viewers gives the keyboard only to the one in use; keys reach all of them).
  void setEnabled(bool on);
  bool enabled() const { return enabled_; }

  bool down(Key k) const { return keyFlags(k) & kDown; }
  bool pressed(Key k) const { return keyFlags(k) & kPressed; }
  bool released(Key k) const { return keyFlags(k) & kReleased; }
  bool down(MouseButton b) const { return buttonFlags(b) & kDown; }
  bool pressed(MouseButton b) const { return buttonFlags(b) & kPressed; }
  bool released(MouseButton b) const { return buttonFlags(b) & kReleased; }
  // Either Shift / Ctrl / Alt key.
  bool shiftDown() const { return down(Key::LeftShift) || down(Key::RightShift); }
  bool ctrlDown() const { return down(Key::LeftCtrl) || down(Key::RightCtrl); }
  bool altDown() const { return down(Key::LeftAlt) || down(Key::RightAlt); }

  // Window coordinates, pixels from the top-left (y grows downwards).
  glm::vec2 cursorPosition() const { return glm::vec2(cursor_); }
  // How far the cursor moved this frame. Also while locked, where
  // the position is virtual and unbounded. The jump a lock change can cause is not motion.
  glm::vec2 cursorDelta() const { return glm::vec2(delta_); }
  glm::vec2 scroll() const { return scroll_; }  // wheel offsets this frame

  // Cursor lock (hidden and captured; pointer lock in a browser). A request goes to the
  // platform at the end of the frame; locked() says what the platform reported, which is what
  // counts: a browser may refuse the lock, or end it itself on Escape.
  bool locked() const { return locked_; }
  void requestCursorLock(bool lock) { lockRequest_ = lock; }
  // The latest request not yet passed on; the engine takes it once per frame.
  std::optional<bool> takeCursorLockRequest();

 private:
  enum : uint8_t { kDown = 1, kPressed = 2, kReleased = 4 };
  static void press(uint8_t& flags);
  static void release(uint8_t& flags);
  uint8_t keyFlags(Key k) const;
  uint8_t buttonFlags(MouseButton b) const;
  void releaseAll();
  bool enabled_ = true;

  std::array<uint8_t, size_t(Key::Count)> keys_{};
  std::array<uint8_t, size_t(MouseButton::Count)> buttons_{};
  // Double: a locked cursor's virtual position grows without bound as the user turns round and
  // round, and a float position would quantise the deltas taken from it.
  glm::dvec2 cursor_{0.0}, delta_{0.0};
  glm::vec2 scroll_{0.0f};
  bool haveCursor_ = false;  // false: the next position starts a path rather than moving
  bool locked_ = false;
  std::optional<bool> lockRequest_;
};

}  // namespace td
