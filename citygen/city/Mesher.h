#pragma once
#include <cstdint>
#include <vector>

#include "citygen/city/Blocks.h"
#include "citygen/city/VoxelWorld.h"
#include "core/Progress.h"

// Meshing: every visible face a quad on lattice corners, corners deduplicated through a hash map.
// The mesh is what the OBJ writer writes, in the order it writes it.

namespace td::city {

// A point in sixteenths of a block packed as x:21 | z:21 | y:21 bits (the scale limit keeps
// x and z far below 2^21 / 16 blocks).
inline uint64_t packPoint(int x, int y, int z) {
  return (uint64_t(x) << 42) | (uint64_t(z) << 21) | uint64_t(y);
}

struct Quad {
  uint32_t corner[4];       // 0-based position indices
  uint8_t tile, direction;  // direction: a Direction, or 6 + a diagonal (plant crosses)
};

// One `o` group: a square tile of the town, its faces sorted by material.
struct CityObject {
  int tileX, tileZ;
  uint64_t count[kMaterialCount];
};

struct CityMesh {
  std::vector<uint64_t> points;
  std::vector<Quad> quads;  // object by object, material by material within each
  std::vector<CityObject> objects;
};

// The diagonal normals of plant crosses, after the six axis directions.
enum Diagonal : uint8_t { kPosXPosZ = 6, kNegXNegZ, kPosXNegZ, kNegXPosZ, kNormalCount };

// Meshes the world in square tiles of the town, one CityObject each: the visible faces of the
// tile's blocks, then its models. Points are numbered in the order of their first use.
CityMesh meshWorld(const VoxelWorld& world, ProgressThrottle& progress);

}  // namespace td::city
