#include "FrameUniforms.h"

#include <cstddef>

#include "Shader.h"
#include "platform/gl.h"

namespace td {

FrameUniforms::FrameUniforms(GpuMemory& memory) : memory_(memory) {
  glGenBuffers(1, &buffer_);
  glBindBuffer(GL_UNIFORM_BUFFER, buffer_);
  glBufferData(GL_UNIFORM_BUFFER, sizeof(GpuFrameBlock), nullptr, GL_DYNAMIC_DRAW);
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
  memory_.bufferBytes += sizeof(GpuFrameBlock);
}

FrameUniforms::~FrameUniforms() {
  glDeleteBuffers(1, &buffer_);
  memory_.bufferBytes -= sizeof(GpuFrameBlock);
}

void FrameUniforms::upload(const GpuFrameBlock& block) {
  const int lights = block.lightCount.x < 0 ? 0 : block.lightCount.x;
  const size_t used = offsetof(GpuFrameBlock, lights) + size_t(lights) * sizeof(GpuLight);
  glBindBuffer(GL_UNIFORM_BUFFER, buffer_);
  glBufferSubData(GL_UNIFORM_BUFFER, 0, GLsizeiptr(used), &block);
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
  glBindBufferBase(GL_UNIFORM_BUFFER, kFrameBlockBinding, buffer_);
  ++uploads_;
}

}  // namespace td
