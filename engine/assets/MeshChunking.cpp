#include "MeshChunking.h"

#include <algorithm>
#include <vector>

#include "MeshData.h"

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
void radixSortByKey(LargeVector<uint64_t>& values, LargeVector<uint64_t>& scratch) {
  // Each pass clears and sums 65537 counters (512 KiB), which costs more than sorting a few
  // thousand values outright (small shapes, and every fuzz input). The order is the same: the
  // values start in triangle order, so the stable passes leave ties by triangle, as the
  // whole-value comparison does.
  if (values.size() < 4096) {
    std::sort(values.begin(), values.end());
    return;
  }
  scratch.resize(values.size());
  std::vector<size_t> count(65537);
  for (int shift = 32; shift < 64; shift += 16) {
    std::fill(count.begin(), count.end(), 0);
    for (uint64_t v : values) ++count[((v >> shift) & 0xFFFF) + 1];
    for (size_t i = 1; i < count.size(); ++i) count[i] += count[i - 1];
    for (uint64_t v : values) scratch[count[(v >> shift) & 0xFFFF]++] = v;
    values.swap(scratch);
  }
}

}  // namespace

void sortTrianglesSpatially(LargeVector<uint32_t>& indices, TriangleSortScratch& scratch) {
  const size_t triangles = indices.size() / 3;
  if (triangles < 2 || scratch.centroids.size() < triangles) return;
  Bounds cb;
  for (size_t t = 0; t < triangles; ++t) cb.expand(scratch.centroids[t]);
  const glm::vec3 extent = glm::max(cb.max - cb.min, glm::vec3(1e-30f));
  // One scale for all axes keeps cells cubic, so flat models still split along their length.
  const float scale = 1023.0f / std::max({extent.x, extent.y, extent.z});
  scratch.keys.resize(triangles);
  for (size_t t = 0; t < triangles; ++t) {
    const glm::vec3 q =
        glm::clamp((scratch.centroids[t] - cb.min) * scale, glm::vec3(0.0f), glm::vec3(1023.0f));
    const uint32_t key = spreadBits(uint32_t(q.x)) | (spreadBits(uint32_t(q.y)) << 1) |
                         (spreadBits(uint32_t(q.z)) << 2);
    scratch.keys[t] = (uint64_t(key) << 32) | uint64_t(t);
  }
  radixSortByKey(scratch.keys, scratch.keysSwap);
  scratch.reordered.resize(indices.size());
  for (size_t i = 0; i < triangles; ++i) {
    const size_t t = size_t(scratch.keys[i] & 0xFFFFFFFFu);
    scratch.reordered[3 * i] = indices[3 * t];
    scratch.reordered[3 * i + 1] = indices[3 * t + 1];
    scratch.reordered[3 * i + 2] = indices[3 * t + 2];
  }
  std::copy(scratch.reordered.begin(), scratch.reordered.end(), indices.begin());
}

}  // namespace td
