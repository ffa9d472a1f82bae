#include "Town.h"

#include <algorithm>

namespace td::city {
namespace {

// Stage names are compared by pointer in ProgressThrottle: one constant each.
constexpr const char* kStageBuild = "build";

// Percent of the free grass columns that grow a plant.
constexpr int kPlantPercent = 55;

}  // namespace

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

}  // namespace td::city
