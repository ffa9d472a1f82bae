#pragma once
// The passes that draw the scene's meshes or overlays rather than a full-screen triangle: the
// sun's shadow map, the forward frame, the G-buffer, the clear of a frame with nothing to draw
// and the GUI text over the output.
#include <memory>

#include "RenderPass.h"

namespace td {

class SunShadows;
class TextRenderer;

// The renderer's mesh drawing as the scene passes call it (SceneRenderer implements it):
// culling, light assignment, ordering and submission live there, not in the passes.
class SceneDrawing {
 public:
  // Draws every visible mesh into `into`: lit and encoded (forward), or into the G-buffer.
  virtual bool drawScene(PassContext& ctx, const RenderTarget& into, bool gbuffer) = 0;
  // What the output shows where nothing was drawn (no camera, no mesh yet).
  virtual void clearOutput(PassContext& ctx) = 0;
  // The blended materials (AlphaMode::Blend) of the last drawScene's list, lit and blended over
  // `into` back to front, each fragment tested against `sceneDepth` (the opaque depth).
  virtual bool drawTransparent(PassContext& ctx, const RenderTarget& into, unsigned sceneDepth) = 0;

 protected:
  ~SceneDrawing() = default;
};

// Fills the output with the background: the whole frame of a scene with nothing to draw.
class ClearPass : public RenderPass {
 public:
  ClearPass(SceneDrawing& drawing, RenderGraph::Resource output)
      : RenderPass("clear"), drawing_(drawing), output_(output) {}
  void declare(RenderGraph::PassBuilder& b) const override { b.write(output_); }
  bool execute(PassContext& ctx) override;

 private:
  SceneDrawing& drawing_;
  RenderGraph::Resource output_;
};

// The forward frame: every visible mesh lit into `color` (the output, or a target a later pass
// reads, which then needs `depth` of its own: the output's framebuffer has one, a graph target
// does not), reading the sun's shadow map when one was drawn (-1: none).
class ForwardPass : public RenderPass {
 public:
  ForwardPass(SceneDrawing& drawing, RenderGraph::Resource color, RenderGraph::Resource depth,
              RenderGraph::Resource shadowMap)
      : RenderPass("forward"), drawing_(drawing), color_(color), depth_(depth), shadowMap_(shadowMap) {}
  void declare(RenderGraph::PassBuilder& b) const override;
  bool execute(PassContext& ctx) override;

 private:
  SceneDrawing& drawing_;
  RenderGraph::Resource color_, depth_, shadowMap_;
};

// The deferred paths' G-buffer: packed material data, positions (-1 in the compact layout,
// which rebuilds them from depth) and depth.
class GBufferPass : public RenderPass {
 public:
  GBufferPass(SceneDrawing& drawing, RenderGraph::Resource packed, RenderGraph::Resource position,
              RenderGraph::Resource depth)
      : RenderPass("gbuffer"), drawing_(drawing), packed_(packed), position_(position), depth_(depth) {}
  void declare(RenderGraph::PassBuilder& b) const override;
  bool execute(PassContext& ctx) override;

 private:
  SceneDrawing& drawing_;
  RenderGraph::Resource packed_, position_, depth_;
};

// The deferred paths' blended materials, forward-lit over the lit picture in `color` after
// the lighting pass: they must see the opaque surfaces' depth (the G-buffer's), and what lies
// behind them must already be shaded.
class TransparentPass : public RenderPass {
 public:
  TransparentPass(SceneDrawing& drawing, RenderGraph::Resource color, RenderGraph::Resource depth,
                  RenderGraph::Resource shadowMap)
      : RenderPass("transparent"), drawing_(drawing), color_(color), depth_(depth), shadowMap_(shadowMap) {}
  void declare(RenderGraph::PassBuilder& b) const override;
  bool execute(PassContext& ctx) override;

 private:
  SceneDrawing& drawing_;
  RenderGraph::Resource color_, depth_, shadowMap_;
};

// The sun's cascades into its depth atlas (SunShadows decided them in the frame's set-up).
class ShadowPass : public RenderPass {
 public:
  ShadowPass(SunShadows& sun, RenderGraph::Resource atlas) : RenderPass("shadows"), sun_(sun), atlas_(atlas) {}
  void declare(RenderGraph::PassBuilder& b) const override { b.write(atlas_); }
  bool execute(PassContext& ctx) override;

 private:
  SunShadows& sun_;
  RenderGraph::Resource atlas_;
};

// The scene's GUI text, blended over the finished output.
class GuiPass : public RenderPass {
 public:
  GuiPass(TextRenderer& text, RenderGraph::Resource output) : RenderPass("gui"), text_(text), output_(output) {}
  void declare(RenderGraph::PassBuilder& b) const override {
    b.read(output_);
    b.write(output_);
  }
  bool execute(PassContext& ctx) override;

 private:
  TextRenderer& text_;
  RenderGraph::Resource output_;
};

}  // namespace td
