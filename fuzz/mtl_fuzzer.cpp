// Fuzzes the MTL parser and the material conversion behind it: the input is the text of the
// MTL file that a fixed one-triangle OBJ names (loadObjFromMemory serves it to the `mtllib`),
// so every run reaches the material code, which the OBJ target gets to only now and then.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "assets/ObjLoader.h"

namespace {

// A triangle with every attribute, using the first material of the seeds ("m0").
constexpr char kObj[] =
    "mtllib fuzz.mtl\n"
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
    "usemtl m0\n"
    "f 1/1/1 2/2/1 3/3/1\n";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string mtl(reinterpret_cast<const char*>(data), size);
  td::ObjLoadOptions options;
  options.tangentsForAll = size % 2 == 1;
  td::PackedMesh mesh;
  td::ObjLoadReport report;
  std::string error;
  const std::string name = "/nonexistent/fuzz.obj";
  if (!td::loadObjFromMemory(kObj, sizeof kObj - 1, name, options, mesh, error, &report, &mtl)) {
    if (error.rfind(name + ":", 0) != 0) std::abort();  // every error names the file
    return 0;
  }
  for (const td::PackedShape& s : mesh.shapes)
    if (s.materialIndex >= int(mesh.materials.size())) std::abort();
  return 0;  // the report's JSON is the obj target's to check
}
