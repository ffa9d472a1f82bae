#include "MeshChunking.h"

#include <algorithm>

namespace td {

namespace {

// Spreads the low 10 bits of v so two zero bits follow each (for 3-D Morton codes).
uint32_t spreadBits(uint32_t v) {
  v &= 0x3FF;
  v = (v | (v << 16)) & 0x030000FF;
  v = (v | (v << 8)) & 0x0300F00F;
  v = (v | (v << 4)) & 0x030C30C3;
  v = (v | (v << 2)) & 0x09249249;
  return v;
}

// Sorts (key << 32 | triangle) values by key: two 16-bit LSD radix passes over the key.
void radixSortByKey(LargeVector<uint64_t>& values) {
  LargeVector<uint64_t> scratch(values.size());
  for (int shift = 32; shift < 64; shift += 16) {
    std::vector<size_t> count(65537, 0);
    for (uint64_t v : values) ++count[((v >> shift) & 0xFFFF) + 1];
    for (size_t i = 1; i < count.size(); ++i) count[i] += count[i - 1];
    for (uint64_t v : values) scratch[count[(v >> shift) & 0xFFFF]++] = v;
    values.swap(scratch);
  }
}

}  // namespace

void sortTrianglesSpatially(LargeVector<uint32_t>& indices,
                            const LargeVector<glm::vec3>& vertexPositions) {
  const size_t triangles = indices.size() / 3;
  if (triangles < 2) return;
  const glm::vec3* pos = vertexPositions.data();
  // Triangles in Morton (Z-curve) order of their centroids, then cut into runs: a run of the
  // curve is a union of few octree cells, so each chunk is compact in space. One O(n) sort,
  // the way linear BVH builders order primitives.
  LargeVector<glm::vec3> centroid(triangles);
  Bounds cb;
  for (size_t t = 0; t < triangles; ++t) {
    centroid[t] = (pos[indices[3 * t]] + pos[indices[3 * t + 1]] + pos[indices[3 * t + 2]]) / 3.0f;
    cb.expand(centroid[t]);
  }
  const glm::vec3 extent = glm::max(cb.max - cb.min, glm::vec3(1e-30f));
  // One scale for all axes keeps cells cubic, so flat models still split along their length.
  const float scale = 1023.0f / std::max({extent.x, extent.y, extent.z});
  LargeVector<uint64_t> keyed(triangles);
  for (size_t t = 0; t < triangles; ++t) {
    const glm::vec3 q = glm::clamp((centroid[t] - cb.min) * scale, glm::vec3(0.0f), glm::vec3(1023.0f));
    const uint32_t key = spreadBits(uint32_t(q.x)) | (spreadBits(uint32_t(q.y)) << 1) |
                         (spreadBits(uint32_t(q.z)) << 2);
    keyed[t] = (uint64_t(key) << 32) | uint64_t(t);
  }
  releaseMemory(centroid);
  radixSortByKey(keyed);
  LargeVector<uint32_t> reordered(indices.size());
  for (size_t i = 0; i < triangles; ++i) {
    const size_t t = size_t(keyed[i] & 0xFFFFFFFFu);
    reordered[3 * i] = indices[3 * t];
    reordered[3 * i + 1] = indices[3 * t + 1];
    reordered[3 * i + 2] = indices[3 * t + 2];
  }
  indices.swap(reordered);
}

std::vector<MeshChunk> splitIntoChunks(LargeVector<uint32_t>& indices,
                                       const LargeVector<glm::vec3>& vertexPositions,
                                       uint32_t maxTriangles) {
  const size_t triangles = indices.size() / 3;
  std::vector<MeshChunk> chunks;
  const glm::vec3* pos = vertexPositions.data();
  auto boundsOf = [&](const uint32_t* tri, size_t count) {
    Bounds b;
    for (size_t i = 0; i < count * 3; ++i) b.expand(pos[tri[i]]);
    return b;
  };
  maxTriangles = std::max<uint32_t>(maxTriangles, 1);
  if (triangles <= maxTriangles) {
    chunks.push_back({0, uint32_t(indices.size()), boundsOf(indices.data(), triangles)});
    return chunks;
  }
  sortTrianglesSpatially(indices, vertexPositions);
  const size_t count = (triangles + maxTriangles - 1) / maxTriangles;
  for (size_t c = 0; c < count; ++c) {
    // Equal runs (within one triangle) rather than full ones and a remainder.
    const size_t begin = triangles * c / count, end = triangles * (c + 1) / count;
    chunks.push_back({uint32_t(3 * begin), uint32_t(3 * (end - begin)),
                      boundsOf(indices.data() + 3 * begin, end - begin)});
  }
  return chunks;
}

}  // namespace td
