#include "Buildings.h"

#include <algorithm>
#include <cstdlib>

#include "citygen/city/Random.h"

namespace td::city {
namespace {

// A thin slab filling the block (x, y, z) except across `thinAxis` (0: x, 2: z), where it spans
// sixteenths [from, to]; the four faces against the opening's sides are not drawn.
void addSlab(VoxelWorld& world, Detail::Kind kind, uint8_t tile, int x, int y, int z, int thinAxis,
             int from, int to) {
  world.set(x, y, z, kAir);
  Detail d{kind, tile, 0, x, z, {x * 16, y * 16, z * 16}, {x * 16 + 16, y * 16 + 16, z * 16 + 16}};
  const int cellStart = d.lo[thinAxis];
  d.lo[thinAxis] = cellStart + from;
  d.hi[thinAxis] = cellStart + to;
  d.hidden = uint8_t(1 << kPosY | 1 << kNegY |
                     (thinAxis == 0 ? 1 << kPosZ | 1 << kNegZ : 1 << kPosX | 1 << kNegX));
  world.details().push_back(d);
}
void addWindow(VoxelWorld& world, int x, int y, int z, int thinAxis) {
  addSlab(world, Detail::kPane, kTileGlass, x, y, z, thinAxis, 7, 9);
}
void addDoor(VoxelWorld& world, int x, int y, int z, int thinAxis) {
  addSlab(world, Detail::kBox, kTileDoorLower, x, y, z, thinAxis, 6, 9);
  addSlab(world, Detail::kBox, kTileDoorUpper, x, y + 1, z, thinAxis, 6, 9);
}

}  // namespace

// The height a building stands at, or -1 where it cannot: off the map, on water, quay or street,
// or on a slope steeper than a cellar's worth of foundation.
int buildingBase(const VoxelWorld& world, const Footprint& f) {
  int lo = kHeight, hi = 0;
  for (int z = f.z0; z <= f.z1; ++z) {
    for (int x = f.x0; x <= f.x1; ++x) {
      if (!world.inside(x, z) || world.has(x, z, kSeaColumn | kQuay | kStreet | kBuilt)) return -1;
      lo = std::min(lo, world.ground(x, z));
      hi = std::max(hi, world.ground(x, z));
    }
  }
  return hi - lo <= 4 ? hi : -1;
}

int buildHouse(VoxelWorld& world, const Footprint& f, int base, const BuildingStyle& s) {
  const int wallTop = base + s.storeys * s.storeyHeight;
  const int doorX = (f.x0 + f.x1) / 2, doorZ = s.doorAtMaxZ ? f.z1 : f.z0;
  for (int z = f.z0; z <= f.z1; ++z) {
    for (int x = f.x0; x <= f.x1; ++x) {
      const bool edge = x == f.x0 || x == f.x1 || z == f.z0 || z == f.z1;
      for (int y = world.ground(x, z) + 1; y < base; ++y) world.set(x, y, z, kCobble);
      world.set(x, base, z, edge ? kCobble : kPlanks);
      for (int y = base + 1; y <= wallTop; ++y) {
        const int level = (y - base) % s.storeyHeight;
        if (!edge) {
          world.set(x, y, z, level == 0 ? kPlanks : kAir);
          continue;
        }
        const bool corner = (x == f.x0 || x == f.x1) && (z == f.z0 || z == f.z1);
        const int along = (z == f.z0 || z == f.z1) ? x - f.x0 : z - f.z0;
        const int length = (z == f.z0 || z == f.z1) ? f.width() : f.depth();
        const bool windowRow = level >= 2 && level <= s.storeyHeight - 2;
        const bool window = !corner && windowRow && along % 3 == 2 && along < length - 1 &&
                            !(x == doorX && z == doorZ);
        const bool alongX = z == f.z0 || z == f.z1;
        if (window)
          addWindow(world, x, y, z, alongX ? 2 : 0);
        else
          world.set(x, y, z, corner || level == 0 ? s.frame : s.wall);
      }
      world.flags(x, z) |= kBuilt;
    }
  }
  addDoor(world, doorX, base + 1, doorZ, 2);

  // The roof climbs one block per row from both eaves; the ends of each layer are gable wall.
  const bool ridgeAlongX = f.width() >= f.depth();
  const int s0 = ridgeAlongX ? f.z0 : f.x0, s1 = ridgeAlongX ? f.z1 : f.x1;
  const int l0 = ridgeAlongX ? f.x0 : f.z0, l1 = ridgeAlongX ? f.x1 : f.z1;
  auto put = [&](int l, int across, int y, uint8_t b) {
    if (ridgeAlongX)
      world.set(l, y, across, b);
    else
      world.set(across, y, l, b);
  };
  int ridge = wallTop;
  for (int j = 0; s0 - 1 + j <= s1 + 1 - j; ++j) {
    const int a = s0 - 1 + j, b = s1 + 1 - j, y = wallTop + 1 + j;
    for (int l = l0 - 1; l <= l1 + 1; ++l) {
      put(l, a, y, s.roof);
      put(l, b, y, s.roof);
    }
    for (int across = a + 1; across < b; ++across) {
      const bool gableWindow = across == (a + b) / 2 && j >= 1 && b - a >= 4;
      for (int l : {l0, l1}) {
        if (!gableWindow)
          put(l, across, y, s.wall);
        else if (ridgeAlongX)
          addWindow(world, l, y, across, 0);
        else
          addWindow(world, across, y, l, 2);
      }
    }
    ridge = y;
  }
  if (s.chimney)
    for (int y = base + 1; y <= ridge + 1; ++y) put(l0 + 1, s1 - 1, y, kBrick);
  return ridge;
}

void buildChurch(VoxelWorld& world, int ox, int oz, uint32_t seed) {
  const Footprint nave{ox + 9, oz + 8, ox + 23, oz + 18};
  const Footprint tower{ox + 3, oz + 10, ox + 9, oz + 16};
  const Footprint whole{tower.x0, nave.z0, nave.x1, nave.z1};
  const int base = buildingBase(world, whole);
  if (base < 0) return;
  BuildingStyle style;
  style.storeyHeight = 9;
  style.wall = kStoneBrick;
  style.frame = kCobble;
  style.roof = kRoofSlate;
  style.doorAtMaxZ = hash(seed, kChurch, ox, oz) % 2;
  buildHouse(world, nave, base, style);

  const int top = base + 22;
  for (int z = tower.z0; z <= tower.z1; ++z) {
    for (int x = tower.x0; x <= tower.x1; ++x) {
      const bool edge = x == tower.x0 || x == tower.x1 || z == tower.z0 || z == tower.z1;
      const bool corner = (x == tower.x0 || x == tower.x1) && (z == tower.z0 || z == tower.z1);
      const bool middle = std::abs(x - (tower.x0 + 3)) <= 1 || std::abs(z - (tower.z0 + 3)) <= 1;
      for (int y = world.ground(x, z) + 1; y < base; ++y) world.set(x, y, z, kCobble);
      world.set(x, base, z, kCobble);
      for (int y = base + 1; y <= top; ++y) {
        uint8_t b = kAir;
        if (edge) {
          b = corner ? kCobble : kStoneBrick;
          if (!corner && middle && y >= top - 4 && y <= top - 2) b = kAir;  // the belfry
          if (!corner && middle && (y - base) % 6 == 3 && y < top - 5) b = kGlass;
        } else if ((y - base) % 6 == 0) {
          b = kPlanks;
        }
        world.set(x, y, z, b);
      }
      world.flags(x, z) |= kBuilt;
    }
  }
  addDoor(world, tower.x0, base + 1, tower.z0 + 3, 0);
  // The spire: rings shrinking by one on each side per layer from an overhang of one.
  for (int j = 0; j <= 4; ++j) {
    const int x0 = tower.x0 - 1 + j, x1 = tower.x1 + 1 - j;
    const int z0 = tower.z0 - 1 + j, z1 = tower.z1 + 1 - j;
    for (int z = z0; z <= z1; ++z)
      for (int x = x0; x <= x1; ++x)
        if (x == x0 || x == x1 || z == z0 || z == z1) world.set(x, top + 1 + j, z, kRoofSlate);
  }
  world.set(tower.x0 + 3, top + 6, tower.z0 + 3, kLog);
  world.set(tower.x0 + 3, top + 7, tower.z0 + 3, kLog);
}

}  // namespace td::city
