#include "FPSController.h"

#include <algorithm>
#include <cmath>

#include "GameObject.h"
#include "Input.h"
#include "Transform.h"

namespace td {

namespace {

// Below this speed (m/s) the motion is over: stops the exponential tail short of denormals.
constexpr double kRestSpeed = 1e-5;

// Pitch stays short of straight up or down, where yaw could not be read back from the view.
constexpr double kPitchLimit = 89.9;

}  // namespace

void FPSController::setup() { readOrientation(owner().transform()); }

void FPSController::handleCursorLock() {
  if (!input_->locked() && input_->pressed(MouseButton::Left)) input_->requestCursorLock(true);
  if (input_->locked() && input_->pressed(Key::Escape)) input_->requestCursorLock(false);
}

void FPSController::readOrientation(const Transform& t) {
  const glm::dvec3 f(t.forward());
  yaw_ = targetYaw_ = glm::degrees(std::atan2(-f.x, -f.z));
  const double limit = std::clamp(double(maxPitch), 0.0, kPitchLimit);
  pitch_ = targetPitch_ = std::clamp(glm::degrees(std::asin(std::clamp(f.y, -1.0, 1.0))), -limit,
                                     limit);
  written_ = t.rotation();
}

void FPSController::update() {
  handleCursorLock();
  double dt = deltaTime();
  if (!(dt > 0.0)) return;  // paused, a first frame, or a clock that went back: nothing moves
  if (maxFrameSeconds > 0.0f) dt = std::min(dt, double(maxFrameSeconds));
  Transform& t = owner().transform();
  if (t.rotation() != written_) readOrientation(t);
  look(dt, t);
  move(dt, t);
}

void FPSController::look(double dt, Transform& t) {
  const bool looking = input_->locked() || input_->down(MouseButton::Right);
  const glm::dvec2 d(input_->cursorDelta());
  if (looking && std::isfinite(d.x) && std::isfinite(d.y)) {
    targetYaw_ -= d.x * mouseSensitivity;  // cursor right turns right: negative about +Y
    targetPitch_ += (invertY ? d.y : -d.y) * mouseSensitivity;  // window y grows downwards
  }
  if (!std::isfinite(targetYaw_)) targetYaw_ = yaw_;
  if (!std::isfinite(targetPitch_)) targetPitch_ = pitch_;
  // The lag never exceeds half a turn: the same final view, and a runaway delta cannot make
  // the camera spin through thousands of turns while it catches up.
  targetYaw_ = yaw_ + std::remainder(targetYaw_ - yaw_, 360.0);
  const double limit = std::clamp(double(maxPitch), 0.0, kPitchLimit);
  targetPitch_ = std::clamp(targetPitch_, -limit, limit);

  const double follow = smoothingTime > 0.0f ? -std::expm1(-dt / smoothingTime) : 1.0;
  yaw_ += (targetYaw_ - yaw_) * follow;
  pitch_ += (targetPitch_ - pitch_) * follow;
  // Whole turns come off both together, so the remaining lag is kept exactly; the rotation is
  // rebuilt from the two angles each frame, so no quaternion error accumulates either.
  if (yaw_ > 180.0 || yaw_ < -180.0) {
    const double turns = 360.0 * std::round(yaw_ / 360.0);
    yaw_ -= turns;
    targetYaw_ -= turns;
  }
  const glm::quat yawQ = glm::angleAxis(float(glm::radians(yaw_)), glm::vec3(0, 1, 0));
  const glm::quat pitchQ = glm::angleAxis(float(glm::radians(pitch_)), glm::vec3(1, 0, 0));
  t.setRotation(yawQ * pitchQ);
  written_ = t.rotation();
}

void FPSController::move(double dt, Transform& t) {
  const Input& in = *input_;
  const glm::dvec3 forward(t.forward()), right(t.right()), up(0.0, 1.0, 0.0);
  glm::dvec3 wish(0.0);
  if (in.down(Key::W)) wish += forward;
  if (in.down(Key::S)) wish -= forward;
  if (in.down(Key::D)) wish += right;
  if (in.down(Key::A)) wish -= right;
  if (in.down(Key::Space) || in.down(Key::E)) wish += up;
  if (in.down(Key::C) || in.down(Key::Q)) wish -= up;

  const double walk = std::max(double(maxSpeed), 0.0);
  const double speed = walk * (in.shiftDown() ? std::max(double(boostFactor), 0.0) : 1.0);
  glm::dvec3 target(0.0);
  double rate = std::max(double(damping), 0.0);
  // Normalised: a diagonal is no faster than straight ahead.
  if (glm::length(wish) > 1e-6 && speed > 0.0) {
    target = glm::normalize(wish) * speed;
    rate = std::max(double(acceleration), 0.0) / walk;
  }
  // v(t) = target + (v0 - target) e^(-rate t), and its integral over the frame.
  const double decay = std::exp(-rate * dt);
  const double span = rate > 1e-9 ? -std::expm1(-rate * dt) / rate : dt;
  const glm::dvec3 offset = velocity_ - target;
  if (!positionKnown_ || t.position() != positionWritten_) position_ = glm::dvec3(t.position());
  position_ += target * dt + offset * span;
  positionWritten_ = glm::vec3(position_);
  positionKnown_ = true;
  t.setPosition(positionWritten_);
  velocity_ = target + offset * decay;
  if (glm::length(target) == 0.0 && glm::length(velocity_) < kRestSpeed)
    velocity_ = glm::dvec3(0.0);
}

}  // namespace td
