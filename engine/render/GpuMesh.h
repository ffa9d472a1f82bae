#pragma once
#include <cstdint>
#include <vector>

#include "assets/MeshData.h"
#include "GpuMemory.h"

namespace td {

// GPU copy of a MeshData: one VAO + vertex buffer + index buffer per shape (thesis: "GPU
// buffers per shape"). Attribute locations: 0 position, 1 normal, 2 uv, 3 tangent, for every shader.
class GpuMesh {
 public:
  struct Shape {
    unsigned vao = 0, vbo = 0, ibo = 0;
    int32_t indexCount = 0;
  };
  GpuMesh(const MeshData& data, GpuMemory& memory);
  ~GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;
  const std::vector<Shape>& shapes() const { return shapes_; }

 private:
  std::vector<Shape> shapes_;
  GpuMemory& memory_;
  int64_t bytes_ = 0;
};

}  // namespace td
