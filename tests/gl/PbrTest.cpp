// The metallic-roughness shading model (Material::pbr, shaders_es/pbr.frag, docs/pbr.md)
// through the API under test: goldens of the sphere grid per path, forward against deferred,
// the BRDF against a C++ mirror of it, the furnace, the hard cases (roughness 0, NaN-free),
// double-sided normal mapping, MASK and BLEND.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "GlTestSupport.h"
#include "assets/Primitives.h"
#include "builders/BuiltinScenes.h"
#include "render/OutputTransform.h"
#include "scene/Camera.h"
#include "scene/Light.h"
#include "scene/Mesh.h"
#include "scene/MeshRenderer.h"

namespace td {
namespace {

// The goldens' reasons (GoldenTest.cpp): 4/255 for llvmpipe's last bits, 0.3% for silhouettes.
const ImageTolerance kGoldenTolerance{4, 0.003};

// ---- a C++ mirror of lighting.glsl's metallic-roughness functions, in double ----
struct PbrPoint {
  glm::dvec3 base{1.0};
  double metallic = 0.0, roughness = 1.0;
  glm::dvec3 n{0, 0, 1}, v{0, 0, 1};
};
constexpr double kPi = 3.14159265358979323846;

glm::dvec3 f0Of(const PbrPoint& p) { return glm::mix(glm::dvec3(0.04), p.base, p.metallic); }

// One directional light of radiance `light` from `l` (unit, towards the light).
glm::dvec3 mirrorDirect(const PbrPoint& p, const glm::dvec3& l, const glm::dvec3& light) {
  const double r = std::clamp(p.roughness, 0.045, 1.0), a2 = r * r * r * r;
  const glm::dvec3 h = glm::normalize(l + p.v);
  const double nl = std::clamp(glm::dot(p.n, l), 0.0, 1.0), nv = std::max(glm::dot(p.n, p.v), 1e-4);
  const double nh = std::clamp(glm::dot(p.n, h), 0.0, 1.0), lh = std::clamp(glm::dot(l, h), 0.0, 1.0);
  const double d = nh * nh * (a2 - 1.0) + 1.0;
  const double D = a2 / (kPi * d * d);
  const double V = 0.5 / (nl * std::sqrt(nv * nv * (1 - a2) + a2) + nv * std::sqrt(nl * nl * (1 - a2) + a2));
  const glm::dvec3 F = f0Of(p) + (1.0 - f0Of(p)) * std::pow(1.0 - lh, 5.0);
  return light * (p.base * (1.0 - p.metallic) + kPi * D * V * F) * nl;
}

glm::dvec3 mirrorSky(const glm::dvec3& sky, double up, double width) {
  return sky * glm::mix(0.4, 1.0, std::clamp(0.5 + 0.5 * up / width, 0.0, 1.0));
}

glm::dvec3 mirrorAmbient(const PbrPoint& p, const glm::dvec3& sky) {
  const double r = std::clamp(p.roughness, 0.045, 1.0), nv = std::max(glm::dot(p.n, p.v), 1e-4);
  const glm::dvec4 c = r * glm::dvec4(-1.0, -0.0275, -0.572, 0.022) + glm::dvec4(1.0, 0.0425, 1.04, -0.04);
  const double a004 = std::min(c.x * c.x, std::exp2(-9.28 * nv)) * c.x + c.y;
  const glm::dvec2 ab = glm::dvec2(-1.04, 1.04) * a004 + glm::dvec2(c.z, c.w);
  const glm::dvec3 E = f0Of(p) * ab.x + ab.y;
  const glm::dvec3 R = glm::reflect(-p.v, p.n);
  return p.base * (1.0 - p.metallic) * mirrorSky(sky, p.n.y, 1.0) * (1.0 - E) + mirrorSky(sky, R.y, std::max(r, 0.05)) * E;
}

// ---- scenes ----
GameObject& addObject(Scene& s, const char* name, MeshShape shape, std::shared_ptr<Material> m) {
  GameObject& o = s.createObject(name);
  o.addComponent<Mesh>()->setData(primitives::single(std::move(shape)));
  o.addComponent<MeshRenderer>()->setMaterial(std::move(m));
  return o;
}

Light& addDirectional(Scene& s, const glm::vec3& towardsLight, const glm::vec3& colour, const glm::vec3& sky) {
  GameObject& o = s.createObject("sun");
  Light* l = o.addComponent<Light>();
  l->diffuse = colour;
  l->specular = colour;
  l->ambient = sky;
  o.transform().lookAt(-towardsLight);
  return *l;
}

void addCamera(Scene& s, const glm::vec3& eye, const glm::vec3& target = glm::vec3(0)) {
  s.createObject("camera").addComponent<Camera>();
  placeCamera(s, eye, target);
}

EngineOptions onPath(RenderPath path, int w, int h, bool floatOutput = false) {
  EngineOptions o = test::optionsUnderTest(w, h, 1);
  o.renderPath = path;
  o.context.floatOutput = floatOutput;
  return o;
}

// The float output's precision here: RGBA32F, or RGBA16F where 32-bit float targets are off.
double floatTolerance() { return test::disabledUnderTest("EXT_color_buffer_float") ? 2e-3 : 2e-4; }

glm::dvec3 floatAt(const test::Capture& c, int x, int y) {
  const size_t i = (size_t(y) * size_t(c.image.width) + size_t(x)) * 4;
  return {c.floatPixels[i], c.floatPixels[i + 1], c.floatPixels[i + 2]};
}

glm::ivec3 pixelAt(const test::Capture& c, int x, int y) {
  const uint8_t* p = c.image.at(x, y);
  return {p[0], p[1], p[2]};
}

const RenderPath kPaths[] = {RenderPath::Forward, RenderPath::Deferred};

#define SKIP_WITHOUT_FLOAT_OUTPUT()                                                                   \
  if (!test::floatOutputUnderTest())                                                                  \
  GTEST_SKIP() << "float and half-float colour targets are disabled here: no float readback (the "  \
                  "other runs cover it)"

// ---- goldens ----
class PbrGrid : public ::testing::TestWithParam<RenderPath> {};

TEST_P(PbrGrid, MatchesItsGolden) {
  const test::Capture c = test::runHeadless(onPath(GetParam(), 240, 240), [](Scene& s) {
    std::string error;
    ASSERT_TRUE(buildBuiltinScene("pbr", s, error)) << error;
  });
  ASSERT_EQ(c.exitCode, 0) << c.error;
  EXPECT_EQ(c.stats.lastFrame.drawCalls, 25);
  EXPECT_TRUE(test::matchesGolden(c.image, std::string("pbr_") + renderPathName(GetParam()), kGoldenTolerance));
}

INSTANTIATE_TEST_SUITE_P(Paths, PbrGrid, ::testing::Values(RenderPath::Forward, RenderPath::Deferred),
                         [](const auto& info) { return std::string(renderPathName(info.param)); });

// Both paths run lighting.glsl's functions on the same values; the G-buffer rounds them: base
// colour and normal to half floats (compact: octahedral snorm16), metallic to 8 bits,
// roughness to a half float where the layout or fallback keeps the shininess so. The grid's
// mirror-like spheres (roughness 0) turn those roundings into the largest differences, at
// their highlights' edges. Measured on llvmpipe (every context variant): at most 3/255 wide
// (half-float normals), 1/255 compact, on 6% of the pixels; 4/255 leaves one step for Mesa's
// last bits, and 0.1% of the pixels beyond it for silhouettes.
TEST(Pbr, ForwardAndDeferredDrawTheSamePicture) {
  auto build = [](Scene& s) {
    std::string error;
    ASSERT_TRUE(buildBuiltinScene("pbr", s, error)) << error;
  };
  const test::Capture forward = test::runHeadless(onPath(RenderPath::Forward, 240, 240), build);
  ASSERT_EQ(forward.exitCode, 0) << forward.error;
  for (GBufferLayout layout : {GBufferLayout::Wide, GBufferLayout::Compact}) {
    SCOPED_TRACE(layout == GBufferLayout::Wide ? "wide" : "compact");
    EngineOptions o = onPath(RenderPath::Deferred, 240, 240);
    o.gbufferLayout = layout;
    const test::Capture deferred = test::runHeadless(o, build);
    ASSERT_EQ(deferred.exitCode, 0) << deferred.error;
    const ImageTolerance t{4, 0.001};
    const ImageComparison cmp = compareImages(forward.image, deferred.image, t);
    EXPECT_TRUE(cmp.passes(t)) << cmp.describe();
  }
}

// ---- the BRDF against its mirror ----
// A flat quad facing the camera, lit by one directional light and the sky: the centre pixel
// of an odd-sized picture sees the quad's centre straight on (V = N), so its linear value is
// the mirror's at that point, on both paths.
TEST(Pbr, AFlatQuadMatchesTheCppMirrorOfTheBrdf) {
  SKIP_WITHOUT_FLOAT_OUTPUT();
  const glm::dvec3 l = glm::normalize(glm::dvec3(0.3, 0.4, 0.8));
  const glm::dvec3 light(0.9, 0.8, 0.7), sky(0.1, 0.12, 0.15);
  struct Case {
    glm::dvec3 base;
    double metallic, roughness;
  };
  const Case cases[] = {{{0.8, 0.5, 0.3}, 0.0, 0.5}, {{0.8, 0.5, 0.3}, 1.0, 0.3}, {{0.9, 0.9, 0.9}, 0.3, 0.8},
                        {{0.2, 0.7, 0.4}, 0.0, 0.045}};
  for (RenderPath path : kPaths) {
    for (const Case& k : cases) {
      SCOPED_TRACE(std::string(renderPathName(path)) + " metallic " + std::to_string(k.metallic) + " roughness " +
                   std::to_string(k.roughness));
      const test::Capture c = test::runHeadless(onPath(path, 33, 33, true), [&](Scene& s) {
        MeshShape quad = primitives::plane(2, 2);
        GameObject& o = addObject(s, "quad", quad,
                                  Material::pbr(glm::vec4(glm::vec3(k.base), 1.0f), float(k.metallic), float(k.roughness)));
        o.transform().rotate(90, 0, 0);  // +Y to +Z: facing the camera
        addDirectional(s, glm::vec3(l), glm::vec3(light), glm::vec3(sky));
        addCamera(s, {0, 0, 2});
      });
      ASSERT_EQ(c.exitCode, 0) << c.error;
      PbrPoint p;
      p.base = k.base, p.metallic = k.metallic, p.roughness = k.roughness;
      const glm::dvec3 expected = mirrorDirect(p, l, light) + mirrorAmbient(p, sky);
      const glm::dvec3 got = floatAt(c, 16, 16);
      // Deferred: the base colour as half floats (2^-11 relative) and metallic in 8 bits.
      const double tol = path == RenderPath::Forward ? floatTolerance() : std::max(floatTolerance(), 4e-3);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], expected[i], tol * std::max(1.0, expected[i])) << "channel " << i;
    }
  }
}

