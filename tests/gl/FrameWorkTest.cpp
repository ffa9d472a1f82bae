// Only the work a scene calls for: an empty scene is one clear on every path; forward and
// deferred programs are compiled per light count without changing a pixel; GL errors are
// still caught where the renderer does not check after every frame.
#include <map>

#include <gtest/gtest.h>

#include "core/ErrorId.h"
#include "GlTestSupport.h"
#include "assets/Primitives.h"
#include "platform/Context.h"
#include "platform/gl.h"
#include "render/graph/GraphTargets.h"
#include "scene/MeshRenderer.h"
#include "scene/Camera.h"
#include "scene/Light.h"
#include "scene/Mesh.h"
#include "builders/BuiltinScenes.h"

namespace td {
namespace {

EngineOptions onPath(RenderPath path, VisMode vis, int w, int h, int frames) {
  EngineOptions o = test::optionsUnderTest(w, h, frames);
  o.renderPath = path;
  o.visMode = vis;
  return o;
}

bool hasTarget(const FrameStats& f, const std::string& prefix) {
  for (const auto& t : f.renderTargets)
    if (t.name.rfind(prefix, 0) == 0) return true;
  return false;
}

TEST(FrameWork, EmptySceneIsOneClearOnEveryPath) {
  struct Case {
    RenderPath path;
    VisMode vis;
    uint8_t r, g, b;  // background sRGB(0.12, 0.14, 0.18); AO view: white; others: black
  };
  const Case cases[] = {{RenderPath::Forward, VisMode::Lit, 31, 36, 46},
                        {RenderPath::Deferred, VisMode::Lit, 31, 36, 46},
                        {RenderPath::Deferred, VisMode::Normals, 0, 0, 0},
                        {RenderPath::DeferredSsao, VisMode::Lit, 31, 36, 46},
                        {RenderPath::DeferredSsao, VisMode::Ao, 255, 255, 255}};
  for (const Case& k : cases) {
    SCOPED_TRACE(std::string(renderPathName(k.path)) + " " + visModeName(k.vis));
    const test::Capture c = test::runHeadless(onPath(k.path, k.vis, 16, 8, 2), [](Scene& s) {
      std::string error;
      ASSERT_TRUE(buildBuiltinScene("empty", s, error)) << error;
    });
    ASSERT_EQ(c.exitCode, 0) << c.error;
    const FrameStats& f = c.stats.lastFrame;
    EXPECT_EQ(f.passes, std::vector<std::string>{"clear"});
    EXPECT_EQ(f.drawCalls, 0);
    EXPECT_FALSE(hasTarget(f, "gbuffer."));
    EXPECT_FALSE(hasTarget(f, "ao."));
    EXPECT_EQ(f.ssaoSamples, 0);
    for (size_t i = 0; i < c.image.pixels.size(); i += 4) {
      ASSERT_NEAR(c.image.pixels[i], k.r, 1) << i;
      ASSERT_NEAR(c.image.pixels[i + 1], k.g, 1) << i;
      ASSERT_NEAR(c.image.pixels[i + 2], k.b, 1) << i;
    }
  }
}

// Two spheres, a sun and a lamp whose range reaches only the right sphere. With the lamp
// first in the scene the left sphere's list is [1] (an indexed variant) and the right one's
// [0, 1]; with the sun first the lists are [0] and [0, 1] (both in frame order). The
// general loop (more lights than variants) gets the same lights plus eight faint ones (too
// faint to change a pixel, yet not dark: a dark light is left out of the frame, FrameLights).
// The lamp has no specular colour: the variants skip its specular term, the general loop not.
void twoSpheres(Scene& s, bool lampFirst, int faintLights, float faintIntensity = 1e-20f, bool lit = true) {
  auto addLamp = [&] {
    GameObject& lamp = s.createObject("lamp");
    Light* l = lamp.addComponent<Light>();
    l->type = Light::Type::Point;
    l->range = 1.2f;
    l->intensity = 3.0f;
    l->specular = glm::vec3(0.0f);  // its variants leave the specular term out
    lamp.transform().setPosition(1.6f, 0.6f, 1.0f);
  };
  auto addSun = [&] {
    GameObject& sun = s.createObject("sun");
    sun.addComponent<Light>()->ambient = glm::vec3(0.05f);
    sun.transform().lookAt({-0.5f, -0.6f, -1.0f});
  };
  if (lit && lampFirst) addLamp();
  if (lit) addSun();
  if (lit && !lampFirst) addLamp();
  for (int i = 0; i < faintLights; ++i) {
    GameObject& o = s.createObject("faint" + std::to_string(i));
    Light* l = o.addComponent<Light>();
    l->intensity = faintIntensity;  // reaches everything, adds (next to) nothing
  }
  const float x[2] = {-1.1f, 1.1f};
  for (int i = 0; i < 2; ++i) {
    GameObject& o = s.createObject("sphere" + std::to_string(i));
    o.addComponent<Mesh>()->setData(primitives::single(primitives::uvSphere(0.8f, 32, 16)));
    o.addComponent<MeshRenderer>()->setMaterial(Material::phong(srgb(0.8f, 0.5f, 0.3f), glm::vec3(0.5f), 24.0f));
    o.transform().setPosition(x[i], 0, 0);
  }
  s.createObject("camera").addComponent<Camera>();
  placeCamera(s, {0, 0.4f, 4.5f}, {0, 0, 0});
}

bool hasProgram(const FrameStats& f, const std::string& name) {
  return std::find(f.programs.begin(), f.programs.end(), name) != f.programs.end();
}

TEST(FrameWork, LightCountVariantsShadeLikeTheGeneralLoop) {
  EngineOptions o = test::optionsUnderTest(160, 80, 1);
  // Shading precision, compared before post AA, whose edge thresholds can turn a one-step
  // difference into a moved blend.
  o.output.aa = EffectMode::Off;
  const test::Capture indexed = test::runHeadless(o, [](Scene& s) { twoSpheres(s, true, 0); });
  const test::Capture ordered = test::runHeadless(o, [](Scene& s) { twoSpheres(s, false, 0); });
  const test::Capture general = test::runHeadless(o, [](Scene& s) { twoSpheres(s, false, 8); });
  ASSERT_EQ(indexed.exitCode, 0) << indexed.error;
  ASSERT_EQ(ordered.exitCode, 0) << ordered.error;
  ASSERT_EQ(general.exitCode, 0) << general.error;
  // Lamp first: the left sphere gets [sun] (indexed), the right [lamp, sun] (point without
  // specular, then directional: point mask 1, specular mask 2). Sun first: [sun] and
  // [sun, lamp] (point mask 2, specular mask 1), both in order.
  const std::string n = "phong+TD_LIGHT_COUNT=";
  EXPECT_TRUE(hasProgram(indexed.stats.lastFrame, n + "1+TD_LIGHT_POINT_MASK=0+TD_LIGHT_SPECULAR_MASK=1"));
  EXPECT_TRUE(hasProgram(indexed.stats.lastFrame,
                         n + "2+TD_LIGHT_POINT_MASK=1+TD_LIGHT_SPECULAR_MASK=2+TD_LIGHTS_IN_ORDER"));
  EXPECT_TRUE(hasProgram(ordered.stats.lastFrame,
                         n + "1+TD_LIGHT_POINT_MASK=0+TD_LIGHT_SPECULAR_MASK=1+TD_LIGHTS_IN_ORDER"));
  EXPECT_TRUE(hasProgram(ordered.stats.lastFrame,
                         n + "2+TD_LIGHT_POINT_MASK=2+TD_LIGHT_SPECULAR_MASK=1+TD_LIGHTS_IN_ORDER"));
  EXPECT_EQ(general.stats.lastFrame.programs, std::vector<std::string>{"phong"});
  // The lamp lights the right sphere only: it is brighter than the left one somewhere.
  const Image& img = ordered.image;
  int left = 0, right = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) (x < img.width / 2 ? left : right) += img.at(x, y)[0];
  EXPECT_GT(right, left);
  // Summation order differs (lamp + sun, sun + lamp): the last bit, nothing more.
  const ImageTolerance t{1, 0.0};
  const ImageComparison a = compareImages(indexed.image, ordered.image, t);
  EXPECT_TRUE(a.passes(t)) << a.describe();
  const ImageComparison b = compareImages(general.image, ordered.image, t);
  EXPECT_TRUE(b.passes(t)) << b.describe();
}

// Dark lights (intensity 0) are left out before the variant is chosen: eight of them beside
// the sun and the lamp leave the two-light programs and the picture exactly as they were, and
// the statistics count them and say why the lights ran.
TEST(FrameWork, DarkLightsAreLeftOutOfTheFrame) {
  for (RenderPath path : {RenderPath::Forward, RenderPath::Deferred}) {
    const EngineOptions o = onPath(path, VisMode::Lit, 160, 80, 1);
    const test::Capture plain = test::runHeadless(o, [](Scene& s) { twoSpheres(s, false, 0); });
    const test::Capture dark = test::runHeadless(o, [](Scene& s) { twoSpheres(s, false, 8, 0.0f); });
    ASSERT_EQ(plain.exitCode, 0) << plain.error;
    ASSERT_EQ(dark.exitCode, 0) << dark.error;
    EXPECT_EQ(dark.stats.lastFrame.programs, plain.stats.lastFrame.programs);
    EXPECT_EQ(dark.stats.lastFrame.lights, 2);
    EXPECT_EQ(dark.stats.lastFrame.lightsDark, 8);
    const ImageComparison cmp = compareImages(dark.image, plain.image, ImageTolerance{0, 0.0});
    EXPECT_TRUE(cmp.passes(ImageTolerance{0, 0.0})) << cmp.describe();
    bool explained = false;
    for (const auto& e : dark.stats.lastFrame.effects)
      explained = explained || (e.name == "lighting" && e.ran &&
                                e.reason == "2 of the scene's 10 lights can change a visible pixel (8 dark, 0 out of view left out)");
    EXPECT_TRUE(explained);
  }
}

// Every effect's decision is in the statistics, with its reason.
TEST(FrameWork, EveryEffectSaysWhyItRanOrNot) {
  auto decisions = [](const FrameStats& f) {
    std::map<std::string, std::pair<bool, std::string>> m;
    for (const auto& e : f.effects) m[e.name] = {e.ran, e.reason};
    return m;
  };
  auto build = [](Scene& s) { twoSpheres(s, false, 0); };
  const test::Capture forward = test::runHeadless(onPath(RenderPath::Forward, VisMode::Lit, 64, 32, 1), build);
  const test::Capture normals = test::runHeadless(onPath(RenderPath::DeferredSsao, VisMode::Normals, 64, 32, 1), build);
  const test::Capture lit = test::runHeadless(onPath(RenderPath::DeferredSsao, VisMode::Lit, 64, 32, 1), build);
  ASSERT_EQ(forward.exitCode, 0) << forward.error;
  ASSERT_EQ(normals.exitCode, 0) << normals.error;
  ASSERT_EQ(lit.exitCode, 0) << lit.error;
  using D = std::pair<bool, std::string>;
  const auto f = decisions(forward.stats.lastFrame);
  EXPECT_EQ(f.at("ssao"), D(false, "the forward path has no AO"));
  EXPECT_EQ(f.at("text"), D(false, "the scene has no GUI text"));
  EXPECT_EQ(f.at("lighting"), D(true, "2 of the scene's 2 lights can change a visible pixel (0 dark, 0 out of view left out)"));
  EXPECT_EQ(f.at("occlusion"), D(false, "auto: 2 chunks in view < 64"));
  EXPECT_EQ(f.at("shadows"), D(false, "no light casts shadows"));
  EXPECT_EQ(decisions(normals.stats.lastFrame).at("ssao"), D(false, "the view shows normals, which does not read AO"));
  EXPECT_EQ(decisions(normals.stats.lastFrame).at("shadows"), D(false, "the view shows normals, which is not lit"));
  EXPECT_EQ(decisions(lit.stats.lastFrame).at("ssao"),
            D(true, "auto: AO can change an output value by at most 124 8-bit steps (ambient light 0.2) > 1 (half resolution)"));
}

TEST(FrameWork, DeferredLightingHasAVariantPerFrameLightCount) {
  const test::Capture c = test::runHeadless(onPath(RenderPath::Deferred, VisMode::Lit, 160, 80, 1),
                                            [](Scene& s) { twoSpheres(s, false, 0); });
  const test::Capture many = test::runHeadless(onPath(RenderPath::Deferred, VisMode::Lit, 160, 80, 1),
                                               [](Scene& s) { twoSpheres(s, false, 8); });
  ASSERT_EQ(c.exitCode, 0) << c.error;
  ASSERT_EQ(many.exitCode, 0) << many.error;
  bool variant = false, general = false;
  for (const auto& p : c.stats.lastFrame.programs)
    variant = variant || (p.rfind("deferred", 0) == 0 &&
                          p.find("TD_LIGHT_COUNT=2+TD_LIGHT_POINT_MASK=2+TD_LIGHT_SPECULAR_MASK=1+TD_LIGHTS_IN_ORDER+TD_PER_PIXEL_RANGE") !=
                              std::string::npos);
  for (const auto& p : many.stats.lastFrame.programs)
    general = general || (p.rfind("deferred", 0) == 0 && p.find("TD_LIGHT_COUNT") == std::string::npos);
  EXPECT_TRUE(variant);
  EXPECT_TRUE(general);
  const ImageTolerance t{1, 0.0};
  const ImageComparison cmp = compareImages(c.image, many.image, t);
  EXPECT_TRUE(cmp.passes(t)) << cmp.describe();
}

// A scene without lights (or whose lights are all dark) runs no light loop: forward's and
// deferred's programs are the zero-light variants, the statistics say why, and every lit pixel
// is the background or black (no light, no ambient, no emission).
TEST(FrameWork, NoLightsRunNoLightLoop) {
  for (RenderPath path : {RenderPath::Forward, RenderPath::Deferred}) {
    for (int dark : {-1, 3}) {  // -1: no light at all; 3: three lights of intensity 0
      const test::Capture c = test::runHeadless(onPath(path, VisMode::Lit, 64, 32, 1), [&](Scene& s) {
        twoSpheres(s, false, std::max(dark, 0), 0.0f, dark >= 0);
        for (Light* l : s.lights()) l->intensity = 0.0f;
        s.background = glm::vec3(0.0f);
      });
      ASSERT_EQ(c.exitCode, 0) << c.error;
      const std::string shader = path == RenderPath::Forward ? "phong" : "deferred";
      bool zeroVariant = false;
      for (const auto& p : c.stats.lastFrame.programs) {
        if (p.rfind(shader, 0) != 0) continue;
        EXPECT_NE(p.find("TD_LIGHT_COUNT=0"), std::string::npos) << p << ": a light loop";
        zeroVariant = zeroVariant || p.find("TD_LIGHT_COUNT=0") != std::string::npos;
      }
      EXPECT_TRUE(zeroVariant) << renderPathName(path);
      const std::string why = dark < 0 ? "the scene has no lights: no light loop"
                                       : "none of the scene's 5 lights can change a visible pixel (5 dark, 0 out of view): no light loop";
      bool explained = false;
      for (const auto& e : c.stats.lastFrame.effects)
        explained = explained || (e.name == "lighting" && !e.ran && e.reason == why);
      EXPECT_TRUE(explained) << renderPathName(path) << " " << dark;
      int brightest = 0;
      for (size_t i = 0; i < c.image.pixels.size(); i += 4)
        brightest = std::max({brightest, int(c.image.pixels[i]), int(c.image.pixels[i + 1]), int(c.image.pixels[i + 2])});
      EXPECT_EQ(brightest, 0);
    }
  }
}

// A GL error raised between frames (standing in for a failure inside one) is reported by
// the next frame when every frame is checked, and within the check interval when only
// resource changes are: late, never lost.
int framesUntilError(platform::ErrorChecks policy, int frames) {
  EngineOptions o = test::optionsUnderTest(8, 8, frames);
  o.context.errorChecks = policy;
  int completed = 0;  // frames that rendered; the one after them failed
  const test::Capture c = test::runHeadless(
      o, [](Scene& s) { twoSpheres(s, false, 0); },
      [&](Engine&, int frame) {
        if (frame == 2) glEnable(GLenum(0x7fff));  // GL_INVALID_ENUM
        completed = frame + 1;
      });
  EXPECT_EQ(c.exitCode, 1);
  EXPECT_EQ(errorIdOf(c.error), ErrorId::GlError) << c.error;
  EXPECT_NE(c.error.find("0x500"), std::string::npos) << c.error;  // GL_INVALID_ENUM
  return completed - 2;  // frames after the injection, the failing one included
}

TEST(FrameWork, GlErrorsAreCaughtWhetherOrNotEveryFrameIsChecked) {
  const int everyFrame = framesUntilError(platform::ErrorChecks::EveryFrame, 10);
  EXPECT_EQ(everyFrame, 1);
  const int onChange = framesUntilError(platform::ErrorChecks::OnChange, 200);
  EXPECT_GE(onChange, 1);
  EXPECT_LE(onChange, 121);
}

TEST(FrameWork, SteadyFramesAreNotCheckedWhenChecksAreOnChange) {
  EngineOptions o = test::optionsUnderTest(8, 8, 6);
  o.context.errorChecks = platform::ErrorChecks::OnChange;
  std::vector<bool> checked;
  const test::Capture c = test::runHeadless(
      o, [](Scene& s) { twoSpheres(s, false, 0); },
      [&](Engine& e, int) { checked.push_back(e.stats().lastFrame.glErrorChecked); });
  ASSERT_EQ(c.exitCode, 0) << c.error;
  ASSERT_EQ(checked.size(), 6u);
  EXPECT_TRUE(checked[0]);  // the first frame made every resource
  for (size_t i = 2; i < checked.size(); ++i) EXPECT_FALSE(checked[i]) << i;
}

// The fast sRGB encode (the default) against the exact pow(): on a lit scene with textures
// and every shading model, 8-bit outputs differ by at most 1 and in few pixels (the fit is
// within 0.25/255 of the curve: docs/srgb.md). Deferred encodes the same way.
TEST(Output, FastSrgbIsWithinOneStepOfExact) {
  for (RenderPath path : {RenderPath::Forward, RenderPath::Deferred}) {
    SCOPED_TRACE(renderPathName(path));
    EngineOptions fast = onPath(path, VisMode::Lit, 320, 180, 1);
    // Shading precision, compared before post AA, whose edge thresholds can turn a one-step
    // difference into a moved blend.
    fast.output.aa = EffectMode::Off;
    EngineOptions exact = fast;
    exact.exactSrgb = true;
    auto build = [](Scene& s) {
      std::string error;
      ASSERT_TRUE(buildBuiltinScene("materials", s, error)) << error;
    };
    const test::Capture a = test::runHeadless(fast, build);
    const test::Capture b = test::runHeadless(exact, build);
    ASSERT_EQ(a.exitCode, 0) << a.error;
    ASSERT_EQ(b.exitCode, 0) << b.error;
    bool exactProgram = false;
    for (const auto& p : b.stats.lastFrame.programs)
      exactProgram = exactProgram || p.find("TD_SRGB_EXACT") != std::string::npos;
    EXPECT_TRUE(exactProgram);
    const ImageTolerance t{1, 0.0};
    const ImageComparison cmp = compareImages(a.image, b.image, t);
    EXPECT_TRUE(cmp.passes(t)) << cmp.describe();
    int differ = 0;
    for (size_t i = 0; i < a.image.pixels.size(); ++i) differ += a.image.pixels[i] != b.image.pixels[i];
    EXPECT_LE(differ, int(a.image.pixels.size() / 10)) << differ;  // 1.6% of values expected
  }
}

// The frame graph's targets refuse, while a pass runs, every resource that pass did not
// declare, a handle the graph does not have, and a resource the frame has not allocated: a
// pass that binds what it never declared is an error naming the pass and the resource, never
// texture 0 bound in silence.
TEST(FrameWork, APassGetsOnlyTheTargetsItDeclared) {
  std::string error;
  const auto context = platform::createContext(test::contextUnderTest(16, 16), error);
  ASSERT_TRUE(context) << error;
  GpuMemory memory;
  GraphTargets targets(memory);
  RenderGraph g2;
  const auto out2 = g2.importOutput();
  const auto ao2 = g2.createTexture("ao.raw", {platform::TextureFormat::R8});
  const auto blurred2 = g2.createTexture("ao.blurred", {platform::TextureFormat::R8});
  g2.addPass("ssao", [&](RenderGraph::PassBuilder& b) { b.write(ao2); });
  g2.addPass("blur", [&](RenderGraph::PassBuilder& b) {
    b.read(ao2);
    b.write(blurred2);
  });
  g2.addPass("lighting", [&](RenderGraph::PassBuilder& b) {
    b.read(blurred2);
    b.write(out2);
  });
  const auto plan = g2.compile();
  ASSERT_TRUE(plan.ok) << plan.error;
  ASSERT_TRUE(targets.realize(g2, plan, 16, 16, error)) << error;
  targets.beginPass(g2, 1);  // blur
  EXPECT_NE(targets.texture(ao2, error), 0u) << error;
  EXPECT_NE(targets.framebuffer({blurred2}, -1, error), 0u) << error;
  EXPECT_EQ(targets.texture(7, error), 0u);
  EXPECT_EQ(error, "render graph: pass 'blur' uses resource #7, which the frame's graph does not have");
  EXPECT_EQ(targets.texture(out2, error), 0u);  // declared? no: blur does not touch the output
  EXPECT_EQ(error, "render graph: pass 'blur' uses 'output', which it did not declare");
  targets.endPass();
  targets.beginPass(g2, 2);  // lighting
  EXPECT_EQ(targets.framebuffer({ao2}, -1, error), 0u);  // allocated, but not lighting's
  EXPECT_EQ(error, "render graph: pass 'lighting' uses 'ao.raw', which it did not declare");
  EXPECT_EQ(targets.texture(out2, error), 0u);  // declared, but the platform owns it
  EXPECT_EQ(error, "render graph: the frame has no target 'output'");
  targets.endPass();
  EXPECT_EQ(targets.texture(ao2, error), 0u);
  EXPECT_EQ(error, "render graph: a target was asked for while no pass runs");
  EXPECT_NE(targets.allocated("ao.raw"), 0u);  // tools reading after the frame
}

}  // namespace
}  // namespace td
