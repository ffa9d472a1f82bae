// The generated city on the GPU, as the demo page shows it: the demo's scene file
// (scenes/demo-city.json) around the compact cache of a small town, from the street camera
// gen-city writes (city.view.json), per renderer. Its goldens are what the browser test compares the
// demo page against (tests/browser/demo.test.mjs), so the page is checked against the native
// GLES rendering of the very same data and camera.
#include <unistd.h>

#include <filesystem>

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

class CityGolden : public ::testing::TestWithParam<const char*> {};

TEST_P(CityGolden, StreetViewMatchesItsGolden) {
  const std::string renderer = GetParam();
  EngineOptions o = test::optionsUnderTest(320, 180, 3);
  // As the page does: the file's settings, then the renderer the URL asks for.
  {
    Scene probe;
    Input input;
    probe.setInput(&input);
    SceneFileSettings settings;
    std::string error;
    ASSERT_TRUE(loadSceneFile(smallCityScene(), probe, settings, error)) << error;
    applySceneFileSettings(settings, o);
  }
  ASSERT_TRUE(parseRenderPath(renderer, o.renderPath));
  const test::Capture c = test::runHeadless(o, [&](Scene& s) {
    SceneFileSettings settings;
    std::string error;
    ASSERT_TRUE(loadSceneFile(smallCityScene(), s, settings, error)) << error;
    ASSERT_NE(s.currentCamera(), nullptr);
    // The page's start view: the street camera gen-city wrote, through viewer.setCamera
    // (placeCamera + fitClipPlanes).
    JsonValue view;
    const std::string viewFile = (fs::path(smallCityScene()).parent_path() / "city.view.json").string();
    ASSERT_TRUE(readJsonFile(viewFile, view, error)) << error;
    const JsonValue &eye = view.get("eye"), &target = view.get("target");
    ASSERT_EQ(eye.size(), 3u);
    ASSERT_EQ(target.size(), 3u);
    placeCamera(s, glm::vec3(eye[0].asNumber(), eye[1].asNumber(), eye[2].asNumber()),
                glm::vec3(target[0].asNumber(), target[1].asNumber(), target[2].asNumber()));
    fitClipPlanes(s, sceneBounds(s));
  });
  ASSERT_EQ(c.exitCode, 0) << c.error;
  EXPECT_GT(c.stats.lastFrame.triangles, 0);
  EXPECT_GT(c.stats.lastFrame.chunksCulled, 0);  // from inside the town, much is behind
  // Golden tolerance as in GoldenTest.cpp (4/255; 0.5% here: the city is mostly edges).
  EXPECT_TRUE(test::matchesGolden(c.image, "city_" + renderer,
                                  ImageTolerance{4, 0.005}));
}

INSTANTIATE_TEST_SUITE_P(Renderers, CityGolden, ::testing::Values("forward", "deferred", "ssao"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace td