// ---- energy ----
// A white dielectric under only the sky, seen straight down: its diffuse takes what the
// specular leaves (1 - E), so it reflects at most the sky's radiance (exactly, where the
// reflection vector sees only sky). Without that weight it reflects 1 + E times the sky.
TEST(Pbr, AWhiteDielectricUnderTheSkyReflectsNoMoreThanTheSky) {
  SKIP_WITHOUT_FLOAT_OUTPUT();
  const float sky = 0.5f;
  for (RenderPath path : kPaths) {
    for (float roughness : {1.0f, 0.5f, 0.045f}) {
      SCOPED_TRACE(std::string(renderPathName(path)) + " roughness " + std::to_string(roughness));
      const test::Capture c = test::runHeadless(onPath(path, 33, 33, true), [&](Scene& s) {
        addObject(s, "floor", primitives::plane(4, 4), Material::pbr(glm::vec4(1), 0.0f, roughness));
        // Only ambient: diffuse and specular black (the light is kept for its ambient colour).
        addDirectional(s, {0, 1, 0}, glm::vec3(0), glm::vec3(sky));
        addCamera(s, {0, 2, 0.01f});
      });
      ASSERT_EQ(c.exitCode, 0) << c.error;
      double highest = 0.0;
      for (size_t i = 0; i < c.floatPixels.size(); i += 4)
        for (int k = 0; k < 3; ++k) highest = std::max(highest, double(c.floatPixels[i + k]));
      EXPECT_LE(highest, sky * (1.0 + floatTolerance()));
      const glm::dvec3 centre = floatAt(c, 16, 16);
      EXPECT_NEAR(centre.r, sky, sky * 4e-3);
    }
  }
}

