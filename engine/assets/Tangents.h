#pragma once
#include "MeshData.h"

namespace td {

struct TangentReport {
  size_t degenerateTriangles = 0;  // zero-area in UV space: contribute nothing
  size_t fallbackVertices = 0;     // no usable UV gradient at all: any perpendicular is used
};

// Generates per-vertex tangents for normal mapping (Lengyel's method, the common core of
// MikkTSpace): each triangle's UV gradient gives a tangent and bitangent, accumulated per
// vertex weighted by the triangle's area, then made orthogonal to the vertex normal
// (Gram-Schmidt); the handedness goes in w. Unlike full MikkTSpace it does not split vertices
// whose triangles disagree on handedness (mirrored UV seams keep the majority's sign), so
// baking tools that assume MikkTSpace may show faint seams there.
TangentReport generateTangents(MeshShape& shape);

}  // namespace td
