#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "Capabilities.h"
#include "ContextOptions.h"

namespace td::platform {

// The input vocabulary a platform speaks to the engine. GLFW, the browser or a test translate
// their own codes into these; engine/ never sees a platform's key codes (scene/Input.h keeps
// the state). Left and right modifiers stay apart so releasing one never hides the other.
enum class Key : uint8_t {
  Unknown,
  A, B, C, D, E, F, G, H, I, J, K, L, M, N, O, P, Q, R, S, T, U, V, W, X, Y, Z,
  Num0, Num1, Num2, Num3, Num4, Num5, Num6, Num7, Num8, Num9,
  Space, Enter, Tab, Backspace, Escape,
  LeftShift, RightShift, LeftCtrl, RightCtrl, LeftAlt, RightAlt,
  Up, Down, Left, Right, PageUp, PageDown, Home, End, Insert, Delete,
  F1, F2, F3, F4, F5, F6, F7, F8, F9, F10, F11, F12,
  Count  // not a key: the number of them
};
enum class MouseButton : uint8_t { Left, Right, Middle, Count };

// One thing that happened to the keyboard, mouse or cursor, in arrival order. Positions are in
// window coordinates (pixels from the top-left; not framebuffer pixels on HiDPI screens).
struct InputEvent {
  enum class Type : uint8_t {
    KeyDown, KeyUp, ButtonDown, ButtonUp,
    CursorMoved,        // x, y: the new position (a locked cursor keeps moving virtually)
    Scrolled,           // x, y: wheel offsets (y > 0 away from the user)
    CursorLockChanged,  // locked: what the platform now does, granted or ended by it
    FocusLost           // everything held is released: its release may never arrive
  };
  Type type = Type::FocusLost;
  Key key = Key::Unknown;
  MouseButton button = MouseButton::Left;
  double x = 0.0, y = 0.0;
  bool locked = false;

  static InputEvent keyDown(Key k) { return {.type = Type::KeyDown, .key = k}; }
  static InputEvent keyUp(Key k) { return {.type = Type::KeyUp, .key = k}; }
  static InputEvent buttonDown(MouseButton b) { return {.type = Type::ButtonDown, .button = b}; }
  static InputEvent buttonUp(MouseButton b) { return {.type = Type::ButtonUp, .button = b}; }
  static InputEvent cursorMoved(double x, double y) {
    return {.type = Type::CursorMoved, .x = x, .y = y};
  }
  static InputEvent scrolled(double dx, double dy) {
    return {.type = Type::Scrolled, .x = dx, .y = dy};
  }
  static InputEvent cursorLockChanged(bool on) {
    return {.type = Type::CursorLockChanged, .locked = on};
  }
  static InputEvent focusLost() { return {.type = Type::FocusLost}; }
};

// A render target owned by the platform (the offscreen output of a headless context).
struct OwnedTarget {
  std::string name, format;
  int width = 0, height = 0;
  uint64_t bytes = 0;
};

// One interface over EGL-headless, a native GLFW window and the browser's canvas. Contexts
// override only what differs; the engine sees nothing else of the platform.
class Context {
 public:
  virtual ~Context() = default;
  const Capabilities& capabilities() const { return caps_; }

  virtual int width() const = 0;
  virtual int height() const = 0;
  // The framebuffer that receives the final image: 0 for a window, an FBO when headless.
  virtual unsigned outputFramebuffer() const = 0;
  // Processes window events. False once the user asked to close.
  virtual bool pollEvents() { return true; }
  virtual void present() {}
  // Headless contexts reallocate their output; windows follow the user instead.
  virtual bool resize(int width, int height, std::string& error) { return true; }
  virtual std::vector<OwnedTarget> ownedTargets() const { return {}; }
  // Reads the output as tightly packed RGBA8, top row first.
  bool readOutput(std::vector<uint8_t>& rgba) const;
  // Reads a float output as RGBA floats, top row first (false for 8-bit outputs).
  bool readOutputFloat(std::vector<float>& rgba) const;
  virtual bool hasFloatOutput() const { return false; }
  // The output's depth buffer: 24-bit for a window or a canvas (what their default framebuffers
  // hold), the offscreen output's own when headless (32-bit float).
  virtual TextureFormat outputDepthFormat() const { return TextureFormat::Depth24; }

  // Moves the input events gathered since the last call (by pollEvents, or between frames in a
  // browser) to the end of `out`. Headless contexts have none.
  virtual void drainInputEvents(std::vector<InputEvent>& out) {}
  // Asks to hide and capture the cursor (pointer lock in a browser) or to free it. The outcome
  // comes back as a CursorLockChanged event: a browser may refuse, or end the lock on Escape.
  virtual void setCursorLocked(bool locked) {}

 protected:
  Capabilities caps_;
};

// Creates the context `options` asks for and makes it current. Returns null and sets `error`
// (naming the API and the EGL/GLFW cause) when that is impossible.
std::unique_ptr<Context> createContext(const ContextOptions& options, std::string& error);

}  // namespace td::platform
