#pragma once
#include <string>
#include <vector>

#include "MeshData.h"
#include "ObjMaterial.h"
#include "PackedMesh.h"
#include "core/InputLimits.h"
#include "core/Progress.h"

namespace td {

struct ObjLoadOptions {
  VertexEncoding encoding = VertexEncoding::Exact;
  // Shapes with more triangles are split into spatial chunks of at most this many, each with
  // its bounds, so the renderer can cull them.
  uint32_t chunkTriangles = 16384;
  // Each piece is cut again into culling chunks of at most this many triangles (consecutive
  // in spatial order, so compact): the renderer culls them against the frustum and draws
  // them front to back. Smaller chunks cull closer to the view and order depth better, at
  // the price of more draw calls (see docs/web-peers.md for the measured trade).
  uint32_t cullTriangles = 2048;
  // Tangents cost 16 B (4 B compact) per vertex: by default only shapes whose material has a
  // bump map get them.
  bool tangentsForAll = false;
  // The parser holds a whole line in memory (and a face line's corners besides), so a line
  // is bounded: a 200 MB line with no line break is a corrupt file, not a model. 1 MiB
  // (obj.line-bytes) is over a hundred thousand corners on one face, far past what exporters
  // write. MTL lines have the same bound.
  size_t maxLineBytes = size_t(inputLimits().objLineBytes);
  // MTL files and textures outside the OBJ's folder (after `..` and symbolic links) are
  // refused with a warning unless this is set (--allow-outside-paths; core/PathConfinement.h).
  bool allowOutsidePaths = false;
  ProgressCallback progress;
};

// What one load did, per stage (printed, and the `load` object of `render --stats`).
struct ObjLoadReport {
  std::string file, source = "obj";  // "obj" or "cache"
  uint64_t bytes = 0;
  uint64_t sourceBytes = 0;  // from a cache: the size of the OBJ it was made from
  size_t positions = 0, texcoords = 0, normals = 0, faces = 0;
  size_t vertices = 0, triangles = 0, shapes = 0, chunks = 0, materials = 0;
  size_t droppedFaces = 0;         // fewer than 3 corners
  size_t degenerateTriangles = 0;  // zero area or a non-finite corner: dropped
  size_t generatedNormals = 0;     // vertices without a normal in the file: computed
  size_t repairedNormals = 0;      // face corners whose file normal was zero/NaN: recomputed
  size_t badAttributeIndices = 0;  // face corners with an out-of-range vt/vn: treated as absent
  size_t nonFinitePositions = 0;   // `v` lines with NaN/Inf (faces using them are dropped)
  double readMs = 0, parseMs = 0, buildMs = 0, chunkMs = 0, packMs = 0, cacheMs = 0;
  double milliseconds = 0;  // total
  uint64_t gpuBytes = 0;
  std::string encoding = "exact";
  std::string warnings;  // one per line, each naming its file
  size_t dropped() const { return droppedFaces + degenerateTriangles; }
  size_t repaired() const { return repairedNormals + badAttributeIndices; }
  std::string toJson() const;
  std::string summary() const;  // one line for the terminal
};

// Loads a Wavefront OBJ (+ MTL) through tinyobjloader's streaming callback API straight into a
// GPU-ready mesh: one shape per (object, material), n-gons fan-triangulated, unique vertices
// (position, uv, normal) with indices, normals generated where missing or broken (area
// weighted, within smoothing groups; `s off` facets), degenerate faces dropped and counted,
// big shapes split into spatial chunks. Texture paths resolve against the MTL's folder; MTL
// files and textures outside the OBJ's folder are refused by name unless
// options.allowOutsidePaths.
// On failure returns false and sets `error` as "FILE:LINE: cause" (or "FILE: cause").
bool loadObjPacked(const std::string& path, const ObjLoadOptions& options, PackedMesh& out,
                   std::string& error, ObjLoadReport* report = nullptr);

// The same on bytes in memory; `path` names them in errors and locates MTL files, unless
// `materialText` is given, which then serves every `mtllib` (the fuzz target's way in).
bool loadObjFromMemory(const char* data, size_t size, const std::string& path,
                       const ObjLoadOptions& options, PackedMesh& out, std::string& error,
                       ObjLoadReport* report = nullptr, const std::string* materialText = nullptr);

// The same, decoded to CPU vertices with tangents everywhere (tools and tests).
bool loadObj(const std::string& path, MeshData& out, std::string& error,
             ObjLoadReport* report = nullptr, std::vector<ObjMaterial>* materials = nullptr);

}  // namespace td
