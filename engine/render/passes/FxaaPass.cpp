#include "FxaaPass.h"

#include <algorithm>
#include <cmath>

#include "FullScreenPass.h"
#include "platform/gl.h"
#include "render/Shader.h"
#include "render/graph/GraphTargets.h"

namespace td {

void addFxaaPass(FrameGraph& frame, RenderGraph::Resource picture, RenderGraph::Resource into,
                 const OutputSettings& settings, bool linearInput, bool exactSrgb) {
  std::vector<std::string> defines;
  if (!linearInput) defines.push_back("TD_FXAA_ENCODED_INPUT");
  if (exactSrgb) defines.push_back("TD_SRGB_EXACT");
  auto& pass = frame.add(std::make_unique<FullScreenPass>(
      "fxaa", "fxaa", std::move(defines), std::vector<FullScreenPass::Input>{{"td_picture", picture}}, into));
  // Knobs outside their range are clamped (the parsers refuse them; code may set anything).
  const OutputSettings defaults;
  const float threshold = std::isfinite(settings.fxaaThreshold) ? std::clamp(settings.fxaaThreshold, 0.0f, 1.0f)
                                                                 : defaults.fxaaThreshold;
  const float subpixel =
      std::isfinite(settings.fxaaSubpixel) ? std::clamp(settings.fxaaSubpixel, 0.0f, 1.0f) : defaults.fxaaSubpixel;
  pass.uniforms = [picture, threshold, subpixel](PassContext& ctx, const Shader& program) {
    int w = ctx.output.width, h = ctx.output.height;
    ctx.targets.size(picture, w, h);
    glUniform2f(program.uniform("td_texel"), 1.0f / float(w), 1.0f / float(h));
    glUniform1f(program.uniform("td_fxaaThreshold"), threshold);
    glUniform1f(program.uniform("td_fxaaSubpixel"), subpixel);
  };
}

}  // namespace td
