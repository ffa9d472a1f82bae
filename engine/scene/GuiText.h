#pragma once
#include <string>

#include <glm/glm.hpp>

#include "Component.h"

namespace td {

// 2D text on top of the frame: TrueType glyphs rasterised on demand
// into an atlas, at any size. Position is in pixels from the target's top-left corner.
class GuiText final : public Component {
 public:
  using Component::Component;

  std::string text;
  glm::vec2 position{8.0f, 8.0f};
  float size = 16.0f;                 // pixels, ascent to descent
  glm::vec4 color{1.0f, 1.0f, 1.0f, 1.0f};  // linear RGB + opacity
  std::string font;                   // a .ttf path; empty = the engine's default font
};

}  // namespace td
