#pragma once
#include <glm/glm.hpp>

#include "Component.h"

namespace td {

// A Phong light source: ambient, diffuse and specular colours, linear RGB.
// Directional lights shine along their owner's forward (-Z); point lights from its position.
class Light final : public Component {
 public:
  enum class Type { Directional, Point };
  using Component::Component;

  Type type = Type::Directional;
  glm::vec3 ambient{0.05f};
  glm::vec3 diffuse{1.0f};
  glm::vec3 specular{1.0f};
  float intensity = 1.0f;
  float range = 20.0f;  // point lights: no contribution beyond this distance
  // Directional lights: asks for sun shadows (--shadows auto casts them when this is the
  // frame's one strong light; chooseShadowLight in render/FrameLights.h).
  bool castShadows = false;
};

}  // namespace td
