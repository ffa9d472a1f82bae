#include "RenderPaths.h"

#include <glm/gtc/type_ptr.hpp>

#include "FullScreenPass.h"
#include "ScenePasses.h"
#include "platform/Capabilities.h"
#include "platform/gl.h"
#include "render/Shader.h"
#include "scene/Scene.h"

namespace td {

namespace {

std::vector<std::string> joined(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The SSAO program's sample-count variant: a constant-count variant for the usual counts (the
// panel's steps); any other count runs the general loop, so dragging a slider over 1..256
// does not compile 256 programs.
std::vector<std::string> aoEstimatorDefines(const SsaoSettings& ao) {
  if (ao.estimator == AoEstimator::Horizon)
    return {"TD_GTAO_SLICES=" + std::to_string(std::clamp(ao.slices, 1, kMaxAoSlices)),
            "TD_GTAO_STEPS=" + std::to_string(std::clamp(ao.steps, 1, kMaxAoSteps))};
  const int n = std::clamp(ao.samples, 1, kMaxSsaoSamples);
  if (n <= 64 && (n % 8 == 0 || n == 1 || n == 2 || n == 4)) return {"TD_SSAO_SAMPLES=" + std::to_string(n)};
  return {};
}

// The AO passes over the G-buffer; returns the AO target the lighting reads.
RenderGraph::Resource addAoPasses(FrameGraph& frame, const FrameSetup& setup, const FullScreenPass::Input& packed,
                                  const FullScreenPass::Input& position) {
  const SsaoSettings& ao = setup.ssao;
  // R16F where asked for and renderable (TextureFormat's table), else R8.
  const platform::TextureFormat format =
      ao.halfFloatTarget ? platform::firstRenderable({platform::TextureFormat::R16F, platform::TextureFormat::R8}, setup.caps)
                         : platform::TextureFormat::R8;
  const bool half = ao.halfResolution;
  const float scale = half ? 0.5f : 1.0f;
  const std::vector<std::string> halfDefine = half ? std::vector<std::string>{"TD_AO_HALF"} : std::vector<std::string>{};
  const auto raw = frame.createTexture("ao.raw", {format, scale});
  const char* estimator = ao.estimator == AoEstimator::Horizon ? "gtao" : "ssao";
  auto& estimate = frame.add(std::make_unique<FullScreenPass>(
      "ssao", estimator, joined(joined(setup.gbufferDefines, aoEstimatorDefines(ao)), halfDefine),
      std::vector<FullScreenPass::Input>{packed, position}, raw));
  std::function<void()> update = setup.updateAoKernel;
  estimate.uniforms = [update](PassContext&, const Shader&) {
    if (update) update();
  };
  RenderGraph::Resource small = raw;
  if (ao.blur) {
    // Separable: along x into ao.blurred-x, then along y into ao.blurred.
    const auto blurredX = frame.createTexture("ao.blurred-x", {format, scale});
    const auto blurred = frame.createTexture("ao.blurred", {format, scale});
    frame.add(std::make_unique<FullScreenPass>(
        "ssao-blur-x", "ssao_blur", joined(joined(setup.gbufferDefines, {"TD_BLUR_X"}), halfDefine),
        std::vector<FullScreenPass::Input>{{"td_aoRaw", raw}, packed, position}, blurredX));
    frame.add(std::make_unique<FullScreenPass>(
        "ssao-blur-y", "ssao_blur", joined(setup.gbufferDefines, halfDefine),
        std::vector<FullScreenPass::Input>{{"td_aoRaw", blurredX}, packed, position}, blurred));
    small = blurred;
  }
  if (!half) return small;
  const auto upsampled = frame.createTexture("ao.upsampled", {format});
  frame.add(std::make_unique<FullScreenPass>("ssao-upsample", "ao_upsample", setup.gbufferDefines,
                                             std::vector<FullScreenPass::Input>{{"td_aoSmall", small}, packed, position},
                                             upsampled));
  return upsampled;
}

}  // namespace

void addForwardPath(FrameGraph& frame, const FrameSetup& setup, RenderGraph::Resource color) {
  // Into a target of the graph (a post effect follows): a depth buffer of its own.
  const auto depth = color == frame.output() ? -1 : frame.createTexture("scene.depth", {setup.caps.formats.sceneDepth});
  frame.add(std::make_unique<ForwardPass>(setup.drawing, color, depth, setup.shadowMap));
}

void addDeferredPath(FrameGraph& frame, const FrameSetup& setup, RenderGraph::Resource color) {
  // G-buffer formats come from the capabilities (RGBA32F positions, or the fallbacks).
  const bool compact = setup.layout == GBufferLayout::Compact;
  const auto packed = frame.createTexture("gbuffer.packed", {setup.caps.formats.gbufferPacked});
  const auto depth = frame.createTexture("gbuffer.depth", {setup.caps.formats.sceneDepth});
  // Compact: depth stands in for the position target in every read below.
  const auto position = compact ? -1 : frame.createTexture("gbuffer.position", {setup.caps.formats.gbufferPosition});
  frame.add(std::make_unique<GBufferPass>(setup.drawing, packed, position, depth));
  const FullScreenPass::Input packedIn{"td_gbufferPacked", packed};
  const FullScreenPass::Input positionIn = compact ? FullScreenPass::Input{"td_gbufferDepth", depth}
                                                   : FullScreenPass::Input{"td_gbufferPosition", position};
  std::vector<FullScreenPass::Input> inputs{packedIn, positionIn};
  if (setup.shadowMap >= 0) inputs.push_back({"td_shadowMap", setup.shadowMap});
  if (setup.readsAo) inputs.push_back({"td_ao", addAoPasses(frame, setup, packedIn, positionIn)});
  auto& lighting = frame.add(std::make_unique<FullScreenPass>("lighting", "deferred", setup.lightingDefines,
                                                              std::move(inputs), color));
  const VisMode vis = setup.vis;
  lighting.uniforms = [vis](PassContext& ctx, const Shader& program) {
    glUniform1i(program.uniform("td_visMode"), int(vis));
    glUniform3fv(program.uniform("td_background"), 1, glm::value_ptr(ctx.scene.background));
  };
  // Only lit pictures: the G-buffer views show data, over which blended light means nothing.
  if (setup.blended && setup.vis == VisMode::Lit)
    frame.add(std::make_unique<TransparentPass>(setup.drawing, color, depth, setup.shadowMap));
}

}  // namespace td
