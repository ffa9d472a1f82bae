// GPU-ready meshes on the GPU: the compact (quantised) layout renders like the exact one, and
// chunks outside the frustum are skipped without changing the picture.
#include <gtest/gtest.h>

#include "GlTestSupport.h"
#include "scene/Camera.h"
#include "builders/BuiltinScenes.h"

namespace td {
namespace {

const std::string kModels = std::string(TEARDROP_TESTDATA_DIR) + "/obj/tinyobjloader-models";

test::Capture renderModel(const ModelLoadOptions& load, const glm::vec3* eye = nullptr,
                          const glm::vec3* target = nullptr) {
  return test::renderHeadless(
      [&](Scene& s) {
        std::string error;
        ObjLoadReport report;
        ASSERT_TRUE(buildModelScene(kModels + "/cornell_box.obj", s, error, &report, load))
            << error;
        if (eye) {
          placeCamera(s, *eye, *target);
          s.currentCamera()->setClipPlanes(1.0f, 3000.0f);
        }
      },
      200, 200);
}

ModelLoadOptions noCache(VertexEncoding e, uint32_t chunkTriangles = 16384) {
  ModelLoadOptions o;
  o.cache = CachePolicy::Off;
  o.obj.encoding = e;
  o.obj.chunkTriangles = chunkTriangles;
  return o;
}

TEST(PackedMesh, CompactRendersLikeExact) {
  const test::Capture exact = renderModel(noCache(VertexEncoding::Exact));
  const test::Capture compact = renderModel(noCache(VertexEncoding::Compact));
  ASSERT_EQ(exact.exitCode, 0);
  ASSERT_EQ(compact.exitCode, 0);
  EXPECT_GT(compact.stats.lastFrame.triangles, 0);
  EXPECT_EQ(compact.stats.lastFrame.triangles, exact.stats.lastFrame.triangles);
  // Quantised positions (grid step 2^-7 for the 560-unit box) and 10-bit normals move
  // shading by a few levels at most and silhouettes by under a pixel.
  const ImageTolerance t{6, 0.01};
  const ImageComparison d = compareImages(exact.image, compact.image, t);
  EXPECT_TRUE(d.passes(t)) << d.describe();
  EXPECT_LT(compact.stats.lastFrame.memory.bufferBytes, exact.stats.lastFrame.memory.bufferBytes);
}

TEST(PackedMesh, ChunksOutsideTheViewAreCulledAndThePictureIsTheSame) {
  // From the middle of the box towards one wall, with small chunks: the wall behind the
  // camera is culled. Drawing whole shapes (one chunk each) must give the same picture.
  const glm::vec3 eye(278.0f, 274.0f, 280.0f), target(556.0f, 274.0f, 280.0f);
  const test::Capture chunked = renderModel(noCache(VertexEncoding::Exact, 2), &eye, &target);
  const test::Capture whole = renderModel(noCache(VertexEncoding::Exact, 1u << 30), &eye, &target);
  ASSERT_EQ(chunked.exitCode, 0);
  ASSERT_EQ(whole.exitCode, 0);
  // Whole shapes behind the camera are culled either way; small chunks also cut the
  // shapes the view only partly covers.
  EXPECT_GT(chunked.stats.lastFrame.chunksCulled, whole.stats.lastFrame.chunksCulled);
  EXPECT_GT(chunked.stats.lastFrame.chunksDrawn, 0);
  EXPECT_LT(chunked.stats.lastFrame.triangles, whole.stats.lastFrame.triangles);
  const ImageTolerance same{0, 0.0};
  const ImageComparison d = compareImages(chunked.image, whole.image, same);
  EXPECT_TRUE(d.passes(same)) << d.describe();
}

}  // namespace
}  // namespace td
