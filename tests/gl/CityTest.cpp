// The generated city on the GPU, as the demo page shows it: the compact cache of a small town
// from the demo's street view, per renderer. Its goldens are what the browser test compares the
// demo page against (tests/browser/demo.test.mjs), so the page is checked against the native
// GLES rendering of the very same data and camera.
#include <unistd.h>

#include <filesystem>

#include <gtest/gtest.h>

#include "GlTestSupport.h"
#include "assets/CityGenerator.h"
#include "assets/ObjLoader.h"
#include "scene/Camera.h"
#include "scene/FPSController.h"
#include "scene/Input.h"
#include "scenes/BuiltinScenes.h"

namespace td {
namespace {

namespace fs = std::filesystem;

// The scale the browser test's demo uses (tools/make-demo-cities.sh makes the same files).
constexpr double kScale = 0.02;

std::shared_ptr<const PackedMesh> smallCity() {
  static std::shared_ptr<const PackedMesh> mesh = [] {
    const fs::path dir = fs::temp_directory_path() / ("teardrop-city-gl-" + std::to_string(getpid()));
    std::string error;
    EXPECT_TRUE(generateCity({kScale, 1}, dir.string(), nullptr, error)) << error;
    ObjLoadOptions options;
    options.encoding = VertexEncoding::Compact;  // what `convert --compact` writes for the page
    auto m = std::make_shared<PackedMesh>();
    EXPECT_TRUE(loadObjPacked((dir / "city.obj").string(), options, *m, error)) << error;
    // Textures are loaded when the scene is built: keep the folder until the process ends.
    return std::shared_ptr<const PackedMesh>(std::move(m));
  }();
  return mesh;
}

class CityGolden : public ::testing::TestWithParam<const char*> {};

TEST_P(CityGolden, StreetViewMatchesItsGolden) {
  const std::string renderer = GetParam();
  EngineOptions o = test::optionsUnderTest(320, 180, 3);
  ASSERT_TRUE(parseRenderPath(renderer, o.renderPath));
  Input input;  // as in the page: the walking camera, with nobody pressing anything
  const test::Capture c = test::runHeadless(o, [&](Scene& s) {
    buildMeshScene(smallCity(), s);
    ASSERT_NE(s.currentCamera(), nullptr);
    s.currentCamera()->owner().addComponent<FPSController>(input);
    placeStreetCamera(s, sceneBounds(s));
  });
  ASSERT_EQ(c.exitCode, 0) << c.error;
  EXPECT_GT(c.stats.lastFrame.triangles, 0);
  EXPECT_GT(c.stats.lastFrame.chunksCulled, 0);  // from inside the town, much is behind
  // Golden tolerance as in GoldenTest.cpp (4/255; 0.5% here: the city is mostly edges).
  EXPECT_TRUE(test::matchesGolden(c.image, "city_" + renderer + "_" + test::apiUnderTest(),
                                  ImageTolerance{4, 0.005}));
}

INSTANTIATE_TEST_SUITE_P(Renderers, CityGolden, ::testing::Values("forward", "deferred", "ssao"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace td