// A metal has no diffuse: under only the sky it shows the sky's reflection, F0-tinted.
TEST(Pbr, AMetalUnderOnlyTheSkyIsNotBlack) {
  for (RenderPath path : kPaths) {
    SCOPED_TRACE(renderPathName(path));
    const test::Capture c = test::runHeadless(onPath(path, 33, 33), [&](Scene& s) {
      s.background = glm::vec3(0);
      addObject(s, "ball", primitives::uvSphere(1, 48, 24), Material::pbr(glm::vec4(0.9f, 0.6f, 0.3f, 1.0f), 1.0f, 0.3f));
      addDirectional(s, {0, 1, 0}, glm::vec3(0), glm::vec3(0.3f));
      addCamera(s, {0, 0, 3.5f});
    });
    ASSERT_EQ(c.exitCode, 0) << c.error;
    const glm::ivec3 centre = pixelAt(c, 16, 16);
    // The mirror: V = N = +Z, so R is horizontal, halfway between sky and ground.
    PbrPoint p;
    p.base = {0.9, 0.6, 0.3}, p.metallic = 1.0, p.roughness = 0.3;
    const glm::dvec3 e = mirrorAmbient(p, glm::dvec3(0.3));
    const glm::vec3 encoded = outputTransform(glm::vec3(e), OutputSettings{});
    for (int i = 0; i < 3; ++i) {
      EXPECT_GT(centre[i], 40) << "channel " << i;
      EXPECT_NEAR(centre[i], 255.0 * encoded[i], 2.0) << "channel " << i;
    }
  }
}

