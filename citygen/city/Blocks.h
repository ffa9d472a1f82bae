#pragma once
#include <cstdint>

// What the city is made of: the block types, the atlas tiles their faces show, the six face
// directions with their corners, and the MTL material each block's faces go to. The builders,
// the mesher, the atlas painter and the OBJ writer all agree on these numbers, so they live in
// one place.

namespace td::city {

// clang-format off
enum Block : uint8_t {
  kAir, kWater, kGlass, kLeaves,  // see-through: the faces behind them stay
  kGrass, kDirt, kStone, kSand, kGravel, kCobble, kPlanks, kBrick, kStoneBrick, kPlaster,
  kTimber, kRoofRed, kRoofSlate, kLog, kWool, kBlockCount
};
// clang-format on
inline bool opaque(uint8_t b) { return b >= kGrass; }

// clang-format off
enum Tile : uint8_t {
  kTileGrassTop, kTileGrassSide, kTileDirt, kTileStone, kTileSand, kTileGravel, kTileCobble,
  kTilePlanks, kTileBrick, kTileStoneBrick, kTilePlaster, kTileTimber, kTileRoofRed,
  kTileRoofSlate, kTileLogSide, kTileLogTop, kTileWool, kTileDoorLower, kTileDoorUpper,
  kTileWater, kTileGlass, kTileLeaves, kTileTallGrass, kTilePoppy, kTileDandelion, kTileLantern,
  kTileCount
};
// clang-format on
inline constexpr int kTilePixels = 16, kAtlasTiles = 16, kAtlasPixels = kTilePixels * kAtlasTiles;

struct BlockTiles {
  uint8_t top, side, bottom;
};
inline constexpr BlockTiles kBlockTiles[kBlockCount] = {
    {0, 0, 0},  // air: never meshed
    {kTileWater, kTileWater, kTileWater},
    {kTileGlass, kTileGlass, kTileGlass},
    {kTileLeaves, kTileLeaves, kTileLeaves},
    {kTileGrassTop, kTileGrassSide, kTileDirt},
    {kTileDirt, kTileDirt, kTileDirt},
    {kTileStone, kTileStone, kTileStone},
    {kTileSand, kTileSand, kTileSand},
    {kTileGravel, kTileGravel, kTileGravel},
    {kTileCobble, kTileCobble, kTileCobble},
    {kTilePlanks, kTilePlanks, kTilePlanks},
    {kTileBrick, kTileBrick, kTileBrick},
    {kTileStoneBrick, kTileStoneBrick, kTileStoneBrick},
    {kTilePlaster, kTilePlaster, kTilePlaster},
    {kTileTimber, kTileTimber, kTileTimber},
    {kTileRoofRed, kTileRoofRed, kTileRoofRed},
    {kTileRoofSlate, kTileRoofSlate, kTileRoofSlate},
    {kTileLogTop, kTileLogSide, kTileLogTop},
    {kTileWool, kTileWool, kTileWool},
};

enum Direction : uint8_t { kPosX, kNegX, kPosY, kNegY, kPosZ, kNegZ };
inline constexpr int kStep[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                    {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
// Corners of each face as offsets from the block's minimum corner, counter-clockwise seen from
// outside, starting bottom-left with the texture's up along +Y on the sides and -Z on top.
inline constexpr int kCorners[6][4][3] = {
    {{1, 0, 1}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}},  // +X
    {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}},  // -X
    {{0, 1, 1}, {1, 1, 1}, {1, 1, 0}, {0, 1, 0}},  // +Y
    {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}},  // -Y
    {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},  // +Z
    {{1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {1, 1, 0}},  // -Z
};

// The MTL materials, in the order each object lists its faces.
enum CityMaterial : uint8_t { kMatBlocks, kMatWater, kMatGlass, kMatLeaves, kMaterialCount };
inline constexpr const char* kMaterialNames[kMaterialCount] = {"blocks", "water", "glass",
                                                               "leaves"};
inline CityMaterial materialOf(uint8_t b) {
  return b == kWater ? kMatWater : b == kGlass ? kMatGlass : b == kLeaves ? kMatLeaves : kMatBlocks;
}

// Whether block `self` shows its face toward `next`: opaque faces show wherever they can be seen
// through; water only at its surface (water against glass or leaves is hidden either way);
// glass and leaves against air, water and each other, but not against their own kind.
inline bool facesToward(uint8_t self, uint8_t next) {
  if (opaque(self)) return !opaque(next);
  if (self == kWater) return next == kAir;
  return !opaque(next) && next != self;
}

}  // namespace td::city
