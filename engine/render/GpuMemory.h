#pragma once
#include <cstdint>

namespace td {

// Bytes of GPU memory the engine allocated, by kind. Resources add on allocation and subtract
// on release, so frame statistics report what exists now, not what was ever made.
struct GpuMemory {
  int64_t bufferBytes = 0;
  int64_t textureBytes = 0;
  int64_t renderTargetBytes = 0;
  int64_t total() const { return bufferBytes + textureBytes + renderTargetBytes; }
};

}  // namespace td
