#include "Primitives.h"

#include <cmath>

#include "Tangents.h"

namespace td::primitives {

namespace {
constexpr float kPi = 3.14159265358979323846f;

void finish(MeshShape& s, const char* name) {
  s.name = name;
  for (const auto& v : s.vertices) s.bounds.expand(v.position);
  generateTangents(s);
}

// Appends a (rows+1) x (cols+1) vertex grid and its two triangles per cell, wound so that the
// surface point(u, v) faces the side of cross(dP/du, dP/dv).
template <typename Fn>
void grid(MeshShape& s, int cols, int rows, Fn point) {
  const auto base = static_cast<uint32_t>(s.vertices.size());
  for (int r = 0; r <= rows; ++r)
    for (int c = 0; c <= cols; ++c) s.vertices.push_back(point(float(c) / cols, float(r) / rows));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const uint32_t i0 = base + r * (cols + 1) + c, i1 = i0 + 1;
      const uint32_t i2 = i0 + (cols + 1), i3 = i2 + 1;
      s.indices.insert(s.indices.end(), {i0, i1, i3, i0, i3, i2});
    }
}
}  // namespace

MeshShape cube(float size) {
  MeshShape s;
  const float h = size * 0.5f;
  // Per face: normal, and the two in-plane axes u, v with cross(u, v) == normal.
  const glm::vec3 faces[6][3] = {
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
  for (const auto& f : faces) {
    const glm::vec3 n = f[0], u = f[1], v = f[2];
    grid(s, 1, 1, [&](float a, float b) {
      return Vertex{(n + u * (2 * a - 1) + v * (2 * b - 1)) * h, n, {a, b}};
    });
  }
  finish(s, "cube");
  return s;
}

MeshShape plane(float width, float depth, float uvRepeat) {
  MeshShape s;
  grid(s, 1, 1, [&](float a, float b) {
    return Vertex{{(a - 0.5f) * width, 0.0f, (0.5f - b) * depth}, {0, 1, 0},
                  {a * uvRepeat, b * uvRepeat}};
  });
  finish(s, "plane");
  return s;
}

MeshShape uvSphere(float radius, int segments, int rings) {
  MeshShape s;
  grid(s, segments, rings, [&](float a, float b) {
    const float theta = a * 2 * kPi, phi = (b - 0.5f) * kPi;  // south to north pole
    const glm::vec3 n{std::cos(phi) * std::sin(theta), std::sin(phi), std::cos(phi) * std::cos(theta)};
    return Vertex{n * radius, n, {a, b}};
  });
  finish(s, "sphere");
  return s;
}

MeshShape torus(float R, float r, int majorSegments, int minorSegments) {
  MeshShape s;
  grid(s, majorSegments, minorSegments, [&](float a, float b) {
    const float u = a * 2 * kPi, v = b * 2 * kPi;
    const glm::vec3 ring{std::sin(u), 0.0f, std::cos(u)};
    const glm::vec3 n = ring * std::cos(v) + glm::vec3(0, 1, 0) * std::sin(v);
    return Vertex{ring * R + n * r, n, {a, b}};
  });
  finish(s, "torus");
  return s;
}

MeshShape cylinder(float radius, float height, int segments) {
  MeshShape s;
  const float h = height * 0.5f;
  grid(s, segments, 1, [&](float a, float b) {
    const float t = a * 2 * kPi;
    const glm::vec3 n{std::sin(t), 0.0f, std::cos(t)};
    return Vertex{n * radius + glm::vec3(0, (2 * b - 1) * h, 0), n, {a, b}};
  });
  for (int cap = 0; cap < 2; ++cap) {
    const float y = cap ? h : -h;
    const glm::vec3 n{0, cap ? 1.0f : -1.0f, 0};
    const auto centre = static_cast<uint32_t>(s.vertices.size());
    s.vertices.push_back({{0, y, 0}, n, {0.5f, 0.5f}});
    for (int i = 0; i <= segments; ++i) {
      const float t = float(i) / segments * 2 * kPi;
      s.vertices.push_back({{std::sin(t) * radius, y, std::cos(t) * radius}, n,
                            {0.5f + 0.5f * std::sin(t), 0.5f + 0.5f * std::cos(t)}});
    }
    for (int i = 0; i < segments; ++i) {
      const uint32_t a = centre + 1 + i, b = a + 1;
      if (cap)
        s.indices.insert(s.indices.end(), {centre, a, b});
      else
        s.indices.insert(s.indices.end(), {centre, b, a});
    }
  }
  finish(s, "cylinder");
  return s;
}

MeshData single(MeshShape shape) {
  MeshData m;
  m.shapes.push_back(std::move(shape));
  return m;
}

}  // namespace td::primitives
