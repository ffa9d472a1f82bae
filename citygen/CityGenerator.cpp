// The generated city: a voxel town built in a byte grid, meshed into visible unit-cube faces and
// written as OBJ + MTL + PNG atlas. Everything that decides content is integer arithmetic on a
// hashed seed, so the files are byte-identical on every machine and compiler. This file checks
// the options and runs the stages in order; each stage lives under citygen/city/.
#include "CityGenerator.h"
#include "core/ErrorId.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "citygen/city/Atlas.h"
#include "citygen/city/Mesher.h"
#include "citygen/city/ObjWriter.h"
#include "citygen/city/Town.h"
#include "citygen/city/VoxelWorld.h"
#include "citygen/city/StreetView.h"
#include "core/AtomicFile.h"
#include "core/Clock.h"
#include "core/Image.h"

namespace td {
namespace {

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
    error = withErrorId(ErrorId::OptionInvalid,
                        std::string("city scale must be a number in (0, 16], not ") + text);
    return false;
  }
  if (outDir.empty()) {
    error = withErrorId(ErrorId::OptionInvalid, "no output directory for the city");
    return false;
  }
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(outDir, ec);
  if (ec) {
    error = withErrorId(ErrorId::FileWrite, "cannot create directory '" + outDir + "': " + ec.message());
    return false;
  }
  if (!fs::is_directory(outDir, ec)) {
    error = withErrorId(ErrorId::FileWrite, "cannot write the city into '" + outDir + "': not a directory");
    return false;
  }

  ProgressThrottle throttle(progress);
  const int side = citySide(options.scale);
  city::CityMesh mesh;
  city::StreetView view;
  {
    city::VoxelWorld world(side, side);
    city::buildWorld(world, options.seed, throttle);
    view = city::findStreetView(world);
    mesh = city::meshWorld(world, throttle);
  }  // the grid goes before the text is written

  const fs::path dir(outDir);
  if (!writePng((dir / "city_atlas.png").string(), city::drawAtlas(), error)) return false;
  AtomicFileWriter mtl((dir / "city.mtl").string());
  mtl.write(city::mtlText());
  if (!mtl.commit(error)) return false;
  if (view.found) {
    AtomicFileWriter viewFile((dir / "city.view.json").string());
    viewFile.write(city::streetViewJson(view));
    if (!viewFile.commit(error)) return false;
  }
  uint64_t bytes = 0;
  if (!city::writeObj((dir / "city.obj").string(), mesh, side, side, options.seed, throttle, bytes,
                      error))
    return false;

  if (stats) {
    stats->positions = mesh.points.size();
    stats->texcoords = uint64_t(city::kTileCount) * 4;
    stats->normals = city::kNormalCount;
    stats->faces = mesh.quads.size();
    stats->triangles = stats->faces * 2;
    stats->objBytes = bytes;
    stats->materials = city::kMaterialCount;
    stats->objects = int(mesh.objects.size());
    stats->widthBlocks = stats->depthBlocks = side;
    stats->milliseconds = double(monotonicNs() - start) / 1e6;
  }
  return true;
}

}  // namespace td
