#include <array>

#include "citygen/city/Town.h"

namespace td::city {
namespace {

// Models stand on the first air above the ground: on a pier's deck, not on the sea floor.
int standingHeight(const VoxelWorld& world, int x, int z) {
  int y = world.ground(x, z) + 1;
  while (y < kHeight && world.get(x, y, z) != kAir) ++y;
  return y;
}

void addBox(VoxelWorld& world, int x, int z, uint8_t tile, uint8_t hidden, std::array<int, 3> lo,
            std::array<int, 3> hi) {
  world.details().push_back(
      {Detail::kBox, tile, hidden, x, z, {lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}});
}

}  // namespace

// The fence, lamp and plant models, once every block they stand on is in place. A fence is a
// post and two rails toward each fenced neighbour at the same height (+x and +z, so each rail
// is made once); a lamp a thin post under a lantern; a plant a cross of two quads, both sides.
void addDetails(VoxelWorld& world, uint32_t seed, int plantPercent) {
  const uint8_t bottom = 1 << kNegY, ends[2] = {1 << kPosX | 1 << kNegX, 1 << kPosZ | 1 << kNegZ};
  for (int z = 0; z < world.depth(); ++z) {
    for (int x = 0; x < world.width(); ++x) {
      const int base = standingHeight(world, x, z);
      const int X = x * 16, Y = base * 16, Z = z * 16;
      if (base >= kHeight - 2) continue;
      if (world.has(x, z, kFence)) {
        addBox(world, x, z, kTilePlanks, bottom, {X + 6, Y, Z + 6}, {X + 10, Y + 16, Z + 10});
        for (int axis = 0; axis < 2; ++axis) {
          const int nx = x + (axis == 0), nz = z + (axis == 1);
          if (!world.has(nx, nz, kFence) || standingHeight(world, nx, nz) != base) continue;
          for (int rail : {6, 12}) {
            const std::array<int, 3> lo = axis == 0 ? std::array{X + 10, Y + rail, Z + 7}
                                                    : std::array{X + 7, Y + rail, Z + 10};
            const std::array<int, 3> hi = axis == 0 ? std::array{X + 22, Y + rail + 3, Z + 9}
                                                    : std::array{X + 9, Y + rail + 3, Z + 22};
            addBox(world, x, z, kTilePlanks, ends[axis], lo, hi);
          }
        }
      } else if (world.has(x, z, kLamp)) {
        addBox(world, x, z, kTileTimber, bottom | 1 << kPosY, {X + 7, Y, Z + 7},
               {X + 9, Y + 24, Z + 9});
        addBox(world, x, z, kTileLantern, 0, {X + 5, Y + 24, Z + 5}, {X + 11, Y + 32, Z + 11});
      } else if (!world.has(x, z, kSeaColumn | kQuay | kStreet | kBuilt) &&
                 world.get(x, base - 1, z) == kGrass) {
        const uint32_t h = hash(seed, kPlant, x, z);
        if (int(h % 100) >= plantPercent) continue;
        const int kind = (h >> 8) % 20;
        const uint8_t tile = kind < 14 ? kTileTallGrass : kind < 17 ? kTilePoppy : kTileDandelion;
        const int height = tile == kTileTallGrass ? 14 : 11;
        world.details().push_back(
            {Detail::kCross, tile, 0, x, z, {X + 2, Y, Z + 2}, {X + 14, Y + height, Z + 14}});
      }
    }
  }
}

}  // namespace td::city
