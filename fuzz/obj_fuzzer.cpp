// Fuzzes the OBJ + MTL path: the input is an OBJ; anything after its first NUL byte is served
// as the text of every `mtllib`. Any result is fine as long as it is a clean success (with a
// consistent GPU-ready mesh) or a clean error naming the file: sanitizers catch the rest.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "assets/ObjLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const char* text = reinterpret_cast<const char*>(data);
  const char* nul = static_cast<const char*>(std::memchr(text, '\0', size));
  const size_t objSize = nul ? size_t(nul - text) : size;
  const std::string mtl = nul ? std::string(nul + 1, size - objSize - 1) : std::string();
  td::ObjLoadOptions options;
  options.chunkTriangles = 8;  // exercise the spatial split on small inputs
  options.encoding = size % 2 ? td::VertexEncoding::Compact : td::VertexEncoding::Exact;
  td::PackedMesh mesh;
  td::ObjLoadReport report;
  std::string error;
  const std::string name = "/nonexistent/fuzz.obj";
  if (!td::loadObjFromMemory(text, objSize, name, options, mesh, error, &report, &mtl)) {
    if (error.rfind(name + ":", 0) != 0) std::abort();  // every error names the file
    return 0;
  }
  for (const td::PackedShape& s : mesh.shapes) {
    uint32_t next = 0;
    for (const td::MeshChunk& c : s.chunks) {
      if (c.firstIndex != next) std::abort();
      next += c.indexCount;
    }
    if (next != s.indexCount) std::abort();
    for (size_t i = 0; i < s.indexCount; ++i)
      if (s.index(i) >= s.vertexCount) std::abort();
  }
  (void)report.toJson();
  return 0;
}
