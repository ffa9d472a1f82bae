#pragma once
#include <glm/glm.hpp>

#include "assets/MeshData.h"

namespace td {

// The six planes of a view-projection's clip volume (Gribb & Hartmann: rows of the matrix
// added and subtracted), each as (normal, d) with inside = dot(n, p) + d >= 0. Clip depth is
// GL's -w <= z <= w, or 0 <= z <= w with `zeroToOneDepth` (clip control: reversed depth,
// DepthMode), whose far plane z >= 0 the standard rows would miss.
struct Frustum {
  glm::vec4 planes[6];
  explicit Frustum(const glm::mat4& viewProjection, bool zeroToOneDepth = false) {
    const glm::mat4 m = glm::transpose(viewProjection);  // rows of viewProjection
    planes[0] = m[3] + m[0];
    planes[1] = m[3] - m[0];
    planes[2] = m[3] + m[1];
    planes[3] = m[3] - m[1];
    planes[4] = zeroToOneDepth ? m[2] : m[3] + m[2];
    planes[5] = m[3] - m[2];
  }
  // Conservative: false only when the box is wholly outside one plane. Empty or non-finite
  // boxes count as visible (never hide geometry because of bad bounds).
  bool mayContain(const Bounds& b) const {
    if (b.empty()) return true;
    for (const glm::vec4& p : planes) {
      // The box corner farthest along the plane's normal.
      const glm::vec3 far(p.x >= 0 ? b.max.x : b.min.x, p.y >= 0 ? b.max.y : b.min.y,
                          p.z >= 0 ? b.max.z : b.min.z);
      if (p.x * far.x + p.y * far.y + p.z * far.z + p.w < 0.0f) return false;
    }
    return true;
  }
};

}  // namespace td
