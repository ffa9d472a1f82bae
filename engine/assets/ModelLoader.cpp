#include "ModelLoader.h"

#include <sys/stat.h>

#include <cstdlib>
#include <cstring>

#include "MeshCache.h"
#include "core/Clock.h"
#include "core/Log.h"

namespace td {

namespace {
bool endsWith(const std::string& s, const char* suffix) {
  const size_t n = std::strlen(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

struct FileTime {
  bool exists = false;
  int64_t mtimeNs = 0;
  uint64_t size = 0;
};
FileTime statFile(const std::string& path) {
  struct stat st{};
  FileTime t;
  if (stat(path.c_str(), &st) != 0) return t;
  t.exists = true;
  t.size = uint64_t(st.st_size);
  t.mtimeNs = int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
  return t;
}

CachePolicy policyFromEnvironment(CachePolicy fallback) {
  const char* v = std::getenv("TEARDROP_MESH_CACHE");
  if (!v || !*v) return fallback;
  if (!std::strcmp(v, "off")) return CachePolicy::Off;
  if (!std::strcmp(v, "read")) return CachePolicy::Read;
  if (!std::strcmp(v, "write")) return CachePolicy::ReadWrite;
  log::warning() << "TEARDROP_MESH_CACHE='" << v << "' is not off, read or write; ignored";
  return fallback;
}
}  // namespace

std::string cachePathFor(const std::string& objPath) {
  const auto slash = objPath.find_last_of('/');
  const auto dot = objPath.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return objPath + ".tdmesh";
  return objPath.substr(0, dot) + ".tdmesh";
}

bool loadModel(const std::string& path, const ModelLoadOptions& options, PackedMesh& out,
               std::string& error, ObjLoadReport* report) {
  MeshCacheReadOptions cacheOptions;
  cacheOptions.allowOutsidePaths = options.obj.allowOutsidePaths;
  if (endsWith(path, ".tdmesh")) return readMeshCache(path, out, error, report, cacheOptions);
  const int64_t start = monotonicNs();
  const CachePolicy policy = policyFromEnvironment(options.cache);
  const std::string cachePath = cachePathFor(path);
  const FileTime obj = statFile(path);
  std::string notes;
  if (policy != CachePolicy::Off && obj.exists) {
    const FileTime cache = statFile(cachePath);
    if (cache.exists && cache.mtimeNs >= obj.mtimeNs) {
      ObjLoadReport cached;
      std::string why;
      if (!readMeshCache(cachePath, out, why, &cached, cacheOptions)) {
        notes += why + " (ignored; parsing the OBJ)\n";
      } else if (cached.sourceBytes != obj.size) {
        notes += cachePath + ": made from a " + std::to_string(cached.sourceBytes) +
                 "-byte OBJ, this one has " + std::to_string(obj.size) + " (parsing the OBJ)\n";
        out = PackedMesh{};
      } else if (out.encoding != options.obj.encoding) {
        // Not a problem, just not what was asked for: parse and rewrite.
        out = PackedMesh{};
      } else {
        cached.file = path;
        cached.milliseconds = double(monotonicNs() - start) / 1e6;
        if (report) *report = cached;
        return true;
      }
    }
  }
  ObjLoadReport rep;
  if (!loadObjPacked(path, options.obj, out, error, &rep)) return false;
  rep.warnings = notes + rep.warnings;
  if (policy == CachePolicy::ReadWrite && obj.size >= options.minBytesToWriteCache) {
    const int64_t cacheStart = monotonicNs();
    std::string why;
    if (!writeMeshCache(cachePath, out, rep, why))
      rep.warnings += why + " (the model loaded; only the cache was not written)\n";
    rep.cacheMs = double(monotonicNs() - cacheStart) / 1e6;
  }
  rep.milliseconds = double(monotonicNs() - start) / 1e6;
  if (report) *report = rep;
  return true;
}

}  // namespace td
