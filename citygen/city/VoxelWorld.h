#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "citygen/city/Blocks.h"

// The voxel grid the builders write and the mesher reads: one byte per block, columns
// contiguous so a column scan is sequential, plus per-column ground heights and flags and the
// list of sub-block models.

namespace td::city {

inline constexpr int kHeight = 64;  // church spires top out at y = 52
// The top water block; the water surface is the plane y = kSea + 1.
inline constexpr int kSea = 12;

// clang-format off
enum ColumnFlag : uint8_t {
  kSeaColumn = 1, kQuay = 2, kStreet = 4, kBuilt = 8, kPierColumn = 16, kFence = 32, kLamp = 64
};
// clang-format on

// Sub-block models (glass panes, doors, fence posts and rails, street lamps, grass and flowers),
// in sixteenths of a block like the game's models. They stand in air cells of the grid and add
// the corners that make the positions/triangles ratio near Rungholt's 0.57: closed surfaces of
// whole blocks alone have about one corner per quad (Euler), i.e. ~0.45 per triangle.
struct Detail {
  enum Kind : uint8_t { kBox, kPane, kCross } kind;  // materials: blocks, glass, leaves
  uint8_t tile;
  uint8_t hidden;  // boxes: bitmask of the faces not drawn (on the ground, inside a post)
  int x, z;        // the column, which decides the object
  int lo[3], hi[3];
};

class VoxelWorld {
 public:
  VoxelWorld(int width, int depth)
      : width_(width),
        depth_(depth),
        blocks_(size_t(width) * depth * kHeight, kAir),
        ground_(size_t(width) * depth, 0),
        flags_(size_t(width) * depth, 0) {}
  int width() const { return width_; }
  int depth() const { return depth_; }
  bool inside(int x, int z) const { return x >= 0 && z >= 0 && x < width_ && z < depth_; }
  // Below the grid is solid (the model has no underside); beside and above it is air.
  uint8_t get(int x, int y, int z) const {
    if (y < 0) return kStone;
    if (y >= kHeight || !inside(x, z)) return kAir;
    return blocks_[column(x, z) * kHeight + y];
  }
  void set(int x, int y, int z, uint8_t b) {
    if (y >= 0 && y < kHeight && inside(x, z)) blocks_[column(x, z) * kHeight + y] = b;
  }
  const uint8_t* columnBlocks(int x, int z) const { return &blocks_[column(x, z) * kHeight]; }
  int& ground(int x, int z) { return ground_[column(x, z)]; }
  int ground(int x, int z) const { return ground_[column(x, z)]; }
  uint8_t& flags(int x, int z) { return flags_[column(x, z)]; }
  bool has(int x, int z, uint8_t flag) const {
    return inside(x, z) && (flags_[column(x, z)] & flag);
  }
  std::vector<Detail>& details() { return details_; }
  const std::vector<Detail>& details() const { return details_; }

 private:
  size_t column(int x, int z) const { return size_t(z) * width_ + x; }
  int width_, depth_;
  std::vector<uint8_t> blocks_;
  std::vector<int> ground_;  // the y of the terrain's top block (quays included)
  std::vector<uint8_t> flags_;
  std::vector<Detail> details_;
};

}  // namespace td::city
