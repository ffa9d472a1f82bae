#include <gtest/gtest.h>

#include "render/graph/RenderGraph.h"

namespace td {
namespace {

using Names = std::vector<std::string>;

TEST(RenderGraph, ForwardIsOnePassWritingTheOutput) {
  RenderGraph g;
  const auto out = g.importOutput();
  g.addPass("forward", [&](auto& b) { b.write(out); });
  const auto plan = g.compile();
  ASSERT_TRUE(plan.ok) << plan.error;
  EXPECT_EQ(plan.passNames, Names{"forward"});
  EXPECT_TRUE(plan.culledNames.empty());
  EXPECT_TRUE(plan.textures.empty());  // nothing to allocate: the output is the platform's
}

// The deferred + SSAO shape: when the lighting pass does not read the AO, the AO passes and
// their targets disappear.
struct Deferred {
  RenderGraph g;
  RenderGraph::Resource out, packed, position, depth, ao, aoBlurred;
  explicit Deferred(bool lightingReadsAo) {
    out = g.importOutput();
    packed = g.createTexture("gbuffer.packed", {platform::TextureFormat::RGBA32UI});
    position = g.createTexture("gbuffer.position", {platform::TextureFormat::RGBA32F});
    depth = g.createTexture("gbuffer.depth", {platform::TextureFormat::Depth24});
    ao = g.createTexture("ao", {platform::TextureFormat::R8, 1.0f});
    aoBlurred = g.createTexture("ao.blurred", {platform::TextureFormat::R8});
    g.addPass("gbuffer", [&](auto& b) {
      b.write(packed);
      b.write(position);
      b.write(depth);
    });
    g.addPass("ssao", [&](auto& b) {
      b.read(position);
      b.read(packed);
      b.write(ao);
    });
    g.addPass("ssao-blur", [&](auto& b) {
      b.read(ao);
      b.read(depth);
      b.write(aoBlurred);
    });
    g.addPass("lighting", [&, lightingReadsAo](auto& b) {
      b.read(packed);
      b.read(position);
      if (lightingReadsAo) b.read(aoBlurred);
      b.write(out);
    });
    g.addPass("gui", [&](auto& b) {
      b.read(out);
      b.write(out);
    });
  }
};

TEST(RenderGraph, SsaoChainRunsWhenLightingReadsIt) {
  Deferred d(true);
  const auto plan = d.g.compile();
  ASSERT_TRUE(plan.ok) << plan.error;
  EXPECT_EQ(plan.passNames, (Names{"gbuffer", "ssao", "ssao-blur", "lighting", "gui"}));
  EXPECT_EQ(plan.textures.size(), 5u);
}

TEST(RenderGraph, UnreadPassesAndTheirTargetsAreCulled) {
  Deferred d(false);
  const auto plan = d.g.compile();
  ASSERT_TRUE(plan.ok) << plan.error;
  EXPECT_EQ(plan.passNames, (Names{"gbuffer", "lighting", "gui"}));
  EXPECT_EQ(plan.culledNames, (Names{"ssao", "ssao-blur"}));
  // Only the G-buffer is allocated; ao and ao.blurred are not.
  std::vector<std::string> allocated;
  for (auto r : plan.textures) allocated.push_back(d.g.name(r));
  EXPECT_EQ(allocated, (Names{"gbuffer.packed", "gbuffer.position", "gbuffer.depth"}));
}

TEST(RenderGraph, ReadingWhatNoPassWritesIsAnError) {
  RenderGraph g;
  const auto out = g.importOutput();
  const auto ao = g.createTexture("ao", {platform::TextureFormat::R8});
  g.addPass("lighting", [&](auto& b) {
    b.read(ao);
    b.write(out);
  });
  const auto plan = g.compile();
  EXPECT_FALSE(plan.ok);
  EXPECT_EQ(plan.error, "pass 'lighting' reads 'ao', which no earlier pass writes");
}

// A handle the graph never made (another graph's, a stale one) and two resources of one name
// (the passes' work finds targets by name) are refused when the graph is built.
TEST(RenderGraph, RefusesAnUnknownResourceAndTwoOfOneName) {
  RenderGraph other;
  other.importOutput();
  const auto foreign = other.createTexture("ao", {platform::TextureFormat::R8});
  RenderGraph g;
  const auto out = g.importOutput();
  g.addPass("lighting", [&](auto& b) {
    b.read(foreign);
    b.write(out);
  });
  const auto plan = g.compile();
  EXPECT_FALSE(plan.ok);
  EXPECT_EQ(plan.error, "pass 'lighting' names resource #1, which this graph does not have");
  RenderGraph twice;
  const auto o2 = twice.importOutput();
  const auto a = twice.createTexture("ao", {platform::TextureFormat::R8});
  twice.createTexture("ao", {platform::TextureFormat::R16F});
  twice.addPass("ssao", [&](auto& b) { b.write(a); });
  twice.addPass("lighting", [&](auto& b) {
    b.read(a);
    b.write(o2);
  });
  const auto p2 = twice.compile();
  EXPECT_FALSE(p2.ok);
  EXPECT_EQ(p2.error, "two resources are named 'ao'");
}

TEST(RenderGraph, APassDeclaresWhatItsWorkMayTouch) {
  Deferred d(true);
  EXPECT_EQ(d.g.declaredNames("lighting"), (Names{"gbuffer.packed", "gbuffer.position", "ao.blurred", "output"}));
  EXPECT_TRUE(d.g.declaredNames("no-such-pass").empty());
}

TEST(RenderGraph, ExecuteRunsOnlyPlannedPassesInOrder) {
  Deferred d(false);
  std::vector<std::string> ran;
  RenderGraph g;
  const auto out = g.importOutput();
  const auto tmp = g.createTexture("tmp", {platform::TextureFormat::RGBA8});
  g.addPass("unused", [&](auto& b) { b.write(tmp); }, [&] { ran.push_back("unused"); });
  g.addPass("a", [&](auto& b) { b.write(out); }, [&] { ran.push_back("a"); });
  g.addPass("b", [&](auto& b) {
    b.read(out);
    b.write(out);
  }, [&] { ran.push_back("b"); });
  g.execute(g.compile());
  EXPECT_EQ(ran, (Names{"a", "b"}));
}

}  // namespace
}  // namespace td
