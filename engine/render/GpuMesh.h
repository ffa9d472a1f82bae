#pragma once
#include <cstdint>
#include <vector>

#include "GpuMemory.h"
#include "assets/PackedMesh.h"

namespace td {

// GPU copy of a PackedMesh: one VAO + vertex buffer + index buffer per shape, uploaded from
// the packed bytes as they are. Attribute locations: 0
// position, 1 normal, 2 uv, 3 tangent, for every shader; an absent tangent reads (1,0,0,1).
class GpuMesh {
 public:
  struct Shape {
    unsigned vao = 0, vbo = 0, ibo = 0;
    int32_t indexCount = 0;
    unsigned indexType = 0;  // GL_UNSIGNED_SHORT or GL_UNSIGNED_INT
    uint32_t indexSize = 4;
  };
  GpuMesh(const PackedMesh& data, GpuMemory& memory);
  ~GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;
  const std::vector<Shape>& shapes() const { return shapes_; }
  // Unique for the process's lifetime (an address may be reused): keys per-mesh GPU state
  // kept elsewhere, such as occlusion queries.
  uint64_t serial() const { return serial_; }

 private:
  std::vector<Shape> shapes_;
  GpuMemory& memory_;
  int64_t bytes_ = 0;
  uint64_t serial_;
};

}  // namespace td
