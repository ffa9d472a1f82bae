// The scene's depth (render/DepthMode.h, docs/depth.md): reversed-Z float depth where the
// context has clip control, GL's standard depth where it has not or where asked, both through
// every path that tests or reads depth.
#include <glm/gtc/quaternion.hpp>

#include "GlTestSupport.h"
#include "assets/Primitives.h"
#include "builders/BuiltinScenes.h"
#include "render/CapabilitiesJson.h"
#include "render/Material.h"
#include "scene/Camera.h"
#include "scene/Mesh.h"
#include "scene/MeshRenderer.h"

namespace td {
namespace {

constexpr int kColumns = 6;
constexpr float kDistances[kColumns] = {10, 50, 200, 500, 1000, 2000};
// The back quad's distance beyond the front one's, relative to the distance.
constexpr float kSeparation = 1e-4f;

// Pairs of parallel quads, a green one in front and a red one kSeparation of its distance behind
// it, at each of kDistances, each pair in its own column of the picture. The camera sits at the
// origin looking down -z with the city's near plane (0.05) and a far plane beyond the last pair.
void stackedPlanes(Scene& s, float farPlane) {
  // Each pair faces back along its own view ray (+Y to +Z, then about the vertical), turned 45
  // degrees further like a wall seen at an angle: each quad spans a range of depths, so its
  // depths round pixel by pixel (a quad facing the camera has one depth, one rounding, and ties
  // go to the quad drawn first). The same angle in every column: a fixed turn would show the
  // outer columns edge-on or from behind.
  const float halfWidth = std::tan(glm::radians(30.0f)) * kColumns;  // per unit of distance, aspect 6
  for (int i = 0; i < kColumns; ++i) {
    const float d = kDistances[i];
    const float x = (float(i) + 0.5f - kColumns / 2.0f) * 2.0f * halfWidth / kColumns * d;
    const float towardsCamera = std::atan2(-x, d);
    const glm::quat facing = glm::angleAxis(towardsCamera + glm::radians(45.0f), glm::vec3(0, 1, 0)) *
                             glm::angleAxis(glm::radians(90.0f), glm::vec3(1, 0, 0));
    for (int back = 0; back < 2; ++back) {
      GameObject& o = s.createObject(back ? "back" : "front");
      o.addComponent<Mesh>()->setData(primitives::single(primitives::plane(0.6f * d, 0.8f * d)));
      o.addComponent<MeshRenderer>()->setMaterial(
          Material::basic(back ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
      o.transform().setRotation(facing);
      // The back quad kSeparation of the distance behind the front one, along their normal.
      const glm::vec3 normal = facing * glm::vec3(0, 1, 0);
      o.transform().setPosition(glm::vec3(x, 0.0f, -d) - (back ? kSeparation * d : 0.0f) * normal);
    }
  }
  s.background = glm::vec3(0.0f);
  GameObject& cam = s.createObject("camera");
  Camera* c = cam.addComponent<Camera>();
  c->setFieldOfView(60.0f);
  c->setClipPlanes(0.05f, farPlane);
}

struct Fighting {
  double share = 0;  // of the quads' pixels, those where the back quad shows through
  int covered = 0;
  int coveredInColumn[kColumns] = {};
  std::string mode, format, reason, far;
};

Fighting render(DepthMode mode, RenderPath path, float farPlane = 5000.0f, bool infiniteFar = false) {
  constexpr int kWidth = 240;
  EngineOptions o = test::optionsUnderTest(kWidth, 40, 1);
  o.depth = mode;
  o.renderPath = path;
  o.infiniteFar = infiniteFar;
  const test::Capture c = test::runHeadless(o, [farPlane](Scene& s) { stackedPlanes(s, farPlane); });
  EXPECT_EQ(c.exitCode, 0) << c.error;
  Fighting f;
  int wrong = 0;
  for (size_t i = 0; i + 3 < c.image.pixels.size(); i += 4) {
    const int r = c.image.pixels[i], g = c.image.pixels[i + 1];
    if (r < 64 && g < 64) continue;  // background
    ++f.covered;
    ++f.coveredInColumn[int(i / 4 % kWidth) * kColumns / kWidth];
    wrong += r > g;
  }
  f.far = c.stats.lastFrame.depth.far;
  f.share = f.covered ? double(wrong) / f.covered : 1.0;
  f.mode = c.stats.lastFrame.depth.mode;
  f.format = c.stats.lastFrame.depth.format;
  f.reason = c.stats.lastFrame.depth.reason;
  return f;
}

// Quads 10^-4 of their distance apart, from 10 to 2000 units: reversed float depth keeps them
// apart everywhere; standard depth cannot past a few hundred units (its share is measured and
// printed, and must be far worse, which shows the check sees z-fighting at all).
TEST(Depth, ReversedFloatDepthSeparatesStackedPlanesToTwoThousandUnits) {
  for (RenderPath path : {RenderPath::Forward, RenderPath::Deferred}) {
    SCOPED_TRACE(renderPathName(path));
    const Fighting reversed = render(DepthMode::Auto, path);
    const Fighting standard = render(DepthMode::Standard, path);
    EXPECT_GT(reversed.covered, 240 * 40 / 10);
    for (int i = 0; i < kColumns; ++i)  // every distance is in the picture
      EXPECT_GT(standard.coveredInColumn[i], 240 * 40 / kColumns / 10) << kDistances[i];
    EXPECT_EQ(standard.mode, "standard");
    EXPECT_EQ(standard.reason, "standard (the setting)");
    std::printf("stacked planes, %s: standard depth %.2f%% of pixels wrong, %s %.2f%% (%s)\n",
                renderPathName(path), 100 * standard.share, reversed.mode.c_str(), 100 * reversed.share,
                reversed.format.c_str());
    if (test::disabledUnderTest("EXT_clip_control")) {
      // The fallback: no clip control, so auto is the standard mode, saying why.
      EXPECT_EQ(reversed.mode, "standard");
      EXPECT_NE(reversed.reason.find("no clip control"), std::string::npos) << reversed.reason;
      continue;
    }
    EXPECT_EQ(reversed.mode, "reversed") << reversed.reason;
    EXPECT_EQ(reversed.format, "DEPTH_COMPONENT32F");
    EXPECT_LE(reversed.share, 0.001);
    EXPECT_GE(standard.share, 0.05);
  }
}

// An infinite far plane (--far-plane infinite): with the camera's far plane at 1000, the pair at
// 2000 units is cut away, and the one at 1000 in part, unless the projection has no far plane. Reversed, the planes stay
// apart as with a finite far plane; standard, the farthest pair still passes GL_LESS against
// the cleared 1 (Camera::kInfiniteFarEpsilon).
TEST(Depth, AnInfiniteFarPlaneDrawsWhatTheFiniteOneCuts) {
  for (DepthMode mode : {DepthMode::Auto, DepthMode::Standard}) {
    const Fighting finite = render(mode, RenderPath::Forward, 1000.0f, false);
    const Fighting infinite = render(mode, RenderPath::Forward, 1000.0f, true);
    SCOPED_TRACE(infinite.mode);
    EXPECT_EQ(finite.far, "finite");
    EXPECT_EQ(infinite.far, "infinite");
    EXPECT_EQ(finite.coveredInColumn[kColumns - 1], 0) << "the pair at 2000 units lies past the far plane";
    EXPECT_GT(infinite.coveredInColumn[kColumns - 1], 240 * 40 / kColumns / 10);
    // The pair at 1000 units, turned, reaches past the far plane: cut in part.
    EXPECT_GT(infinite.coveredInColumn[kColumns - 2], finite.coveredInColumn[kColumns - 2]);
    for (int i = 0; i + 2 < kColumns; ++i) EXPECT_EQ(infinite.coveredInColumn[i], finite.coveredInColumn[i]) << i;
    std::printf("infinite far, %s: %.2f%% of pixels wrong\n", infinite.mode.c_str(), 100 * infinite.share);
    if (infinite.mode == "reversed") EXPECT_LE(infinite.share, 0.001);
  }
}

// --disable-extensions GL_ARB_clip_control (GL) / EXT_clip_control (GLES) forces the standard
// mode even where clip control is core, and the stats say why.
TEST(Depth, DisablingClipControlFallsBackToStandardDepth) {
  EngineOptions o = test::optionsUnderTest(32, 32, 1);
  o.context.disabledExtensions.push_back(test::apiUnderTest() == "gl" ? "GL_ARB_clip_control" : "GL_EXT_clip_control");
  o.depth = DepthMode::Reversed;
  const test::Capture c = test::runHeadless(o, [](Scene& s) {
    std::string error;
    ASSERT_TRUE(buildBuiltinScene("primitives", s, error)) << error;
  });
  ASSERT_EQ(c.exitCode, 0) << c.error;
  EXPECT_FALSE(c.capabilities.clipControl.available) << capabilitiesJson(c.capabilities);
  EXPECT_EQ(c.stats.lastFrame.depth.mode, "standard");
  EXPECT_NE(c.stats.lastFrame.depth.reason.find("reversed (the setting), but no clip control"), std::string::npos)
      << c.stats.lastFrame.depth.reason;
  EXPECT_EQ(c.stats.lastFrame.depth.format, "DEPTH_COMPONENT32F");  // the headless output's
}

// Every path draws the same picture in both modes: the primitives scene through forward,
// deferred (wide and compact: positions rebuilt from depth) and SSAO, and the occlusion culler.
// (Not the positions view: it shows fract(position / 4), which jumps from 0 to 1 where the
// floor's y = 0 comes back a rounding below 0 in one mode and above it in the other.)
TEST(Depth, BothModesDrawTheSamePictureOnEveryPath) {
  struct Case {
    RenderPath path;
    GBufferLayout layout;
    VisMode vis;
  };
  for (const Case& k : {Case{RenderPath::Forward, GBufferLayout::Wide, VisMode::Lit},
                        Case{RenderPath::Deferred, GBufferLayout::Wide, VisMode::Lit},
                        Case{RenderPath::Deferred, GBufferLayout::Compact, VisMode::Lit},
                        Case{RenderPath::DeferredSsao, GBufferLayout::Compact, VisMode::Lit}}) {
    SCOPED_TRACE(std::string(renderPathName(k.path)) + " " + gbufferLayoutName(k.layout) + " " + visModeName(k.vis));
    test::Capture both[2];
    for (int reversed = 0; reversed < 2; ++reversed) {
      EngineOptions o = test::optionsUnderTest(160, 90, 2);
      o.renderPath = k.path;
      o.gbufferLayout = k.layout;
      o.visMode = k.vis;
      o.ssao.mode = EffectMode::On;
      o.occlusion = OcclusionMode::On;
      o.depth = reversed ? DepthMode::Reversed : DepthMode::Standard;
      both[reversed] = test::runHeadless(o, [](Scene& s) {
        std::string error;
        ASSERT_TRUE(buildBuiltinScene("primitives", s, error)) << error;
      });
      ASSERT_EQ(both[reversed].exitCode, 0) << both[reversed].error;
    }
    // Silhouettes may move by a rasterised pixel where depth ties break the other way.
    const ImageTolerance tolerance{4, 0.01};
    const ImageComparison d = compareImages(both[0].image, both[1].image, tolerance);
    EXPECT_TRUE(d.passes(tolerance)) << d.describe();
  }
}

// Camera-relative rendering (render/RenderSpace.h): the whole scene, camera included, 10^3,
// 10^5 and 10^6 units from the origin draws the picture it draws at the origin, within 40 dB
// PSNR, on every path and with sun shadows (their texel grid snapped in world space).
TEST(LargeWorlds, AnOffsetSceneDrawsThePictureAtTheOrigin) {
  struct Case {
    const char* scene;
    RenderPath path;
    GBufferLayout layout;
  };
  for (const Case& k : {Case{"primitives", RenderPath::Forward, GBufferLayout::Wide},
                        Case{"primitives", RenderPath::DeferredSsao, GBufferLayout::Compact},
                        Case{"shadows", RenderPath::Forward, GBufferLayout::Wide},
                        Case{"shadows", RenderPath::Deferred, GBufferLayout::Wide}}) {
    SCOPED_TRACE(std::string(k.scene) + " " + renderPathName(k.path) + " " + gbufferLayoutName(k.layout));
    auto at = [&](glm::dvec3 offset) {
      EngineOptions o = test::optionsUnderTest(160, 90, 2);
      o.renderPath = k.path;
      o.gbufferLayout = k.layout;
      o.ssao.mode = EffectMode::On;
      o.worldOffset = offset;
      const std::string scene = k.scene;
      return test::runHeadless(o, [scene](Scene& s) {
        std::string error;
        ASSERT_TRUE(buildBuiltinScene(scene, s, error)) << error;
      });
    };
    const test::Capture origin = at(glm::dvec3(0.0));
    ASSERT_EQ(origin.exitCode, 0) << origin.error;
    for (double d : {1e3, 1e5, 1e6}) {
      const test::Capture far = at(glm::dvec3(d, 0.0, d));
      ASSERT_EQ(far.exitCode, 0) << far.error;
      EXPECT_GE(peakSignalToNoise(far.image, origin.image), 40.0) << "offset " << d;
    }
  }
}

// A town of boxes 200 units across; the camera starts in its middle.
void boxTown(Scene& s) {
  for (int i = -5; i <= 5; ++i)
    for (int j = -5; j <= 5; ++j) {
      GameObject& o = s.createObject("box");
      o.addComponent<Mesh>()->setData(primitives::single(primitives::cube()));
      o.addComponent<MeshRenderer>()->setMaterial(Material::basic(glm::vec3(0.2f + 0.06f * float(i + 5), 0.5f, 0.8f)));
      o.transform().setPosition(18.0f * float(i), 2.0f, 18.0f * float(j));
      o.transform().setScale(glm::vec3(4.0f));
    }
  s.background = glm::vec3(0.0f);
  s.createObject("camera").addComponent<Camera>();
  placeCamera(s, {0, 5, 0}, {10, 5, 0});
  fitClipPlanes(s, sceneBounds(s));
}

// Clip planes that follow the view (Camera::clipPlanesFollowView, as the web viewer's cameras
// have): walked to the town's edge and turned back, the camera still draws the whole town,
// the picture of a camera that fitted its planes there. Fitted once in the middle (the
// demo's behaviour before), the far side of the town is cut away.
TEST(ClipPlanes, FollowTheViewWalkingToTheEdgeAndTurningBack) {
  auto walk = [](bool follow, std::vector<float>& fars) {
    return test::runHeadless(test::optionsUnderTest(160, 90, 3), [&](Scene& s) {
      boxTown(s);
      s.currentCamera()->clipPlanesFollowView = follow;
    }, [&](Engine& e, int frame) {
      fars.push_back(e.scene().currentCamera()->farPlane());
      if (frame == 0) placeCamera(e.scene(), {100, 5, 0}, {110, 5, 0});  // at the edge, looking out
      if (frame == 1) placeCamera(e.scene(), {100, 5, 0}, {90, 5, 0});   // turned back across the town
    });
  };
  std::vector<float> followed, fixed;
  const test::Capture c = walk(true, followed);
  const test::Capture once = walk(false, fixed);
  ASSERT_EQ(c.exitCode, 0) << c.error;
  ASSERT_EQ(once.exitCode, 0) << once.error;
  // The town's far corner from the edge: about 190 units across, 4 units high.
  EXPECT_GT(followed.back(), 190.0f);
  EXPECT_LT(fixed.back(), 150.0f);
  // What a camera that fitted its planes at the edge draws.
  const test::Capture fresh = test::runHeadless(test::optionsUnderTest(160, 90, 1), [](Scene& s) {
    boxTown(s);
    placeCamera(s, {100, 5, 0}, {90, 5, 0});
    fitClipPlanes(s, sceneBounds(s));
  });
  const ImageTolerance exact{0, 0.0};
  const ImageComparison same = compareImages(c.image, fresh.image, exact);
  EXPECT_TRUE(same.passes(exact)) << same.describe();
  const ImageComparison cut = compareImages(once.image, fresh.image, exact);
  EXPECT_GT(cut.differingPixels, 20) << "the fixed planes should cut the town's far side away";
}

}  // namespace
}  // namespace td
