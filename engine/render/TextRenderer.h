#pragma once
#include <map>
#include <memory>
#include <string>

#include "FrameStats.h"
#include "GpuMemory.h"
#include "ShaderLibrary.h"
#include "text/FontAtlas.h"

namespace td {

class Scene;
struct RenderTarget;

// The "gui" pass: draws every GuiText of the scene over the frame, alpha-blended, with one
// atlas texture per font (re-uploaded only when new glyphs were rasterised) and one draw per
// font. It runs only when the scene has text.
class TextRenderer {
 public:
  TextRenderer(ShaderLibrary& shaders, GpuMemory& memory, std::string defaultFont);
  ~TextRenderer();
  bool render(Scene& scene, const RenderTarget& target, FrameStats& stats, std::string& error);
  static bool hasText(const Scene& scene);  // any enabled, non-empty GuiText on an active object

 private:
  struct Font {
    std::unique_ptr<FontAtlas> atlas;
    unsigned texture = 0;
    uint64_t uploadedVersion = ~uint64_t(0);
    int64_t bytes = 0;
  };
  Font* font(const std::string& path, std::string& error);
  ShaderLibrary& shaders_;
  GpuMemory& memory_;
  std::string defaultFont_;
  std::map<std::string, Font> fonts_;
  unsigned vao_ = 0, vbo_ = 0;
  int64_t vboBytes_ = 0;
};

}  // namespace td
