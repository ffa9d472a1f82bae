#pragma once
#include <string>

#include <glm/glm.hpp>

#include "citygen/city/VoxelWorld.h"

namespace td::city {

// A camera standing in a street at eye height, looking along it: the view a player of the
// town starts from, and the one the browser benchmark measures (frustum and occlusion culling
// at street level). In the OBJ's coordinates (x and z centred on the town, y up, 1 per block).
struct StreetView {
  glm::vec3 eye{0.0f}, target{0.0f, 0.0f, -1.0f};
  bool found = false;
};

// The street running along z nearest the town's centre, half-way between two crossings (no
// lamp post in the way), looking the way the street stays on land longer. found = false when
// the town has no street on land (a tiny scale under water).
StreetView findStreetView(const VoxelWorld& world);

// {"eye": [x, y, z], "target": [x, y, z]}: what gen-city writes as city.view.json.
std::string streetViewJson(const StreetView& view);

}  // namespace td::city
