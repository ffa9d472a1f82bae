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
  // The pass now running, and what it declared: from beginPass until endPass, texture() and
  // framebuffer() refuse any other name, so a misspelled or undeclared resource is an error
  // naming the pass and the resource, never a silent texture 0.
  void beginPass(const RenderGraph& graph, const std::string& pass);
  void endPass();
  // The texture of `name`: 0 with `error` when the frame has no such target, or when the
  // running pass did not declare it.
  unsigned texture(const std::string& name, std::string& error) const;
  // For tools that read a target after the frame (no pass running): 0 when not allocated.
  unsigned allocated(const std::string& name) const;
  // The allocated size of `name` (a scaled target is smaller than the output); false when
  // it is not allocated.
  bool size(const std::string& name, int& width, int& height) const;
  // A framebuffer with these colour targets (in order) and optional depth target, cached.
  unsigned framebuffer(const std::vector<std::string>& colors, const std::string& depth,
                       std::string& error);
  std::vector<RenderTargetStat> stats() const;

  static int bytesPerPixel(platform::TextureFormat format);

 private:
  struct Target {
    platform::TextureFormat format = platform::TextureFormat::RGBA8;
    int width = 0, height = 0;
    bool compare = false;
    unsigned texture = 0;
    int64_t bytes = 0;
  };
  void release(Target& t);
  void dropFramebuffers();
  GpuMemory& memory_;
  std::string pass_;                   // the pass running, empty between passes
  std::vector<std::string> declared_;  // what it declared
  std::map<std::string, Target> targets_;
  std::map<std::string, unsigned> framebuffers_;
};

}  // namespace td
