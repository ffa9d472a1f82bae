#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "PackedMesh.h"

namespace td {

// Splits a triangle list into spatial chunks of at most `maxTriangles` triangles: recursive
// median splits of the triangle centroids along the longest axis (a bounding-volume
// hierarchy's leaves), so each chunk is compact in space and the renderer can cull it.
// Reorders `indices` in place so each chunk is one contiguous range; returns the chunks with
// their bounds (from their triangles' corners), in index order. One chunk when small.
std::vector<MeshChunk> splitIntoChunks(
    std::vector<uint32_t>& indices, const std::function<const glm::vec3&(uint32_t)>& positionOf,
    uint32_t maxTriangles);

}  // namespace td
