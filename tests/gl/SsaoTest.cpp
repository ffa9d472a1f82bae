// SSAO through the API under test: goldens, culling, and the hard cases (no self-occlusion on
// a flat floor at any angle, monotonic occlusion towards a crease, finite output).
#include <cmath>

#include <gtest/gtest.h>

#include "GlTestSupport.h"
#include "assets/Primitives.h"
#include "scene/MeshRenderer.h"
#include "scene/Camera.h"
#include "scene/Light.h"
#include "scene/Mesh.h"
#include "builders/BuiltinScenes.h"
#include "builders/HardCaseScenes.h"

namespace td {
namespace {

// 4/255 as everywhere; 0.5% of pixels: besides silhouettes, the AO of a pixel depends on which
// texel each kernel point lands in, which a rasterisation difference can move.
const ImageTolerance kAoTolerance{4, 0.005};

EngineOptions ssao(VisMode vis, int w, int h, int frames = 1) {
  EngineOptions o = test::optionsUnderTest(w, h, frames);
  o.renderPath = RenderPath::DeferredSsao;
  o.visMode = vis;
  return o;
}

void buildPrimitives(Scene& s) {
  std::string error;
  ASSERT_TRUE(buildBuiltinScene("primitives", s, error)) << error;
}

TEST(Ssao, LitAndAoViewsMatchTheirGoldens) {
  for (VisMode vis : {VisMode::Lit, VisMode::Ao}) {
    const test::Capture c = test::runHeadless(ssao(vis, 320, 180, 3), buildPrimitives);
    ASSERT_EQ(c.exitCode, 0) << c.error;
    EXPECT_EQ(c.stats.lastFrame.passes,
              (std::vector<std::string>{"gbuffer", "ssao", "ssao-blur-x", "ssao-blur-y", "ssao-upsample", "lighting"}));
    EXPECT_EQ(c.stats.lastFrame.ssaoSamples, SsaoSettings{}.samples);
    EXPECT_TRUE(test::matchesGolden(c.image, std::string("ssao_") + visModeName(vis),
                                    kAoTolerance));
  }
}

bool hasTarget(const FrameStats& f, const std::string& name) {
  for (const auto& t : f.renderTargets)
    if (t.name == name) return true;
  return false;
}

TEST(Ssao, DeferredWithoutAoRunsNoAoPassAndAllocatesNoAoTarget) {
  const test::Capture plain = test::runHeadless(ssao(VisMode::Lit, 32, 32), buildPrimitives);
  ASSERT_EQ(plain.exitCode, 0) << plain.error;
  EXPECT_TRUE(hasTarget(plain.stats.lastFrame, "ao.raw"));
  EngineOptions d = test::optionsUnderTest(32, 32, 1);
  d.renderPath = RenderPath::Deferred;
  const test::Capture deferred = test::runHeadless(d, buildPrimitives);
  ASSERT_EQ(deferred.exitCode, 0) << deferred.error;
  EXPECT_FALSE(hasTarget(deferred.stats.lastFrame, "ao.raw"));
  EXPECT_FALSE(hasTarget(deferred.stats.lastFrame, "ao.blurred"));
  // The ssao renderer showing normals: nothing reads AO, so its passes are not set up.
  const test::Capture normals = test::runHeadless(ssao(VisMode::Normals, 32, 32), buildPrimitives);
  ASSERT_EQ(normals.exitCode, 0) << normals.error;
  EXPECT_EQ(normals.stats.lastFrame.passes, (std::vector<std::string>{"gbuffer", "lighting"}));
  EXPECT_TRUE(normals.stats.lastFrame.culledPasses.empty());
  EXPECT_FALSE(hasTarget(normals.stats.lastFrame, "ao.raw"));
}

std::string aoDecision(const FrameStats& f) {
  for (const auto& e : f.effects)
    if (e.name == "ssao") return (e.ran ? "ran: " : "skipped: ") + e.reason;
  return "no decision";
}

// The primitives scene with every light's ambient scaled so the frame's ambient light is
// `ambient` (largest channel): what AO can darken at most.
void primitivesWithAmbient(Scene& s, float ambient) {
  buildPrimitives(s);
  glm::vec3 sum(0.0f);
  for (Light* l : s.lights()) sum += l->ambient * l->intensity;
  const float scale = ambient / std::max({sum.r, sum.g, sum.b});
  for (Light* l : s.lights()) l->ambient *= scale;
}

// Auto computes AO only where it can change the lit picture: with the ambient light so low
// that AO could move no output value by a whole 8-bit step (0.9 steps), the AO passes and
// targets are gone, and the picture is the one with AO forced on within that one step where
// rounding falls. With the scene's own ambient, auto runs AO; on and off force it.
TEST(Ssao, AutoSkipsAoWhereItCannotChangeThePicture) {
  const float faint = 0.9f / 255.0f / 12.92f;  // encodes to 0.9 steps (the linear segment)
  auto run = [&](EffectMode mode, float ambient) {
    EngineOptions o = ssao(VisMode::Lit, 160, 90);
    o.ssao.mode = mode;
    o.output.aa = EffectMode::Off;  // the shading within a step, before post AA moves blends
    return test::runHeadless(o, [&](Scene& s) { primitivesWithAmbient(s, ambient); });
  };
  const test::Capture skipped = run(EffectMode::Auto, faint), forced = run(EffectMode::On, faint);
  ASSERT_EQ(skipped.exitCode, 0) << skipped.error;
  ASSERT_EQ(forced.exitCode, 0) << forced.error;
  EXPECT_EQ(skipped.stats.lastFrame.passes, (std::vector<std::string>{"gbuffer", "lighting"})) << aoDecision(skipped.stats.lastFrame);
  EXPECT_FALSE(hasTarget(skipped.stats.lastFrame, "ao.raw"));
  EXPECT_EQ(aoDecision(skipped.stats.lastFrame).rfind("skipped: auto: AO can change an output value by at most 0.9 8-bit steps", 0), 0u)
      << aoDecision(skipped.stats.lastFrame);
  EXPECT_EQ(aoDecision(forced.stats.lastFrame), "ran: on (the setting) (half resolution)");
  EXPECT_TRUE(hasTarget(forced.stats.lastFrame, "ao.raw"));
  const ImageComparison oneStep = compareImages(skipped.image, forced.image, ImageTolerance{1, 0.0});
  EXPECT_TRUE(oneStep.passes(ImageTolerance{1, 0.0})) << oneStep.describe();
  // Visible ambient: auto runs AO, and off still skips it.
  const test::Capture visible = run(EffectMode::Auto, 0.05f), off = run(EffectMode::Off, 0.05f);
  ASSERT_EQ(visible.exitCode, 0) << visible.error;
  ASSERT_EQ(off.exitCode, 0) << off.error;
  EXPECT_TRUE(hasTarget(visible.stats.lastFrame, "ao.raw")) << aoDecision(visible.stats.lastFrame);
  EXPECT_EQ(aoDecision(off.stats.lastFrame), "skipped: off (the setting)");
  EXPECT_FALSE(hasTarget(off.stats.lastFrame, "ao.raw"));
  // There AO is visible: the picture with it differs from the one without by more than a step.
  const ImageComparison differs = compareImages(visible.image, off.image, ImageTolerance{1, 0.0});
  EXPECT_FALSE(differs.passes(ImageTolerance{1, 0.0}));
}

GameObject& addPlane(Scene& s, float size) {
  GameObject& o = s.createObject("floor");
  o.addComponent<Mesh>()->setData(primitives::single(primitives::plane(size, size)));
  o.addComponent<MeshRenderer>()->setMaterial(Material::phong({0.7f, 0.7f, 0.7f}));
  return o;
}

// The darkest AO (0..255) over a flat floor seen `degrees` off its normal, where nothing
// occludes it.
int darkestOpenFloor(EngineOptions o, float degrees) {
  const test::Capture c = test::runHeadless(o, [&](Scene& s) {
    addPlane(s, 400.0f);
    s.createObject("camera").addComponent<Camera>();
    const float a = glm::radians(std::max(degrees, 0.01f));
    placeCamera(s, glm::vec3(0, std::cos(a), std::sin(a)) * 6.0f, {0, 0, 0});
  });
  EXPECT_EQ(c.exitCode, 0) << c.error;
  int darkest = 255;
  for (size_t i = 0; i < c.image.pixels.size(); i += 4) darkest = std::min<int>(darkest, c.image.pixels[i]);
  return darkest;
}

// From straight above to 85 degrees off its normal, every floor pixel keeps AO >= 0.98 (no
// self-occlusion from depth precision or the angle).
TEST(Ssao, FlatFloorHasNoSelfOcclusionAtAnyAngle) {
  for (float degrees : {0.0f, 30.0f, 60.0f, 75.0f, 85.0f})
    EXPECT_GE(darkestOpenFloor(ssao(VisMode::Ao, 96, 64), degrees), int(0.98 * 255)) << "at " << degrees << " degrees";
}

// The horizon estimator on the same floor: every pixel is exactly open. Its samples are whole
// pixels off the slice's line; without the tangent-plane test they lifted a flat surface's own
// pixels above its horizon, and a floor read 0.97.
TEST(Ssao, HorizonEstimatorLeavesAFlatFloorExactlyOpen) {
  EngineOptions o = ssao(VisMode::Ao, 96, 64);
  o.ssao.estimator = AoEstimator::Horizon;
  o.ssao.slices = 4;
  o.ssao.steps = 8;
  for (float degrees : {0.0f, 30.0f, 60.0f, 75.0f, 85.0f})
    EXPECT_EQ(darkestOpenFloor(o, degrees), 255) << "at " << degrees << " degrees";
}

// The floor and wall of HardCaseScenes (a crease at x = 0); a camera at `eye`.
void buildFloorAndWall(Scene& s, const glm::vec3& eye, const glm::vec3& target) {
  addFloorAndWall(s);
  s.createObject("camera").addComponent<Camera>();
  placeCamera(s, eye, target);
}

// Counts the renderer writes out (1, 2, 4, multiples of 8 to 64) get their own program; any
// other count runs the general loop. Both measure the same occlusion: by a wall, the mean
// occlusion of 24 and 20 samples agrees within 10% of itself.
TEST(Ssao, UnrolledAndGeneralSampleCountsAgree) {
  double mean[2] = {0, 0};
  const int counts[2] = {24, 20};
  for (int i = 0; i < 2; ++i) {
    EngineOptions o = ssao(VisMode::Ao, 160, 80);
    o.ssao.samples = counts[i];
    o.ssao.radius = 1.0f;
    const test::Capture c = test::runHeadless(
        o, [](Scene& s) { buildFloorAndWall(s, {-1.0f, 3.0f, 3.0f}, {0.5f, 0.0f, 0.0f}); });
    ASSERT_EQ(c.exitCode, 0) << c.error;
    EXPECT_EQ(c.stats.lastFrame.ssaoSamples, counts[i]);
    bool unrolled = false, general = false;
    for (const auto& p : c.stats.lastFrame.programs) {
      if (p.rfind("ssao+", 0) != 0 && p != "ssao") continue;
      unrolled = unrolled || p.find("TD_SSAO_SAMPLES=24") != std::string::npos;
      general = general || p.find("TD_SSAO_SAMPLES") == std::string::npos;
    }
    EXPECT_EQ(unrolled, i == 0);
    EXPECT_EQ(general, i == 1);
    for (size_t k = 0; k < c.image.pixels.size(); k += 4) mean[i] += 1.0 - c.image.pixels[k] / 255.0;
    mean[i] /= double(c.image.pixels.size() / 4);
  }
  EXPECT_GT(mean[0], 0.01);  // there is occlusion to compare
  EXPECT_NEAR(mean[0], mean[1], 0.1 * mean[0]);
}

// The floor in front of a wall: AO falls monotonically towards the crease (no banding), and is
// clearly below 1 there, with either estimator. Seen from above, so screen x is floor x.
class SsaoCrease : public ::testing::TestWithParam<AoEstimator> {};
INSTANTIATE_TEST_SUITE_P(Estimators, SsaoCrease, ::testing::Values(AoEstimator::Hemisphere, AoEstimator::Horizon),
                         [](const auto& info) { return std::string(aoEstimatorName(info.param)); });
TEST_P(SsaoCrease, OcclusionFallsMonotonicallyTowardsACrease) {
  EngineOptions o = ssao(VisMode::Ao, 160, 80);
  o.ssao.estimator = GetParam();
  o.ssao.samples = 64;
  o.ssao.slices = 4;
  o.ssao.steps = 8;
  o.ssao.radius = 1.0f;
  const test::Capture c = test::runHeadless(
      o, [](Scene& s) { buildFloorAndWall(s, {-1.0f, 8.0f, 0.001f}, {-1.0f, 0.0f, 0.0f}); });
  ASSERT_EQ(c.exitCode, 0) << c.error;
  // Mean AO per column over the middle rows, from 1.5 radii out to the crease.
  const int w = c.image.width, h = c.image.height;
  auto columnMean = [&](int x) {
    double sum = 0;
    for (int y = h / 4; y < 3 * h / 4; ++y) sum += c.image.at(x, y)[0];
    return sum / double(h / 2);
  };
  // Find the crease: the first column, left to right, where the top face of the wall begins
  // (the wall top is at height 1, nearer the camera: the AO view shows it unoccluded = 255).
  int crease = -1;
  for (int x = 0; x < w; ++x)
    if (columnMean(x) < 230) {
      crease = x;
      break;
    }
  ASSERT_GT(crease, 10) << "no occlusion found near the wall";
  // From well away to the darkest column near the crease: never brighter by more than noise.
  int darkestX = crease;
  for (int x = crease; x < std::min(w, crease + 12); ++x)
    if (columnMean(x) < columnMean(darkestX)) darkestX = x;
  const int from = std::max(0, crease - 30);
  for (int x = from + 1; x <= darkestX; ++x)
    EXPECT_LE(columnMean(x), columnMean(x - 1) + 1.5) << "column " << x;
  EXPECT_LT(columnMean(darkestX), 0.9 * 255);
  EXPECT_GT(columnMean(from), 0.97 * 255);
}

// The horizon estimator compiles its own program with its slice and step counts, and the
// statistics say which estimator ran and how many depth reads a pixel it made.
TEST(Ssao, HorizonEstimatorRunsItsOwnProgram) {
  EngineOptions o = ssao(VisMode::Ao, 64, 48);
  o.ssao.estimator = AoEstimator::Horizon;
  o.ssao.slices = 3;
  o.ssao.steps = 5;
  const test::Capture c = test::runHeadless(o, buildPrimitives);
  ASSERT_EQ(c.exitCode, 0) << c.error;
  EXPECT_EQ(c.stats.lastFrame.ssaoEstimator, "horizon");
  EXPECT_EQ(c.stats.lastFrame.ssaoSamples, 2 * 3 * 5);
  bool gtao = false;
  for (const auto& p : c.stats.lastFrame.programs)
    gtao = gtao || (p.rfind("gtao", 0) == 0 && p.find("TD_GTAO_SLICES=3") != std::string::npos &&
                    p.find("TD_GTAO_STEPS=5") != std::string::npos);
  EXPECT_TRUE(gtao);
}

// Without the blur the lighting reads the raw AO (upsampled at half resolution): the blur
// passes and their targets are not set up. With halfFloatTarget the AO targets are R16F where
// half floats render.
TEST(Ssao, BlurOffSkipsTheBlurPassesAndHalfFloatTargetsAreR16F) {
  EngineOptions o = ssao(VisMode::Ao, 64, 48);
  o.ssao.blur = false;
  o.ssao.halfResolution = false;
  o.ssao.halfFloatTarget = true;
  const test::Capture c = test::runHeadless(o, buildPrimitives);
  ASSERT_EQ(c.exitCode, 0) << c.error;
  EXPECT_EQ(c.stats.lastFrame.passes, (std::vector<std::string>{"gbuffer", "ssao", "lighting"}));
  EXPECT_FALSE(hasTarget(c.stats.lastFrame, "ao.blurred"));
  // R8 where neither float colour extension is there (the gles-fallbacks run).
  const std::string expected = test::floatOutputUnderTest() ? "R16F" : "R8";
  std::string format;
  for (const auto& t : c.stats.lastFrame.renderTargets)
    if (t.name == "ao.raw") format = t.format;
  EXPECT_EQ(format, expected);
}

// Every pass that ran has a time: GPU queries where the context has them (here: GL core and
// EXT_disjoint_timer_query), available from the second frame on.
TEST(Ssao, EveryPassIsTimed) {
  const test::Capture c = test::runHeadless(ssao(VisMode::Lit, 64, 36, 3), buildPrimitives);
  ASSERT_EQ(c.exitCode, 0) << c.error;
  const auto& times = c.stats.lastFrame.passTimes;
  ASSERT_EQ(times.size(), 6u);
  const std::vector<std::string> expected = {"gbuffer", "ssao", "ssao-blur-x", "ssao-blur-y", "ssao-upsample", "lighting"};
  const bool gpu = c.capabilities.gpuTimerQuery.available;
  for (size_t i = 0; i < times.size(); ++i) {
    EXPECT_EQ(times[i].pass, expected[i]);
    EXPECT_GT(times[i].ms, 0.0);
    EXPECT_EQ(times[i].gpu, gpu);
  }
}

// The compact layout (20 B/px, no position target) gives the wide layout's picture: the
// octahedral normal and depth-rebuilt positions are within a step of 8-bit output.
TEST(Ssao, CompactLayoutAgreesWithTheWideLayout) {
  EngineOptions wide = ssao(VisMode::Lit, 160, 90, 2);
  // Shading precision, compared before post AA, whose edge thresholds can turn a one-step
  // difference into a moved blend.
  wide.output.aa = EffectMode::Off;
  EngineOptions compact = wide;
  compact.gbufferLayout = GBufferLayout::Compact;
  const test::Capture a = test::runHeadless(wide, buildPrimitives);
  const test::Capture b = test::runHeadless(compact, buildPrimitives);
  ASSERT_EQ(a.exitCode, 0) << a.error;
  ASSERT_EQ(b.exitCode, 0) << b.error;
  EXPECT_EQ(b.stats.lastFrame.gbufferBytesPerPixel, 20);
  EXPECT_FALSE(hasTarget(b.stats.lastFrame, "gbuffer.position"));
  // Where the wide layout keeps float32 positions (RGBA32F, or their bits in RGBA32UI), the
  // two pictures differ by the compact layout's depth rebuild alone: at most 1/255 on any pixel
  // (docs/gbuffer.md). The no-float fallback's wide layout stores half-float positions, whose
  // own error is larger than the depth rebuild's: 3/255 there (llvmpipe measures 2 at 160x90).
  std::string position;
  for (const auto& target : a.stats.lastFrame.renderTargets)
    if (target.name == "gbuffer.position") position = target.format;
  const ImageTolerance t{position == "RGBA16F" ? 3 : 1, 0.0};
  const ImageComparison cmp = compareImages(a.image, b.image, t);
  EXPECT_TRUE(cmp.passes(t)) << "wide position target " << position << ": " << cmp.describe();
}

TEST(Ssao, NaNNormalsAndExtremeLightsGiveNoNaN) {
  if (!test::floatOutputUnderTest())
    GTEST_SKIP() << "float and half-float colour targets are disabled here: no float readback (the other runs cover it)";
  EngineOptions o = ssao(VisMode::Lit, 64, 48);
  o.context.floatOutput = true;
  // Unclamped where the output is RGBA32F: NaN and Inf would show (NumericHardCases.TheChecker...).
  o.unclampedLinearOutput = !test::disabledUnderTest("EXT_color_buffer_float");
  const test::Capture c = test::runHeadless(o, [](Scene& s) {
    MeshShape quad = primitives::plane(2, 2);
    quad.vertices[0].normal = glm::vec3(NAN, 0.0f, 0.0f);
    quad.vertices[1].normal = glm::vec3(0.0f);
    GameObject& f = s.createObject("floor");
    f.addComponent<Mesh>()->setData(primitives::single(quad));
    f.addComponent<MeshRenderer>()->setMaterial(Material::phong({0.8f, 0.8f, 0.8f}, glm::vec3(1), 1e4f));
    for (int i = 0; i < 64; ++i) {
      Light* l = s.createObject("spark").addComponent<Light>();
      l->type = Light::Type::Point;
      l->intensity = 1e6f;
      l->range = 0.5f;
      l->owner().transform().setPosition(float(i % 8) * 0.25f - 1.0f, 0.0f, float(i / 8) * 0.25f - 1.0f);
    }
    s.createObject("camera").addComponent<Camera>();
    placeCamera(s, {0, 2, 2}, {0, 0, 0});
  });
  ASSERT_EQ(c.exitCode, 0) << c.error;
  size_t bad = 0;
  for (float v : c.floatPixels) bad += std::isfinite(v) ? 0 : 1;
  EXPECT_EQ(bad, 0u);
}

const RenderTargetStat* targetNamed(const FrameStats& f, const std::string& name) {
  for (const auto& t : f.renderTargets)
    if (t.name == name) return &t;
  return nullptr;
}

// Half-resolution AO: the AO targets are half the output's size (rounded; an odd size too),
// an upsample pass brings the result to full size, and the statistics say so. A flat floor
// stays exactly open with both estimators: the upsample adds no darkening of its own.
TEST(Ssao, HalfResolutionComputesAQuarterOfThePixelsAndUpsamples) {
  for (AoEstimator estimator : {AoEstimator::Hemisphere, AoEstimator::Horizon}) {
    EngineOptions o = ssao(VisMode::Ao, 63, 47);
    o.ssao.estimator = estimator;
    o.ssao.halfResolution = true;
    const test::Capture c = test::runHeadless(o, buildPrimitives);
    ASSERT_EQ(c.exitCode, 0) << c.error;
    EXPECT_EQ(c.stats.lastFrame.passes,
              (std::vector<std::string>{"gbuffer", "ssao", "ssao-blur-x", "ssao-blur-y", "ssao-upsample", "lighting"}));
    EXPECT_TRUE(c.stats.lastFrame.ssaoHalfResolution);
    for (const char* name : {"ao.raw", "ao.blurred-x", "ao.blurred"}) {
      const RenderTargetStat* t = targetNamed(c.stats.lastFrame, name);
      ASSERT_NE(t, nullptr) << name;
      EXPECT_EQ(t->width, 32) << name;
      EXPECT_EQ(t->height, 24) << name;
    }
    const RenderTargetStat* up = targetNamed(c.stats.lastFrame, "ao.upsampled");
    ASSERT_NE(up, nullptr);
    EXPECT_EQ(up->width, 63);
    EXPECT_EQ(up->height, 47);
    EngineOptions floor = ssao(VisMode::Ao, 96, 64);
    floor.ssao = o.ssao;
    floor.ssao.slices = 4, floor.ssao.steps = 8;
    for (float degrees : {0.0f, 60.0f, 85.0f})
      EXPECT_GE(darkestOpenFloor(floor, degrees), estimator == AoEstimator::Horizon ? 255 : int(0.98 * 255))
          << aoEstimatorName(estimator) << " at " << degrees << " degrees";
  }
  // Full resolution: no upsample pass and no upsampled target.
  EngineOptions fullSize = ssao(VisMode::Ao, 64, 48);
  fullSize.ssao.halfResolution = false;
  const test::Capture full = test::runHeadless(fullSize, buildPrimitives);
  ASSERT_EQ(full.exitCode, 0) << full.error;
  EXPECT_FALSE(full.stats.lastFrame.ssaoHalfResolution);
  EXPECT_FALSE(hasTarget(full.stats.lastFrame, "ao.upsampled"));
}

// Seen from above, the wall's open top face (AO 1) borders the floor beside it, darkened by
// the wall, across a depth edge. At half resolution an AO texel next to the edge may have been
// computed on the floor; the upsample takes only texels computed on the pixel's own surface,
// so every pixel of the top stays exactly open (a plain bilinear upsample darkens the top's
// first column by the floor's AO).
TEST(Ssao, HalfResolutionUpsampleDoesNotBleedAcrossAnEdge) {
  EngineOptions full = ssao(VisMode::Ao, 160, 80);
  full.ssao.radius = 1.0f;
  full.ssao.samples = 16;
  full.ssao.halfResolution = false;
  EngineOptions half = full;
  half.ssao.halfResolution = true;
  EngineOptions positions = full;
  positions.visMode = VisMode::Positions;
  // The camera slides by half a pixel (about 0.05 units at the wall's top) between runs, so the
  // edges fall on even and on odd columns: on an even one every top pixel has its own texel.
  int top = 0, darkened = 0, worst = 0;
  for (float shift : {0.0f, 0.05f, 0.1f, 0.15f}) {
    auto build = [shift](Scene& s) {
      buildFloorAndWall(s, {1.0f + shift, 8.0f, 0.001f}, {1.0f + shift, 0.0f, 0.0f});
    };
    const test::Capture a = test::runHeadless(full, build);
    const test::Capture b = test::runHeadless(half, build);
    const test::Capture p = test::runHeadless(positions, build);
    ASSERT_EQ(a.exitCode, 0) << a.error;
    ASSERT_EQ(b.exitCode, 0) << b.error;
    ASSERT_EQ(p.exitCode, 0) << p.error;
    const int w = a.image.width, h = a.image.height;
    double meanA = 0, meanB = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int va = a.image.at(x, y)[0], vb = b.image.at(x, y)[0];
        meanA += (255 - va) / 255.0, meanB += (255 - vb) / 255.0;
        // The positions view shows fract(y / 4): 0 on the floor, 0.25 (64) on the top at y = 1.
        if (std::abs(int(p.image.at(x, y)[1]) - 64) > 2) continue;
        ++top;
        EXPECT_EQ(va, 255) << "the top is open at full size (" << x << ", " << y << ")";
        if (vb != 255) ++darkened, worst = std::max(worst, 255 - vb);
      }
    meanA /= double(w * h), meanB /= double(w * h);
    EXPECT_GT(meanA, 0.01);  // there is occlusion to compare
    // Half resolution keeps most of the occlusion: its blur spans twice the pixels, and beside
    // the edge it is one-sided, which lightens the floor's darkest columns there (measured:
    // about 25% less occlusion over this picture).
    EXPECT_NEAR(meanB, meanA, 0.35 * meanA) << "shift " << shift;
  }
  EXPECT_GT(top, 4 * 40 * 80) << "the wall's top was not found";
  EXPECT_EQ(darkened, 0) << "top pixels darkened by up to " << worst << "/255";
}

}  // namespace
}  // namespace td
