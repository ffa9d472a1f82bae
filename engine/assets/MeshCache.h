#pragma once
#include <string>

#include "ObjLoader.h"
#include "PackedMesh.h"

namespace td {

// The binary mesh cache (.tdmesh; docs/mesh-cache.md is the format): a GPU-ready PackedMesh
// as it lies in memory, behind a header with magic, version, endianness, a section table and
// checksums. Reading maps the file and points the shapes into it: no per-vertex work.
constexpr uint32_t kMeshCacheVersion = 1;

// Writes atomically (temporary + rename): a failed or interrupted write leaves any previous
// file as it was. `source` is the report of the load that produced `mesh` (kept in the
// cache, so a cached load still tells what the original parse dropped or repaired).
bool writeMeshCache(const std::string& path, const PackedMesh& mesh, const ObjLoadReport& source,
                    std::string& error);

struct MeshCacheReadOptions {
  bool verifyChecksum = true;  // off only for fuzzing the structure checks behind it
  bool prefault = true;        // map all pages up front
  // Texture paths outside the cache's folder are marked refused (ObjMaterial::*Refused) with a
  // warning, unless this is set, as ObjLoadOptions::allowOutsidePaths for an OBJ.
  bool allowOutsidePaths = false;
};

// Reads and validates a cache. False with `error` as "FILE: cause" for a wrong magic,
// version, endianness, size, checksum or an inconsistent section, or one over the cache's
// InputLimits (cache.records, cache.string-bytes, cache.strings-total-bytes: a file whose
// records all name one big string is refused before the copies are made). `report` gets the stored
// source counts plus this read's timings.
bool readMeshCache(const std::string& path, PackedMesh& out, std::string& error,
                   ObjLoadReport* report = nullptr, const MeshCacheReadOptions& options = {});

// The same checks on bytes in memory (the fuzz target; `name` stands in for the file name).
bool parseMeshCache(const uint8_t* data, size_t size, const std::string& name, PackedMesh& out,
                    std::string& error, ObjLoadReport* report,
                    const MeshCacheReadOptions& options = {});

}  // namespace td
