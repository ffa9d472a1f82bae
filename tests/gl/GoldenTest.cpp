// Golden images through the API under test (CTest runs this suite for gl and gles).
#include <gtest/gtest.h>

#include "GlTestSupport.h"
#include "builders/BuiltinScenes.h"

namespace td {
namespace {

// Tolerances, each with its reason:
// - maxChannelDifference 4/255: llvmpipe releases differ in the last bits of pow/exp in the
//   sRGB encode and of attribute interpolation; a real shading change moves far more.
// - maxDifferingFraction 0.3%: rasterisation rules let silhouette pixels flip between Mesa
//   versions; the primitives view at 320x180 has about 1500 silhouette pixels, 0.3% = 173.
//   A missing object or wrong material changes several percent.
const ImageTolerance kGoldenTolerance{4, 0.003};

const std::string kModels = std::string(TEARDROP_TESTDATA_DIR) + "/obj/tinyobjloader-models";

TEST(Golden, PrimitivesScene) {
  const test::Capture c = test::renderHeadless(
      [](Scene& s) {
        std::string error;
        ASSERT_TRUE(buildBuiltinScene("primitives", s, error)) << error;
      },
      320, 180, 3);
  ASSERT_EQ(c.exitCode, 0);
  EXPECT_EQ(c.stats.lastFrame.passes, std::vector<std::string>{"forward"});
  EXPECT_EQ(c.stats.lastFrame.drawCalls, 6);
  EXPECT_TRUE(test::matchesGolden(c.image, "primitives", kGoldenTolerance));
}

TEST(Golden, ObjModelFramedOnItsBounds) {
  const test::Capture c = test::renderHeadless(
      [](Scene& s) {
        std::string error;
        ASSERT_TRUE(buildModelScene(kModels + "/cornell_box.obj", s, error)) << error;
      },
      200, 200);
  ASSERT_EQ(c.exitCode, 0);
  EXPECT_GT(c.stats.lastFrame.triangles, 0);
  EXPECT_TRUE(test::matchesGolden(c.image, "cornell_box",
                                  kGoldenTolerance));
}

// The same GLSL ES source through both flavours gives the same picture: the GLES path is what
// the browser runs, so this is the native proof of the web shaders.
TEST(Golden, GlAndGlesAgree) {
  Image images[2];
  int i = 0;
  for (platform::Api api : {platform::Api::GL, platform::Api::GLES}) {
    platform::ContextOptions o = test::contextUnderTest(320, 180);
    o.api = api;
    const test::Capture c = test::renderHeadless(
        [](Scene& s) {
          std::string error;
          ASSERT_TRUE(buildBuiltinScene("primitives", s, error)) << error;
        },
        320, 180, 3, &o);
    ASSERT_EQ(c.exitCode, 0);
    images[i++] = c.image;
  }
  const ImageComparison cmp = compareImages(images[0], images[1], kGoldenTolerance);
  EXPECT_TRUE(cmp.passes(kGoldenTolerance)) << cmp.describe();
}

}  // namespace
}  // namespace td
