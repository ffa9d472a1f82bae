// The draw list (render/DrawList), on the CPU: what is in view, which lights each object
// receives, the front-to-back order, the occlusion culler's hidden chunks and the index runs
// the submitter draws. The GL tests (OcclusionTest, the goldens) see the same list drawn.
#include <map>
#include <set>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "render/DrawList.h"

namespace td {
namespace {

// A camera at the origin looking down -z, 90 degrees, near 0.1, far 100.
DrawView view() {
  DrawView v;
  v.viewProjection = glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 100.0f);
  v.eye = glm::vec3(0.0f);
  v.nearPlane = 0.1f;
  v.farPlane = 100.0f;
  v.occlusion = OcclusionMode::Off;
  return v;
}

Bounds box(glm::vec3 centre, float half = 0.5f) {
  Bounds b;
  b.expand(centre - glm::vec3(half));
  b.expand(centre + glm::vec3(half));
  return b;
}

// One shape whose chunks are unit boxes at `centres`, each `indices` indices long, one after
// the other in the index buffer.
PackedShape shapeOf(const std::vector<glm::vec3>& centres, uint32_t indices = 6) {
  PackedShape s;
  for (const glm::vec3& c : centres) {
    MeshChunk chunk;
    chunk.firstIndex = s.indexCount;
    chunk.indexCount = indices;
    chunk.bounds = box(c);
    s.bounds.expand(chunk.bounds);
    s.chunks.push_back(chunk);
    s.indexCount += indices;
  }
  return s;
}

DrawSource source(const PackedMesh& mesh, uint64_t serial = 1, glm::mat4 model = glm::mat4(1.0f)) {
  DrawSource s;
  s.model = model;
  s.packed = &mesh;
  s.serial = serial;
  return s;
}

GpuLight point(glm::vec3 at, float range, bool specular = false) {
  GpuLight l{};
  l.position = glm::vec4(at, 1.0f);
  l.diffuse = glm::vec4(1.0f, 1.0f, 1.0f, range);
  l.specular = glm::vec4(glm::vec3(specular ? 1.0f : 0.0f), 0.0f);
  return l;
}

GpuLight sun() {
  GpuLight l{};
  l.position = glm::vec4(0.0f, 1.0f, 0.0f, 0.0f);
  l.diffuse = glm::vec4(1.0f);
  l.specular = glm::vec4(1.0f, 1.0f, 1.0f, 0.0f);
  return l;
}

// Hides the chunks listed (by chunk index) and records what the list asked of it.
class FakeOcclusion final : public ChunkOcclusion {
 public:
  std::set<uint32_t> hide;
  std::set<uint32_t> pending;  // chunks whose query is in flight
  std::vector<uint32_t> queued;
  int frames = 0;
  void beginFrame(const glm::vec3&, const glm::dvec3&, float) override { ++frames; }
  OcclusionSlot& slot(uint64_t serial, size_t shape, size_t, uint32_t chunk, size_t) override {
    OcclusionSlot& s = slots_[{serial, shape, chunk}];
    s.pending = pending.count(chunk) > 0;
    s.query = chunk;  // which chunk the slot is, for the tests
    return s;
  }
  bool shouldDraw(OcclusionSlot& s, const Bounds&, float) override { return !hide.count(s.query); }
  void queueBox(OcclusionSlot& s, const Bounds&) override { queued.push_back(s.query); }
  bool restarted() const override { return false; }
  int resultsRead() const override { return 0; }

