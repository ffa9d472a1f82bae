#pragma once
#include <functional>
#include <string>
#include <vector>

#include "platform/TextureFormat.h"

namespace td {

// A frame as a graph of passes over named resources (STYLE: "a render graph"). Passes declare
// what they read and write; compile() keeps only the passes whose writes are read, directly or
// through other passes, by the graph's output, and lists the resources those passes touch.
// So work a scene does not need is never run, and its targets are never allocated: a
// deferred frame shown in a G-buffer view culls the lighting inputs it does not read.
// This part is pure bookkeeping (no GL), tested on the CPU; the renderer allocates the
// surviving resources and runs the surviving passes in declaration order.
class RenderGraph {
 public:
  using Resource = int;

  // A target the graph may allocate: its format, and its size relative to the output (1 = full
  // resolution, 0.5 = half). The graph only records it (no GL here); GraphTargets allocates.
  struct TextureDesc {
    platform::TextureFormat format = platform::TextureFormat::RGBA8;
    float scale = 1.0f;
    // A size of its own instead (both > 0): a shadow map's texels do not follow the output.
    int width = 0, height = 0;
    // A depth target read with comparison (sampler2DShadow) and bilinear filtering: each
    // lookup is a 2x2 percentage-closer filter.
    bool compare = false;
    // Sampled with bilinear filtering (a post effect's input) instead of as exact texels.
    bool filtered = false;
  };

  // The frame's destination, owned by the platform: never allocated, always read.
  Resource importOutput(const std::string& name = "output");
  Resource createTexture(const std::string& name, TextureDesc desc);

  class PassBuilder {
   public:
    void read(Resource r) { reads.push_back(r); }
    void write(Resource r) { writes.push_back(r); }
    std::vector<Resource> reads, writes;
  };
  // `declare` states the pass's reads and writes; `run` is the work, kept for execute().
  void addPass(const std::string& name, const std::function<void(PassBuilder&)>& declare,
               std::function<void()> run = {});

  struct Plan {
    std::vector<int> passes;              // indices of the passes that run, in order
    std::vector<std::string> passNames;   // the same, by name
    std::vector<std::string> culledNames; // passes declared but not needed
    std::vector<Resource> textures;       // created textures that must be allocated
    bool ok = true;
    // e.g. a pass reading what no pass writes, a handle the graph never made, two resources
    // of one name
    std::string error;
  };
  Plan compile() const;
  // Runs the `run` callbacks of the planned passes, in order; `around` (optional) is told each
  // pass's index before (begin = true) and after it runs, for timing and for what the pass
  // may touch (GraphTargets::beginPass).
  void execute(const Plan& plan, const std::function<void(int pass, bool begin)>& around = {}) const;

  // The names of the resources pass `pass` declared (reads, then writes); empty for a pass the
  // graph does not have.
  std::vector<std::string> declaredNames(const std::string& pass) const;
  // Whether pass number `pass` declared `r` (read or written): what its work may touch.
  bool declares(int pass, Resource r) const;
  const std::string& passName(int pass) const { return passes_[size_t(pass)].name; }

  const std::string& name(Resource r) const { return resources_[size_t(r)].name; }
  const TextureDesc& desc(Resource r) const { return resources_[size_t(r)].desc; }
  bool imported(Resource r) const { return resources_[size_t(r)].imported; }
  size_t resourceCount() const { return resources_.size(); }

 private:
  struct ResourceEntry {
    std::string name;
    TextureDesc desc;
    bool imported = false;
  };
  struct Pass {
    std::string name;
    std::vector<Resource> reads, writes;
    std::function<void()> run;
  };
  std::vector<ResourceEntry> resources_;
  std::vector<Pass> passes_;
};

}  // namespace td
