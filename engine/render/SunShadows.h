#pragma once
// Sun shadows: cascaded shadow maps of the frame's light 0 (a directional light), side by side
// in one depth atlas that the forward and deferred lighting sample with comparison (PCF,
// shaders_es/shadow.glsl). This part fits the cascades, collects the casters each one needs
// and draws them; the renderer decides which light casts (chooseShadowLight) and owns the
// atlas as the render graph's "shadow.map" target.
#include <string>
#include <vector>

#include "FrameStats.h"
#include "FrameUniforms.h"
#include "RenderSpace.h"

namespace td {

class Camera;
class Scene;
class ShaderLibrary;

class SunShadows {
 public:
  // Fits the cascades to `camera` for `block.lights[0]`, collects the casters they reach and
  // fills the block's shadow fields. False, with `reason`, when no caster reaches a cascade
  // (the frame then has no shadow pass). `maxTextureSize` bounds the atlas; `reversedDepth`: the
  // block's view-projection has [0, 1] clip depth (DepthMode).
  // `space`: the frame's camera-relative space (RenderSpace), which the block's matrices and
  // lights are in; the casters' matrices and the cascades are put there too.
  bool prepare(Scene& scene, GpuMemory& memory, const Camera& camera, const ShadowSettings& settings,
               int maxTextureSize, bool reversedDepth, const RenderSpace& space, GpuFrameBlock& block,
               std::string& reason);
  // Draws the casters into the atlas bound as `framebuffer`'s depth (depth only).
  bool draw(ShaderLibrary& shaders, unsigned framebuffer, FrameStats& stats, std::string& error);

  int cascades() const { return cascades_; }
  int resolution() const { return resolution_; }
  int atlasWidth() const { return resolution_ * cascades_; }
  int atlasHeight() const { return resolution_; }
  int casterDraws() const { return int(draws_.size()); }
  int64_t casterTriangles() const { return casterTriangles_; }  // what draw() will draw

 private:
  // A run of consecutive chunks of one shape, for one cascade.
  struct Draw {
    int cascade;
    unsigned vao, indexType;
    uint32_t indexSize;
    glm::mat4 model;
    size_t firstIndex, indexCount;
  };
  std::vector<Draw> draws_;  // kept between frames (cleared, not freed)
  ShadowCascade cascade_[kMaxShadowCascades];
  ShadowSettings settings_;
  int cascades_ = 0, resolution_ = 0;
  int64_t casterTriangles_ = 0;
};

}  // namespace td
