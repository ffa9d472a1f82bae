#include "Tangents.h"

#include <cmath>

namespace td {

namespace {
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Any unit vector perpendicular to n (n is unit length).
glm::vec3 perpendicular(const glm::vec3& n) {
  const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(axis, n));
}
}  // namespace

TangentReport generateTangents(MeshShape& shape) {
  TangentReport report;
  std::vector<glm::vec3> tan(shape.vertices.size(), glm::vec3(0.0f));
  std::vector<glm::vec3> bit(shape.vertices.size(), glm::vec3(0.0f));
  for (size_t i = 0; i + 2 < shape.indices.size(); i += 3) {
    const uint32_t ia = shape.indices[i], ib = shape.indices[i + 1], ic = shape.indices[i + 2];
    const Vertex &a = shape.vertices[ia], &b = shape.vertices[ib], &c = shape.vertices[ic];
    const glm::vec3 e1 = b.position - a.position, e2 = c.position - a.position;
    const glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
    const float det = d1.x * d2.y - d2.x * d1.y;
    if (!(std::abs(det) > 1e-20f) || !std::isfinite(det)) {
      ++report.degenerateTriangles;
      continue;
    }
    // Solving [e1 e2] = [T B] [d1 d2] gives T and B scaled by 1/det; multiplying by the
    // triangle's doubled area |e1 x e2| weights larger triangles more.
    const float area2 = glm::length(glm::cross(e1, e2));
    const float r = area2 / det;
    const glm::vec3 t = (e1 * d2.y - e2 * d1.y) * r, bt = (e2 * d1.x - e1 * d2.x) * r;
    if (!finite(t) || !finite(bt)) {
      ++report.degenerateTriangles;
      continue;
    }
    for (uint32_t v : {ia, ib, ic}) {
      tan[v] += t;
      bit[v] += bt;
    }
  }
  for (size_t v = 0; v < shape.vertices.size(); ++v) {
    Vertex& vx = shape.vertices[v];
    const glm::vec3 n = vx.normal;
    glm::vec3 t = tan[v] - n * glm::dot(n, tan[v]);
    const float len = glm::length(t);
    if (!(len > 1e-12f) || !std::isfinite(len)) {
      ++report.fallbackVertices;
      vx.tangent = glm::vec4(perpendicular(n), 1.0f);
      continue;
    }
    t /= len;
    const float w = glm::dot(glm::cross(n, t), bit[v]) < 0.0f ? -1.0f : 1.0f;
    vx.tangent = glm::vec4(t, w);
  }
  return report;
}

}  // namespace td
