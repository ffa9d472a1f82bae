#include "GpuMesh.h"

#include <cstddef>

#include "platform/gl.h"

namespace td {

GpuMesh::GpuMesh(const MeshData& data, GpuMemory& memory) : memory_(memory) {
  for (const MeshShape& s : data.shapes) {
    Shape g;
    g.indexCount = static_cast<int32_t>(s.indices.size());
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    glGenBuffers(1, &g.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    const auto vbytes = static_cast<GLsizeiptr>(s.vertices.size() * sizeof(Vertex));
    glBufferData(GL_ARRAY_BUFFER, vbytes, s.vertices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<void*>(offsetof(Vertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<void*>(offsetof(Vertex, uv)));
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<void*>(offsetof(Vertex, tangent)));
    glGenBuffers(1, &g.ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
    const auto ibytes = static_cast<GLsizeiptr>(s.indices.size() * sizeof(uint32_t));
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, ibytes, s.indices.data(), GL_STATIC_DRAW);
    bytes_ += vbytes + ibytes;
    shapes_.push_back(g);
  }
  glBindVertexArray(0);
  memory_.bufferBytes += bytes_;
}

GpuMesh::~GpuMesh() {
  for (Shape& g : shapes_) {
    glDeleteBuffers(1, &g.vbo);
    glDeleteBuffers(1, &g.ibo);
    glDeleteVertexArrays(1, &g.vao);
  }
  memory_.bufferBytes -= bytes_;
}

}  // namespace td
