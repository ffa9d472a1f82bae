#include "Transform.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "GameObject.h"
#include "core/Log.h"

namespace td {

namespace {
bool finite(const glm::quat& q) {
  return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}
// Renormalising after every change keeps |q| = 1 to float precision however many incremental
// rotations accumulate (drift would otherwise scale the model matrix).
glm::quat normalised(const glm::quat& q, const glm::quat& fallback) {
  const float len = glm::length(q);
  if (!(len > 1e-20f) || !finite(q)) return fallback;
  return q / len;
}
}  // namespace

bool Transform::acceptFinite(const glm::vec3& v, const char* what) {
  if (std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)) return true;
  if (!warnedNonFinite_) {
    warnedNonFinite_ = true;
    log::warning() << "object '" << owner().name() << "': a " << what << " of (" << v.x << ", " << v.y << ", "
                   << v.z << ") is not finite; kept the previous one (this warning is not repeated)";
  }
  return false;
}

void Transform::setPosition(const glm::vec3& p) {
  if (!acceptFinite(p, "position")) return;
  position_ = p;
  markDirty();
}

void Transform::setScale(const glm::vec3& s) {
  if (!acceptFinite(s, "scale")) return;
  scale_ = s;
  markDirty();
}

Transform::~Transform() {
  setParent(nullptr);
  for (Transform* c : children_) {
    c->parent_ = nullptr;
    c->markDirty();
  }
}

void Transform::markDirty() {
  if (worldDirty_) return;
  worldDirty_ = true;
  if (children_.empty()) return;  // the common case, a leaf moving every frame: no allocation
  std::vector<Transform*> pending(children_.begin(), children_.end());
  while (!pending.empty()) {
    Transform* t = pending.back();
    pending.pop_back();
    if (t->worldDirty_) continue;
    t->worldDirty_ = true;
    pending.insert(pending.end(), t->children_.begin(), t->children_.end());
  }
}

void Transform::setRotation(const glm::quat& q) {
  rotation_ = normalised(q, rotation_);
  markDirty();
}

void Transform::translateLocal(const glm::vec3& delta) { setPosition(position_ + rotation_ * delta); }

void Transform::rotate(float x, float y, float z) {
  const glm::quat q = glm::angleAxis(glm::radians(x), glm::vec3(1, 0, 0)) *
                      glm::angleAxis(glm::radians(y), glm::vec3(0, 1, 0)) *
                      glm::angleAxis(glm::radians(z), glm::vec3(0, 0, 1));
  rotation_ = normalised(rotation_ * q, rotation_);
  markDirty();
}

void Transform::rotateAround(const glm::vec3& axis, float degrees) {
  const float len = glm::length(axis);
  if (!(len > 1e-20f) || !std::isfinite(degrees)) return;
  rotation_ = normalised(rotation_ * glm::angleAxis(glm::radians(degrees), axis / len), rotation_);
  markDirty();
}

void Transform::yaw(float degrees) {
  if (!std::isfinite(degrees)) return;
  rotation_ = normalised(glm::angleAxis(glm::radians(degrees), glm::vec3(0, 1, 0)) * rotation_,
                         rotation_);
  markDirty();
}

void Transform::pitch(float degrees) { rotateAround({1, 0, 0}, degrees); }
void Transform::roll(float degrees) { rotateAround({0, 0, 1}, degrees); }

void Transform::lookAt(const glm::vec3& target, const glm::vec3& upHint) {
  const glm::vec3 toTarget = target - position_;
  const float distance = glm::length(toTarget);
  if (!(distance > 1e-12f) || !std::isfinite(distance)) return;  // eye == target: keep rotation
  const glm::vec3 f = toTarget / distance;
  glm::vec3 up = upHint;
  glm::vec3 r = glm::cross(f, up);
  if (!(glm::length(r) > 1e-6f)) {
    // Up (anti)parallel to the view direction: any perpendicular up gives a valid frame; take
    // the world axis least aligned with the view, so the choice is stable for nearby inputs.
    const glm::vec3 a = glm::abs(f);
    up = (a.x <= a.y && a.x <= a.z) ? glm::vec3(1, 0, 0)
         : (a.y <= a.z)             ? glm::vec3(0, 1, 0)
                                    : glm::vec3(0, 0, 1);
    r = glm::cross(f, up);
  }
  r = glm::normalize(r);
  const glm::vec3 u = glm::cross(r, f);
  glm::mat3 basis(r, u, -f);  // columns: local x, y, z in parent space
  rotation_ = normalised(glm::quat_cast(basis), rotation_);
  markDirty();
}

glm::vec3 Transform::forward() const { return rotation_ * glm::vec3(0, 0, -1); }
glm::vec3 Transform::right() const { return rotation_ * glm::vec3(1, 0, 0); }
glm::vec3 Transform::up() const { return rotation_ * glm::vec3(0, 1, 0); }

glm::mat4 Transform::localMatrix() const {
  glm::mat4 m = glm::mat4_cast(rotation_);
  m[0] *= scale_.x;
  m[1] *= scale_.y;
  m[2] *= scale_.z;
  m[3] = glm::vec4(position_, 1.0f);
  return m;
}

glm::mat4 Transform::worldMatrix() const {
  if (!worldDirty_) return world_;
  // The dirty part of the chain, up to the first clean ancestor (whose ancestors are clean by
  // the invariant), then computed from the top down: each matrix once, no recursion.
  thread_local std::vector<const Transform*> chain;
  chain.clear();
  for (const Transform* t = this; t && t->worldDirty_; t = t->parent_) chain.push_back(t);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const Transform* t = *it;
    t->world_ = t->parent_ ? t->parent_->world_ * t->localMatrix() : t->localMatrix();
    t->worldDirty_ = false;
  }
  return world_;
}

glm::vec3 Transform::worldPosition() const { return glm::vec3(worldMatrix()[3]); }

bool Transform::setParent(Transform* parent) {
  // Only a transform with children can be an ancestor of `parent`: a leaf (every object while
  // a chain is built top down) skips the walk, which made building a long chain quadratic.
  if (parent == this) return false;
  if (!children_.empty())
    for (Transform* p = parent; p; p = p->parent_)
      if (p == this) return false;
  if (parent_) {
    auto& siblings = parent_->children_;
    siblings.erase(std::remove(siblings.begin(), siblings.end(), this), siblings.end());
  }
  parent_ = parent;
  if (parent_) parent_->children_.push_back(this);
  markDirty();
  return true;
}

}  // namespace td
