#pragma once
#include <string>

#include "MeshData.h"

namespace td {

struct ObjLoadReport {
  size_t positions = 0, triangles = 0, vertices = 0;
  size_t droppedFaces = 0;      // fewer than 3 corners, or zero area
  size_t generatedNormals = 0;  // vertices whose normal was computed (none in the file)
  double milliseconds = 0;
  std::string warnings;
};

// Loads a Wavefront OBJ through tinyobjloader (the thesis' loadOBJ), one MeshShape per
// OBJ shape: unique vertices, polygons fan-triangulated, normals generated (area-weighted)
// where the file has none. Materials and scale come with the assets work.
// On failure returns false and sets `error` as "FILE:LINE: cause" (or "FILE: cause").
bool loadObj(const std::string& path, MeshData& out, std::string& error,
             ObjLoadReport* report = nullptr);

}  // namespace td
