#pragma once
#include <map>
#include <memory>
#include <string>

#include "FrameStats.h"
#include "GpuMemory.h"
#include "Material.h"
#include "Shader.h"
#include "platform/Capabilities.h"

namespace td {

class Scene;

// Where a frame goes: a framebuffer and its size.
struct RenderTarget {
  unsigned framebuffer = 0;
  int width = 0, height = 0;
};

// The thesis' MainRenderer: one pass that draws every enabled Renderer with its material's
// program, lit by the scene's lights. Shader variants are compiled on first use, so only the
// variants a scene uses exist.
class ForwardRenderer {
 public:
  static constexpr int kMaxLights = 8;
  explicit ForwardRenderer(const platform::Capabilities& caps);
  ~ForwardRenderer();

  // Draws `scene` into `target`. False with `error` (e.g. a shader that does not compile,
  // which is never replaced by a silent fallback).
  bool render(Scene& scene, const RenderTarget& target, FrameStats& stats, std::string& error);

  GpuMemory& memory() { return memory_; }
  std::vector<std::string> programNames() const;

 private:
  Shader* program(const Material& m, std::string& error);
  const platform::Capabilities& caps_;
  GpuMemory memory_;
  std::map<std::string, std::unique_ptr<Shader>> programs_;
  Material defaultMaterial_;
};

}  // namespace td
