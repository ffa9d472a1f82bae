#include "Random.h"

namespace td::city {

int valueNoise(uint32_t seed, uint32_t stream, int x, int z, int cell) {
  const int cx = floorDiv(x, cell), cz = floorDiv(z, cell);
  auto smooth = [](int64_t t) { return (t * t * (3 * 65536 - 2 * t)) >> 32; };
  const int64_t sx = smooth(int64_t(x - cx * cell) * 65536 / cell);
  const int64_t sz = smooth(int64_t(z - cz * cell) * 65536 / cell);
  auto at = [&](int i, int k) -> int64_t { return hash(seed, stream, cx + i, cz + k) >> 16; };
  const int64_t top = at(0, 0) + (((at(1, 0) - at(0, 0)) * sx) >> 16);
  const int64_t bottom = at(0, 1) + (((at(1, 1) - at(0, 1)) * sx) >> 16);
  return int(top + (((bottom - top) * sz) >> 16));
}

int fractalNoise(uint32_t seed, uint32_t stream, int x, int z) {
  const int sum = 4 * valueNoise(seed, stream, x, z, 64) +
                  2 * valueNoise(seed, stream + 100, x, z, 32) +
                  valueNoise(seed, stream + 200, x, z, 16);
  return sum / 7;
}

}  // namespace td::city
