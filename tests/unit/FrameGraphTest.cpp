#include <gtest/gtest.h>

#include "render/FrameStats.h"
#include "render/SceneRenderer.h"
#include "render/passes/FrameGraph.h"
#include "scene/Scene.h"

// The pass objects over the graph, on the CPU: no pass here touches GL.
namespace td {
namespace {

using Names = std::vector<std::string>;

// A pass that records its work, and fails when told to.
class Recording : public RenderPass {
 public:
  Recording(std::string name, std::vector<RenderGraph::Resource> reads, RenderGraph::Resource write, Names& log,
            bool fails = false)
      : RenderPass(std::move(name)), reads_(std::move(reads)), write_(write), log_(log), fails_(fails) {}
  void declare(RenderGraph::PassBuilder& b) const override {
    for (auto r : reads_) b.read(r);
    b.write(write_);
  }
  bool execute(PassContext& ctx) override {
    log_.push_back(name());
    if (fails_) ctx.error = name() + " failed";
    return !fails_;
  }

 private:
  std::vector<RenderGraph::Resource> reads_;
  RenderGraph::Resource write_;
  Names& log_;
  bool fails_;
};

struct FrameRun {
  Scene scene;
  RenderTarget output{0, 4, 4};
  FrameStats stats;
  std::string error;
  GpuMemory memory;
  GraphTargets targets{memory};
  ShaderLibrary shaders{platform::Api::GL, "."};
  PassContext ctx{scene, output, 0, stats, error, targets, shaders, 0};
};

TEST(FrameGraph, RunsTheKeptPassesInOrderAndNeverTheCulledOnes) {
  Names log;
  FrameGraph f;
  const auto a = f.createTexture("a", {});
  const auto unused = f.createTexture("unused", {});
  f.add(std::make_unique<Recording>("makes-a", std::vector<RenderGraph::Resource>{}, a, log));
  f.add(std::make_unique<Recording>("nobody-reads-me", std::vector<RenderGraph::Resource>{}, unused, log));
  f.add(std::make_unique<Recording>("reads-a", std::vector<RenderGraph::Resource>{a}, f.output(), log));
  const auto plan = f.compile();
  ASSERT_TRUE(plan.ok) << plan.error;
  EXPECT_EQ(plan.culledNames, Names{"nobody-reads-me"});
  FrameRun run;
  Names around;
  EXPECT_TRUE(f.execute(plan, run.ctx, [&](int pass, bool begin) {
    if (begin) around.push_back(f.graph().passName(pass));
  }));
  EXPECT_EQ(log, (Names{"makes-a", "reads-a"}));
  EXPECT_EQ(around, log);
}

TEST(FrameGraph, AFailingPassStopsTheFrameWithItsError) {
  Names log;
  FrameGraph f;
  const auto a = f.createTexture("a", {});
  f.add(std::make_unique<Recording>("makes-a", std::vector<RenderGraph::Resource>{}, a, log, true));
  f.add(std::make_unique<Recording>("reads-a", std::vector<RenderGraph::Resource>{a}, f.output(), log));
  FrameRun run;
  EXPECT_FALSE(f.execute(f.compile(), run.ctx, {}));
  EXPECT_EQ(log, Names{"makes-a"});
  EXPECT_EQ(run.error, "makes-a failed");
}

// A pass that declares a handle of another frame's graph is refused when the graph compiles.
TEST(FrameGraph, AForeignHandleIsRefusedAtCompile) {
  Names log;
  FrameGraph other;
  other.createTexture("x", {});
  other.createTexture("y", {});
  const auto foreign = other.createTexture("z", {});
  FrameGraph f;
  f.add(std::make_unique<Recording>("reads-z", std::vector<RenderGraph::Resource>{foreign}, f.output(), log));
  const auto plan = f.compile();
  EXPECT_FALSE(plan.ok);
  EXPECT_EQ(plan.error, "pass 'reads-z' names resource #3, which this graph does not have");
}

}  // namespace
}  // namespace td
