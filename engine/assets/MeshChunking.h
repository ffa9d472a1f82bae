#pragma once
#include <cstdint>
#include <vector>

#include "PackedMesh.h"
#include "core/LargeAllocator.h"

namespace td {

// Splits a triangle list into spatial chunks of at most `maxTriangles` triangles: the
// triangles sorted along a Morton curve of their centroids and cut into equal runs, so each
// chunk is compact in space and the renderer can cull it. Reorders `indices` in place so each
// chunk is one contiguous range; returns the chunks with their bounds (from their triangles'
// corners), in index order. One chunk when small.
// Reorders whole triangles of `indices` along a Morton (Z-order) curve of their centroids,
// so any run of consecutive triangles is compact in space. `vertexPositions[v]` is vertex
// v's position.
void sortTrianglesSpatially(LargeVector<uint32_t>& indices,
                            const LargeVector<glm::vec3>& vertexPositions);

// `vertexPositions[v]` is vertex v's position.
std::vector<MeshChunk> splitIntoChunks(LargeVector<uint32_t>& indices,
                                       const LargeVector<glm::vec3>& vertexPositions,
                                       uint32_t maxTriangles);

}  // namespace td
