#include "citygen/city/StreetView.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "citygen/city/Town.h"

namespace td::city {

namespace {
constexpr float kEyeHeight = 1.7f;  // above the street's surface, in blocks (metres)
constexpr int kLookAhead = 48;      // blocks scanned along the street to choose a direction

bool onStreet(const VoxelWorld& w, int x, int z) {
  return w.inside(x, z) && w.has(x, z, kStreet) && !w.has(x, z, kPierColumn) && !w.has(x, z, kSeaColumn);
}
}  // namespace

StreetView findStreetView(const VoxelWorld& world) {
  StreetView best;
  double bestDistance = std::numeric_limits<double>::infinity();
  const double cx = world.width() / 2.0, cz = world.depth() / 2.0;
  for (int x = 0; x < world.width(); ++x) {
    if (floorMod(x + kCellOffset, kCell) != kStreetWidth / 2) continue;  // a street's middle column
    for (int z = 0; z < world.depth(); ++z) {
      if (floorMod(z + kCellOffset, kCell) != kCell / 2) continue;  // between two crossings
      if (!onStreet(world, x, z)) continue;
      const double d = std::hypot(x + 0.5 - cx, z + 0.5 - cz);
      if (d >= bestDistance) continue;
      int ahead[2] = {0, 0};  // street columns towards -z and +z
      for (int k = 0; k < 2; ++k)
        for (int step = 1; step <= kLookAhead && onStreet(world, x, z + (k ? step : -step)); ++step) ++ahead[k];
      const float dir = ahead[1] > ahead[0] ? 1.0f : -1.0f;
      // Block (x, z) spans [x, x+1] before centring; the street's surface is its top.
      const glm::vec3 eye(float(x) + 0.5f - float(world.width() / 2),
                          float(world.ground(x, z) + 1) + kEyeHeight,
                          float(z) + 0.5f - float(world.depth() / 2));
      best.eye = eye;
      best.target = eye + glm::vec3(0.0f, 0.0f, dir * 40.0f);
      best.found = true;
      bestDistance = d;
    }
  }
  return best;
}

std::string streetViewJson(const StreetView& v) {
  char text[256];
  std::snprintf(text, sizeof text, "{\"eye\": [%.2f, %.2f, %.2f], \"target\": [%.2f, %.2f, %.2f]}\n",
                double(v.eye.x), double(v.eye.y), double(v.eye.z), double(v.target.x),
                double(v.target.y), double(v.target.z));
  return text;
}

}  // namespace td::city
