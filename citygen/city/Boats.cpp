#include "citygen/city/Town.h"

namespace td::city {

// Sailing boats: a plank hull in the water, a log mast and a wool sail, one per 20 x 20 blocks of
// deep enough, open water at most.
void launchBoats(VoxelWorld& world, uint32_t seed) {
  constexpr int kSpacing = 20;
  for (int bz = 0; bz * kSpacing < world.depth(); ++bz) {
    for (int bx = 0; bx * kSpacing < world.width(); ++bx) {
      const uint32_t h = hash(seed, kBoat, bx, bz);
      if (h % 100 >= 45) continue;
      const bool alongX = (h >> 8) % 2;
      const int x = bx * kSpacing + pick(h >> 10, 2, 11), z = bz * kSpacing + pick(h >> 16, 2, 11);
      auto at = [&](int l, int w, int& wx, int& wz) {
        wx = alongX ? x + l : x + w;
        wz = alongX ? z + w : z + l;
      };
      bool room = true;
      for (int l = -1; l <= 7 && room; ++l) {
        for (int w = -1; w <= 3 && room; ++w) {
          int wx, wz;
          at(l, w, wx, wz);
          room = world.has(wx, wz, kSeaColumn) && !world.has(wx, wz, kPierColumn) &&
                 world.ground(wx, wz) <= kSea - 2;
        }
      }
      if (!room) continue;
      for (int l = 0; l <= 6; ++l) {
        for (int w = 0; w <= 2; ++w) {
          int wx, wz;
          at(l, w, wx, wz);
          const bool end = l == 0 || l == 6;
          if (end && w != 1) continue;
          if (!end) world.set(wx, kSea, wz, kPlanks);
          if (end || w != 1) world.set(wx, kSea + 1, wz, kPlanks);
          if (l == 4)
            for (int y = kSea + 3; y <= kSea + 5; ++y) world.set(wx, y, wz, kWool);
        }
      }
      int mx, mz;
      at(3, 1, mx, mz);
      for (int y = kSea; y <= kSea + 6; ++y) world.set(mx, y, mz, kLog);
    }
  }
}

}  // namespace td::city
