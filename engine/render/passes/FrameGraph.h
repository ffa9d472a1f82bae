#pragma once
#include <functional>
#include <memory>
#include <vector>

#include "RenderPass.h"

namespace td {

// A frame's render graph with the pass objects that make it: the render paths (RenderPaths.h)
// add passes, compile() keeps those the output needs, execute() runs them with the frame's
// context. Pure bookkeeping like RenderGraph; the passes' own work does the GL.
class FrameGraph {
 public:
  FrameGraph() : output_(graph_.importOutput()) {}

  RenderGraph::Resource output() const { return output_; }
  RenderGraph::Resource createTexture(const std::string& name, RenderGraph::TextureDesc desc) {
    return graph_.createTexture(name, desc);
  }
  // Adds `pass`: its declare() runs now, its execute() when a plan that keeps it runs.
  template <class P>
  P& add(std::unique_ptr<P> pass) {
    P& p = *pass;
    addPass(std::move(pass));
    return p;
  }

  RenderGraph::Plan compile() const { return graph_.compile(); }
  // Runs the plan's passes in order with `ctx`; `around(pass, begin)` brackets each one (timing,
  // GraphTargets::beginPass). After a pass fails the rest are skipped: false, ctx.error says why.
  bool execute(const RenderGraph::Plan& plan, PassContext& ctx, const std::function<void(int, bool)>& around);

  const RenderGraph& graph() const { return graph_; }

 private:
  void addPass(std::unique_ptr<RenderPass> pass);
  RenderGraph graph_;
  RenderGraph::Resource output_;
  std::vector<std::unique_ptr<RenderPass>> passes_;
  PassContext* running_ = nullptr;  // the context of execute(), for the passes' run callbacks
  bool ok_ = true;
};

}  // namespace td
