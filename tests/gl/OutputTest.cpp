// The output transform (exposure, tone map, sRGB encode), the linear scene colour and the
// output pass, and post anti-aliasing (FXAA), through the API under test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "GlTestSupport.h"
#include "assets/Primitives.h"
#include "render/OutputTransform.h"
#include "scene/MeshRenderer.h"
#include "scene/Camera.h"
#include "scene/Mesh.h"
#include "builders/BuiltinScenes.h"

namespace td {
namespace {

void buildPrimitives(Scene& s) {
  std::string error;
  ASSERT_TRUE(buildBuiltinScene("primitives", s, error)) << error;
}

bool hasPass(const FrameStats& f, const std::string& name) {
  return std::find(f.passes.begin(), f.passes.end(), name) != f.passes.end();
}

const FrameStats::Effect* effect(const FrameStats& f, const std::string& name) {
  for (const auto& e : f.effects)
    if (e.name == name) return &e;
  return nullptr;
}

// A white box, unlit (basic), turned 17 degrees about the view axis against a black
// background: long straight edges at an angle, the staircase FXAA is for.
void tiltedBox(Scene& s) {
  s.background = glm::vec3(0.0f);
  GameObject& box = s.createObject("box");
  box.addComponent<Mesh>()->setData(primitives::single(primitives::cube(1.0f)));
  box.addComponent<MeshRenderer>()->setMaterial(Material::basic(glm::vec3(1.0f)));
  box.transform().setRotation(glm::angleAxis(glm::radians(17.0f), glm::vec3(0, 0, 1)));
  s.createObject("camera").addComponent<Camera>();
  placeCamera(s, {0, 0, 2.6f}, {0, 0, 0});
}

// The picture at `factor` times the size, box-filtered down in linear light: what each pixel
// would show if it averaged factor x factor samples.
Image supersampledDown(const Image& big, int factor) {
  Image out;
  out.width = big.width / factor;
  out.height = big.height / factor;
  out.pixels.assign(size_t(out.width) * out.height * 4, 255);
  auto decode = [](uint8_t v) {
    const float c = v / 255.0f;
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
  };
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 3; ++c) {
        float sum = 0.0f;
        for (int dy = 0; dy < factor; ++dy)
          for (int dx = 0; dx < factor; ++dx) sum += decode(big.at(x * factor + dx, y * factor + dy)[c]);
        out.pixels[(size_t(y) * out.width + x) * 4 + c] =
            uint8_t(std::lround(255.0f * encodeSrgb(sum / float(factor * factor))));
      }
  return out;
}

double meanError(const Image& a, const Image& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    if (i % 4 != 3) sum += std::abs(int(a.pixels[i]) - int(b.pixels[i]));
  return sum / double(a.pixels.size() / 4 * 3);
}

// FXAA against a 16-sample supersampled picture of the same view: on the tilted box's edges
// the error falls well under that of the aliased picture, and where a pixel and its
// neighbours agree (the flat background and face) it changes nothing at all.
TEST(PostAa, FxaaBringsEdgesCloserToTheSupersampledPicture) {
  auto render = [](EffectMode aa, int w, int h) {
    EngineOptions o = test::optionsUnderTest(w, h, 1);
    o.output.aa = aa;
    return test::runHeadless(o, tiltedBox);
  };
  const test::Capture off = render(EffectMode::Off, 160, 90), on = render(EffectMode::On, 160, 90);
  const test::Capture big = render(EffectMode::Off, 640, 360);
  ASSERT_EQ(off.exitCode, 0) << off.error;
  ASSERT_EQ(on.exitCode, 0) << on.error;
  ASSERT_EQ(big.exitCode, 0) << big.error;
  EXPECT_TRUE(hasPass(on.stats.lastFrame, "fxaa"));
  EXPECT_FALSE(hasPass(off.stats.lastFrame, "fxaa"));
  const Image reference = supersampledDown(big.image, 4);
  const double aliased = meanError(off.image, reference), smoothed = meanError(on.image, reference);
  EXPECT_GT(aliased, 0.5);  // the staircase is there to be smoothed
  // Blending the picture's light as coverage would: llvmpipe measures 0.53 of the aliased
  // error, from the RGBA16F input or, where half floats do not render, from the encoded RGBA8
  // input decoded by hand (FXAA blending encoded values darkens a half-covered pixel: 0.73).
  std::string input;
  for (const auto& t : on.stats.lastFrame.renderTargets)
    if (t.name == "post.picture") input = t.format;
  EXPECT_EQ(input, platform::renderable(platform::TextureFormat::RGBA16F, on.capabilities) ? "RGBA16F" : "RGBA8");
  EXPECT_LT(smoothed, 0.6 * aliased) << "aliased " << aliased << ", with FXAA " << smoothed;
  int flat = 0;
  for (int y = 1; y + 1 < off.image.height; ++y)
    for (int x = 1; x + 1 < off.image.width; ++x) {
      bool same = true;
      for (int dy = -1; dy <= 1 && same; ++dy)
        for (int dx = -1; dx <= 1 && same; ++dx)
          same = std::equal(off.image.at(x, y), off.image.at(x, y) + 3, off.image.at(x + dx, y + dy));
      if (!same) continue;
      ++flat;
      ASSERT_TRUE(std::equal(off.image.at(x, y), off.image.at(x, y) + 4, on.image.at(x, y))) << x << "," << y;
    }
  EXPECT_GT(flat, 160 * 90 / 2);
}

// Auto AA smooths lit pictures only: the deferred data views are shown as stored, and a
// linear output (the references' float targets) is data too. Each says why. (Off is the
// default.)
TEST(PostAa, AutoLeavesDataViewsAlone) {
  EngineOptions o = test::optionsUnderTest(64, 36, 1);
  const test::Capture byDefault = test::runHeadless(o, buildPrimitives);  // off: its cost (OutputSettings)
  ASSERT_EQ(byDefault.exitCode, 0) << byDefault.error;
  EXPECT_FALSE(hasPass(byDefault.stats.lastFrame, "fxaa"));
  o.output.aa = EffectMode::Auto;
  o.renderPath = RenderPath::Deferred;
  o.visMode = VisMode::Normals;
  const test::Capture normals = test::runHeadless(o, buildPrimitives);
  ASSERT_EQ(normals.exitCode, 0) << normals.error;
  EXPECT_FALSE(hasPass(normals.stats.lastFrame, "fxaa"));
  const auto* aa = effect(normals.stats.lastFrame, "aa");
  ASSERT_TRUE(aa);
  EXPECT_FALSE(aa->ran);
  EXPECT_EQ(aa->reason, "auto: the view shows normals, data that smoothing would change");
  o.visMode = VisMode::Lit;
  const test::Capture lit = test::runHeadless(o, buildPrimitives);
  ASSERT_EQ(lit.exitCode, 0) << lit.error;
  aa = effect(lit.stats.lastFrame, "aa");
  ASSERT_TRUE(aa);
  EXPECT_TRUE(aa->ran);
  EXPECT_EQ(aa->reason, "auto: a lit picture, whose geometric edges FXAA smooths");
}

// The linear scene colour (hdr on): the scene's passes write RGBA16F and the output pass
// converts it. Against the output transform folded into the scene's passes (the default) the
// picture differs by half-float rounding at most: one 8-bit step. Where RGBA16F does not
// render (the no-float runs), on falls back to folding and says so.
TEST(OutputPass, LinearSceneColourMatchesTheFoldedTransform) {
  for (RenderPath path : {RenderPath::Forward, RenderPath::DeferredSsao}) {
    SCOPED_TRACE(renderPathName(path));
    EngineOptions folded = test::optionsUnderTest(160, 90, 2);
    folded.renderPath = path;
    folded.output.aa = EffectMode::Off;  // the output transform alone
    folded.output.exposure = 1.7f;
    folded.output.toneMap = ToneMap::Neutral;
    EngineOptions linear = folded;
    linear.output.hdr = EffectMode::On;
    const test::Capture a = test::runHeadless(folded, buildPrimitives), b = test::runHeadless(linear, buildPrimitives);
    ASSERT_EQ(a.exitCode, 0) << a.error;
    ASSERT_EQ(b.exitCode, 0) << b.error;
    EXPECT_FALSE(hasPass(a.stats.lastFrame, "output"));
    const bool halfFloats = platform::renderable(platform::TextureFormat::RGBA16F, b.capabilities);
    EXPECT_EQ(hasPass(b.stats.lastFrame, "output"), halfFloats);
    const auto* output = effect(b.stats.lastFrame, "output");
    ASSERT_TRUE(output);
    EXPECT_EQ(output->ran, halfFloats) << output->reason;
    if (!halfFloats)
      EXPECT_NE(output->reason.find("RGBA16F targets do not render here"), std::string::npos) << output->reason;
    const ImageTolerance t{1, 0.0};
    const ImageComparison cmp = compareImages(a.image, b.image, t);
    EXPECT_TRUE(cmp.passes(t)) << cmp.describe();
  }
}

// Exposure and the tone maps reach the picture as the CPU transform computes them: the
// background (no mesh covers the top row) against outputTransform(), for every tone map.
TEST(OutputPass, ExposureAndToneMapsMatchTheCpuTransform) {
  for (ToneMap map : {ToneMap::None, ToneMap::Neutral, ToneMap::Aces})
    for (EffectMode hdr : {EffectMode::Auto, EffectMode::On}) {
      SCOPED_TRACE(std::string(toneMapName(map)) + (hdr == EffectMode::On ? " linear" : " folded"));
      EngineOptions o = test::optionsUnderTest(64, 36, 1);
      o.output.exposure = 3.0f;
      o.output.toneMap = map;
      o.output.hdr = hdr;
      const test::Capture c = test::runHeadless(o, buildPrimitives);
      ASSERT_EQ(c.exitCode, 0) << c.error;
      Scene probe;
      buildPrimitives(probe);
      const glm::vec3 want = outputTransform(probe.background, o.output) * 255.0f;
      const uint8_t* p = c.image.at(32, 0);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k], want[k], 1.0) << "channel " << k;
    }
}

}  // namespace
}  // namespace td
