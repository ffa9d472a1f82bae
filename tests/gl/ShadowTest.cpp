// Sun shadows through the API under test: goldens, the pass and atlas only when a light casts,
// and the hard cases: no acne on lit floor, box top and wall, no lit gap between a box's base
// and its shadow (peter-panning), judged against where the shadow is, found by rays.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "GlTestSupport.h"
#include "scene/MeshRenderer.h"
#include "scene/Camera.h"
#include "scene/Light.h"
#include "builders/BuiltinScenes.h"
#include "builders/HardCaseScenes.h"

namespace td {
namespace {

constexpr int kW = 480, kH = 270;
// 4/255 as the other goldens; 0.5% of pixels: besides silhouettes, a PCF edge pixel depends
// on which shadow-map texels its taps land in, which a rasterisation difference can move.
const ImageTolerance kShadowTolerance{4, 0.005};

void shadowScene(Scene& s) {
  std::string error;
  ASSERT_TRUE(buildBuiltinScene("shadows", s, error)) << error;
}

EngineOptions options(RenderPath path, ShadowMode mode = ShadowMode::Auto) {
  EngineOptions o = test::optionsUnderTest(kW, kH, 1);
  o.renderPath = path;
  o.shadows.mode = mode;
  return o;
}

bool hasTarget(const FrameStats& f, const std::string& name) {
  for (const auto& t : f.renderTargets)
    if (t.name == name) return true;
  return false;
}

const FrameStats::Effect* effect(const FrameStats& f, const std::string& name) {
  for (const auto& e : f.effects)
    if (e.name == name) return &e;
  return nullptr;
}

TEST(Shadows, ForwardAndDeferredMatchTheirGoldens) {
  for (RenderPath path : {RenderPath::Forward, RenderPath::Deferred}) {
    SCOPED_TRACE(renderPathName(path));
    const test::Capture c = test::runHeadless(options(path), shadowScene);
    ASSERT_EQ(c.exitCode, 0) << c.error;
    const FrameStats& f = c.stats.lastFrame;
    ASSERT_FALSE(f.passes.empty());
    EXPECT_EQ(f.passes.front(), "shadows");
    EXPECT_TRUE(hasTarget(f, "shadow.map"));
    EXPECT_EQ(f.shadows.light, 0);
    EXPECT_EQ(f.shadows.cascades, ShadowSettings{}.cascades);
    EXPECT_GT(f.shadows.draws, 0);
    ASSERT_NE(effect(f, "shadows"), nullptr);
    EXPECT_TRUE(effect(f, "shadows")->ran) << effect(f, "shadows")->reason;
    EXPECT_TRUE(test::matchesGolden(c.image, std::string("shadows_") + renderPathName(path), kShadowTolerance));
  }
}

TEST(Shadows, NoLightThatCastsMeansNoShadowPassAndNoAtlas) {
  // The same scene with the sun not asking (auto), and with shadows off while it asks.
  auto noCaster = [](Scene& s) {
    shadowScene(s);
    for (Light* l : s.lights()) l->castShadows = false;
  };
  for (RenderPath path : {RenderPath::Forward, RenderPath::Deferred}) {
    SCOPED_TRACE(renderPathName(path));
    const test::Capture none = test::runHeadless(options(path), noCaster);
    const test::Capture off = test::runHeadless(options(path, ShadowMode::Off), shadowScene);
    for (const test::Capture* c : {&none, &off}) {
      ASSERT_EQ(c->exitCode, 0) << c->error;
      const FrameStats& f = c->stats.lastFrame;
      EXPECT_EQ(std::count(f.passes.begin(), f.passes.end(), "shadows"), 0);
      EXPECT_EQ(std::count(f.culledPasses.begin(), f.culledPasses.end(), "shadows"), 0);
      EXPECT_FALSE(hasTarget(f, "shadow.map"));
      EXPECT_EQ(f.shadows.light, -1);
      ASSERT_NE(effect(f, "shadows"), nullptr);
      EXPECT_FALSE(effect(f, "shadows")->ran);
    }
    EXPECT_EQ(effect(none.stats.lastFrame, "shadows")->reason, "no light casts shadows");
    EXPECT_EQ(effect(off.stats.lastFrame, "shadows")->reason, "off (the setting)");
    // `on` casts from the brightest directional light, asked or not.
    const test::Capture on = test::runHeadless(options(path, ShadowMode::On), noCaster);
    ASSERT_EQ(on.exitCode, 0) << on.error;
    EXPECT_EQ(on.stats.lastFrame.passes.front(), "shadows");
  }
}

TEST(Shadows, AFaintSunAsksInVainUnderAuto) {
  // A fill light brighter than the sun: the sun gives less than half the direct light.
  auto faint = [](Scene& s) {
    shadowScene(s);
    GameObject& fill = s.createObject("fill");
    Light* l = fill.addComponent<Light>();
    l->type = Light::Type::Directional;
    l->diffuse = glm::vec3(1.5f);
    fill.transform().lookAt({0.3f, -1.0f, 0.2f});
  };
  const test::Capture c = test::runHeadless(options(RenderPath::Forward), faint);
  ASSERT_EQ(c.exitCode, 0) << c.error;
  const FrameStats::Effect* e = effect(c.stats.lastFrame, "shadows");
  ASSERT_NE(e, nullptr);
  EXPECT_FALSE(e->ran);
  EXPECT_NE(e->reason.find("< 0.50"), std::string::npos) << e->reason;
}

// Auto's cost rule: a caster pass over the triangle budget draws no shadow, and says so; `on`
// ignores the budget. The scene's own count sets the budget just below and at it.
TEST(Shadows, AutoDrawsNoShadowOverTheCasterBudget) {
  const test::Capture within = test::runHeadless(options(RenderPath::Forward), shadowScene);
  ASSERT_EQ(within.exitCode, 0) << within.error;
  const int64_t triangles = within.stats.lastFrame.shadows.triangles;
  ASSERT_GT(triangles, 0);
  const FrameStats::Effect* fits = effect(within.stats.lastFrame, "shadows");
  ASSERT_NE(fits, nullptr);
  EXPECT_NE(fits->reason.find("its caster pass draws " + std::to_string(triangles) +
                              " triangles, within the budget of 8 M (shadow-budget)"),
            std::string::npos)
      << fits->reason;
  for (RenderPath path : {RenderPath::Forward, RenderPath::Deferred}) {
    SCOPED_TRACE(renderPathName(path));
    EngineOptions o = options(path);
    o.shadows.casterBudget = triangles - 1;
    const test::Capture over = test::runHeadless(o, shadowScene);
    ASSERT_EQ(over.exitCode, 0) << over.error;
    const FrameStats& f = over.stats.lastFrame;
    EXPECT_EQ(std::count(f.passes.begin(), f.passes.end(), "shadows"), 0);
    EXPECT_FALSE(hasTarget(f, "shadow.map"));
    const FrameStats::Effect* e = effect(f, "shadows");
    ASSERT_NE(e, nullptr);
    EXPECT_FALSE(e->ran);
    EXPECT_NE(e->reason.find("but its caster pass would draw " + std::to_string(triangles) + " triangles, over the budget of " +
                             std::to_string(triangles - 1)),
              std::string::npos)
        << e->reason;
    o.shadows.casterBudget = triangles;  // at the budget: drawn
    const test::Capture at = test::runHeadless(o, shadowScene);
    EXPECT_EQ(at.stats.lastFrame.passes.front(), "shadows");
    o.shadows.casterBudget = 1;
    o.shadows.mode = ShadowMode::On;  // on: the budget does not apply
    const test::Capture on = test::runHeadless(o, shadowScene);
    EXPECT_EQ(on.stats.lastFrame.passes.front(), "shadows");
  }
}

// Whether the ray from `p` towards the sun meets the axis-aligned box [lo, hi] (slabs).
bool rayHitsBox(const glm::vec3& p, const glm::vec3& d, const glm::vec3& lo, const glm::vec3& hi) {
  float t0 = 0.0f, t1 = 1e30f;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12f) {
      if (p[a] < lo[a] || p[a] > hi[a]) return false;
      continue;
    }
    float ta = (lo[a] - p[a]) / d[a], tb = (hi[a] - p[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta), t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// The shadows scene's casters (HardCaseScenes): the box and the wall.
const glm::vec3 kBoxLo(-1, 0, -1), kBoxHi(1, 2, 1), kWallLo(5.8f, 0, -4), kWallHi(6.2f, 3, 4);

glm::vec3 towardsSun() {
  return glm::normalize(glm::vec3(kShadowCaseTowardsSun[0], kShadowCaseTowardsSun[1], kShadowCaseTowardsSun[2]));
}

// Whether the sun's ray from `p` meets a caster grown by `margin` (shrunk when negative).
bool shadowedBy(const glm::vec3& p, float margin, bool box = true, bool wall = true) {
  const glm::vec3 m(margin);
  return (box && rayHitsBox(p, towardsSun(), kBoxLo - m, kBoxHi + m)) ||
         (wall && rayHitsBox(p, towardsSun(), kWallLo - m, kWallHi + m));
}

float luma(const Image& img, int x, int y) {
  const uint8_t* p = img.at(x, y);
  return 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
}

// Where the shadows scene's camera shows a world point: its pixel, when it is in the picture
// and no caster hides it.
struct View {
  glm::mat4 viewProjection;
  glm::vec3 eye;
  View() {
    Scene s;
    shadowScene(s);
    Camera* cam = s.currentCamera();
    cam->setAspectFromSize(kW, kH);
    viewProjection = cam->projectionMatrix() * cam->viewMatrix();
    eye = cam->owner().transform().worldPosition();
  }
  bool pixel(const glm::vec3& p, int& x, int& y) const {
    const glm::vec4 c = viewProjection * glm::vec4(p, 1.0f);
    if (c.w <= 0.0f) return false;
    x = int(std::floor((c.x / c.w * 0.5f + 0.5f) * kW));
    y = int(std::floor((0.5f - c.y / c.w * 0.5f) * kH));
    if (x < 1 || y < 1 || x >= kW - 1 || y >= kH - 1) return false;
    const glm::vec3 d = eye - p, from = p + d * 1e-3f;
    return !rayHitsBox(from, d, kBoxLo, kBoxHi) && !rayHitsBox(from, d, kWallLo, kWallHi);
  }
};

// Sample points: `lit` far (0.4 units) from every shadow, on the floor, the box top and the
// wall's sunlit face; `dark` well inside the casters' shadows (0.1 units in), plus a row just
// beside the box's base on the side away from the sun, where peter-panning would leave a gap.
struct Samples {
  std::vector<glm::vec3> lit, dark;
  Samples(bool box, bool wall) {
    for (float x = -10.0f; x <= 10.0f; x += 0.5f)
      for (float z = -8.0f; z <= 8.0f; z += 0.5f) {
        const glm::vec3 p(x, 0.0f, z);
        if ((std::abs(x) < 1.5f && std::abs(z) < 1.5f) || (x > 5.3f && x < 6.7f && std::abs(z) < 4.5f)) continue;
        if (!shadowedBy(p, 0.4f)) lit.push_back(p);
        else if (shadowedBy(p, -0.1f, box, wall)) dark.push_back(p);
      }
    for (float x = -0.6f; x <= 0.6f; x += 0.3f)
      for (float z = -0.6f; z <= 0.6f; z += 0.3f) lit.push_back({x, 2.0f, z});
    for (float y = 0.4f; y <= 2.6f; y += 0.3f)
      for (float z = -3.5f; z <= 3.5f; z += 0.5f) lit.push_back({5.8f, y, z});
    if (box)
      for (float z = -0.8f; z <= 0.8f; z += 0.2f) dark.push_back({1.1f, 0.0f, z});
  }
};

std::string where(const glm::vec3& p, int x, int y) {
  char s[96];
  std::snprintf(s, sizeof s, "(%g, %g, %g), pixel %d,%d", double(p.x), double(p.y), double(p.z), x, y);
  return s;
}

// At each visible point: whether every channel of `a` is within 2/255 of `b` (acne, or an
// opted-out object's shadow, is a point where it is not).
struct Check {
  int seen = 0, failed = 0;
  std::string first;  // where the first failure is
  void add(bool ok, const glm::vec3& p, int x, int y) {
    ++seen;
    if (!ok && failed++ == 0) first = where(p, x, y);
  }
};

Check sameAt(const std::vector<glm::vec3>& points, const Image& a, const Image& b, const View& view) {
  Check c;
  for (const glm::vec3& p : points) {
    int x, y;
    if (!view.pixel(p, x, y)) continue;
    bool ok = true;
    for (int ch = 0; ch < 3; ++ch) ok = ok && std::abs(int(a.at(x, y)[ch]) - int(b.at(x, y)[ch])) <= 2;
    c.add(ok, p, x, y);
  }
  return c;
}

// At each visible `dark` point: at most a fifth of the sun's light gets through (on against
// off, above the ambient-only picture). A gap at the box's base fails it.
Check darkAt(const std::vector<glm::vec3>& points, const Image& on, const Image& off, const Image& ambient,
             const View& view) {
  Check c;
  for (const glm::vec3& p : points) {
    int x, y;
    if (!view.pixel(p, x, y)) continue;
    const float shadowed = luma(on, x, y), lit = luma(off, x, y), floor = luma(ambient, x, y);
    EXPECT_GT(lit - floor, 20.0f) << "the sun must light " << where(p, x, y) << " when unshadowed";
    c.add(shadowed - floor <= 0.2f * (lit - floor), p, x, y);
  }
  return c;
}

struct Pictures {
  test::Capture on, off, ambient;
};

Pictures render(RenderPath path, const ShadowSettings& settings, GBufferLayout layout = GBufferLayout::Wide) {
  Pictures p;
  EngineOptions o = options(path);
  o.shadows = settings;
  o.gbufferLayout = layout;
  EngineOptions off = options(path, ShadowMode::Off);
  off.gbufferLayout = layout;
  p.on = test::runHeadless(o, shadowScene);
  p.off = test::runHeadless(off, shadowScene);
  // The sun's direct light gone, its ambient kept: what a fully shadowed pixel shows.
  p.ambient = test::runHeadless(off, [](Scene& s) {
    shadowScene(s);
    for (Light* l : s.lights()) l->diffuse = l->specular = glm::vec3(0.0f);
  });
  for (const test::Capture* c : {&p.on, &p.off, &p.ambient}) EXPECT_EQ(c->exitCode, 0) << c->error;
  return p;
}

// Forward, deferred, and deferred with the compact G-buffer, whose positions are rebuilt from
// 24-bit depth (an error that grows with distance, which the shadow lookup must step over).
TEST(Shadows, NoAcneOnLitSurfacesAndNoGapAtTheBase) {
  const View view;
  const Samples samples(true, true);
  const std::pair<RenderPath, GBufferLayout> cases[] = {{RenderPath::Forward, GBufferLayout::Wide},
                                                        {RenderPath::Deferred, GBufferLayout::Wide},
                                                        {RenderPath::Deferred, GBufferLayout::Compact}};
  for (const auto& [path, layout] : cases) {
    SCOPED_TRACE(std::string(renderPathName(path)) + " " + gbufferLayoutName(layout));
    const Pictures p = render(path, ShadowSettings{}, layout);
    if (layout == GBufferLayout::Compact) EXPECT_FALSE(hasTarget(p.on.stats.lastFrame, "gbuffer.position"));
    const Check acne = sameAt(samples.lit, p.on.image, p.off.image, view);
    EXPECT_GT(acne.seen, 300);
    EXPECT_EQ(acne.failed, 0) << "acne at " << acne.first;
    const Check gap = darkAt(samples.dark, p.on.image, p.off.image, p.ambient.image, view);
    EXPECT_GT(gap.seen, 15);
    EXPECT_EQ(gap.failed, 0) << "light in the shadow at " << gap.first;
  }
}

TEST(Shadows, TheChecksSeeAcneWithoutBiasAndAGapWithTooMuch) {
  // The two checks above can fail: without any bias the lit floor shadows itself; with the
  // receiver pushed 40 texels along its normal the shadow leaves the box's base.
  const View view;
  const Samples samples(true, true);
  ShadowSettings none;
  none.normalOffsetTexels = 0.0f, none.slopeBias = 0.0f, none.constantBias = 0.0f;
  const Pictures unbiased = render(RenderPath::Forward, none);
  EXPECT_GT(sameAt(samples.lit, unbiased.on.image, unbiased.off.image, view).failed, 10);
  ShadowSettings far;
  far.normalOffsetTexels = 40.0f;
  const Pictures detached = render(RenderPath::Forward, far);
  EXPECT_GT(darkAt(samples.dark, detached.on.image, detached.off.image, detached.ambient.image, view).failed, 3);
}

TEST(Shadows, ObjectsThatOptOutNeitherCastNorReceive) {
  // Where only the box shadows the floor: lit as with shadows off when the box does not cast,
  // or when the floor does not receive. The shadow pass still runs (the wall casts).
  const View view;
  const Samples boxOnly(true, false);
  std::vector<glm::vec3> boxShadow;
  for (const glm::vec3& p : boxOnly.dark)
    if (!shadowedBy(p, 0.4f, false, true)) boxShadow.push_back(p);
  for (RenderPath path : {RenderPath::Forward, RenderPath::Deferred}) {
    SCOPED_TRACE(renderPathName(path));
    const test::Capture noCast = test::runHeadless(options(path), [](Scene& s) {
      shadowScene(s);
      s.find("box")->getComponent<MeshRenderer>()->castShadows = false;
    });
    const test::Capture noReceive = test::runHeadless(options(path), [](Scene& s) {
      shadowScene(s);
      s.find("floor")->getComponent<MeshRenderer>()->receiveShadows = false;
    });
    const test::Capture off = test::runHeadless(options(path, ShadowMode::Off), shadowScene);
    const test::Capture on = test::runHeadless(options(path), shadowScene);
    for (const test::Capture* c : {&noCast, &noReceive, &off, &on}) ASSERT_EQ(c->exitCode, 0) << c->error;
    for (const test::Capture* c : {&noCast, &noReceive}) EXPECT_EQ(c->stats.lastFrame.passes.front(), "shadows");
    const Check cast = sameAt(boxShadow, noCast.image, off.image, view);
    EXPECT_GT(cast.seen, 10);
    EXPECT_EQ(cast.failed, 0) << "the box casts although it opted out, at " << cast.first;
    const Check receive = sameAt(boxShadow, noReceive.image, off.image, view);
    EXPECT_EQ(receive.failed, 0) << "the floor receives although it opted out, at " << receive.first;
    // And the same points are shadowed when nobody opts out (the check can fail).
    int darker = 0;
    for (const glm::vec3& p : boxShadow) {
      int x, y;
      if (view.pixel(p, x, y) && luma(on.image, x, y) + 20.0f < luma(off.image, x, y)) ++darker;
    }
    EXPECT_GT(darker, 10);
  }
}

}  // namespace
}  // namespace td
