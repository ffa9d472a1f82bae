#pragma once
#include <string>

#include "render/RenderTarget.h"
#include "render/graph/RenderGraph.h"

namespace td {

class GraphTargets;
class Scene;
class ShaderLibrary;
struct FrameStats;

// What a pass's work is given while the frame runs: the scene, the frame's destination, its
// statistics and error, and the targets, which it reaches through the handles it declared.
struct PassContext {
  Scene& scene;
  const RenderTarget& output;            // the frame's destination (the graph's imported output)
  RenderGraph::Resource outputResource;  // ... as the graph's handle
  FrameStats& stats;
  std::string& error;
  GraphTargets& targets;
  ShaderLibrary& shaders;
  unsigned emptyVao;  // full-screen passes draw without vertex buffers

  // Where a pass draws when `color` is its one colour target: the frame's destination for the
  // output, else the target's framebuffer at the target's own size (half-resolution AO is
  // smaller than the frame). False with `error` for a resource the pass did not declare.
  bool drawTarget(RenderGraph::Resource color, RenderTarget& into);
};

// One pass of a frame: what it reads and writes, declared with the graph's handles when the
// frame is set up, and its work, run only when the compiled graph keeps the pass.
class RenderPass {
 public:
  explicit RenderPass(std::string name) : name_(std::move(name)) {}
  virtual ~RenderPass() = default;
  const std::string& name() const { return name_; }
  virtual void declare(RenderGraph::PassBuilder& b) const = 0;
  // False with ctx.error when the work fails (a shader that does not compile, a target the
  // pass did not declare): never replaced by a silent fallback.
  virtual bool execute(PassContext& ctx) = 0;

 private:
  std::string name_;
};

}  // namespace td
