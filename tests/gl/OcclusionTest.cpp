// Occlusion culling (OcclusionCuller): chunks hidden behind nearer ones are skipped without
// changing the picture of a still camera, on every path; a moving camera sees a chunk that
// comes into view one frame late, and only then; a camera cut starts over at once.
#include <gtest/gtest.h>

#include "GlTestSupport.h"
#include "assets/Primitives.h"
#include "scene/MeshRenderer.h"
#include "render/SceneRenderer.h"
#include "scene/Camera.h"
#include "scene/Light.h"
#include "scene/Mesh.h"
#include "builders/BuiltinScenes.h"

namespace td {
namespace {

constexpr int kW = 128, kH = 64;
constexpr int kHiddenSpheres = 20;

// A wall facing the camera with 20 spheres behind it (hidden from the start view) and one
// sphere beside it (visible). The camera starts at (0, 0, 6) looking down -z; far 100.
void wallScene(Scene& s) {
  GameObject& sun = s.createObject("sun");
  sun.addComponent<Light>()->ambient = glm::vec3(0.1f);
  sun.transform().lookAt({-0.4f, -0.7f, -1.0f});
  GameObject& wall = s.createObject("wall");
  wall.addComponent<Mesh>()->setData(primitives::single(primitives::cube(1.0f)));
  wall.addComponent<MeshRenderer>()->setMaterial(Material::phong(srgb(0.7f, 0.7f, 0.65f)));
  wall.transform().setScale({6.0f, 4.0f, 0.4f});
  auto sphere = [&](const std::string& name, const glm::vec3& at, const glm::vec3& colour) {
    GameObject& o = s.createObject(name);
    o.addComponent<Mesh>()->setData(primitives::single(primitives::uvSphere(0.3f, 16, 8)));
    o.addComponent<MeshRenderer>()->setMaterial(Material::phong(colour, glm::vec3(0.4f), 24.0f));
    o.transform().setPosition(at);
  };
  for (int i = 0; i < kHiddenSpheres; ++i)
    sphere("behind" + std::to_string(i), {-2.0f + float(i % 5), -1.2f + 0.8f * float(i / 5), -2.0f},
           srgb(0.9f, 0.3f + 0.03f * float(i), 0.2f));
  sphere("beside", {4.5f, 0.0f, 0.0f}, srgb(0.2f, 0.5f, 0.9f));
  s.createObject("camera").addComponent<Camera>()->setClipPlanes(0.1f, 100.0f);
  placeCamera(s, {0, 0, 6}, {0, 0, 0});
}

EngineOptions options(OcclusionMode mode, RenderPath path, int frames) {
  EngineOptions o = test::optionsUnderTest(kW, kH, frames);
  o.occlusion = mode;
  o.renderPath = path;
  return o;
}

// Every frame's picture and statistics, with the camera at eye(k) for frame k, looking at
// the wall's centre. Reading each frame back waits for the GPU, so every query of a frame
// has its answer when the next begins: the counts below do not depend on timing.
struct Frames {
  std::vector<Image> frames;
  std::vector<FrameStats> stats;
  int exitCode = -1;
  std::string error;
  bool conservativeQueries = false;
};
Frames record(EngineOptions o, const std::function<glm::vec3(int)>& eye) {
  Frames r;
  const test::Capture c = test::runHeadless(
      std::move(o),
      [&](Scene& s) {
        wallScene(s);
        placeCamera(s, eye(0), glm::vec3(0.0f));
      },
      [&](Engine& e, int k) {
        Image img;
        img.width = kW;
        img.height = kH;
        EXPECT_TRUE(e.context()->readOutput(img.pixels));
        r.frames.push_back(std::move(img));
        r.stats.push_back(e.stats().lastFrame);
        r.conservativeQueries = e.context()->capabilities().occlusionQueryConservative.available;
        const glm::vec3 next = eye(k + 1);
        placeCamera(e.scene(), next, glm::vec3(0.0f));
      });
  r.exitCode = c.exitCode;
  r.error = c.error;
  return r;
}

size_t differingPixels(const Image& a, const Image& b) {
  size_t n = 0;
  for (size_t i = 0; i + 3 < a.pixels.size(); i += 4)
    if (a.pixels[i] != b.pixels[i] || a.pixels[i + 1] != b.pixels[i + 1] || a.pixels[i + 2] != b.pixels[i + 2])
      ++n;
  return n;
}

TEST(Occlusion, StillCameraHidesWhatIsBehindAndKeepsThePicture) {
  for (RenderPath path : {RenderPath::Forward, RenderPath::DeferredSsao}) {
    SCOPED_TRACE(renderPathName(path));
    const auto still = [](int) { return glm::vec3(0, 0, 6); };
    const Frames off = record(options(OcclusionMode::Off, path, 4), still);
    const Frames on = record(options(OcclusionMode::On, path, 4), still);
    ASSERT_EQ(off.exitCode, 0) << off.error;
    ASSERT_EQ(on.exitCode, 0) << on.error;
    ASSERT_EQ(on.frames.size(), 4u);
    for (size_t k = 0; k < on.frames.size(); ++k)
      EXPECT_EQ(differingPixels(off.frames[k], on.frames[k]), 0u) << "frame " << k;
    // Frame 0 knows nothing and draws everything (in queries); from frame 1 on the spheres
    // behind the wall are boxes only.
    EXPECT_TRUE(on.stats[0].occlusion.restarted);
    EXPECT_EQ(on.stats[0].occlusion.chunksHidden, 0);
    EXPECT_EQ(on.stats[0].occlusion.queries, kHiddenSpheres + 2);
    for (size_t k = 1; k < on.stats.size(); ++k) {
      const FrameStats& f = on.stats[k];
      EXPECT_FALSE(f.occlusion.restarted) << k;
      EXPECT_EQ(f.occlusion.chunksHidden, kHiddenSpheres) << k;
      EXPECT_EQ(f.chunksDrawn, 2) << k;  // the wall and the sphere beside it
      EXPECT_EQ(f.occlusion.results, kHiddenSpheres + 2) << k;  // every query answered
    }
    EXPECT_LT(on.stats.back().triangles, off.stats.back().triangles);
    EXPECT_FALSE(off.stats.back().occlusion.active);
  }
}

TEST(Occlusion, ChunksComingIntoViewAppearOneFrameLate) {
  // The camera slides right past the wall's edge, still facing it (0.2 per frame, under the
  // cut threshold of 1% of far = 1.0), revealing the spheres behind it, then stands still.
  static constexpr int kMoving = 40, kFrames = kMoving + 3;
  const auto slide = [](int k) { return glm::vec3(0.2f * float(std::min(k, kMoving)), 0, 6); };
  const Frames off = record(options(OcclusionMode::Off, RenderPath::Forward, kFrames), slide);
  const Frames on = record(options(OcclusionMode::On, RenderPath::Forward, kFrames), slide);
  ASSERT_EQ(off.exitCode, 0) << off.error;
  ASSERT_EQ(on.exitCode, 0) << on.error;
  ASSERT_EQ(on.frames.size(), size_t(kFrames));
  size_t worst = 0, total = 0;
  int framesWrong = 0;
  for (int k = 0; k < kFrames; ++k) {
    const size_t d = differingPixels(off.frames[size_t(k)], on.frames[size_t(k)]);
    worst = std::max(worst, d);
    total += d;
    framesWrong += d > 0;
    EXPECT_FALSE(on.stats[size_t(k)].occlusion.restarted && k > 0) << k;
  }
  // While moving, a revealed sliver is missing for one frame: a few pixels at most.
  const double pixels = double(kW * kH);
  std::printf("moving camera: %d of %d frames differ; worst %.3f%%, mean %.4f%% of the pixels\n",
              framesWrong, kFrames, 100.0 * double(worst) / pixels, 100.0 * double(total) / pixels / kFrames);
  EXPECT_LE(double(worst) / pixels, 0.01);
  // Some spheres did come into view, so the test exercised the latency ...
  EXPECT_LT(on.stats[size_t(kMoving)].occlusion.chunksHidden, kHiddenSpheres);
  // ... and one frame after the camera stops, the picture is exact again.
  for (int k = kMoving + 1; k < kFrames; ++k)
    EXPECT_EQ(differingPixels(off.frames[size_t(k)], on.frames[size_t(k)]), 0u) << "frame " << k;
}

TEST(Occlusion, ACameraCutStartsOver) {
  // Frame 3 jumps to a view past the wall's end (5 units > 1% of far): nothing from the old
  // view is trusted, so that frame is exact although most spheres were hidden before.
  const auto cut = [](int k) { return k < 3 ? glm::vec3(0, 0, 6) : glm::vec3(5.0f, 0, 3.0f); };
  const Frames off = record(options(OcclusionMode::Off, RenderPath::Forward, 5), cut);
  const Frames on = record(options(OcclusionMode::On, RenderPath::Forward, 5), cut);
  ASSERT_EQ(on.exitCode, 0) << on.error;
  ASSERT_EQ(on.stats.size(), 5u);
  EXPECT_EQ(on.stats[2].occlusion.chunksHidden, kHiddenSpheres);
  EXPECT_TRUE(on.stats[3].occlusion.restarted);
  EXPECT_EQ(on.stats[3].occlusion.chunksHidden, 0);
  for (size_t k = 0; k < 5; ++k) EXPECT_EQ(differingPixels(off.frames[k], on.frames[k]), 0u) << k;
}

TEST(Occlusion, AutoRunsOnlyForFramesWithManyChunks) {
  const auto still = [](int) { return glm::vec3(0, 0, 6); };
  // 22 chunks in view: under kAutoOcclusionChunks, so Auto leaves it off.
  const Frames few = record(options(OcclusionMode::Auto, RenderPath::Forward, 2), still);
  ASSERT_EQ(few.exitCode, 0) << few.error;
  EXPECT_FALSE(few.stats.back().occlusion.active);
  EXPECT_EQ(few.stats.back().occlusion.queries, 0);
  // The built-in scene neither.
  const test::Capture builtin = test::runHeadless(test::optionsUnderTest(64, 32, 2), [](Scene& s) {
    std::string error;
    ASSERT_TRUE(buildBuiltinScene("primitives", s, error)) << error;
  });
  ASSERT_EQ(builtin.exitCode, 0) << builtin.error;
  EXPECT_FALSE(builtin.stats.lastFrame.occlusion.active);
}

TEST(Occlusion, AutoThresholdIsASetting) {
  // The wall scene has 22 chunks in view (the wall, 20 spheres behind it, one beside it):
  // a threshold of 23 keeps Auto off, 22 turns it on and it hides the spheres behind.
  const auto still = [](int) { return glm::vec3(0, 0, 6); };
  EngineOptions above = options(OcclusionMode::Auto, RenderPath::Forward, 3);
  above.occlusionAutoChunks = kHiddenSpheres + 3;
  EngineOptions at = above;
  at.occlusionAutoChunks = kHiddenSpheres + 2;
  const Frames off = record(above, still);
  const Frames on = record(at, still);
  ASSERT_EQ(off.exitCode, 0) << off.error;
  ASSERT_EQ(on.exitCode, 0) << on.error;
  ASSERT_EQ(off.stats.size(), 3u);
  ASSERT_EQ(on.stats.size(), 3u);
  EXPECT_EQ(off.stats.back().chunksDrawn, kHiddenSpheres + 2);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_FALSE(off.stats[k].occlusion.active) << k;
    EXPECT_EQ(off.stats[k].occlusion.queries, 0) << k;
    EXPECT_TRUE(on.stats[k].occlusion.active) << k;
  }
  EXPECT_EQ(on.stats.back().occlusion.chunksHidden, kHiddenSpheres);
  EXPECT_EQ(differingPixels(off.frames.back(), on.frames.back()), 0u);
}

TEST(Occlusion, ExactQueriesWhereConservativeOnesAreMissing) {
  // Desktop GL 4.2 has only the exact kind without ARB_ES3_compatibility; GLES 3.0 has both.
  EngineOptions o = options(OcclusionMode::On, RenderPath::Forward, 3);
  o.context.disabledExtensions.push_back("ARB_ES3_compatibility");
  const auto still = [](int) { return glm::vec3(0, 0, 6); };
  const Frames exact = record(o, still);
  const Frames off = record(options(OcclusionMode::Off, RenderPath::Forward, 3), still);
  ASSERT_EQ(exact.exitCode, 0) << exact.error;
  ASSERT_EQ(off.exitCode, 0) << off.error;
  EXPECT_EQ(exact.conservativeQueries, test::apiUnderTest() == "gles");
  EXPECT_EQ(exact.stats.back().occlusion.chunksHidden, kHiddenSpheres);
  EXPECT_EQ(differingPixels(off.frames.back(), exact.frames.back()), 0u);
}

}  // namespace
}  // namespace td
