#include "Camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "GameObject.h"

namespace td {

void Camera::setClipPlanes(float n, float f) {
  if (!std::isfinite(n) || !std::isfinite(f)) return;
  // Keep 0 < near < far, else depth is inverted or divides by zero.
  near_ = std::max(n, 1e-6f);
  far_ = std::max(f, near_ * 1.0001f);
}

void Camera::fitClipPlanes(const Bounds& bounds) {
  if (bounds.empty()) return;
  const glm::vec3 eye = owner().transform().worldPosition();
  float farthest = 0.0f;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner(i & 1 ? bounds.max.x : bounds.min.x, i & 2 ? bounds.max.y : bounds.min.y,
                           i & 4 ? bounds.max.z : bounds.min.z);
    farthest = std::max(farthest, glm::length(corner - eye));
  }
  const float far = std::max(farthest * 1.01f, 1e-3f);
  setClipPlanes(far * kFitNearRatio, far);
}

void Camera::setAspectFromSize(int width, int height) {
  if (width > 0 && height > 0) aspect_ = float(width) / float(height);
}

glm::mat4 Camera::projectionMatrix() const { return projectionMatrix(false); }

glm::mat4 Camera::projectionMatrix(bool reversedDepth) const { return projectionMatrix(reversedDepth, false); }

glm::mat4 Camera::projectionMatrix(bool reversedDepth, bool infiniteFar) const {
  const float fov = std::clamp(fovDegrees_, 1e-3f, 179.0f);
  if (infiniteFar && reversedDepth) {
    // The limit of the reversed projection below as far goes to infinity: clip z = near,
    // w = distance, so depth = near / distance.
    glm::mat4 m = glm::perspectiveRH_ZO(glm::radians(fov), aspect_, 1.0f, 2.0f);
    m[2][2] = 0.0f;
    m[2][3] = -1.0f;
    m[3][2] = near_;
    return m;
  }
  if (infiniteFar) return glm::tweakedInfinitePerspective(glm::radians(fov), aspect_, near_, kInfiniteFarEpsilon);
  // Reversed: the [0, 1] projection with near and far swapped, so depth = near / distance
  // scaled to reach 0 at the far plane.
  if (reversedDepth) return glm::perspectiveRH_ZO(glm::radians(fov), aspect_, far_, near_);
  return glm::perspective(glm::radians(fov), aspect_, near_, far_);
}

glm::mat4 Camera::viewMatrix() const {
  // Rigid part of the world transform only: a scaled camera must not scale the world.
  const Transform& t = owner().transform();
  glm::mat4 world = t.parent() ? t.parent()->worldMatrix() : glm::mat4(1.0f);
  glm::mat4 local = glm::mat4_cast(t.rotation());
  local[3] = glm::vec4(t.position(), 1.0f);
  world = world * local;
  for (int i = 0; i < 3; ++i) {
    const float len = glm::length(glm::vec3(world[i]));
    if (len > 0.0f) world[i] /= len;
  }
  return glm::inverse(world);
}

}  // namespace td
