#pragma once
#include <cstdint>

#include "citygen/city/Random.h"
#include "citygen/city/VoxelWorld.h"
#include "core/Progress.h"

// The town's plan and the stages that build it. Each stage reads what the earlier ones left in
// the world (streets skip the sea, houses skip streets, trees skip houses, models go on last),
// so buildWorld runs them in one fixed order; each stage lives in its own file.

namespace td::city {

// The town plan: a grid of 24-block cells, a 3-wide street along two sides of each, the 21 x 21
// inside split into four plots with a house on each corner facing the streets.
// The offset keeps a street off the map's edge.
inline constexpr int kCell = 24, kStreetWidth = 3, kCellOffset = 12;

inline int cellOf(int x) { return floorDiv(x + kCellOffset, kCell); }
inline int cellOrigin(int cell) { return cell * kCell - kCellOffset; }  // its first street column
inline bool streetAt(int x, int z) {
  return floorMod(x + kCellOffset, kCell) < kStreetWidth ||
         floorMod(z + kCellOffset, kCell) < kStreetWidth;
}

// Builds the whole town in plan order: terrain, harbour walls, streets and piers, the cells'
// buildings, parks and trees, then boats in the free water and the sub-block models. (Town.cpp)
void buildWorld(VoxelWorld& world, uint32_t seed, ProgressThrottle& progress);

// Terrain.cpp: rolling hills, a sea toward the +x+z corner whose coast wiggles, sand under water.
void buildTerrain(VoxelWorld& world, uint32_t seed);
// Terrain.cpp: a stone-brick harbour wall wherever land meets the sea, two blocks above the water.
void buildQuays(VoxelWorld& world);
// Terrain.cpp: railings along the harbour wall's water side, except where a street or pier meets
// it; after the streets, which decide where the piers are.
void railQuays(VoxelWorld& world);

// Streets.cpp: gravel streets on the plan's grid with a lamp at each crossing; a street that runs
// into the sea goes on as a plank pier.
void buildStreets(VoxelWorld& world, uint32_t seed);

// Cells.cpp: what the cell (cx, cz) holds: a church, woods, a market square, a park or four
// houses with fenced gardens, and their trees.
void buildCell(VoxelWorld& world, int cx, int cz, uint32_t seed);

// Boats.cpp: sailing boats, one per 20 x 20 blocks of deep enough, open water at most.
void launchBoats(VoxelWorld& world, uint32_t seed);

// Details.cpp: the fence, lamp and plant models, once every block they stand on is in place;
// `plantPercent` of the free grass columns grow a plant.
void addDetails(VoxelWorld& world, uint32_t seed, int plantPercent);

}  // namespace td::city
