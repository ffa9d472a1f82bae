#include "ReportWorkloads.h"

#include <cstdio>
#include <filesystem>

#include "citygen/CityGenerator.h"
#include "core/JsonReader.h"
#include "builders/BuiltinScenes.h"

namespace fs = std::filesystem;

namespace td::report {
namespace {

bool readVec3(const JsonValue& v, glm::vec3& out) {
  if (v.size() != 3) return false;
  out = glm::vec3(float(v[0].asNumber()), float(v[1].asNumber()), float(v[2].asNumber()));
  return true;
}

}  // namespace

bool cityAtScale(const RunSettings& run, double scale, CityFiles& out, std::string& error) {
  char name[32];
  std::snprintf(name, sizeof name, "city-%g", scale);
  const fs::path base = run.dataDir.empty() ? fs::temp_directory_path() / "teardrop-report" : fs::path(run.dataDir);
  out.dir = (base / name).string();
  out.obj = out.dir + "/city.obj";
  out.cache = out.dir + "/city.tdmesh";
  std::error_code ec;
  if (!fs::exists(out.obj, ec) || !fs::exists(out.dir + "/city.view.json", ec)) {
    fs::create_directories(out.dir, ec);
    CityOptions options;
    options.scale = scale;
    if (!generateCity(options, out.dir, nullptr, error)) return false;
  }
  JsonValue view;
  if (!readJsonFile(out.dir + "/city.view.json", view, error)) return false;
  if (!readVec3(view.get("eye"), out.streetEye) || !readVec3(view.get("target"), out.streetTarget))
    return error = out.dir + "/city.view.json: expected {\"eye\": [x,y,z], \"target\": [x,y,z]}", false;
  return true;
}

std::vector<NamedView> cityViews(const CityFiles& city, Scene& scene) {
  const Bounds b = sceneBounds(scene);
  const glm::vec3 centre = (b.min + b.max) * 0.5f, size = b.max - b.min;
  const float extent = std::max(size.x, size.z);
  // Above: over the town's -x,-z edge at 1.5x its height plus a tenth of its width, looking at
  // the far third: roofs, streets and the depth of the whole town in one frame.
  const glm::vec3 aboveEye(b.min.x + 0.1f * size.x, b.max.y * 1.5f + 0.1f * extent, b.min.z + 0.1f * size.z);
  const glm::vec3 aboveTarget(centre.x + 0.15f * size.x, b.min.y, centre.z + 0.15f * size.z);
  // Far: outside the town along its diagonal, high enough to see over the first rows.
  const glm::vec3 farEye = centre + glm::vec3(-0.9f * extent, 0.45f * extent, -0.9f * extent);
  return {{"street", city.streetEye, city.streetTarget},
          {"above", aboveEye, aboveTarget},
          {"far", farEye, centre}};
}

bool placeCityView(const CityFiles& city, Scene& scene, const std::string& name) {
  for (const NamedView& v : cityViews(city, scene)) {
    if (v.name != name) continue;
    placeCamera(scene, v.eye, v.target);
    fitClipPlanes(scene, sceneBounds(scene));
    return true;
  }
  return false;
}

}  // namespace td::report
