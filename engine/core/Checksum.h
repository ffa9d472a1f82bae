#pragma once
#include <cstddef>
#include <cstdint>

namespace td {

// A fast 64-bit checksum for cache files: four independent multiply-rotate lanes over 32-byte
// blocks (the structure of xxHash64, written here from its published description), so it runs
// near memory speed and detects truncation, bit rot and partial writes. Not cryptographic.
// Streaming: update() in pieces gives the same value as one call over their concatenation.
class Checksum64 {
 public:
  explicit Checksum64(uint64_t seed = 0);
  void update(const void* data, size_t size);
  uint64_t finish() const;

 private:
  uint64_t lane_[4];
  uint64_t seed_, total_ = 0;
  uint8_t pending_[32];
  size_t pendingSize_ = 0;
};

uint64_t checksum64(const void* data, size_t size, uint64_t seed = 0);

}  // namespace td
