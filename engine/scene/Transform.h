#pragma once
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "Component.h"

namespace td {

// Position, rotation (unit quaternion) and scale of a GameObject, relative to its parent.
// World = parent's world x local. Angles are in degrees.
// Convention: the object looks down its local -Z, with local +Y up (OpenGL's camera frame).
// World matrices are cached: a change marks the transform and its descendants dirty, and
// worldMatrix() recomputes only the dirty part of the chain above it, root first, without
// recursion. Asking every object of a chain 100000 deep for its world matrix costs linear
// time (it recursed, at quadratic cost, and overflowed the stack).
class Transform final : public Component {
 public:
  using Component::Component;
  ~Transform() override;

  const glm::vec3& position() const { return position_; }
  const glm::quat& rotation() const { return rotation_; }
  const glm::vec3& scale() const { return scale_; }
  // A position or scale with a NaN or infinite component is refused: the transform keeps what
  // it had, and the first refusal logs a warning naming the object (a NaN would reach every
  // matrix below it and every pixel it covers). A scale of 0 is kept: its object draws flat
  // or not at all, never NaN.
  void setPosition(const glm::vec3& p);
  void setPosition(float x, float y, float z) { setPosition({x, y, z}); }
  void setRotation(const glm::quat& q);  // normalised; a zero or non-finite quaternion is ignored
  void setScale(const glm::vec3& s);
  void setScale(float uniform) { setScale(glm::vec3(uniform)); }

  // Moves by `delta` in the parent's space.
  void translate(const glm::vec3& delta) { setPosition(position_ + delta); }
  void translate(float x, float y, float z) { translate({x, y, z}); }
  // Moves by `delta` along the object's own axes (x right, y up, -z forward).
  void translateLocal(const glm::vec3& delta);

  // Rotates about the object's own axes by Euler angles in degrees (x, then y, then z).
  void rotate(float xDegrees, float yDegrees, float zDegrees);
  // Rotates by `degrees` about `axis` given in the object's own space.
  void rotateAround(const glm::vec3& axis, float degrees);
  // FPS-style: yaw about the parent's up (+Y), pitch about the object's right, roll about its
  // forward. Yaw in parent space keeps the horizon level however far one pitches.
  void yaw(float degrees);
  void pitch(float degrees);
  void roll(float degrees);

  // Turns so that -Z points at `target` (in parent space). Degenerate input keeps a valid
  // frame: up parallel to the view picks another up; eye == target keeps the current rotation.
  void lookAt(const glm::vec3& target, const glm::vec3& up = {0, 1, 0});

  glm::vec3 forward() const;  // -Z in parent space
  glm::vec3 right() const;    // +X
  glm::vec3 up() const;       // +Y

  glm::mat4 localMatrix() const;   // T * R * S
  glm::mat4 worldMatrix() const;   // parent's world * local (cached)
  glm::vec3 worldPosition() const;

  // Hierarchy. setParent keeps the local values (the object moves with its new parent);
  // setParent(nullptr) detaches. Cycles are refused (returns false).
  bool setParent(Transform* parent);
  Transform* parent() const { return parent_; }
  const std::vector<Transform*>& children() const { return children_; }

 private:
  glm::vec3 position_{0.0f};
  glm::quat rotation_{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 scale_{1.0f};
  bool warnedNonFinite_ = false;  // a refused value was logged once
  bool acceptFinite(const glm::vec3& v, const char* what);
  Transform* parent_ = nullptr;
  std::vector<Transform*> children_;
  // Invariant: a dirty transform's descendants are all dirty, so marking stops at one that is.
  void markDirty();
  mutable glm::mat4 world_{1.0f};
  mutable bool worldDirty_ = true;
};

}  // namespace td
