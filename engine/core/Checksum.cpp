#include "Checksum.h"

#include <algorithm>
#include <cstring>

namespace td {

namespace {
constexpr uint64_t kP1 = 0x9E3779B185EBCA87ull, kP2 = 0xC2B2AE3D27D4EB4Full,
                   kP3 = 0x165667B19E3779F9ull, kP4 = 0x85EBCA77C2B2AE63ull,
                   kP5 = 0x27D4EB2F165667C5ull;

inline uint64_t rotl(uint64_t x, int r) { return (x << r) | (x >> (64 - r)); }
inline uint64_t load64(const uint8_t* p) {
  uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}
inline uint32_t load32(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}
inline uint64_t round(uint64_t acc, uint64_t input) {
  acc += input * kP2;
  return rotl(acc, 31) * kP1;
}
inline uint64_t merge(uint64_t acc, uint64_t lane) {
  acc ^= round(0, lane);
  return acc * kP1 + kP4;
}
}  // namespace

Checksum64::Checksum64(uint64_t seed) : seed_(seed) {
  lane_[0] = seed + kP1 + kP2;
  lane_[1] = seed + kP2;
  lane_[2] = seed;
  lane_[3] = seed - kP1;
}

void Checksum64::update(const void* data, size_t size) {
  const uint8_t* p = static_cast<const uint8_t*>(data);
  total_ += size;
  if (pendingSize_ > 0) {
    const size_t take = std::min(size, 32 - pendingSize_);
    std::memcpy(pending_ + pendingSize_, p, take);
    pendingSize_ += take;
    p += take;
    size -= take;
    if (pendingSize_ < 32) return;
    for (int i = 0; i < 4; ++i) lane_[i] = round(lane_[i], load64(pending_ + 8 * i));
    pendingSize_ = 0;
  }
  uint64_t a = lane_[0], b = lane_[1], c = lane_[2], d = lane_[3];
  while (size >= 32) {
    a = round(a, load64(p));
    b = round(b, load64(p + 8));
    c = round(c, load64(p + 16));
    d = round(d, load64(p + 24));
    p += 32;
    size -= 32;
  }
  lane_[0] = a, lane_[1] = b, lane_[2] = c, lane_[3] = d;
  std::memcpy(pending_, p, size);
  pendingSize_ = size;
}

uint64_t Checksum64::finish() const {
  uint64_t h;
  if (total_ >= 32) {
    h = rotl(lane_[0], 1) + rotl(lane_[1], 7) + rotl(lane_[2], 12) + rotl(lane_[3], 18);
    for (int i = 0; i < 4; ++i) h = merge(h, lane_[i]);
  } else {
    h = seed_ + kP5;
  }
  h += total_;
  const uint8_t* p = pending_;
  const uint8_t* end = pending_ + pendingSize_;
  for (; p + 8 <= end; p += 8) h = rotl(h ^ round(0, load64(p)), 27) * kP1 + kP4;
  if (p + 4 <= end) {
    h = rotl(h ^ (uint64_t(load32(p)) * kP1), 23) * kP2 + kP3;
    p += 4;
  }
  for (; p < end; ++p) h = rotl(h ^ (uint64_t(*p) * kP5), 11) * kP1;
  h ^= h >> 33;
  h *= kP2;
  h ^= h >> 29;
  h *= kP3;
  h ^= h >> 32;
  return h;
}

uint64_t checksum64(const void* data, size_t size, uint64_t seed) {
  Checksum64 c(seed);
  c.update(data, size);
  return c.finish();
}

}  // namespace td
