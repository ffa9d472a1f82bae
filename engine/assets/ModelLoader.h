#pragma once
#include <string>

#include "ObjLoader.h"
#include "PackedMesh.h"

namespace td {

// When loading an OBJ may use or write the binary cache beside it (FILE.obj -> FILE.tdmesh).
enum class CachePolicy {
  Off,        // parse the OBJ, touch no cache
  Read,       // use a valid, newer cache; never write one
  ReadWrite,  // ... and write one after parsing (the default for OBJ files >= 4 MiB)
};

struct ModelLoadOptions {
  ObjLoadOptions obj;
  CachePolicy cache = CachePolicy::ReadWrite;
  uint64_t minBytesToWriteCache = 4u << 20;  // small OBJs parse in milliseconds
};

// The cache path for an OBJ: its extension replaced by .tdmesh.
std::string cachePathFor(const std::string& objPath);

// Loads a model: a .tdmesh directly, or an OBJ through its cache when the cache is newer than
// the OBJ, was made from a file of the same size, and has the requested encoding; otherwise
// parses the OBJ and (policy permitting) writes the cache atomically. A broken or stale cache
// is reported as a warning and replaced, never trusted. TEARDROP_MESH_CACHE=off|read|write
// overrides the policy.
bool loadModel(const std::string& path, const ModelLoadOptions& options, PackedMesh& out,
               std::string& error, ObjLoadReport* report = nullptr);

}  // namespace td
