#pragma once
#include <map>
#include <string>
#include <vector>

#include "RenderGraph.h"
#include "render/FrameStats.h"
#include "render/GpuMemory.h"

namespace td {

// GPU textures for the resources a compiled graph needs, kept across frames and reallocated
// only when a resource's format or size changes (a resize). Resources the plan does not need
// are released, so a culled pass's targets stop costing memory.
class GraphTargets {
 public:
  explicit GraphTargets(GpuMemory& memory) : memory_(memory) {}
  ~GraphTargets();
  GraphTargets(const GraphTargets&) = delete;
  GraphTargets& operator=(const GraphTargets&) = delete;

  // Allocates what `plan` uses for an output of width x height. False with `error` for a
  // format the engine does not know.
  bool realize(const RenderGraph& graph, const RenderGraph::Plan& plan, int width, int height,
               std::string& error);
  // The pass now running (its index in `graph`): from beginPass until endPass, texture(),
  // size() and framebuffer() refuse every resource it did not declare, so a pass that binds
  // what it never declared is an error naming the pass and the resource, never texture 0 bound
  // in silence. Resources are the graph's handles: no name is looked up while a frame runs.
  void beginPass(const RenderGraph& graph, int pass);
  void endPass();
  // The texture of `r`: 0 with `error` when no pass is running, the running pass did not
  // declare `r`, or the frame has no target for it (the imported output has none).
  unsigned texture(RenderGraph::Resource r, std::string& error) const;
  // The allocated size of `r` (a scaled target is smaller than the output); false when it
  // is not allocated.
  bool size(RenderGraph::Resource r, int& width, int& height) const;
  // A framebuffer with these colour targets (in order) and optional depth target (-1: none),
  // cached; 0 with `error` for a resource refused as texture() refuses it.
  unsigned framebuffer(const std::vector<RenderGraph::Resource>& colors, RenderGraph::Resource depth,
                       std::string& error);
  // For tools that read a target after the frame (no pass running): 0 when not allocated.
  unsigned allocated(const std::string& name) const;
  std::vector<RenderTargetStat> stats() const;

  static int bytesPerPixel(platform::TextureFormat format);

 private:
  struct Target {
    platform::TextureFormat format = platform::TextureFormat::RGBA8;
    int width = 0, height = 0;
    bool compare = false, filtered = false;
    unsigned texture = 0;
    int64_t bytes = 0;
  };
  void release(Target& t);
  void dropFramebuffers();
  GpuMemory& memory_;
  const Target* find(RenderGraph::Resource r, std::string& error) const;
  const RenderGraph* graph_ = nullptr;  // the graph of the pass running, null between passes
  int pass_ = -1;
  std::map<std::string, Target> targets_;
  std::map<std::string, unsigned> framebuffers_;
};

}  // namespace td
