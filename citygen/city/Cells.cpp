// What each cell of the town plan holds: a church, woods, a market square, a park, or houses
// with fenced gardens, and the trees among them.
#include <cstdlib>

#include "citygen/city/Buildings.h"
#include "citygen/city/Town.h"

namespace td::city {
namespace {

// A tree: a log trunk and a leaf blob, grown only on grass with room around it.
void growTree(VoxelWorld& world, int x, int z, uint32_t seed) {
  if (!world.inside(x, z) || world.has(x, z, kSeaColumn | kQuay | kStreet | kBuilt | kFence))
    return;
  const int g = world.ground(x, z);
  if (world.get(x, g, z) != kGrass) return;
  const uint32_t h = hash(seed, kTree, x, z);
  const int trunk = 4 + int(h % 3);
  for (int dz = -2; dz <= 2; ++dz)
    for (int dx = -2; dx <= 2; ++dx)
      for (int y = g + 1; y <= g + trunk + 1; ++y)
        if (world.get(x + dx, y, z + dz) != kAir || !world.inside(x + dx, z + dz)) return;
  for (int dy = trunk - 2; dy <= trunk + 1; ++dy) {
    const int r = dy < trunk ? 2 : 1;
    for (int dz = -r; dz <= r; ++dz) {
      for (int dx = -r; dx <= r; ++dx) {
        const bool corner = std::abs(dx) == r && std::abs(dz) == r;
        // Corners are ragged below and cut off on top, as in the game.
        if (corner && (dy == trunk + 1 || hash(seed, kTreeShape, x + dx * 7 + dy, z + dz) % 2))
          continue;
        world.set(x + dx, g + dy, z + dz, kLeaves);
      }
    }
  }
  for (int y = g + 1; y <= g + trunk; ++y) world.set(x, y, z, kLog);
}

// A market square: cobblestone paving and a fountain pool in the middle.
void buildSquare(VoxelWorld& world, int ox, int oz) {
  for (int z = oz + kStreetWidth; z < oz + kCell; ++z)
    for (int x = ox + kStreetWidth; x < ox + kCell; ++x)
      if (world.inside(x, z) && !world.has(x, z, kSeaColumn | kQuay | kBuilt))
        world.set(x, world.ground(x, z), z, kCobble);
  const Footprint pool{ox + 11, oz + 11, ox + 15, oz + 15};
  const int base = buildingBase(world, pool);
  if (base < 0) return;
  for (int z = pool.z0; z <= pool.z1; ++z) {
    for (int x = pool.x0; x <= pool.x1; ++x) {
      const bool rim = x == pool.x0 || x == pool.x1 || z == pool.z0 || z == pool.z1;
      for (int y = world.ground(x, z) + 1; y <= base; ++y) world.set(x, y, z, kCobble);
      world.set(x, base + 1, z, rim ? kStoneBrick : kWater);
      world.flags(x, z) |= kBuilt;
    }
  }
  world.set(pool.x0 + 2, base + 1, pool.z0 + 2, kStoneBrick);
  world.set(pool.x0 + 2, base + 2, pool.z0 + 2, kStoneBrick);
}

// Fences along the plots' sides where no house stands, with a gate in the middle of each side.
void fenceGardens(VoxelWorld& world, int ox, int oz) {
  for (int lz = kStreetWidth; lz < kCell; ++lz) {
    for (int lx = kStreetWidth; lx < kCell; ++lx) {
      const bool line = lx == 3 || lx == 13 || lx == 23 || lz == 3 || lz == 13 || lz == 23;
      const bool gate = lx == 8 || lx == 18 || lz == 8 || lz == 18;
      const int x = ox + lx, z = oz + lz;
      if (!line || gate || !world.inside(x, z) ||
          world.has(x, z, kSeaColumn | kQuay | kStreet | kBuilt))
        continue;
      const int g = world.ground(x, z);
      if (world.get(x, g, z) == kGrass && world.get(x, g + 1, z) == kAir)
        world.flags(x, z) |= kFence;
    }
  }
}

}  // namespace

void buildCell(VoxelWorld& world, int cx, int cz, uint32_t seed) {
  const int ox = cellOrigin(cx), oz = cellOrigin(cz);
  // One church per district of 4 x 4 cells, in a cell the district's hash picks.
  const uint32_t district = hash(seed, kChurch, floorDiv(cx, 4), floorDiv(cz, 4));
  if (floorMod(cx, 4) == int(district % 4) && floorMod(cz, 4) == int((district >> 8) % 4)) {
    buildChurch(world, ox, oz, seed);
    return;
  }
  const int centre = world.inside(ox + 13, oz + 13) ? world.ground(ox + 13, oz + 13) : 0;
  const uint32_t kind = hash(seed, kCellKind, cx, cz) % 100;
  if (centre >= kSea + 9) {  // hill tops stay wooded
    for (int i = 0; i < 10; ++i) {
      const uint32_t h = hash(seed, kForestTrees, cx * 16 + i, cz);
      growTree(world, ox + 5 + pick(h, 0, 16), oz + 5 + pick(h >> 8, 0, 16), seed);
    }
    return;
  }
  if (kind < 7) {
    buildSquare(world, ox, oz);
    for (int corner = 0; corner < 4; ++corner)
      growTree(world, ox + (corner & 1 ? 20 : 6), oz + (corner & 2 ? 20 : 6), seed);
    return;
  }
  const int plots = kind < 15 ? 0 : 4;  // a park: trees only
  for (int p = 0; p < plots; ++p) {
    const int px = p & 1, pz = p >> 1;
    const uint32_t h = hash(seed, kHouse, cx * 2 + px, cz * 2 + pz);
    // Plot sides: 10 blocks on the near half of the cell, 11 on the far one.
    const int plotW = px ? 11 : 10, plotD = pz ? 11 : 10;
    const int sx = pick(h, 6, plotW - 1), sz = pick(h >> 4, 6, plotD - 1);
    const int x0 = px ? ox + kCell - sx : ox + kStreetWidth;
    const int z0 = pz ? oz + kCell - sz : oz + kStreetWidth;
    const Footprint f{x0, z0, x0 + sx - 1, z0 + sz - 1};
    const int base = buildingBase(world, f);
    if (base < 0) continue;
    BuildingStyle style;
    style.storeys = 1 + int((h >> 8) % 5 + 1) / 2;  // 1, 2, 2, 3, 3 -> mostly two or three
    static constexpr Block kWalls[] = {kPlanks,     kBrick,  kPlaster, kPlaster,
                                       kStoneBrick, kCobble, kBrick,   kPlanks};
    style.wall = kWalls[(h >> 12) % 8];
    style.frame = style.wall == kPlaster ? kTimber : kLog;
    style.roof = (h >> 16) % 5 < 3 ? kRoofRed : kRoofSlate;
    style.doorAtMaxZ = pz == 1;
    style.chimney = (h >> 20) % 3 == 0;
    buildHouse(world, f, base, style);
  }
  if (plots) fenceGardens(world, ox, oz);
  const int trees = plots ? 2 : 7;
  for (int i = 0; i < trees; ++i) {
    const uint32_t h = hash(seed, kGardenTrees, cx * 16 + i, cz);
    const int span = plots ? 6 : 16;
    const int first = plots ? 10 : 5;
    growTree(world, ox + first + pick(h, 0, span), oz + first + pick(h >> 8, 0, span), seed);
  }
}

}  // namespace td::city
