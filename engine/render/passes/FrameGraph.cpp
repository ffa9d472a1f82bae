#include "FrameGraph.h"

#include "render/SceneRenderer.h"
#include "render/graph/GraphTargets.h"

namespace td {

bool PassContext::drawTarget(RenderGraph::Resource color, RenderTarget& into) {
  if (color == outputResource) {
    into = output;
    return true;
  }
  const unsigned fbo = targets.framebuffer({color}, -1, error);
  if (!fbo) return false;
  into = {fbo, output.width, output.height};
  targets.size(color, into.width, into.height);
  return true;
}

void FrameGraph::addPass(std::unique_ptr<RenderPass> pass) {
  RenderPass* p = pass.get();
  passes_.push_back(std::move(pass));
  graph_.addPass(p->name(), [p](RenderGraph::PassBuilder& b) { p->declare(b); },
                 [this, p] { ok_ = ok_ && p->execute(*running_); });
}

bool FrameGraph::execute(const RenderGraph::Plan& plan, PassContext& ctx,
                         const std::function<void(int, bool)>& around) {
  running_ = &ctx;
  ok_ = true;
  graph_.execute(plan, around);
  running_ = nullptr;
  return ok_;
}

}  // namespace td
