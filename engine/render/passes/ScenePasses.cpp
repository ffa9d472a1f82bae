#include "ScenePasses.h"

#include "render/SceneRenderer.h"
#include "render/SunShadows.h"
#include "render/TextRenderer.h"
#include "render/graph/GraphTargets.h"

namespace td {

bool ClearPass::execute(PassContext& ctx) {
  drawing_.clearOutput(ctx);
  return true;
}

void ForwardPass::declare(RenderGraph::PassBuilder& b) const {
  if (shadowMap_ >= 0) b.read(shadowMap_);
  b.write(color_);
  if (depth_ >= 0) b.write(depth_);
}

bool ForwardPass::execute(PassContext& ctx) {
  if (depth_ < 0) {
    RenderTarget into;
    return ctx.drawTarget(color_, into) && drawing_.drawScene(ctx, into, false);
  }
  const unsigned fbo = ctx.targets.framebuffer({color_}, depth_, ctx.error);
  return fbo && drawing_.drawScene(ctx, {fbo, ctx.output.width, ctx.output.height}, false);
}

void GBufferPass::declare(RenderGraph::PassBuilder& b) const {
  b.write(packed_);
  if (position_ >= 0) b.write(position_);
  b.write(depth_);
}

bool GBufferPass::execute(PassContext& ctx) {
  std::vector<RenderGraph::Resource> colors{packed_};
  if (position_ >= 0) colors.push_back(position_);
  const unsigned fbo = ctx.targets.framebuffer(colors, depth_, ctx.error);
  return fbo && drawing_.drawScene(ctx, {fbo, ctx.output.width, ctx.output.height}, true);
}

void TransparentPass::declare(RenderGraph::PassBuilder& b) const {
  if (shadowMap_ >= 0) b.read(shadowMap_);
  b.read(depth_);
  b.read(color_);
  b.write(color_);
}

bool TransparentPass::execute(PassContext& ctx) {
  RenderTarget into;
  if (!ctx.drawTarget(color_, into)) return false;
  const unsigned depth = ctx.targets.texture(depth_, ctx.error);
  return depth && drawing_.drawTransparent(ctx, into, depth);
}

bool ShadowPass::execute(PassContext& ctx) {
  const unsigned fbo = ctx.targets.framebuffer({}, atlas_, ctx.error);
  return fbo && sun_.draw(ctx.shaders, fbo, ctx.stats, ctx.error);
}

bool GuiPass::execute(PassContext& ctx) { return text_.render(ctx.scene, ctx.output, ctx.stats, ctx.error); }

}  // namespace td
