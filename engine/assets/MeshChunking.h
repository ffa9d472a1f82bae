#pragma once
#include <cstdint>

#include <glm/glm.hpp>

#include "core/LargeAllocator.h"

namespace td {

// Buffers for sortTrianglesSpatially, kept between calls so a loader sorting hundreds of
// shapes touches fresh memory once, not once per shape.
struct TriangleSortScratch {
  LargeVector<glm::vec3> centroids;  // the caller fills one per triangle
  LargeVector<uint64_t> keys, keysSwap;
  LargeVector<uint32_t> reordered;
};

// Reorders whole triangles of `indices` along a Morton (Z-order) curve of their centroids
// (`scratch.centroids`, one per triangle, filled by the caller), so any run of consecutive
// triangles is compact in space: cut into runs, they make chunks the renderer can cull. One
// O(n) radix sort, the way linear BVH builders order primitives.
void sortTrianglesSpatially(LargeVector<uint32_t>& indices, TriangleSortScratch& scratch);

}  // namespace td
