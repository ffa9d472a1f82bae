#pragma once
#include <cstdint>
#include <string>

#include "core/Progress.h"

namespace td {

// A Rungholt-class test city, generated instead of downloaded: a Minecraft-like voxel town
// (terrain, sea, streets, houses, church towers, trees, boats, harbour walls) written as a plain
// OBJ of visible unit-cube faces. docs/city.md describes the content and the measured sizes.
struct CityOptions {
  // Scales the town's area: counts grow about linearly with it. 1 is Rungholt's size
  // (~3.3 M positions, ~5.8 M triangles). Must be in (0, kMaxCityScale].
  double scale = 1.0;
  uint32_t seed = 1;
};

// The memory bound: the voxel grid, face list and position map grow with the scale (peak RSS
// 0.22 GB at scale 1, 0.87 GB at 4), so 16 keeps a run within about 3.5 GB.
inline constexpr double kMaxCityScale = 16.0;

struct CityStats {
  uint64_t positions = 0, texcoords = 0, normals = 0;
  uint64_t faces = 0;      // quads, one `f` line each
  uint64_t triangles = 0;  // 2 * faces, what a loader makes of them
  uint64_t objBytes = 0;
  int materials = 0;
  int objects = 0;  // `o` groups: square tiles of the town
  int widthBlocks = 0, depthBlocks = 0;
  double milliseconds = 0;
};

// Writes DIR/city.obj, DIR/city.mtl, DIR/city_atlas.png and DIR/city.view.json (a camera
// standing in a street, city::findStreetView; absent when no street is on land) (creates DIR). Deterministic: the same
// options give byte-identical files on every machine (integer noise and geometry throughout).
// Each file is written to a temporary and renamed, the OBJ last, so a city.obj present means a
// complete set. False with `error` naming the file and the cause.
bool generateCity(const CityOptions& options, const std::string& outDir, CityStats* stats,
                  std::string& error, const ProgressCallback& progress = {});

}  // namespace td