// ---- hard cases ----
// Roughness 0 (clamped to 0.045) under 1e6 point lights at distance -> 0 and a grazing sun:
// GGX peaks near 8e4 and nothing becomes NaN or Inf, read unclamped where the output is RGBA32F.
TEST(Pbr, RoughnessZeroUnderPointLightsStaysFinite) {
  SKIP_WITHOUT_FLOAT_OUTPUT();
  for (RenderPath path : kPaths) {
    SCOPED_TRACE(renderPathName(path));
    EngineOptions o = onPath(path, 64, 48, true);
    o.unclampedLinearOutput = !test::disabledUnderTest("EXT_color_buffer_float");
    const test::Capture c = test::runHeadless(o, [](Scene& s) {
      const float metallic[2] = {0.0f, 1.0f};
      for (int i = 0; i < 2; ++i)
        addObject(s, "ball", primitives::uvSphere(0.6f, 32, 16), Material::pbr(glm::vec4(0.8f), metallic[i], 0.0f))
            .transform()
            .setPosition(-0.7f + 1.4f * float(i), 0, 0);
      addObject(s, "floor", primitives::plane(6, 6), Material::pbr(glm::vec4(0.5f), 0.0f, 0.0f))
          .transform()
          .setPosition(0, -0.6f, 0);
      addDirectional(s, {1, 0, 0}, glm::vec3(1), glm::vec3(0.1f));  // edge-on to the floor
      for (int i = 0; i < 32; ++i) {
        Light* p = s.createObject("spark").addComponent<Light>();
        p->type = Light::Type::Point;
        p->intensity = 1e6f;
        p->range = 1.0f;
        const float a = float(i) * 0.9f;
        p->owner().transform().setPosition(glm::vec3(-0.7f + 1.4f * float(i % 2), 0, 0) +
                                           0.6f * glm::normalize(glm::vec3(std::cos(a), std::sin(a), 0.8f)));
      }
      addCamera(s, {0, 0.5f, 2.5f});
    });
    ASSERT_EQ(c.exitCode, 0) << c.error;
    size_t bad = 0;
    for (float v : c.floatPixels) bad += std::isfinite(v) ? 0 : 1;
    EXPECT_EQ(bad, 0u);
    EXPECT_GT(*std::max_element(c.floatPixels.begin(), c.floatPixels.end()), 1000.0f);
  }
}

