// The streets of the town plan, their lamps, and the piers where streets run into the sea.
#include "citygen/city/Town.h"

namespace td::city {

void buildStreets(VoxelWorld& world, uint32_t seed) {
  const int w = world.width(), d = world.depth();
  for (int z = 0; z < d; ++z) {
    for (int x = 0; x < w; ++x) {
      if (!streetAt(x, z)) continue;
      if (!world.has(x, z, kSeaColumn)) {
        if (!world.has(x, z, kQuay)) world.set(x, world.ground(x, z), z, kGravel);
        world.flags(x, z) |= kStreet;
        // A lamp on one corner of every crossing.
        if (floorMod(x + kCellOffset, kCell) == 0 && floorMod(z + kCellOffset, kCell) == 0)
          world.flags(x, z) |= kLamp;
        continue;
      }
      // A street that runs into the sea goes on as a plank pier for up to 12 blocks, on log
      // posts, at the quay's height; only every other street has one.
      const bool alongZ = floorMod(x + kCellOffset, kCell) < kStreetWidth;
      const int line = alongZ ? cellOf(x) : cellOf(z);
      if (hash(seed, kPier, line, alongZ) % 2) continue;
      bool nearLand = false;
      for (int step = 1; step <= 12 && !nearLand; ++step) {
        for (int dir : {-1, 1}) {
          const int px = alongZ ? x : x + dir * step, pz = alongZ ? z + dir * step : z;
          nearLand = nearLand || (world.inside(px, pz) && !world.has(px, pz, kSeaColumn));
        }
      }
      if (!nearLand) continue;
      world.set(x, kSea + 2, z, kPlanks);
      world.flags(x, z) |= kPierColumn;
      const int across = floorMod((alongZ ? x : z) + kCellOffset, kCell);
      const int along = alongZ ? z : x;
      if (across != 1 && along % 4 == 0)
        for (int y = world.ground(x, z) + 1; y <= kSea + 1; ++y) world.set(x, y, z, kLog);
      if (across != 1) world.flags(x, z) |= kFence;  // railings along both edges
    }
  }
}

}  // namespace td::city
