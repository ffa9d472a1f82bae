#include "GpuMesh.h"

#include <atomic>
#include <cstddef>

#include "platform/gl.h"

namespace td {

namespace {
GLenum glType(AttributeType t) {
  switch (t) {
    case AttributeType::Float32: return GL_FLOAT;
    case AttributeType::Uint16: return GL_UNSIGNED_SHORT;
    case AttributeType::Int8: return GL_BYTE;
    case AttributeType::None: break;
  }
  return GL_FLOAT;
}

void bindAttribute(GLuint location, const VertexAttribute& a, GLsizei stride) {
  if (a.components == 0) {
    glDisableVertexAttribArray(location);
    return;
  }
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, a.components, glType(a.type), a.normalized ? GL_TRUE : GL_FALSE,
                        stride, reinterpret_cast<void*>(size_t(a.offset)));
}
}  // namespace

GpuMesh::GpuMesh(const PackedMesh& data, GpuMemory& memory) : memory_(memory) {
  static std::atomic<uint64_t> nextSerial{1};
  serial_ = nextSerial++;
  for (const PackedShape& s : data.shapes) {
    Shape g;
    g.indexCount = static_cast<int32_t>(s.indexCount);
    g.indexSize = s.indexSize;
    g.indexType = s.indexSize == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    glGenBuffers(1, &g.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    const auto vbytes = static_cast<GLsizeiptr>(size_t(s.vertexCount) * s.format.stride);
    glBufferData(GL_ARRAY_BUFFER, vbytes, s.vertices, GL_STATIC_DRAW);
    const auto stride = static_cast<GLsizei>(s.format.stride);
    bindAttribute(0, s.format.position, stride);
    bindAttribute(1, s.format.normal, stride);
    bindAttribute(2, s.format.uv, stride);
    bindAttribute(3, s.format.tangent, stride);
    if (s.format.tangent.components == 0) glVertexAttrib4f(3, 1.0f, 0.0f, 0.0f, 1.0f);
    glGenBuffers(1, &g.ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
    const auto ibytes = static_cast<GLsizeiptr>(size_t(s.indexCount) * s.indexSize);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, ibytes, s.indices, GL_STATIC_DRAW);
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