// ---- double-sided ----
// A flat normal map tilting the normal 30 degrees towards +U (+X on the plane). Seen from
// below, a double-sided plane's back face is lit with the front's normal reversed (glTF):
// (-sin, -cos, 0). Flipping only the geometric normal would give (sin, -cos, 0), which the light
// from below-left sees at N.L 0.39 instead of 0.99.
std::shared_ptr<Texture> tiltedNormalMap(float degrees) {
  const float a = glm::radians(degrees);
  Image img;
  img.width = img.height = 4;
  const glm::vec3 m(std::sin(a), 0.0f, std::cos(a));
  for (int i = 0; i < 16; ++i)
    for (int k = 0; k < 4; ++k)
      img.pixels.push_back(uint8_t(std::lround(k < 3 ? (m[k] * 0.5f + 0.5f) * 255.0f : 255.0f)));
  return std::make_shared<Texture>(std::move(img), "tilted", ColorSpace::Linear);
}

TEST(Pbr, ADoubleSidedNormalMappedBackFaceIsLitAsTheFrontReversed) {
  SKIP_WITHOUT_FLOAT_OUTPUT();
  const glm::dvec3 l = glm::normalize(glm::dvec3(-0.6, -0.8, 0.0));
  const glm::dvec3 eye(0, -2, 0.6);
  for (RenderPath path : kPaths) {
    SCOPED_TRACE(renderPathName(path));
    const test::Capture c = test::runHeadless(onPath(path, 33, 33, true), [&](Scene& s) {
      auto m = Material::pbr(glm::vec4(0.8f, 0.8f, 0.8f, 1.0f), 0.0f, 0.6f);
      m->set("normalMap", tiltedNormalMap(30.0f));
      m->setDoubleSided(true);
      addObject(s, "sheet", primitives::plane(4, 4), m);
      addDirectional(s, glm::vec3(l), glm::vec3(1), glm::vec3(0));
      addCamera(s, glm::vec3(eye));
    });
    ASSERT_EQ(c.exitCode, 0) << c.error;
    PbrPoint p;
    p.base = glm::dvec3(0.8), p.metallic = 0.0, p.roughness = 0.6;
    const double a = glm::radians(30.0);
    p.n = {-std::sin(a), -std::cos(a), 0.0};
    p.v = glm::normalize(eye);
    const glm::dvec3 expected = mirrorDirect(p, l, glm::dvec3(1));
    const glm::dvec3 got = floatAt(c, 16, 16);
    // The map's 8 bits and (deferred) the half-float normal: about 1% of N.L.
    EXPECT_NEAR(got.r, expected.r, 0.01 * expected.r) << "expected " << expected.r;
  }
}

// Single-sided (the default): the back face is culled, the background shows.
TEST(Pbr, ASingleSidedBackFaceIsNotDrawn) {
  for (RenderPath path : kPaths) {
    SCOPED_TRACE(renderPathName(path));
    const test::Capture c = test::runHeadless(onPath(path, 17, 17), [&](Scene& s) {
      s.background = glm::vec3(0);
      addObject(s, "sheet", primitives::plane(4, 4), Material::pbr(glm::vec4(1), 0.0f, 0.5f));
      addDirectional(s, {0, -1, 0}, glm::vec3(1), glm::vec3(0.2f));
      addCamera(s, {0, -2, 0.6f});
    });
    ASSERT_EQ(c.exitCode, 0) << c.error;
    EXPECT_EQ(pixelAt(c, 8, 8), glm::ivec3(0));
  }
}

// ---- alpha ----
// Unlit pieces: no light, so a pbr surface shows exactly its emissive colour (the sky is 0).
std::shared_ptr<Material> glowing(const glm::vec3& emissive, float alpha, Material::AlphaMode mode) {
  auto m = Material::pbr(glm::vec4(0, 0, 0, alpha), 0.0f, 1.0f);
  m->set("emissiveFactor", emissive);
  m->setAlphaMode(mode);
  return m;
}

