#pragma once
#include <cstdint>

#include "citygen/city/VoxelWorld.h"

// Houses and churches: the buildings of a cell. Their windows and doors are sub-block models
// set into openings in the walls.

namespace td::city {

struct Footprint {
  int x0, z0, x1, z1;  // inclusive
  int width() const { return x1 - x0 + 1; }
  int depth() const { return z1 - z0 + 1; }
};

// The height a building stands at, or -1 where it cannot: off the map, on water, quay or street,
// or on a slope steeper than a cellar's worth of foundation.
int buildingBase(const VoxelWorld& world, const Footprint& f);

struct BuildingStyle {
  int storeys = 1, storeyHeight = 4;
  Block wall = kPlanks, frame = kLog, roof = kRoofRed;
  bool doorAtMaxZ = false, chimney = false;
};

// A house: cobblestone foundation to the floor, walls with a frame at the corners and at each
// floor, a window every third block on every storey, a door, plank floors, a stepped gable roof
// over the long axis with an overhang of one and gable walls, maybe a chimney. Returns the y of
// the roof's ridge.
int buildHouse(VoxelWorld& world, const Footprint& f, int base, const BuildingStyle& s);

// A church in the cell whose first street column is (ox, oz): a tall stone nave and a square
// tower with belfry openings and a stepped spire; nothing where the ground does not allow it.
void buildChurch(VoxelWorld& world, int ox, int oz, uint32_t seed);

}  // namespace td::city
