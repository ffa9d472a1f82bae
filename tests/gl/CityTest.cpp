// The generated city on the GPU, as the demo page shows it: the demo's scene file
// (scenes/demo-city.json) around the compact cache of a small town, from the street camera
// gen-city writes (city.view.json), per renderer. Its goldens are what the browser test compares the
// demo page against (tests/browser/demo.test.mjs), so the page is checked against the native
// GLES rendering of the very same data and camera.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <functional>

#include <gtest/gtest.h>

#include "GlTestSupport.h"
#include "citygen/CityGenerator.h"
#include "assets/MeshCache.h"
#include "assets/ObjLoader.h"
#include "core/JsonReader.h"
#include "scene/Camera.h"
#include "scene/FPSController.h"
#include "scene/Input.h"
#include "builders/BuiltinScenes.h"
#include "builders/SceneFile.h"

namespace td {
namespace {

namespace fs = std::filesystem;

// The scale the browser test's demo uses (tools/make-demo-cities.sh makes the same files).
constexpr double kScale = 0.02;

// The folder the page's files come from: city.tdmesh (compact, as `convert --compact`
// writes it), city_atlas.png and scene.json, as tools/make-demo-cities.sh lays them out.
std::string smallCityScene() {
  static const std::string scene = [] {
    const fs::path dir = fs::temp_directory_path() / ("teardrop-city-gl-" + std::to_string(getpid()));
    std::string error;
    EXPECT_TRUE(generateCity({kScale, 1}, dir.string(), nullptr, error)) << error;
    ObjLoadOptions options;
    options.encoding = VertexEncoding::Compact;
    PackedMesh mesh;
    ObjLoadReport report;
    EXPECT_TRUE(loadObjPacked((dir / "city.obj").string(), options, mesh, error, &report)) << error;
    EXPECT_TRUE(writeMeshCache((dir / "city.tdmesh").string(), mesh, report, error)) << error;
    fs::copy_file(std::string(TEARDROP_SCENES_DIR) + "/demo-city.json", dir / "scene.json",
                  fs::copy_options::overwrite_existing);
    return (dir / "scene.json").string();
  }();
  return scene;
}

// The small town from the page's settings (its scene file) and the view `place` sets up, with
// `tune` changing the engine's options last.
test::Capture renderCity(const std::function<void(Scene&)>& place, const std::function<void(EngineOptions&)>& tune,
                         int frames = 2) {
  EngineOptions o = test::optionsUnderTest(320, 180, frames);
  {
    Scene probe;
    Input input;
    probe.setInput(&input);
    SceneFileSettings settings;
    std::string error;
    EXPECT_TRUE(loadSceneFile(smallCityScene(), probe, settings, error)) << error;
    applySceneFileSettings(settings, o);
  }
  tune(o);
  return test::runHeadless(o, [&](Scene& s) {
    SceneFileSettings settings;
    std::string error;
    ASSERT_TRUE(loadSceneFile(smallCityScene(), s, settings, error)) << error;
    ASSERT_NE(s.currentCamera(), nullptr);
    place(s);
  });
}

// The page's start view: the street camera gen-city wrote (city.view.json), through
// viewer.setCamera (placeCamera + fitClipPlanes).
void streetView(Scene& s) {
  JsonValue view;
  std::string error;
  const std::string viewFile = (fs::path(smallCityScene()).parent_path() / "city.view.json").string();
  ASSERT_TRUE(readJsonFile(viewFile, view, error)) << error;
  const JsonValue &eye = view.get("eye"), &target = view.get("target");
  ASSERT_EQ(eye.size(), 3u);
  ASSERT_EQ(target.size(), 3u);
  placeCamera(s, glm::vec3(eye[0].asNumber(), eye[1].asNumber(), eye[2].asNumber()),
              glm::vec3(target[0].asNumber(), target[1].asNumber(), target[2].asNumber()));
  fitClipPlanes(s, sceneBounds(s));
}

class CityGolden : public ::testing::TestWithParam<const char*> {};

TEST_P(CityGolden, StreetViewMatchesItsGolden) {
  const std::string renderer = GetParam();
  // As the page does: the file's settings, then the renderer the URL asks for.
  const test::Capture c = renderCity(streetView, [&](EngineOptions& o) {
    ASSERT_TRUE(parseRenderPath(renderer, o.renderPath));
  }, 3);
  ASSERT_EQ(c.exitCode, 0) << c.error;
  EXPECT_GT(c.stats.lastFrame.triangles, 0);
  EXPECT_GT(c.stats.lastFrame.chunksCulled, 0);  // from inside the town, much is behind
  // Golden tolerance as in GoldenTest.cpp (4/255; 0.5% here: the city is mostly edges).
  EXPECT_TRUE(test::matchesGolden(c.image, "city_" + renderer,
                                  ImageTolerance{4, 0.005}));
}

INSTANTIATE_TEST_SUITE_P(Renderers, CityGolden, ::testing::Values("forward", "deferred", "ssao"),
                         [](const auto& info) { return std::string(info.param); });

// From outside the town, above the roofs, looking down across all of it.
void farView(Scene& s) {
  const Bounds b = sceneBounds(s);
  const glm::vec3 centre = 0.5f * (b.min + b.max), size = b.max - b.min;
  const float across = std::max(size.x, size.z);
  placeCamera(s, centre + glm::vec3(0.0f, 0.45f * across, 0.9f * across), centre);
  fitClipPlanes(s, b);
}

// Camera-relative rendering on the city (docs/depth.md): the town, camera included, 10^3, 10^5
// and 10^6 units from the origin draws the picture it draws at the origin, within 40 dB PSNR,
// from the street and from afar, forward and deferred + SSAO.
TEST(LargeWorlds, TheCityFarFromTheOriginDrawsThePictureAtTheOrigin) {
  for (const char* path : {"forward", "ssao"}) {
    using View = void (*)(Scene&);
    for (const std::pair<const char*, View>& entry : {std::pair<const char*, View>{"street", streetView},
                                                        std::pair<const char*, View>{"far", farView}}) {
      // Not a structured binding: clang 14 (the sanitizer build) cannot capture one in a lambda.
      const char* name = entry.first;
      const View view = entry.second;
      SCOPED_TRACE(std::string(path) + ", " + name + " view");
      auto at = [&](double offset) {
        return renderCity(view, [&](EngineOptions& o) {
          ASSERT_TRUE(parseRenderPath(path, o.renderPath));
          o.worldOffset = glm::dvec3(offset, 0.0, -offset);
        });
      };
      const test::Capture origin = at(0.0);
      ASSERT_EQ(origin.exitCode, 0) << origin.error;
      for (double d : {1e3, 1e5, 1e6}) {
        const test::Capture far = at(d);
        ASSERT_EQ(far.exitCode, 0) << far.error;
        const double db = peakSignalToNoise(far.image, origin.image);
        std::printf("city %s %s view at %.0e: %.1f dB\n", path, name, d, db);
        EXPECT_GE(db, 40.0) << "offset " << d;
      }
    }
  }
}

// The city's own far view does not z-fight: drawn with the planes the viewer fits (near =
// far / 10^4), reversed, it is the picture drawn with near pushed out to half the distance of
// the town's nearest corner, where depth has precision to spare: at most 2 pixels differ by more
// than 8/255. Standard depth with the fitted planes shows more (printed), which shows the check
// sees z-fighting at all.
TEST(Depth, TheCitysFarViewDoesNotZFight) {
  auto draw = [](DepthMode mode, bool nearOut) {
    return renderCity([nearOut](Scene& s) {
      farView(s);
      if (!nearOut) return;
      Camera* c = s.currentCamera();
      const Bounds b = sceneBounds(s);
      const glm::vec3 eye = c->owner().transform().worldPosition();
      const float nearest = glm::length(glm::clamp(eye, b.min, b.max) - eye);
      c->setClipPlanes(0.5f * nearest, c->farPlane());
    }, [mode](EngineOptions& o) {
      o.renderPath = RenderPath::Forward;
      o.depth = mode;
    });
  };
  const test::Capture reference = draw(DepthMode::Reversed, true);
  const test::Capture fitted = draw(DepthMode::Auto, false);
  const test::Capture standard = draw(DepthMode::Standard, false);
  for (const test::Capture* c : {&reference, &fitted, &standard}) ASSERT_EQ(c->exitCode, 0) << c->error;
  const ImageTolerance tolerance{8, 0.0};
  const ImageComparison f = compareImages(fitted.image, reference.image, tolerance);
  const ImageComparison st = compareImages(standard.image, reference.image, tolerance);
  std::printf("city far view against near pushed out: %s %.3f%% of pixels differ, standard %.3f%%\n",
              fitted.stats.lastFrame.depth.mode.c_str(), 100 * f.differingFraction, 100 * st.differingFraction);
  if (fitted.stats.lastFrame.depth.mode != "reversed") return;  // no clip control: auto is standard
  EXPECT_LE(f.differingPixels, 2) << f.describe();
  // The check sees z-fighting: standard depth at the same planes shows it (18 pixels here).
  EXPECT_GT(st.differingPixels, 5) << st.describe();
}

}  // namespace
}  // namespace td
