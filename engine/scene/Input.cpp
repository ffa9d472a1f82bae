#include "Input.h"

#include <cmath>

namespace td {

void Input::beginFrame() {
  for (uint8_t& f : keys_) f &= kDown;
  for (uint8_t& f : buttons_) f &= kDown;
  delta_ = glm::dvec2(0.0);
  scroll_ = glm::vec2(0.0f);
}

// A second "down" while held (a key repeat, a duplicate from the platform) is not a new press.
void Input::press(uint8_t& flags) {
  if (!(flags & kDown)) flags |= kDown | kPressed;
}

void Input::release(uint8_t& flags) {
  if (flags & kDown) flags = uint8_t((flags & ~kDown) | kReleased);
}

uint8_t Input::keyFlags(Key k) const {
  return size_t(k) < keys_.size() ? keys_[size_t(k)] : 0;
}

uint8_t Input::buttonFlags(MouseButton b) const {
  return size_t(b) < buttons_.size() ? buttons_[size_t(b)] : 0;
}

void Input::releaseAll() {
  for (uint8_t& f : keys_) release(f);
  for (uint8_t& f : buttons_) release(f);
}

void Input::setEnabled(bool on) {
  if (!on && enabled_) releaseAll();
  enabled_ = on;
}

void Input::apply(const InputEvent& e) {
  using Type = InputEvent::Type;
  if (!enabled_ && (e.type == Type::KeyDown || e.type == Type::KeyUp ||
                    e.type == Type::ButtonDown || e.type == Type::ButtonUp))
    return;
  switch (e.type) {
    case Type::KeyDown:
    case Type::KeyUp:
      // Unknown and out-of-range keys are dropped: a platform may know keys the engine does not.
      if (e.key == Key::Unknown || size_t(e.key) >= keys_.size()) return;
      e.type == Type::KeyDown ? press(keys_[size_t(e.key)]) : release(keys_[size_t(e.key)]);
      return;
    case Type::ButtonDown:
    case Type::ButtonUp:
      if (size_t(e.button) >= buttons_.size()) return;
      e.type == Type::ButtonDown ? press(buttons_[size_t(e.button)])
                                 : release(buttons_[size_t(e.button)]);
      return;
    case Type::CursorMoved: {
      // A NaN or infinite position would poison every delta after it.
      if (!std::isfinite(e.x) || !std::isfinite(e.y)) return;
      const glm::dvec2 p(e.x, e.y);
      if (haveCursor_) delta_ += p - cursor_;
      cursor_ = p;
      haveCursor_ = true;
      return;
    }
    case Type::Scrolled:
      if (std::isfinite(e.x) && std::isfinite(e.y)) scroll_ += glm::vec2(float(e.x), float(e.y));
      return;
    case Type::CursorLockChanged:
      // Locking may warp the cursor (GLFW centres it; a browser's virtual position starts
      // anywhere): the next position starts a new path instead of counting as a look.
      if (e.locked != locked_) haveCursor_ = false;
      locked_ = e.locked;
      return;
    case Type::FocusLost:
      releaseAll();
      return;
  }
}

std::optional<bool> Input::takeCursorLockRequest() {
  std::optional<bool> r = lockRequest_;
  lockRequest_.reset();
  return r;
}

}  // namespace td
