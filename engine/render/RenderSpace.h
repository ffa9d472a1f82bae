#pragma once
// Camera-relative rendering: the space every position a shader sees is given in. World
// positions never reach the GPU in absolute float32 (at 10^6 units a float steps in 1/16ths,
// so vertices jitter and cracks open); each frame's space has its origin at the eye, and a
// model matrix's translation is moved into it in double precision on the CPU.
// `offset` (EngineOptions::worldOffset, --offset) places the whole scene, camera included,
// that far from the world's origin: a test that huge coordinates change nothing.
#include <glm/glm.hpp>

namespace td {

struct RenderSpace {
  glm::dvec3 offset{0.0};  // the scene's place in the world
  glm::dvec3 origin{0.0};  // this frame's origin, in the world: the eye (offset included)

  // The world point `p` of the scene (before the offset) in this space.
  glm::vec3 point(const glm::vec3& p) const { return glm::vec3(glm::dvec3(p) + offset - origin); }
  // A world matrix of the scene (affine) as a matrix into this space.
  glm::mat4 matrix(const glm::mat4& world) const {
    glm::dmat4 m(world);
    m[3] += glm::dvec4(offset - origin, 0.0);
    return glm::mat4(m);
  }
};

}  // namespace td
