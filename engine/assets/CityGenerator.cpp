// The generated city: a voxel town built in a byte grid, meshed into visible unit-cube faces and
// written as OBJ + MTL + PNG atlas. Everything that decides content is integer arithmetic on a
// hashed seed, so the files are byte-identical on every machine and compiler.
#include "CityGenerator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/AtomicFile.h"
#include "core/Clock.h"
#include "core/Image.h"

namespace td {
namespace {

// ---------------------------------------------------------------------------------------------
// Randomness: one hash of (seed, stream, coordinates), so a feature at (x, z) never depends on
// the order in which anything else was generated.

uint64_t mix64(uint64_t z) {  // the splitmix64 finaliser
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

uint32_t hash(uint32_t seed, uint32_t stream, int32_t a, int32_t b = 0) {
  const uint64_t h = mix64((uint64_t(seed) << 32) | stream);
  return uint32_t(mix64(h ^ ((uint64_t(uint32_t(a)) << 32) | uint32_t(b))) >> 32);
}

int pick(uint32_t h, int lo, int hi) { return lo + int(h % uint32_t(hi - lo + 1)); }

int floorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
int floorMod(int a, int b) { return a - floorDiv(a, b) * b; }

// Hash streams: each kind of decision draws from its own.
// clang-format off
enum Stream : uint32_t {
  kHills = 1, kCoast, kCoastDetail, kSeabed, kCellKind, kChurch, kHouse, kTree, kTreeShape,
  kForestTrees, kGardenTrees, kBoat, kPier, kPlant
};
// clang-format on

// Value noise in [0, 65535]: hashed lattice values every `cell` blocks, smoothstep-blended in
// 16.16 fixed point (floats could round differently under another compiler's contraction).
int valueNoise(uint32_t seed, uint32_t stream, int x, int z, int cell) {
  const int cx = floorDiv(x, cell), cz = floorDiv(z, cell);
  auto smooth = [](int64_t t) { return (t * t * (3 * 65536 - 2 * t)) >> 32; };
  const int64_t sx = smooth(int64_t(x - cx * cell) * 65536 / cell);
  const int64_t sz = smooth(int64_t(z - cz * cell) * 65536 / cell);
  auto at = [&](int i, int k) -> int64_t { return hash(seed, stream, cx + i, cz + k) >> 16; };
  const int64_t top = at(0, 0) + (((at(1, 0) - at(0, 0)) * sx) >> 16);
  const int64_t bottom = at(0, 1) + (((at(1, 1) - at(0, 1)) * sx) >> 16);
  return int(top + (((bottom - top) * sz) >> 16));
}

int fractalNoise(uint32_t seed, uint32_t stream, int x, int z) {
  const int sum = 4 * valueNoise(seed, stream, x, z, 64) +
                  2 * valueNoise(seed, stream + 100, x, z, 32) +
                  valueNoise(seed, stream + 200, x, z, 16);
  return sum / 7;
}

// ---------------------------------------------------------------------------------------------
// Blocks and the atlas tiles their faces show.

// clang-format off
enum Block : uint8_t {
  kAir, kWater, kGlass, kLeaves,  // see-through: the faces behind them stay
  kGrass, kDirt, kStone, kSand, kGravel, kCobble, kPlanks, kBrick, kStoneBrick, kPlaster,
  kTimber, kRoofRed, kRoofSlate, kLog, kWool, kBlockCount
};
// clang-format on
bool opaque(uint8_t b) { return b >= kGrass; }

// clang-format off
enum Tile : uint8_t {
  kTileGrassTop, kTileGrassSide, kTileDirt, kTileStone, kTileSand, kTileGravel, kTileCobble,
  kTilePlanks, kTileBrick, kTileStoneBrick, kTilePlaster, kTileTimber, kTileRoofRed,
  kTileRoofSlate, kTileLogSide, kTileLogTop, kTileWool, kTileDoorLower, kTileDoorUpper,
  kTileWater, kTileGlass, kTileLeaves, kTileTallGrass, kTilePoppy, kTileDandelion, kTileLantern,
  kTileCount
};
// clang-format on
constexpr int kTilePixels = 16, kAtlasTiles = 16, kAtlasPixels = kTilePixels * kAtlasTiles;

struct BlockTiles {
  uint8_t top, side, bottom;
};
constexpr BlockTiles kBlockTiles[kBlockCount] = {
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
constexpr int kStep[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
// Corners of each face as offsets from the block's minimum corner, counter-clockwise seen from
// outside, starting bottom-left with the texture's up along +Y on the sides and -Z on top.
constexpr int kCorners[6][4][3] = {
    {{1, 0, 1}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}},  // +X
    {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}},  // -X
    {{0, 1, 1}, {1, 1, 1}, {1, 1, 0}, {0, 1, 0}},  // +Y
    {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}},  // -Y
    {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},  // +Z
    {{1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {1, 1, 0}},  // -Z
};

// The MTL materials, in the order each object lists its faces.
enum CityMaterial : uint8_t { kMatBlocks, kMatWater, kMatGlass, kMatLeaves, kMaterialCount };
constexpr const char* kMaterialNames[kMaterialCount] = {"blocks", "water", "glass", "leaves"};
CityMaterial materialOf(uint8_t b) {
  return b == kWater ? kMatWater : b == kGlass ? kMatGlass : b == kLeaves ? kMatLeaves : kMatBlocks;
}

// Whether block `self` shows its face toward `next`: opaque faces show wherever they can be seen
// through; water only at its surface (water against glass or leaves is hidden either way);
// glass and leaves against air, water and each other, but not against their own kind.
bool facesToward(uint8_t self, uint8_t next) {
  if (opaque(self)) return !opaque(next);
  if (self == kWater) return next == kAir;
  return !opaque(next) && next != self;
}

// ---------------------------------------------------------------------------------------------
// The voxel grid: one byte per block, columns contiguous so a column scan is sequential.

constexpr int kHeight = 64;  // church spires top out at y = 52
constexpr int kSea = 12;     // the top water block; the water surface is the plane y = kSea + 1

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

// ---------------------------------------------------------------------------------------------
// Terrain: rolling hills, a sea toward the +x+z corner whose coast wiggles, sand under water.

void buildTerrain(VoxelWorld& world, uint32_t seed) {
  const int w = world.width(), d = world.depth();
  // The coast wiggles by up to 12 blocks, less on a tiny map so its sea never vanishes.
  const int wiggle = std::clamp((w + d) / 40, 1, 12);
  for (int z = 0; z < d; ++z) {
    for (int x = 0; x < w; ++x) {
      // Signed distance to the coast in blocks (positive: seaward): the diagonal x + z = 0.7 of
      // the span, divided by sqrt(2) (1000/1414), bent by two octaves of noise.
      int sea = (x + z - (w + d) * 7 / 10) * 1000 / 1414;
      sea += (valueNoise(seed, kCoast, x, z, 48) - 32768) * wiggle / 32768;
      sea += (valueNoise(seed, kCoastDetail, x, z, 12) - 32768) * 3 / 32768;
      int top;
      if (sea > 0) {
        top = kSea - 1 - std::min(9, sea / 3) - int(hash(seed, kSeabed, x, z) % 4 == 0);
        for (int y = 0; y <= top; ++y) world.set(x, y, z, y >= top - 1 ? kSand : kStone);
        for (int y = top + 1; y <= kSea; ++y) world.set(x, y, z, kWater);
        world.flags(x, z) |= kSeaColumn;
      } else {
        // Hills up to 10 blocks, ramped up from the shore so the coast is low.
        const int hill = fractalNoise(seed, kHills, x, z) * 11 / 65536;
        top = kSea + 1 + std::min(hill, -sea / 2);
        for (int y = 0; y <= top; ++y)
          world.set(x, y, z, y == top ? kGrass : y >= top - 3 ? kDirt : kStone);
      }
      world.ground(x, z) = top;
    }
  }
}

// A stone-brick harbour wall wherever land meets the sea, two blocks above the water.
void buildQuays(VoxelWorld& world) {
  const int w = world.width(), d = world.depth();
  for (int z = 0; z < d; ++z) {
    for (int x = 0; x < w; ++x) {
      if (world.has(x, z, kSeaColumn)) continue;
      bool coast = false;
      for (int dz = -1; dz <= 1; ++dz)
        for (int dx = -1; dx <= 1; ++dx) coast = coast || world.has(x + dx, z + dz, kSeaColumn);
      if (!coast) continue;
      int& top = world.ground(x, z);
      top = std::max(top, kSea + 2);
      for (int y = kSea - 4; y <= kSea + 2; ++y) world.set(x, y, z, kStoneBrick);
      world.flags(x, z) |= kQuay;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The town plan: a grid of 24-block cells, a 3-wide street along two sides of each, the 21 x 21
// inside split into four plots with a house on each corner facing the streets.

constexpr int kCell = 24, kStreetWidth = 3, kCellOffset = 12;  // offset: no street on the edge
// Percent of the free grass columns that grow a plant.
constexpr int kPlantPercent = 55;

int cellOf(int x) { return floorDiv(x + kCellOffset, kCell); }
int cellOrigin(int cell) { return cell * kCell - kCellOffset; }  // its first street column
bool streetAt(int x, int z) {
  return floorMod(x + kCellOffset, kCell) < kStreetWidth ||
         floorMod(z + kCellOffset, kCell) < kStreetWidth;
}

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

struct Footprint {
  int x0, z0, x1, z1;  // inclusive
  int width() const { return x1 - x0 + 1; }
  int depth() const { return z1 - z0 + 1; }
};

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

struct BuildingStyle {
  int storeys = 1, storeyHeight = 4;
  Block wall = kPlanks, frame = kLog, roof = kRoofRed;
  bool doorAtMaxZ = false, chimney = false;
};

// A house: cobblestone foundation to the floor, walls with a frame at the corners and at each
// floor, a window every third block on every storey, a door, plank floors, a stepped gable roof
// over the long axis with an overhang of one and gable walls, maybe a chimney. Returns the y of
// the roof's ridge.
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

// A church: a tall stone nave and a square tower with belfry openings and a stepped spire.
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

// ---------------------------------------------------------------------------------------------
// Meshing: every visible face a quad on lattice corners, corners deduplicated through a hash map.

// A point in sixteenths of a block packed as x:21 | z:21 | y:21 bits (the scale limit keeps
// x and z far below 2^21 / 16 blocks).
uint64_t packPoint(int x, int y, int z) {
  return (uint64_t(x) << 42) | (uint64_t(z) << 21) | uint64_t(y);
}

// Open addressing with linear probing in flat arrays (12 bytes a slot, at most half full): at
// scale 1, 3.3 M points in 8 M slots, 100 MB, with no allocation per point.
class PointIndex {
 public:
  explicit PointIndex(size_t expected) {
    size_t capacity = 1024;
    while (capacity < expected * 2) capacity *= 2;
    slots_.assign(capacity, 0);
    values_.assign(capacity, 0);
    points_.reserve(expected);
  }
  uint32_t indexOf(uint64_t point) {
    if ((points_.size() + 1) * 2 > slots_.size()) grow();
    const uint64_t key = point + 1;  // 0 marks an empty slot
    for (size_t i = mix64(point) & (slots_.size() - 1);; i = (i + 1) & (slots_.size() - 1)) {
      if (slots_[i] == key) return values_[i];
      if (slots_[i] == 0) {
        slots_[i] = key;
        values_[i] = uint32_t(points_.size());
        points_.push_back(point);
        return values_[i];
      }
    }
  }
  // The points in index order (the order of first use).
  std::vector<uint64_t> takePoints() { return std::move(points_); }

 private:
  void grow() {
    std::vector<uint64_t> old = std::move(slots_);
    slots_.assign(old.size() * 2, 0);
    values_.assign(old.size() * 2, 0);
    const size_t mask = slots_.size() - 1;
    for (uint32_t v = 0; v < points_.size(); ++v) {
      size_t i = mix64(points_[v]) & mask;
      while (slots_[i]) i = (i + 1) & mask;
      slots_[i] = points_[v] + 1;
      values_[i] = v;
    }
  }
  std::vector<uint64_t> slots_;
  std::vector<uint32_t> values_;
  std::vector<uint64_t> points_;
};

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

// Stage names are compared by pointer in ProgressThrottle: one constant each.
constexpr const char* kStageBuild = "build";
constexpr const char* kStageGenerate = "generate";
constexpr const char* kStageWrite = "write";

constexpr int kObjectTile = 64;  // blocks per object side: ~30k quads each at scale 1

// One face of the box [lo, hi] (sixteenths), corners as kCorners orders them.
Quad boxFace(PointIndex& index, const int lo[3], const int hi[3], int dir, uint8_t tile) {
  Quad q;
  for (int c = 0; c < 4; ++c) {
    const int* o = kCorners[dir][c];
    q.corner[c] =
        index.indexOf(packPoint(o[0] ? hi[0] : lo[0], o[1] ? hi[1] : lo[1], o[2] ? hi[2] : lo[2]));
  }
  q.tile = tile;
  q.direction = uint8_t(dir);
  return q;
}

// The diagonal normals of plant crosses, after the six axis directions.
enum Diagonal : uint8_t { kPosXPosZ = 6, kNegXNegZ, kPosXNegZ, kNegXPosZ, kNormalCount };

// A plant: two diagonal planes through the block, each written with both windings so it shows
// from every side without a two-sided material (MTL has none).
void crossFaces(PointIndex& index, const Detail& d, std::vector<Quad>& out) {
  const int x0 = d.lo[0], x1 = d.hi[0], z0 = d.lo[2], z1 = d.hi[2], y0 = d.lo[1], y1 = d.hi[1];
  // Bottom-left to top-left of each plane, counter-clockwise seen from the first normal.
  const int planes[2][4][2] = {{{x0, z0}, {x1, z1}, {x1, z1}, {x0, z0}},
                               {{x1, z0}, {x0, z1}, {x0, z1}, {x1, z0}}};
  const uint8_t normals[2][2] = {{kNegXPosZ, kPosXNegZ}, {kNegXNegZ, kPosXPosZ}};
  for (int p = 0; p < 2; ++p) {
    uint32_t c[4];
    for (int i = 0; i < 4; ++i)
      c[i] = index.indexOf(packPoint(planes[p][i][0], i < 2 ? y0 : y1, planes[p][i][1]));
    out.push_back({{c[0], c[1], c[2], c[3]}, d.tile, normals[p][0]});
    out.push_back({{c[1], c[0], c[3], c[2]}, d.tile, normals[p][1]});
  }
}

CityMesh meshWorld(const VoxelWorld& world, ProgressThrottle& progress) {
  const int w = world.width(), d = world.depth();
  // Per column: the highest non-air block and the height up to which it is solid from the
  // bottom; a block can only show a face between the lowest such height around it and the top.
  std::vector<int> top(size_t(w) * d), solid(size_t(w) * d);
  for (int z = 0; z < d; ++z) {
    for (int x = 0; x < w; ++x) {
      const uint8_t* c = world.columnBlocks(x, z);
      int t = kHeight - 1, s = 0;
      while (t >= 0 && c[t] == kAir) --t;
      while (s < kHeight && opaque(c[s])) ++s;
      top[size_t(z) * w + x] = t;
      solid[size_t(z) * w + x] = s;
    }
  }
  auto solidAt = [&](int x, int z) { return world.inside(x, z) ? solid[size_t(z) * w + x] : 0; };

  CityMesh mesh;
  const size_t columns = size_t(w) * d;
  PointIndex index(columns * 9);  // measured: ~9 points per column
  mesh.quads.reserve(columns * 8);
  std::array<std::vector<Quad>, kMaterialCount> pending;
  const int tilesX = (w + kObjectTile - 1) / kObjectTile,
            tilesZ = (d + kObjectTile - 1) / kObjectTile;
  std::vector<std::vector<uint32_t>> detailsOfTile(size_t(tilesX) * tilesZ);
  for (uint32_t i = 0; i < world.details().size(); ++i) {
    const Detail& detail = world.details()[i];
    detailsOfTile[size_t(detail.z / kObjectTile) * tilesX + detail.x / kObjectTile].push_back(i);
  }
  for (int tz = 0; tz < tilesZ; ++tz) {
    for (int tx = 0; tx < tilesX; ++tx) {
      for (auto& p : pending) p.clear();
      for (int z = tz * kObjectTile; z < std::min(d, (tz + 1) * kObjectTile); ++z) {
        for (int x = tx * kObjectTile; x < std::min(w, (tx + 1) * kObjectTile); ++x) {
          const uint8_t* column = world.columnBlocks(x, z);
          const int from = std::min({solid[size_t(z) * w + x] - 1, solidAt(x + 1, z),
                                     solidAt(x - 1, z), solidAt(x, z + 1), solidAt(x, z - 1)});
          for (int y = std::max(0, from); y <= top[size_t(z) * w + x]; ++y) {
            const uint8_t b = column[y];
            if (b == kAir) continue;
            for (int dir = 0; dir < 6; ++dir) {
              const int* s = kStep[dir];
              if (!facesToward(b, world.get(x + s[0], y + s[1], z + s[2]))) continue;
              const BlockTiles& t = kBlockTiles[b];
              const uint8_t tile = dir == kPosY ? t.top : dir == kNegY ? t.bottom : t.side;
              const int lo[3] = {x * 16, y * 16, z * 16},
                        hi[3] = {lo[0] + 16, lo[1] + 16, lo[2] + 16};
              pending[materialOf(b)].push_back(boxFace(index, lo, hi, dir, tile));
            }
          }
        }
      }
      for (uint32_t i : detailsOfTile[size_t(tz) * tilesX + tx]) {
        const Detail& detail = world.details()[i];
        if (detail.kind == Detail::kCross) {
          crossFaces(index, detail, pending[kMatLeaves]);
          continue;
        }
        const CityMaterial material = detail.kind == Detail::kPane ? kMatGlass : kMatBlocks;
        for (int dir = 0; dir < 6; ++dir)
          if (!(detail.hidden & (1 << dir)))
            pending[material].push_back(boxFace(index, detail.lo, detail.hi, dir, detail.tile));
      }
      CityObject object{tx, tz, {}};
      for (int m = 0; m < kMaterialCount; ++m) {
        object.count[m] = pending[m].size();
        mesh.quads.insert(mesh.quads.end(), pending[m].begin(), pending[m].end());
      }
      mesh.objects.push_back(object);
      progress.report(kStageGenerate, uint64_t(tz) * tilesX + tx + 1, uint64_t(tilesX) * tilesZ,
                      "tiles");
    }
  }
  mesh.points = index.takePoints();
  return mesh;
}

// Railings along the harbour wall's water side, except where a street or pier meets it.
void railQuays(VoxelWorld& world) {
  for (int z = 0; z < world.depth(); ++z) {
    for (int x = 0; x < world.width(); ++x) {
      if (!world.has(x, z, kQuay) || world.has(x, z, kStreet)) continue;
      bool water = false, pier = false;
      for (const auto& [dx, dz] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        water = water || world.has(x + dx, z + dz, kSeaColumn);
        pier = pier || world.has(x + dx, z + dz, kPierColumn);
      }
      if (water && !pier) world.flags(x, z) |= kFence;
    }
  }
}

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

// Builds the whole town in plan order: terrain, harbour walls, streets and piers, the cells'
// buildings, parks and trees, then boats in the free water.
void buildWorld(VoxelWorld& world, uint32_t seed, ProgressThrottle& progress) {
  constexpr uint64_t kSteps = 4;
  buildTerrain(world, seed);
  progress.report(kStageBuild, 1, kSteps, "steps");
  buildQuays(world);
  buildStreets(world, seed);
  progress.report(kStageBuild, 2, kSteps, "steps");
  for (int cz = cellOf(0); cz <= cellOf(world.depth() - 1); ++cz)
    for (int cx = cellOf(0); cx <= cellOf(world.width() - 1); ++cx) buildCell(world, cx, cz, seed);
  progress.report(kStageBuild, 3, kSteps, "steps");
  launchBoats(world, seed);
  railQuays(world);
  addDetails(world, seed, kPlantPercent);
  // A later building may have filled a window or door opening: its model would be hidden.
  auto buried = [&](const Detail& d) {
    return world.get(d.lo[0] / 16, d.lo[1] / 16, d.lo[2] / 16) != kAir;
  };
  auto& details = world.details();
  details.erase(std::remove_if(details.begin(), details.end(), buried), details.end());
  progress.report(kStageBuild, 4, kSteps, "steps");
}

// ---------------------------------------------------------------------------------------------
// The atlas: 16 x 16-texel tiles drawn from integer noise. It does not depend on the city's
// seed: it is the town's texture pack.

constexpr uint32_t kAtlasSeed = 0x7EA4D409u;

struct Texel {
  int r, g, b, a = 255;
};
Texel tone(int r, int g, int b, int delta, int a = 255) {
  auto c = [](int v) { return std::clamp(v, 0, 255); };
  return {c(r + delta), c(g + delta), c(b + delta), a};
}
int jitter(uint32_t h, int amplitude) { return int(h % uint32_t(2 * amplitude + 1)) - amplitude; }

// Value noise in [0, 255] that wraps at the tile's edge, so neighbouring blocks show no seam.
int tileNoise(int tile, int salt, int x, int y, int cell) {
  const int periods = kTilePixels / cell, cx = x / cell, cy = y / cell;
  const int fx = x % cell, fy = y % cell;
  auto at = [&](int i, int k) {
    return int(hash(kAtlasSeed + salt, tile, (cx + i) % periods, (cy + k) % periods) >> 24);
  };
  return (at(0, 0) * (cell - fx) * (cell - fy) + at(1, 0) * fx * (cell - fy) +
          at(0, 1) * (cell - fx) * fy + at(1, 1) * fx * fy) /
         (cell * cell);
}

Texel dirtTexel(uint32_t n) {
  const int speck = (n >> 8) % 9 == 0 ? -26 : (n >> 8) % 13 == 0 ? 18 : 0;
  return tone(134, 96, 67, jitter(n, 12) + speck);
}

Texel drawTexel(int tile, int x, int y) {
  const uint32_t n = hash(kAtlasSeed, tile, x, y);
  const bool border = x == 0 || y == 0 || x == kTilePixels - 1 || y == kTilePixels - 1;
  switch (tile) {
    case kTileGrassTop:
      return tone(96, 160, 56, jitter(n, 16) + ((n >> 8) % 7 == 0 ? -22 : 0));
    case kTileGrassSide: {
      const int fringe = 3 + int(hash(kAtlasSeed + 1, tile, x) % 3);
      return y < fringe ? tone(96, 160, 56, jitter(n, 14)) : dirtTexel(n);
    }
    case kTileDirt:
      return dirtTexel(n);
    case kTileStone:
      return tone(128, 128, 128, (tileNoise(tile, 0, x, y, 4) - 128) / 5 + jitter(n, 7));
    case kTileSand:
      return tone(219, 207, 161, jitter(n, 9) + ((n >> 8) % 11 == 0 ? -18 : 0));
    case kTileGravel: {
      static constexpr int kShades[4] = {22, -4, -24, 38};
      return tone(128, 120, 118,
                  kShades[hash(kAtlasSeed, tile, x / 2, y / 2 + 99) % 4] + jitter(n, 6));
    }
    case kTileCobble: {
      const int row = y / 4, stone = (x + row * 3) / 5;
      if (y % 4 == 0 || (x + row * 3) % 5 == 0) return tone(78, 78, 78, jitter(n, 6));
      return tone(132, 132, 132,
                  jitter(hash(kAtlasSeed, tile, stone, row + 50), 20) + jitter(n, 6) +
                      (y % 4 == 1 ? 10 : 0));
    }
    case kTilePlanks: {
      const int row = y / 4;
      if (y % 4 == 3) return tone(118, 92, 54, jitter(n, 5));
      const int joint = x == (row * 7 + 3) % kTilePixels ? -30 : 0;
      return tone(162, 130, 78, jitter(hash(kAtlasSeed, tile, row, 77), 10) + jitter(n, 7) + joint);
    }
    case kTileBrick: {
      const int row = y / 4, shifted = x + (row % 2) * 4;
      if (y % 4 == 3 || shifted % 8 == 7) return tone(184, 180, 172, jitter(n, 6));
      return tone(150, 72, 56, jitter(n, 9) + jitter(hash(kAtlasSeed, tile, shifted / 8, row), 10));
    }
    case kTileStoneBrick: {
      const int row = y / 8;
      if (y % 8 == 7 || (x + row * 8) % 16 == 15) return tone(92, 92, 92, jitter(n, 5));
      return tone(126, 126, 126, jitter(n, 8) + (y % 8 == 0 ? 12 : 0));
    }
    case kTilePlaster:
      return tone(226, 219, 198, jitter(n, 5) + (tileNoise(tile, 0, x, y, 4) - 128) / 20);
    case kTileTimber:
      if (x % 4 == 3) return tone(70, 46, 26, jitter(n, 5));
      return tone(98, 68, 40, jitter(n, 6) + jitter(hash(kAtlasSeed, tile, x / 4, 5), 8));
    case kTileRoofRed:
    case kTileRoofSlate: {
      const int shifted = x + ((y / 4) % 2) * 2;
      const int shade = y % 4 == 3 ? -35 : shifted % 4 == 0 ? -22 : y % 4 == 0 ? 12 : 0;
      return tile == kTileRoofRed ? tone(166, 64, 48, shade + jitter(n, 8))
                                  : tone(74, 82, 98, shade + jitter(n, 6));
    }
    case kTileLogSide:
      return tone(102, 80, 48,
                  jitter(hash(kAtlasSeed, tile, x, 3), 14) + jitter(n, 6) + (x % 4 == 0 ? -20 : 0));
    case kTileLogTop: {
      if (border) return tone(102, 80, 48, jitter(n, 8));
      const int d2 = (2 * x - 15) * (2 * x - 15) + (2 * y - 15) * (2 * y - 15);
      int r = 0;
      while ((r + 1) * (r + 1) <= d2) ++r;  // integer sqrt: no float rounding
      return tone(182, 148, 92, ((r / 2) % 3 == 0 ? -28 : 0) + jitter(n, 6));
    }
    case kTileWool:
      return tone(234, 236, 236, jitter(n, 5) + ((x + y) % 4 == 0 ? -6 : 0));
    case kTileDoorLower:
    case kTileDoorUpper: {
      const bool upper = tile == kTileDoorUpper;
      if (x == 0 || x == 15 || (upper ? y == 0 : y == 15)) return tone(72, 50, 30, jitter(n, 5));
      if (upper && x >= 3 && x <= 12 && y >= 3 && y <= 10) {
        if (x == 7 || x == 8 || y == 6 || y == 7) return tone(72, 50, 30, jitter(n, 5));
        return tone(176, 206, 220, jitter(n, 6));
      }
      if (!upper && x >= 11 && x <= 12 && y >= 1 && y <= 2) return tone(48, 48, 52, 0);
      return tone(140, 104, 62, jitter(n, 7) + (x % 5 == 0 ? -24 : 0));
    }
    case kTileWater: {
      const int wave = (tileNoise(tile, 0, x, y, 4) - 128) / 6;
      const int crest = tileNoise(tile, 1, x, y, 8) > 190 ? 26 : 0;
      return tone(44, 86, 196, wave + crest + jitter(n, 5));
    }
    case kTileGlass:
      if (border) return tone(222, 236, 240, jitter(n, 4));
      if ((x - y + 16) % 16 == 4 || (x - y + 16) % 16 == 5) return tone(236, 245, 250, 0, 150);
      return tone(180, 214, 230, jitter(n, 4), 70);
    case kTileTallGrass:
    case kTilePoppy:
    case kTileDandelion: {
      // Plants are cut out of a transparent ground; its colour is grass, for renderers that do
      // not test alpha (they show a green tuft).
      const Texel clear = tone(70, 120, 40, 0, 0);
      if (tile == kTileTallGrass) {
        const uint32_t blade = hash(kAtlasSeed + 2, tile, x);
        const int height = 5 + int(blade % 10);
        if (blade % 4 == 0 || kTilePixels - 1 - y >= height) return clear;
        return tone(84, 150, 48, jitter(n, 14) - (kTilePixels - 1 - y) * 2);
      }
      const int dx = 2 * x - 15, dy = 2 * y - 10;
      const int head = dx * dx + dy * dy;
      if (head <= 4) return tone(60, 40, 20, 0);
      if (head <= (tile == kTilePoppy ? 40 : 26))
        return tile == kTilePoppy ? tone(200, 30, 30, jitter(n, 12))
                                  : tone(240, 210, 40, jitter(n, 10));
      if ((x == 7 || x == 8) && y >= 8) return tone(60, 120, 40, jitter(n, 8));
      if ((y == 11 && (x == 5 || x == 6)) || (y == 12 && (x == 9 || x == 10)))
        return tone(64, 132, 44, jitter(n, 8));
      return clear;
    }
    case kTileLantern:
      if (border || x == 8 || y == 4) return tone(50, 50, 56, jitter(n, 4));
      return tone(250, 200, 90, jitter(n, 10));
    case kTileLeaves:
      // Holes are transparent (for alpha-tested renderers) in a dark leaf colour (for others).
      if ((n >> 12) % 7 == 0) return tone(34, 72, 22, 0, 0);
      return tone(56, 116, 36, jitter(n, 24));
    default:
      return tone(128, 128, 128, 0);  // unused tiles: neutral, so mip levels stay neutral
  }
}

Image drawAtlas() {
  Image atlas;
  atlas.width = atlas.height = kAtlasPixels;
  atlas.pixels.resize(size_t(kAtlasPixels) * kAtlasPixels * 4);
  for (int py = 0; py < kAtlasPixels; ++py) {
    for (int px = 0; px < kAtlasPixels; ++px) {
      const int tile = (py / kTilePixels) * kAtlasTiles + px / kTilePixels;
      const Texel t = drawTexel(tile < kTileCount ? tile : -1, px % kTilePixels, py % kTilePixels);
      uint8_t* p = &atlas.pixels[(size_t(py) * kAtlasPixels + px) * 4];
      p[0] = uint8_t(t.r);
      p[1] = uint8_t(t.g);
      p[2] = uint8_t(t.b);
      p[3] = uint8_t(t.a);
    }
  }
  return atlas;
}

// ---------------------------------------------------------------------------------------------
// Text: integers formatted by hand into a large buffer, written in 4 MiB blocks.

char* putUint(char* p, uint64_t v) {
  char digits[20];
  int n = 0;
  do {
    digits[n++] = char('0' + v % 10);
    v /= 10;
  } while (v);
  while (n) *p++ = digits[--n];
  return p;
}
uint64_t uintLength(uint64_t v) {
  uint64_t n = 1;
  while (v >= 10) v /= 10, ++n;
  return n;
}

// n / 512 in [0, 1] written exactly: every such value has at most 9 decimals (1/512 = 0.001953125).
std::string fraction512(int n) {
  if (n <= 0) return "0";
  if (n >= 512) return "1";
  std::string digits = std::to_string(uint64_t(n) * 1953125u);
  digits.insert(0, 9 - digits.size(), '0');
  while (digits.back() == '0') digits.pop_back();
  return "0." + digits;
}

// Sixteenths of a block as exact decimals: "12", "-3.5", "0.0625" (every k/16 has at most four
// decimals, so the text is exact and needs no float formatting).
constexpr const char* kSixteenths[16] = {"",  "0625", "125", "1875", "25", "3125", "375", "4375",
                                         "5", "5625", "625", "6875", "75", "8125", "875", "9375"};
char* putSixteenths(char* p, int64_t v) {
  if (v < 0) *p++ = '-';
  const uint64_t a = uint64_t(v < 0 ? -v : v);
  p = putUint(p, a / 16);
  if (const char* f = kSixteenths[a % 16]; *f) {
    *p++ = '.';
    while (*f) *p++ = *f++;
  }
  return p;
}
uint64_t sixteenthsLength(int64_t v) {
  const uint64_t a = uint64_t(v < 0 ? -v : v);
  return (v < 0) + uintLength(a / 16) + (a % 16 ? 1 + std::strlen(kSixteenths[a % 16]) : 0);
}

// The vertex written for a point, in sixteenths: x and z centred on the town, y up from its
// floor.
struct PointText {
  int64_t x, y, z;
};
PointText pointText(uint64_t point, int width, int depth) {
  const int64_t mask = (int64_t(1) << 21) - 1;
  return {int64_t(point >> 42) - width / 2 * 16, int64_t(point & mask),
          int64_t((point >> 21) & mask) - depth / 2 * 16};
}
uint64_t vertexLineLength(const PointText& p) {  // "v x y z\n"
  return 5 + sixteenthsLength(p.x) + sixteenthsLength(p.y) + sixteenthsLength(p.z);
}
// A corner's texcoord index: four per tile, in corner order.
uint64_t texcoordIndex(const Quad& q, int c) { return uint64_t(q.tile) * 4 + c + 1; }
uint64_t faceLineLength(const Quad& q) {
  uint64_t n = 2;  // "f" and "\n"
  for (int c = 0; c < 4; ++c)
    n += 3 + uintLength(q.corner[c] + 1ull) + uintLength(texcoordIndex(q, c)) +
         uintLength(q.direction + 1u);
  return n;
}

class BlockWriter {
 public:
  BlockWriter(AtomicFileWriter& file, ProgressThrottle& progress, uint64_t total)
      : file_(file), progress_(progress), total_(total), buffer_(kBlock + kLine) {}
  // Room for one line of at most kLine bytes; hand back its end to advance().
  char* line() {
    if (used_ > kBlock) flush();
    return buffer_.data() + used_;
  }
  void advance(char* end) { used_ = size_t(end - buffer_.data()); }
  void text(const std::string& s) {
    if (s.size() <= kLine) {
      char* p = line();
      std::memcpy(p, s.data(), s.size());
      advance(p + s.size());
      return;
    }
    flush();
    file_.write(s);
    written_ += s.size();
  }
  void flush() {
    file_.write(buffer_.data(), used_);
    written_ += used_;
    used_ = 0;
    progress_.report(kStageWrite, written_, total_, "bytes");
  }
  uint64_t written() const { return written_; }

 private:
  static constexpr size_t kBlock = size_t(4) << 20, kLine = 256;
  AtomicFileWriter& file_;
  ProgressThrottle& progress_;
  uint64_t total_, written_ = 0;
  std::vector<char> buffer_;
  size_t used_ = 0;
};

std::string objectLine(const CityObject& o) {
  return "o tile_" + std::to_string(o.tileX) + "_" + std::to_string(o.tileZ) + "\n";
}
std::string usemtlLine(int m) { return std::string("usemtl ") + kMaterialNames[m] + "\n"; }

bool writeObj(const std::string& path, const CityMesh& mesh, int width, int depth, uint32_t seed,
              ProgressThrottle& progress, uint64_t& bytes, std::string& error) {
  std::string header = "# Teardrop generated city (teardrop gen-city): seed " +
                       std::to_string(seed) + ", " + std::to_string(width) + " x " +
                       std::to_string(depth) + " blocks\n";
  header += "# 1 unit = 1 block, +Y up; each face a quad, counter-clockwise seen from outside\n";
  header += "# " + std::to_string(mesh.points.size()) + " positions, " +
            std::to_string(mesh.quads.size()) + " quads (" + std::to_string(mesh.quads.size() * 2) +
            " triangles), " + std::to_string(int(kMaterialCount)) + " materials, " +
            std::to_string(mesh.objects.size()) + " objects\n";
  header += "mtllib city.mtl\n";
  std::string attributes;
  for (int t = 0; t < kTileCount; ++t) {
    // Inset by half a texel so that filtering never reaches the neighbouring tile; the atlas's
    // top row is v = 1 (OBJ's v points up).
    const int c = t % kAtlasTiles, r = t / kAtlasTiles;
    const std::string u0 = fraction512(32 * c + 1), u1 = fraction512(32 * c + 31);
    const std::string vTop = fraction512(511 - 32 * r), vBottom = fraction512(481 - 32 * r);
    attributes += "vt " + u0 + " " + vBottom + "\nvt " + u1 + " " + vBottom + "\nvt " + u1 + " " +
                  vTop + "\nvt " + u0 + " " + vTop + "\n";
  }
  for (const auto& s : kStep)
    attributes += "vn " + std::to_string(s[0]) + " " + std::to_string(s[1]) + " " +
                  std::to_string(s[2]) + "\n";
  attributes +=
      "vn 0.7071068 0 0.7071068\nvn -0.7071068 0 -0.7071068\n"  // the Diagonal order
      "vn 0.7071068 0 -0.7071068\nvn -0.7071068 0 0.7071068\n";

  // The exact size first, so progress has a total and the stats need no second look.
  uint64_t total = header.size() + attributes.size();
  for (uint64_t p : mesh.points) total += vertexLineLength(pointText(p, width, depth));
  for (const Quad& q : mesh.quads) total += faceLineLength(q);
  for (const CityObject& o : mesh.objects) {
    total += objectLine(o).size();
    for (int m = 0; m < kMaterialCount; ++m)
      if (o.count[m]) total += usemtlLine(m).size();
  }

  AtomicFileWriter file(path);
  BlockWriter out(file, progress, total);
  out.text(header);
  for (uint64_t point : mesh.points) {
    const PointText v = pointText(point, width, depth);
    char* p = out.line();
    *p++ = 'v';
    *p++ = ' ';
    p = putSixteenths(p, v.x);
    *p++ = ' ';
    p = putSixteenths(p, v.y);
    *p++ = ' ';
    p = putSixteenths(p, v.z);
    *p++ = '\n';
    out.advance(p);
  }
  out.text(attributes);
  const Quad* q = mesh.quads.data();
  for (const CityObject& o : mesh.objects) {
    out.text(objectLine(o));
    for (int m = 0; m < kMaterialCount; ++m) {
      if (!o.count[m]) continue;
      out.text(usemtlLine(m));
      for (uint64_t i = 0; i < o.count[m]; ++i, ++q) {
        char* p = out.line();
        *p++ = 'f';
        for (int c = 0; c < 4; ++c) {
          *p++ = ' ';
          p = putUint(p, q->corner[c] + 1ull);
          *p++ = '/';
          p = putUint(p, texcoordIndex(*q, c));
          *p++ = '/';
          p = putUint(p, q->direction + 1u);
        }
        *p++ = '\n';
        out.advance(p);
      }
    }
  }
  out.flush();
  bytes = out.written();
  return file.commit(error);
}

std::string mtlText() {
  struct Look {
    const char* kd;
    const char* ks;
    int ns;
    const char* d;
    int illum;
  };
  // Water and glass: tinted, glossy and partly transparent; blocks and leaves: matte atlas.
  const Look looks[kMaterialCount] = {{"1 1 1", "0 0 0", 1, "1", 1},
                                      {"0.55 0.7 1", "0.6 0.6 0.6", 200, "0.8", 2},
                                      {"0.85 0.95 1", "0.8 0.8 0.8", 400, "0.5", 2},
                                      {"1 1 1", "0 0 0", 1, "1", 1}};
  std::string s = "# Teardrop generated city: the materials of city.obj, one atlas for all\n";
  for (int m = 0; m < kMaterialCount; ++m) {
    const Look& l = looks[m];
    s += std::string("\nnewmtl ") + kMaterialNames[m] + "\nKa 0.2 0.2 0.2\nKd " + l.kd + "\nKs " +
         l.ks + "\nNs " + std::to_string(l.ns) + "\nd " + l.d + "\nillum " +
         std::to_string(l.illum) + "\nmap_Kd city_atlas.png\n";
  }
  return s;
}

// The side, in blocks, of a scale-1 town: tuned so that it has Rungholt's counts.
constexpr double kFullScaleSide = 612.0;

int citySide(double scale) {
  return std::max(8, int(std::lround(kFullScaleSide * std::sqrt(scale))));
}

}  // namespace

bool generateCity(const CityOptions& options, const std::string& outDir, CityStats* stats,
                  std::string& error, const ProgressCallback& progress) {
  const int64_t start = monotonicNs();
  if (!(options.scale > 0.0 && options.scale <= kMaxCityScale)) {  // NaN fails too
    char text[64];
    std::snprintf(text, sizeof text, "%g", options.scale);
    error = std::string("city scale must be a number in (0, 16], not ") + text;
    return false;
  }
  if (outDir.empty()) {
    error = "no output directory for the city";
    return false;
  }
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(outDir, ec);
  if (ec) {
    error = "cannot create directory '" + outDir + "': " + ec.message();
    return false;
  }
  if (!fs::is_directory(outDir, ec)) {
    error = "cannot write the city into '" + outDir + "': not a directory";
    return false;
  }

  ProgressThrottle throttle(progress);
  const int side = citySide(options.scale);
  CityMesh mesh;
  {
    VoxelWorld world(side, side);
    buildWorld(world, options.seed, throttle);
    mesh = meshWorld(world, throttle);
  }  // the grid goes before the text is written

  const fs::path dir(outDir);
  if (!writePng((dir / "city_atlas.png").string(), drawAtlas(), error)) return false;
  AtomicFileWriter mtl((dir / "city.mtl").string());
  mtl.write(mtlText());
  if (!mtl.commit(error)) return false;
  uint64_t bytes = 0;
  if (!writeObj((dir / "city.obj").string(), mesh, side, side, options.seed, throttle, bytes,
                error))
    return false;

  if (stats) {
    stats->positions = mesh.points.size();
    stats->texcoords = uint64_t(kTileCount) * 4;
    stats->normals = kNormalCount;
    stats->faces = mesh.quads.size();
    stats->triangles = stats->faces * 2;
    stats->objBytes = bytes;
    stats->materials = kMaterialCount;
    stats->objects = int(mesh.objects.size());
    stats->widthBlocks = stats->depthBlocks = side;
    stats->milliseconds = double(monotonicNs() - start) / 1e6;
  }
  return true;
}

}  // namespace td
