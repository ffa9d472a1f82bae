#include "ConvertCommand.h"

#include <cstdio>

#include "assets/MeshCache.h"
#include "assets/ObjLoader.h"
#include "core/Progress.h"

namespace td::cli {

int convertCommand(const std::vector<std::string>& args) {
  std::vector<std::string> files;
  ObjLoadOptions options;
  bool quiet = false;
  for (const std::string& a : args) {
    if (a == "--compact") options.encoding = VertexEncoding::Compact;
    else if (a == "--exact") options.encoding = VertexEncoding::Exact;
    else if (a == "--quiet") quiet = true;
    else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "teardrop convert: unknown option '%s'\n", a.c_str());
      return 2;
    } else files.push_back(a);
  }
  if (files.size() != 2) {
    std::fprintf(stderr,
                 "usage: teardrop convert IN.obj OUT.tdmesh [--compact|--exact] [--quiet]\n");
    return 2;
  }
  if (!quiet) options.progress = terminalProgressBar();
  PackedMesh mesh;
  ObjLoadReport report;
  std::string error;
  if (!loadObjPacked(files[0], options, mesh, error, &report)) {
    std::fprintf(stderr, "teardrop convert: %s\n", error.c_str());
    return 1;
  }
  if (!report.warnings.empty()) std::fprintf(stderr, "%s", report.warnings.c_str());
  if (!writeMeshCache(files[1], mesh, report, error)) {
    std::fprintf(stderr, "teardrop convert: %s\n", error.c_str());
    return 1;
  }
  if (!quiet) {
    std::printf("%s\n", report.summary().c_str());
    std::printf("wrote %s (%s vertices, %.1f MB of GPU-ready data)\n", files[1].c_str(),
                encodingName(options.encoding), double(mesh.gpuBytes()) / 1e6);
  }
  return 0;
}

}  // namespace td::cli
