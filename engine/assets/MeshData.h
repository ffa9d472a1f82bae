#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace td {

// Interleaved so one buffer and one attribute setup serve every shader (48 bytes).
// tangent.xyz is the direction of increasing u, orthogonal to the normal; tangent.w = +-1 is
// the handedness: bitangent = w * cross(normal, tangent.xyz).
struct Vertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  glm::vec2 uv{0.0f};
  glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};
};

struct Bounds {
  glm::vec3 min{std::numeric_limits<float>::infinity()};
  glm::vec3 max{-std::numeric_limits<float>::infinity()};
  bool empty() const { return !(min.x <= max.x); }
  void expand(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  void expand(const Bounds& b) {
    if (!b.empty()) {
      expand(b.min);
      expand(b.max);
    }
  }
  glm::vec3 center() const { return empty() ? glm::vec3(0.0f) : (min + max) * 0.5f; }
  float radius() const { return empty() ? 0.0f : glm::length(max - min) * 0.5f; }
};

// One drawable part of a model (an OBJ shape/material run): unique vertices + triangle list.
struct MeshShape {
  std::string name;
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;  // three per triangle
  int materialIndex = -1;         // into the model's materials; -1 = the renderer's default
  Bounds bounds;
  size_t triangleCount() const { return indices.size() / 3; }
};

struct MeshData {
  std::vector<MeshShape> shapes;
  Bounds bounds() const {
    Bounds b;
    for (const auto& s : shapes) b.expand(s.bounds);
    return b;
  }
  size_t triangleCount() const {
    size_t n = 0;
    for (const auto& s : shapes) n += s.triangleCount();
    return n;
  }
  size_t vertexCount() const {
    size_t n = 0;
    for (const auto& s : shapes) n += s.vertices.size();
    return n;
  }
};

}  // namespace td