 private:
  std::map<std::tuple<uint64_t, size_t, uint32_t>, OcclusionSlot> slots_;
};

TEST(DrawList, ChunksOutsideTheFrustumAreCulledAndCounted) {
  PackedMesh mesh;
  // In front, behind the camera, far to the left, beyond the far plane.
  mesh.shapes.push_back(shapeOf({{0, 0, -5}, {0, 0, 5}, {-50, 0, -5}, {0, 0, -150}}));
  PackedMesh behind;
  behind.shapes.push_back(shapeOf({{0, 0, 10}}));
  DrawList list;
  FrameStats stats;
  list.build({source(mesh), source(behind, 2)}, view(), nullptr, stats);
  EXPECT_EQ(stats.chunksDrawn, 1);
  EXPECT_EQ(stats.chunksCulled, 4);
  EXPECT_EQ(stats.objectsDrawn, 2);  // objects are counted; shapes with nothing in view are not listed
  ASSERT_EQ(list.shapes.size(), 1u);
  ASSERT_EQ(list.runs.size(), 1u);
  EXPECT_EQ(list.runs[0].firstIndex, 0u);
  EXPECT_EQ(list.runs[0].indexCount, 6u);
}

// Reversed depth's clip depth is [0, 1]: its far plane is z >= 0, which GL's -w <= z rows would
// miss (with the reversed projection they put the far plane at infinity).
TEST(DrawList, TheFarPlaneCullsWithReversedDepthToo) {
  PackedMesh mesh;
  mesh.shapes.push_back(shapeOf({{0, 0, -5}, {0, 0, -150}}));  // before and beyond the far plane (100)
  DrawView v = view();
  v.viewProjection = glm::perspectiveRH_ZO(glm::radians(90.0f), 1.0f, 100.0f, 0.1f);  // far and near swapped
  v.zeroToOneDepth = true;
  DrawList list;
  FrameStats stats;
  list.build({source(mesh)}, v, nullptr, stats);
  EXPECT_EQ(stats.chunksDrawn, 1);
  EXPECT_EQ(stats.chunksCulled, 1);
  v.zeroToOneDepth = false;  // read as [-1, 1]: the far chunk is kept
  FrameStats loose;
  list.build({source(mesh)}, v, nullptr, loose);
  EXPECT_EQ(loose.chunksDrawn, 2);
}

TEST(DrawList, ShapesAndChunksGoNearToFar) {
  PackedMesh far, near;
  far.shapes.push_back(shapeOf({{0, 0, -30}, {0, 0, -20}}));
  near.shapes.push_back(shapeOf({{0, 0, -9}, {0, 0, -3}, {0, 0, -6}}));
  DrawList list;
  FrameStats stats;
  list.build({source(far, 1), source(near, 2)}, view(), nullptr, stats);
  ASSERT_EQ(list.shapes.size(), 2u);
  EXPECT_EQ(list.objects[list.shapes[0].object].source.serial, 2u);  // the near object first
  EXPECT_NEAR(list.shapes[0].distance2, 2.5f * 2.5f, 1e-4f);       // its nearest box face
  // Within the near shape: chunks 1 (z=-3), 2 (z=-6), 0 (z=-9).
  const DrawList::Shape& s = list.shapes[0];
  ASSERT_EQ(s.chunkCount, 3u);
  EXPECT_EQ(list.chunks[s.firstChunk].chunk, 1u);
  EXPECT_EQ(list.chunks[s.firstChunk + 1].chunk, 2u);
  EXPECT_EQ(list.chunks[s.firstChunk + 2].chunk, 0u);
  // Chunks 1 then 2 follow each other in the index buffer: one run; chunk 0 does not follow 2.
  ASSERT_EQ(s.runCount, 2u);
  EXPECT_EQ(list.runs[s.firstRun].firstIndex, 6u);
  EXPECT_EQ(list.runs[s.firstRun].indexCount, 12u);
  EXPECT_EQ(list.runs[s.firstRun + 1].firstIndex, 0u);
  EXPECT_EQ(list.runs[s.firstRun + 1].indexCount, 6u);
  // The far shape's chunks go 1 then 0: two runs, near first.
  const DrawList::Shape& f = list.shapes[1];
  ASSERT_EQ(f.runCount, 2u);
  EXPECT_EQ(list.runs[f.firstRun].firstIndex, 6u);
  EXPECT_EQ(list.runs[f.firstRun + 1].firstIndex, 0u);
}

TEST(DrawList, ChunksInIndexOrderJoinOneDraw) {
  PackedMesh mesh;
  mesh.shapes.push_back(shapeOf({{0, 0, -3}, {0, 0, -5}, {0, 0, -7}, {0, 0, -9}}));
  DrawList list;
  FrameStats stats;
  list.build({source(mesh)}, view(), nullptr, stats);
  ASSERT_EQ(list.runs.size(), 1u);
  EXPECT_EQ(list.runs[0].firstIndex, 0u);
  EXPECT_EQ(list.runs[0].indexCount, 24u);
  EXPECT_EQ(list.runs[0].query, nullptr);
}

TEST(DrawList, EmptyShapesAreNotListed) {
  PackedMesh mesh;
  mesh.shapes.push_back(PackedShape{});
  mesh.shapes.push_back(shapeOf({{0, 0, -3}}));
  DrawList list;
  FrameStats stats;
  list.build({source(mesh)}, view(), nullptr, stats);
  ASSERT_EQ(list.shapes.size(), 1u);
  EXPECT_EQ(list.shapes[0].shape, 1u);
}

TEST(DrawList, EachObjectGetsTheLightsThatReachIt) {
  PackedMesh mesh;
  mesh.shapes.push_back(shapeOf({{0, 0, 0}}));
  // Object A at z=-5, object B at z=-50. The sun reaches both; a point light at z=-5 with
  // range 2 reaches A alone; a point light at z=-80 range 1 reaches neither.
  const std::vector<GpuLight> lights{point({0, 0, -5}, 2, true), sun(), point({0, 0, -80}, 1)};
  DrawView v = view();
  v.lights = lights.data();
  v.lightCount = int(lights.size());
  DrawList list;
  FrameStats stats;
  list.build({source(mesh, 1, glm::translate(glm::mat4(1.0f), {0, 0, -5})),
              source(mesh, 2, glm::translate(glm::mat4(1.0f), {0, 0, -50}))},
             v, nullptr, stats);
  ASSERT_EQ(list.objects.size(), 2u);
  const DrawList::Object& a = list.objects[0];
  const DrawList::Object& b = list.objects[1];
  ASSERT_EQ(a.lights, 2);
  EXPECT_EQ(a.lightIndex[0].x, 0);
  EXPECT_EQ(a.lightIndex[0].y, 1);
  // A's lights are the frame's first two: the in-order variant; light 0 is a point light;
  // both have specular colour.
  EXPECT_EQ(a.lightVariant, lightVariantDefines(2, true, 0b01u, 0b11u));
  ASSERT_EQ(b.lights, 1);
  EXPECT_EQ(b.lightIndex[0].x, 1);
  EXPECT_EQ(b.lightVariant, lightVariantDefines(1, false, 0u, 0b1u));  // the sun, not the frame's first
  EXPECT_EQ(stats.lightObjectPairsCulled, 3);  // (0, B), (2, A), (2, B)
  EXPECT_EQ(stats.lightsSkipped, 1);           // light 2 reaches nothing drawn

  // Without range culling every light reaches every object.
  v.lightRangeCulling = false;
  FrameStats all;
  list.build({source(mesh, 1, glm::translate(glm::mat4(1.0f), {0, 0, -5}))}, v, nullptr, all);
  EXPECT_EQ(list.objects[0].lights, 3);
  EXPECT_EQ(all.lightObjectPairsCulled, 0);
  EXPECT_EQ(all.lightsSkipped, 0);
}

TEST(DrawList, LightVariantsStopAtTheirLimit) {
  EXPECT_EQ(lightVariantDefines(0, true, 0, 0).front(), "TD_LIGHT_COUNT=0");
  EXPECT_FALSE(lightVariantDefines(kLightVariants, true, 0, 0).empty());
  EXPECT_TRUE(lightVariantDefines(kLightVariants + 1, true, 0, 0).empty());  // the general program
}

TEST(DrawList, CompactPositionsCarryTheirGridInTheDrawMatrices) {
  PackedMesh mesh;
  mesh.shapes.push_back(shapeOf({{0, 0, -3}}));
  mesh.encoding = VertexEncoding::Compact;
  mesh.grid.offset = glm::vec3(1, 2, 3);
  mesh.grid.step = 0.25f;
  DrawList list;
  FrameStats stats;
  list.build({source(mesh)}, view(), nullptr, stats);
  const DrawList::Object& o = list.objects[0];
  EXPECT_EQ(o.drawModel * glm::vec4(4, 0, 0, 1), glm::vec4(2, 2, 3, 1));  // offset + step * stored
  EXPECT_FLOAT_EQ(o.drawNormalMatrix[0][0], 4.0f);                        // the step undone for normals
}

TEST(DrawList, OcclusionRunsFromTheAutoThresholdAndSaysWhy) {
  PackedMesh mesh;
  mesh.shapes.push_back(shapeOf({{0, 0, -3}, {0, 0, -5}, {0, 0, -7}}));
  FakeOcclusion occlusion;
  DrawView v = view();
  v.occlusion = OcclusionMode::Auto;
  v.occlusionAutoChunks = 4;
  DrawList list;
  FrameStats below;
  list.build({source(mesh)}, v, &occlusion, below);
  EXPECT_FALSE(list.occlusionActive);
  EXPECT_EQ(occlusion.frames, 0);  // the culler is not consulted
  ASSERT_EQ(below.effects.size(), 1u);
  EXPECT_EQ(below.effects[0].reason, "auto: 3 chunks in view < 4");
  v.occlusionAutoChunks = 3;
  FrameStats at;
  list.build({source(mesh)}, v, &occlusion, at);
  EXPECT_TRUE(list.occlusionActive);
  EXPECT_TRUE(at.occlusion.active);
  EXPECT_EQ(at.effects[0].reason, "auto: 3 chunks in view >= 3");
  // Without a culler it cannot run, whatever the setting.
  v.occlusion = OcclusionMode::On;
  FrameStats none;
  list.build({source(mesh)}, v, nullptr, none);
  EXPECT_FALSE(list.occlusionActive);
}

TEST(DrawList, HiddenChunksAreNotDrawnAndTheirBoxesAreTested) {
  PackedMesh mesh;
  mesh.shapes.push_back(shapeOf({{0, 0, -3}, {0, 0, -5}, {0, 0, -7}, {0, 0, -9}}));
  FakeOcclusion occlusion;
  occlusion.hide = {1};
  occlusion.pending = {2, 3};  // their queries are in flight: drawn without a new one
  DrawView v = view();
  v.occlusion = OcclusionMode::On;
  DrawList list;
  FrameStats stats;
  list.build({source(mesh)}, v, &occlusion, stats);
  EXPECT_EQ(occlusion.frames, 1);
  EXPECT_EQ(stats.occlusion.chunksHidden, 1);
  EXPECT_EQ(stats.chunksDrawn, 3);
  EXPECT_EQ(occlusion.queued, std::vector<uint32_t>{1});
  const DrawList::Shape& s = list.shapes[0];
  ASSERT_EQ(s.chunkCount, 3u);
  EXPECT_TRUE(list.chunks[s.firstChunk + 3].hidden);  // after the count
  // Chunk 0 is drawn alone inside its query; chunks 2 and 3 join one plain draw; the hidden
  // chunk 1 is a gap.
  ASSERT_EQ(s.runCount, 2u);
  const DrawList::Run& queried = list.runs[s.firstRun];
  ASSERT_NE(queried.query, nullptr);
  EXPECT_EQ(queried.query->query, 0u);
  EXPECT_EQ(queried.firstIndex, 0u);
  EXPECT_EQ(queried.indexCount, 6u);
  const DrawList::Run& plain = list.runs[s.firstRun + 1];
  EXPECT_EQ(plain.query, nullptr);
  EXPECT_EQ(plain.firstIndex, 12u);
  EXPECT_EQ(plain.indexCount, 12u);
}

TEST(DrawList, EverythingHiddenLeavesTheShapeWithoutRuns) {
  PackedMesh mesh;
  mesh.shapes.push_back(shapeOf({{0, 0, -3}, {0, 0, -5}}));
  FakeOcclusion occlusion;
  occlusion.hide = {0, 1};
  DrawView v = view();
  v.occlusion = OcclusionMode::On;
  DrawList list;
  FrameStats stats;
  list.build({source(mesh)}, v, &occlusion, stats);
  ASSERT_EQ(list.shapes.size(), 1u);
  EXPECT_EQ(list.shapes[0].chunkCount, 0u);
  EXPECT_EQ(list.shapes[0].runCount, 0u);
  EXPECT_EQ(stats.chunksDrawn, 0);
}

TEST(DrawList, RebuildingReusesTheList) {
  PackedMesh mesh;
  mesh.shapes.push_back(shapeOf({{0, 0, -3}, {0, 0, -5}}));
  DrawList list;
  FrameStats first, second;
  list.build({source(mesh)}, view(), nullptr, first);
  list.build({source(mesh)}, view(), nullptr, second);
  EXPECT_EQ(list.objects.size(), 1u);
  EXPECT_EQ(list.chunks.size(), 2u);
  EXPECT_EQ(list.runs.size(), 1u);
  EXPECT_EQ(second.chunksDrawn, 2);
}

TEST(DrawList, NonFiniteTransformsHideNothing) {
  // A NaN model matrix gives NaN boxes: the frustum cannot rule them out, so they are drawn
  // (the shaders' own checks decide what shows) rather than silently dropped.
  PackedMesh mesh;
  mesh.shapes.push_back(shapeOf({{0, 0, -3}}));
  glm::mat4 nan(1.0f);
  nan[3].x = std::nanf("");
  DrawList list;
  FrameStats stats;
  list.build({source(mesh, 1, nan)}, view(), nullptr, stats);
  EXPECT_EQ(stats.chunksDrawn, 1);
}

}  // namespace
}  // namespace td
