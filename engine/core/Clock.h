#pragma once
#include <chrono>
#include <cstdint>

namespace td {

// Monotonic time in nanoseconds, for frame and pass timing (never the wall clock, which jumps).
inline int64_t monotonicNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace td
