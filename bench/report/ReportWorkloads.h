#pragma once
// The report's fixed, named workloads: the generated city at a scale, kept in the run's data
// folder (generated once, reused while the engine binary is older), and the named cameras
// every city section uses. Version 1: changing a camera or the seed changes this number and
// the page says so.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ReportSection.h"

namespace td {
class Scene;
}

namespace td::report {

inline constexpr int kWorkloadVersion = 1;

struct CityFiles {
  std::string dir, obj, cache;  // city.obj (+ .mtl, atlas), city.tdmesh (exact encoding)
  glm::vec3 streetEye{0.0f}, streetTarget{0.0f};  // city.view.json
};

// Generates (or reuses) the city at `scale` (seed 1) under run.dataDir/city-SCALE.
bool cityAtScale(const RunSettings& run, double scale, CityFiles& out, std::string& error);

// The named views of a town, from its bounds and street view:
//   street: standing in the street (city.view.json), as the demo starts;
//   above:  above the roofs near one edge, looking down across the town;
//   far:    outside the town, the whole of it in view.
struct NamedView {
  std::string name;
  glm::vec3 eye, target;
};
std::vector<NamedView> cityViews(const CityFiles& city, Scene& scene);
// One of them by name (false for an unknown name).
bool placeCityView(const CityFiles& city, Scene& scene, const std::string& name);

}  // namespace td::report
