#pragma once
// Transforms the renderer's passes share: a box into world space, and the matrix a draw sends
// for a mesh's stored positions.
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "assets/PackedMesh.h"

namespace td {

// World-space bounds of a local box under `m` (the box of its eight transformed corners).
inline Bounds transformBounds(const Bounds& b, const glm::mat4& m) {
  Bounds out;
  if (b.empty()) return out;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner{i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y,
                           i & 4 ? b.max.z : b.min.z};
    out.expand(glm::vec3(m * glm::vec4(corner, 1.0f)));
  }
  return out;
}

// Compact positions are grid steps: the grid's offset and (uniform, power-of-two) step join
// the model matrix, so shaders read them as ordinary positions.
inline glm::mat4 drawModelMatrix(const glm::mat4& model, const PackedMesh& packed) {
  if (packed.encoding != VertexEncoding::Compact) return model;
  return model * glm::translate(glm::mat4(1.0f), packed.grid.offset) *
         glm::scale(glm::mat4(1.0f), glm::vec3(packed.grid.step));
}

}  // namespace td
