// The ground and the sea's edge: hills, seabed and water, the harbour wall and its railings.
#include <algorithm>
#include <utility>

#include "citygen/city/Town.h"

namespace td::city {

void buildTerrain(VoxelWorld& world, uint32_t seed) {
  const int w = world.width(), d = world.depth();
  // The coast wiggles by up to 12 blocks, less on a tiny map so its sea never vanishes.
  const int wiggle = std::clamp((w + d) / 40, 1, 12);
  for (int z = 0; z < d; ++z) {
    for (int x = 0; x < w; ++x) {
      // Signed distance to the coast in blocks (positive: seaward): the diagonal x + z = 0.7 of
      // the span, divided by sqrt(2) (1000/1414), bent by two octaves of noise.
      int sea = (x + z - (w + d) * 7 / 10) * 1000 / 1414;
      sea += (valueNoise(seed, kCoast, x, z, 48) - 32768) * wiggle / 32768;
      sea += (valueNoise(seed, kCoastDetail, x, z, 12) - 32768) * 3 / 32768;
      int top;
      if (sea > 0) {
        top = kSea - 1 - std::min(9, sea / 3) - int(hash(seed, kSeabed, x, z) % 4 == 0);
        for (int y = 0; y <= top; ++y) world.set(x, y, z, y >= top - 1 ? kSand : kStone);
        for (int y = top + 1; y <= kSea; ++y) world.set(x, y, z, kWater);
        world.flags(x, z) |= kSeaColumn;
      } else {
        // Hills up to 10 blocks, ramped up from the shore so the coast is low.
        const int hill = fractalNoise(seed, kHills, x, z) * 11 / 65536;
        top = kSea + 1 + std::min(hill, -sea / 2);
        for (int y = 0; y <= top; ++y)
          world.set(x, y, z, y == top ? kGrass : y >= top - 3 ? kDirt : kStone);
      }
      world.ground(x, z) = top;
    }
  }
}

// A stone-brick harbour wall wherever land meets the sea, two blocks above the water.
void buildQuays(VoxelWorld& world) {
  const int w = world.width(), d = world.depth();
  for (int z = 0; z < d; ++z) {
    for (int x = 0; x < w; ++x) {
      if (world.has(x, z, kSeaColumn)) continue;
      bool coast = false;
      for (int dz = -1; dz <= 1; ++dz)
        for (int dx = -1; dx <= 1; ++dx) coast = coast || world.has(x + dx, z + dz, kSeaColumn);
      if (!coast) continue;
      int& top = world.ground(x, z);
      top = std::max(top, kSea + 2);
      for (int y = kSea - 4; y <= kSea + 2; ++y) world.set(x, y, z, kStoneBrick);
      world.flags(x, z) |= kQuay;
    }
  }
}

void railQuays(VoxelWorld& world) {
  for (int z = 0; z < world.depth(); ++z) {
    for (int x = 0; x < world.width(); ++x) {
      if (!world.has(x, z, kQuay) || world.has(x, z, kStreet)) continue;
      bool water = false, pier = false;
      for (const auto& [dx, dz] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        water = water || world.has(x + dx, z + dz, kSeaColumn);
        pier = pier || world.has(x + dx, z + dz, kPierColumn);
      }
      if (water && !pier) world.flags(x, z) |= kFence;
    }
  }
}

}  // namespace td::city
