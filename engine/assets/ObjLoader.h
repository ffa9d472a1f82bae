#pragma once
#include <string>

#include "MeshData.h"

namespace td {

// A material from the model's MTL file, as the file states it (colours as written, which
// exporters mean as display, i.e. sRGB, values; texture paths resolved against the MTL's
// folder). The scene code turns it into an engine Material.
struct ObjMaterial {
  std::string name;
  glm::vec3 ambient{0.0f}, diffuse{0.8f}, specular{0.0f};
  float shininess = 1.0f;  // Ns
  float opacity = 1.0f;    // d
  std::string diffuseMap;  // map_Kd
  std::string bumpMap;     // map_Bump / bump
};

struct ObjLoadReport {
  size_t positions = 0, triangles = 0, vertices = 0;
  size_t droppedFaces = 0;      // fewer than 3 corners, or zero area
  size_t generatedNormals = 0;  // vertices whose normal was computed (none in the file)
  double milliseconds = 0;
  std::string warnings;
};

// Loads a Wavefront OBJ through tinyobjloader (the thesis' loadOBJ): one MeshShape per OBJ
// shape and material (a `usemtl` inside an object splits it), unique vertices, polygons
// fan-triangulated, normals generated (area-weighted) where the file has none. Each shape's
// materialIndex points into `materials` (filled from the MTL when given); -1: none.
// On failure returns false and sets `error` as "FILE:LINE: cause" (or "FILE: cause").
bool loadObj(const std::string& path, MeshData& out, std::string& error,
             ObjLoadReport* report = nullptr, std::vector<ObjMaterial>* materials = nullptr);

}  // namespace td
