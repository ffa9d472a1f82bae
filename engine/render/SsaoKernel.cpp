#include "SsaoKernel.h"

#include "core/NameTable.h"

#include <algorithm>
#include <cmath>

#include "Shader.h"
#include "platform/gl.h"

namespace td {

namespace {
// xorshift32: tiny, and unlike <random>'s distributions, the same numbers on every platform.
struct Xorshift {
  uint32_t state = 0x9E3779B9u;
  float next() {
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    return float(state >> 8) * (1.0f / 16777216.0f);
  }
};
}  // namespace

void buildSsaoKernel(int samples, glm::vec4* out) {
  const int n = std::clamp(samples, 1, kMaxSsaoSamples);
  Xorshift rng;
  for (int i = 0; i < n; ++i) {
    glm::vec3 d;
    do {
      d = {rng.next() * 2 - 1, rng.next() * 2 - 1, 0.15f + 0.85f * rng.next()};
    } while (glm::length(d) > 1.0f || glm::length(d) < 0.2f);  // uniform in direction
    d = glm::normalize(d);
    d.z = std::max(d.z, 0.15f);
    d = glm::normalize(d);
    const float t = float(i + 1) / float(n);
    out[i] = glm::vec4(d * (0.1f + 0.9f * t * t), 0.0f);
  }
}

namespace {
const NamedValue<AoEstimator> kEstimators[] = {{AoEstimator::Hemisphere, "hemisphere"}, {AoEstimator::Horizon, "horizon"}};
}

const char* aoEstimatorName(AoEstimator e) { return nameIn(kEstimators, e); }
bool parseAoEstimator(const std::string& name, AoEstimator& out) { return parseIn(kEstimators, name, out); }

SsaoKernelBuffer::SsaoKernelBuffer(GpuMemory& memory) : memory_(memory) {
  glGenBuffers(1, &buffer_);
  glBindBuffer(GL_UNIFORM_BUFFER, buffer_);
  glBufferData(GL_UNIFORM_BUFFER, sizeof(GpuSsaoBlock), nullptr, GL_DYNAMIC_DRAW);
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
  memory_.bufferBytes += sizeof(GpuSsaoBlock);
}

SsaoKernelBuffer::~SsaoKernelBuffer() {
  glDeleteBuffers(1, &buffer_);
  memory_.bufferBytes -= sizeof(GpuSsaoBlock);
}

void SsaoKernelBuffer::update(const SsaoSettings& s) {
  const bool same = valid_ && s.samples == current_.samples && s.radius == current_.radius &&
                    s.bias == current_.bias && s.intensity == current_.intensity;
  if (!same) {
    GpuSsaoBlock block{};
    const int n = std::clamp(s.samples, 1, kMaxSsaoSamples);
    buildSsaoKernel(n, block.samples);
    block.params = glm::vec4(std::max(s.radius, 1e-4f), std::max(s.bias, 0.0f), s.intensity, float(n));
    glBindBuffer(GL_UNIFORM_BUFFER, buffer_);
    glBufferSubData(GL_UNIFORM_BUFFER, 0, sizeof block, &block);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
    current_ = s;
    valid_ = true;
    ++uploads_;
  }
  glBindBufferBase(GL_UNIFORM_BUFFER, kSsaoBlockBinding, buffer_);
}

}  // namespace td
