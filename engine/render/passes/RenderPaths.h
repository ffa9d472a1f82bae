#pragma once
// One function per render path, each adding its pass objects to the frame's graph. The
// renderer decides the frame's effects first (SceneRenderer::prepareFrame and the effect
// decisions); these only wire what was decided.
#include <string>
#include <vector>

#include "FrameGraph.h"
#include "render/RenderSettings.h"
#include "render/SsaoKernel.h"

namespace platform {
struct Capabilities;
}

namespace td {

class SceneDrawing;

// What the path functions read: this frame's settings and decisions.
struct FrameSetup {
  const platform::Capabilities& caps;
  SceneDrawing& drawing;
  VisMode vis = VisMode::Lit;
  const SsaoSettings& ssao;
  GBufferLayout layout = GBufferLayout::Wide;
  bool readsAo = false;                    // the deferred path sets up its AO passes
  bool blended = false;                    // the scene draws AlphaMode::Blend materials
  RenderGraph::Resource shadowMap = -1;    // the sun's atlas when a light casts, else -1
  std::vector<std::string> gbufferDefines;   // how full-screen passes read the G-buffer
  std::vector<std::string> lightingDefines;  // the deferred lighting program's variant
  // Uploads the AO kernel (SSAO's samples) before the AO pass draws.
  std::function<void()> updateAoKernel;
};

// Forward: the meshes lit straight into `color`.
void addForwardPath(FrameGraph& frame, const FrameSetup& setup, RenderGraph::Resource color);

// Deferred and deferred + SSAO: the G-buffer, the AO passes when setup.readsAo (estimate,
// separable blur, upsample for half resolution) and the lighting into `color`; blended
// materials (setup.blended) are drawn forward over the lit picture after it ("transparent"),
// depth tested against the G-buffer's depth.
void addDeferredPath(FrameGraph& frame, const FrameSetup& setup, RenderGraph::Resource color);

}  // namespace td
