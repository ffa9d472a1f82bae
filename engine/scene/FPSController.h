#pragma once
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "Script.h"

namespace td {

class Input;
class Transform;

// Fly-through camera control as a Script on the camera's object:
//   W/S along the view, A/D sideways, Space or E up, C or Q down (world up), Shift runs;
//   a left click locks the cursor, Escape frees it; the mouse looks while the cursor is locked,
//   or while the right button is held (for hosts without pointer lock).
//
// It reads the Input it is given: camera.addComponent<FPSController>(engine.input()). Passing it
// keeps Script free of any route to the engine, and lets a test drive one with its own Input.
// The Input must outlive the controller (the engine's does: it outlives the scene).
//
// The original controller's feel (docs/history.md: acceleration, top speed, velocity damping,
// rotational damping) in terms of elapsed time, so the path is the same at 30, 60, 144 or
// 240 fps. Each frame is integrated exactly (the keys are constant within a frame, so the solution is closed-form):
//   keys held:    dv/dt = (target - v) * acceleration / maxSpeed, target = maxSpeed along keys
//   none held:    dv/dt = -damping * v            (v *= exp(-damping * dt))
// The mouse moves a target yaw/pitch; the view follows it by 1 - exp(-dt / smoothingTime).
// Frames longer than maxFrameSeconds (a tab switch, a breakpoint) count as that long.
class FPSController final : public Script {
 public:
  FPSController(GameObject& owner, Input& input) : Script(owner), input_(&input) {}

  // Defaults translate the original per-frame constants at its 60 Hz into rates where it gives
  // them: damping 0.85 a frame = 9.75/s; rotational damping 0.6 a frame = a 33 ms time constant.
  float maxSpeed = 5.0f;          // m/s, the walking speed held keys approach
  float acceleration = 20.0f;     // m/s², from rest (times boostFactor while running)
  float boostFactor = 3.0f;       // speed multiplier while Shift is held
  float damping = 10.0f;          // 1/s, how fast the motion dies once the keys are released
  float mouseSensitivity = 0.1f;  // degrees per pixel of cursor motion
  float smoothingTime = 0.033f;   // s, time constant of the look's lag; 0 = none
  float maxPitch = 89.0f;         // degrees above and below the horizon (at most 89.9)
  float maxFrameSeconds = 0.1f;   // s, the longest frame integrated as it was
  bool invertY = false;           // true: moving the mouse up looks down

  void setup() override;
  void update() override;

  // Degrees: yaw about the parent's +Y (0 looks down -Z, positive turns left), wrapped to
  // [-180, 180]; pitch above the horizon. The view as shown, smoothing included.
  double yaw() const { return yaw_; }
  double pitch() const { return pitch_; }
  glm::vec3 velocity() const { return glm::vec3(velocity_); }  // m/s, parent space

 private:
  void handleCursorLock();
  void readOrientation(const Transform& t);  // adopts a rotation set by someone else
  void look(double dt, Transform& t);
  void move(double dt, Transform& t);

  Input* input_;
  double yaw_ = 0.0, pitch_ = 0.0;              // shown
  double targetYaw_ = 0.0, targetPitch_ = 0.0;  // where the mouse has put them
  glm::dvec3 velocity_{0.0};
  glm::quat written_{1.0f, 0.0f, 0.0f, 0.0f};   // the rotation this controller last set
  // The position integrated in double precision, and the float it last wrote. A float
  // position gains a frame's step only to its own rounding: at 10^5 units a 0.02-unit step
  // rounds to a multiple of 1/128, so a long walk in float fell 3.5% short (the ten-million
  // frame test). A position set by someone else (a teleport) is adopted.
  glm::dvec3 position_{0.0};
  glm::vec3 positionWritten_{0.0f};
  bool positionKnown_ = false;
};

}  // namespace td
