// Fuzzes the .tdmesh reader's structure checks. The checksum is skipped (a fuzzer would
// almost never get past it), so every section, count and offset check is exercised on its
// own; what it accepts must be safe to upload: every index names a vertex. The cache's string
// and record limits are smaller than the engine's (docs/limits.md), so inputs within -max_len
// reach those refusals too (the seeds regression-untrusted-*).
#include <cstdint>
#include <cstdlib>
#include <string>

#include "assets/MeshCache.h"
#include "core/InputLimits.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool limited = [] {
    td::InputLimits l = td::inputLimits();
    l.cacheStringBytes = 1024;
    l.cacheStringTotalBytes = 8192;
    l.cacheRecords = 1024;
    td::setInputLimits(l);
    return true;
  }();
  (void)limited;
  td::PackedMesh mesh;
  td::ObjLoadReport report;
  std::string error;
  td::MeshCacheReadOptions options;
  options.verifyChecksum = size % 4 == 0;  // now and then the full path, checksum included
  if (!td::parseMeshCache(data, size, "fuzz.tdmesh", mesh, error, &report, options)) {
    if (error.rfind("fuzz.tdmesh: ", 0) != 0) std::abort();
    return 0;
  }
  for (const td::PackedShape& s : mesh.shapes) {
    for (size_t i = 0; i < s.indexCount; ++i)
      if (s.index(i) >= s.vertexCount) std::abort();
    // Touch every vertex byte: ASan flags any that lie outside the input.
    volatile uint8_t sink = 0;
    const size_t bytes = size_t(s.vertexCount) * s.format.stride;
    for (size_t b = 0; b < bytes; b += 7) sink = sink + s.vertices[b];
  }
  return 0;
}
