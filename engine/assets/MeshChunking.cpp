#include "MeshChunking.h"

#include <algorithm>

namespace td {

std::vector<MeshChunk> splitIntoChunks(
    std::vector<uint32_t>& indices, const std::function<const glm::vec3&(uint32_t)>& positionOf,
    uint32_t maxTriangles) {
  const size_t triangles = indices.size() / 3;
  std::vector<MeshChunk> chunks;
  auto boundsOf = [&](const uint32_t* tri, size_t count) {
    Bounds b;
    for (size_t i = 0; i < count * 3; ++i) b.expand(positionOf(tri[i]));
    return b;
  };
  if (triangles <= std::max<uint32_t>(maxTriangles, 1)) {
    chunks.push_back({0, uint32_t(indices.size()), boundsOf(indices.data(), triangles)});
    return chunks;
  }
  std::vector<glm::vec3> centroid(triangles);
  for (size_t t = 0; t < triangles; ++t)
    centroid[t] = (positionOf(indices[3 * t]) + positionOf(indices[3 * t + 1]) +
                   positionOf(indices[3 * t + 2])) / 3.0f;
  std::vector<uint32_t> order(triangles);
  for (size_t t = 0; t < triangles; ++t) order[t] = uint32_t(t);

  // Ranges of `order` still too big; leaves come out in left-to-right order.
  struct Range {
    size_t begin, end;
  };
  std::vector<Range> stack{{0, triangles}}, leaves;
  while (!stack.empty()) {
    const Range r = stack.back();
    stack.pop_back();
    if (r.end - r.begin <= maxTriangles) {
      leaves.push_back(r);
      continue;
    }
    Bounds cb;
    for (size_t i = r.begin; i < r.end; ++i) cb.expand(centroid[order[i]]);
    const glm::vec3 e = cb.max - cb.min;
    const int axis = e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
    const size_t mid = r.begin + (r.end - r.begin) / 2;
    std::nth_element(order.begin() + long(r.begin), order.begin() + long(mid),
                     order.begin() + long(r.end), [&](uint32_t a, uint32_t b) {
                       return centroid[a][axis] < centroid[b][axis];
                     });
    stack.push_back({mid, r.end});  // popped second: the left half comes out first
    stack.push_back({r.begin, mid});
  }
  std::vector<uint32_t> reordered(indices.size());
  size_t at = 0;
  for (const Range& r : leaves) {
    MeshChunk c;
    c.firstIndex = uint32_t(at);
    for (size_t i = r.begin; i < r.end; ++i) {
      const uint32_t t = order[i];
      for (int k = 0; k < 3; ++k) reordered[at++] = indices[3 * size_t(t) + size_t(k)];
    }
    c.indexCount = uint32_t(at) - c.firstIndex;
    c.bounds = boundsOf(reordered.data() + c.firstIndex, c.indexCount / 3);
    chunks.push_back(c);
  }
  indices.swap(reordered);
  return chunks;
}

}  // namespace td
