#pragma once
#include <string>

#include <glm/glm.hpp>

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
  // The map lies outside the model's folder (core/PathConfinement.h) and outside paths were
  // not allowed: the path is kept for messages, the file is never read (the placeholder shows).
  bool diffuseMapRefused = false, bumpMapRefused = false;
  bool operator==(const ObjMaterial&) const = default;
};

}  // namespace td
