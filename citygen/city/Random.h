#pragma once
#include <cstdint>

// The city's randomness: one hash of (seed, stream, coordinates), so a feature at (x, z) never
// depends on the order in which anything else was generated, and integer arithmetic only, so the
// town is the same on every machine and compiler. The hash is inline: the builders call it per
// column and the atlas per texel.

namespace td::city {

inline uint64_t mix64(uint64_t z) {  // the splitmix64 finaliser
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

inline uint32_t hash(uint32_t seed, uint32_t stream, int32_t a, int32_t b = 0) {
  const uint64_t h = mix64((uint64_t(seed) << 32) | stream);
  return uint32_t(mix64(h ^ ((uint64_t(uint32_t(a)) << 32) | uint32_t(b))) >> 32);
}

inline int pick(uint32_t h, int lo, int hi) { return lo + int(h % uint32_t(hi - lo + 1)); }

inline int floorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
inline int floorMod(int a, int b) { return a - floorDiv(a, b) * b; }

// Hash streams: each kind of decision draws from its own.
// clang-format off
enum Stream : uint32_t {
  kHills = 1, kCoast, kCoastDetail, kSeabed, kCellKind, kChurch, kHouse, kTree, kTreeShape,
  kForestTrees, kGardenTrees, kBoat, kPier, kPlant
};
// clang-format on

// Value noise in [0, 65535]: hashed lattice values every `cell` blocks, smoothstep-blended in
// 16.16 fixed point (floats could round differently under another compiler's contraction).
int valueNoise(uint32_t seed, uint32_t stream, int x, int z, int cell);

// Three octaves of valueNoise (cells of 64, 32 and 16 blocks, weighted 4:2:1), in [0, 65535]:
// hills with some small bumps. The octaves draw from `stream`, `stream + 100` and `stream + 200`.
int fractalNoise(uint32_t seed, uint32_t stream, int x, int z);

}  // namespace td::city