// glTF MASK: drawn where alpha >= alphaCutoff, discarded below. Three quads side by side with
// alpha exactly at the cutoff (drawn), the float just below it (discarded) and well below.
TEST(Pbr, MaskDiscardsExactlyBelowTheCutoff) {
  const float cutoff = 0.5f;
  const float alphas[3] = {cutoff, std::nextafter(cutoff, 0.0f), 0.1f};
  for (RenderPath path : kPaths) {
    SCOPED_TRACE(renderPathName(path));
    const test::Capture c = test::runHeadless(onPath(path, 96, 32), [&](Scene& s) {
      s.background = glm::vec3(0, 0, 1);
      for (int i = 0; i < 3; ++i) {
        auto m = glowing({1, 0, 0}, alphas[i], Material::AlphaMode::Mask);
        m->set("alphaCutoff", cutoff);
        GameObject& o = addObject(s, "quad", primitives::plane(0.9f, 0.9f), m);
        o.transform().setPosition(-1.0f + float(i), 0, 0);
        o.transform().rotate(90, 0, 0);
      }
      addCamera(s, {0, 0, 1.207f});  // fov 45, 3:1: x in [-1.5, 1.5], 32 pixels a unit
    });
    ASSERT_EQ(c.exitCode, 0) << c.error;
    EXPECT_EQ(pixelAt(c, 16 + 0 * 32, 16), glm::ivec3(255, 0, 0));
    EXPECT_EQ(pixelAt(c, 16 + 1 * 32, 16), glm::ivec3(0, 0, 255));
    EXPECT_EQ(pixelAt(c, 16 + 2 * 32, 16), glm::ivec3(0, 0, 255));
  }
}

// BLEND: two half-transparent quads overlapping in the middle, the front one first in the
// scene: drawn back to front (premultiplied, over the opaque background) the middle is
// front * a + (back * a + background * (1 - a)) * (1 - a), in the output's encoded values.
// In scene order (front first) the back quad would end on top instead.
TEST(Pbr, BlendDrawsBehindThenFront) {
  const float a = 0.5f;
  const glm::vec3 bg(0.0f, 1.0f, 0.0f), front(1, 0, 0), back(0, 0, 1);
  for (RenderPath path : kPaths) {
    SCOPED_TRACE(renderPathName(path));
    const test::Capture c = test::runHeadless(onPath(path, 33, 33), [&](Scene& s) {
      s.background = bg;
      GameObject& f = addObject(s, "front", primitives::plane(1.2f, 1.2f), glowing(front, a, Material::AlphaMode::Blend));
      f.transform().setPosition(0.3f, 0, 0.2f);
      f.transform().rotate(90, 0, 0);
      GameObject& b = addObject(s, "back", primitives::plane(1.2f, 1.2f), glowing(back, a, Material::AlphaMode::Blend));
      b.transform().setPosition(-0.3f, 0, -0.2f);
      b.transform().rotate(90, 0, 0);
      addCamera(s, {0, 0, 2});
    });
    ASSERT_EQ(c.exitCode, 0) << c.error;
    const glm::vec3 expected = 255.0f * (front * a + (back * a + bg * (1 - a)) * (1 - a));
    const glm::ivec3 middle = pixelAt(c, 16, 16);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(middle[i], expected[i], 2.0) << "channel " << i;
    EXPECT_EQ(c.stats.lastFrame.drawCalls, 2);
  }
}

// A blended surface behind an opaque one is hidden by it on both paths (the deferred
// transparent pass tests the G-buffer's depth).
TEST(Pbr, BlendIsHiddenBehindOpaqueSurfaces) {
  for (RenderPath path : kPaths) {
    SCOPED_TRACE(renderPathName(path));
    const test::Capture c = test::runHeadless(onPath(path, 33, 33), [&](Scene& s) {
      s.background = glm::vec3(0);
      GameObject& wall = addObject(s, "wall", primitives::plane(0.6f, 0.6f), glowing({0, 1, 0}, 1.0f, Material::AlphaMode::Opaque));
      wall.transform().rotate(90, 0, 0);
      GameObject& b = addObject(s, "behind", primitives::plane(2, 2), glowing({1, 0, 0}, 0.5f, Material::AlphaMode::Blend));
      b.transform().setPosition(0, 0, -0.5f);
      b.transform().rotate(90, 0, 0);
      addCamera(s, {0, 0, 2});
    });
    ASSERT_EQ(c.exitCode, 0) << c.error;
    EXPECT_EQ(pixelAt(c, 16, 16), glm::ivec3(0, 255, 0));   // the wall, nothing over it
    EXPECT_NEAR(pixelAt(c, 2, 16).r, 128, 2);               // the blended quad beside it
    if (path != RenderPath::Forward) {
      const auto& passes = c.stats.lastFrame.passes;
      EXPECT_NE(std::find(passes.begin(), passes.end(), "transparent"), passes.end());
    }
  }
}

}  // namespace
}  // namespace td
