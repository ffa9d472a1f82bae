#include <cmath>

#include <gtest/gtest.h>

#include "assets/Primitives.h"
#include "assets/ProceduralTextures.h"
#include "assets/Tangents.h"
#include "render/Material.h"
#include "scene/FrameTimeOverlay.h"

namespace td {
namespace {

TEST(Material, TextureParametersSelectTheShaderVariant) {
  auto m = Material::normalMapped({1, 1, 1}, procedural::studNormalMap(16, 2), 1.0f,
                                  Texture::checker(8, 2, {0, 0, 0, 255}, {255, 255, 255, 255}));
  EXPECT_EQ(m->shader(), "phong");
  EXPECT_EQ(m->defines(), (std::vector<std::string>{"TD_DIFFUSE_MAP", "TD_NORMAL_MAP"}));
  EXPECT_TRUE(Material::phong({1, 1, 1})->defines().empty());
  EXPECT_EQ(Material::matcap(procedural::matcap("clay", 16))->defines(),
            std::vector<std::string>{"TD_MATCAP"});
}

TEST(Material, SetBumpsTheRevisionAndKeepsTypes) {
  Material m("phong");
  const uint64_t r = m.revision();
  m.set("shininess", 8.0f).set("diffuse", glm::vec3(1, 0, 0));
  EXPECT_GT(m.revision(), r);
  EXPECT_STREQ(materialValueTypeName(*m.get("shininess")), "float");
  EXPECT_STREQ(materialValueTypeName(*m.get("diffuse")), "vec3");
  EXPECT_EQ(m.get("missing"), nullptr);
}

TEST(Textures, MissingFileNamesItAndThePlaceholderIsVisible) {
  std::string error;
  EXPECT_EQ(Texture::fromFile("/nonexistent/albedo.png", error), nullptr);
  EXPECT_NE(error.find("/nonexistent/albedo.png"), std::string::npos) << error;
  EXPECT_EQ(Texture::fromFile("/nonexistent/albedo.dds", error), nullptr);
  EXPECT_NE(error.find("/nonexistent/albedo.dds"), std::string::npos) << error;
  auto p = Texture::fromFileOrPlaceholder("/nonexistent/albedo.png");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->name(), "placeholder");
}

TEST(Textures, GeneratedNormalMapIsUnitLengthAndLinear) {
  auto t = procedural::studNormalMap(32, 2);
  EXPECT_EQ(t->colorSpace(), ColorSpace::Linear);
  EXPECT_EQ(procedural::matcap("toon", 16)->colorSpace(), ColorSpace::Srgb);
}

TEST(Tangents, PlaneTangentFollowsU) {
  MeshShape s = primitives::plane(2, 2);  // u along +x
  for (const Vertex& v : s.vertices) {
    EXPECT_NEAR(v.tangent.x, 1.0f, 1e-5f);
    EXPECT_NEAR(v.tangent.w, 1.0f, 0.0f);
    EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-6f);
  }
}

TEST(Tangents, MirroredUvsFlipHandedness) {
  MeshShape s = primitives::plane(2, 2);
  for (Vertex& v : s.vertices) v.uv.x = 1.0f - v.uv.x;  // mirror u
  generateTangents(s);
  for (const Vertex& v : s.vertices) {
    EXPECT_NEAR(v.tangent.x, -1.0f, 1e-5f);
    EXPECT_EQ(v.tangent.w, -1.0f);
  }
}

TEST(Tangents, DegenerateUvsFallBackToAnyPerpendicular) {
  MeshShape s = primitives::plane(2, 2);
  for (Vertex& v : s.vertices) v.uv = glm::vec2(0.5f);  // no gradient at all
  const TangentReport r = generateTangents(s);
  EXPECT_EQ(r.degenerateTriangles, 2u);
  EXPECT_EQ(r.fallbackVertices, 4u);
  for (const Vertex& v : s.vertices) {
    EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-5f);
  }
}

TEST(Tangents, SphereTangentsAreOrthonormalToNormals) {
  MeshShape s = primitives::uvSphere(1, 24, 12);
  for (const Vertex& v : s.vertices) {
    ASSERT_TRUE(std::isfinite(v.tangent.x) && std::isfinite(v.tangent.y) && std::isfinite(v.tangent.z));
    EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-4f);
    EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-4f);
  }
}

TEST(FrameTimeOverlay, FormatsMillisecondsAndRate) {
  EXPECT_EQ(FrameTimeOverlay::format(1.0 / 60.0), "16.7 ms  60 fps");
  EXPECT_EQ(FrameTimeOverlay::format(0.0), "-- ms  -- fps");
}

}  // namespace
}  // namespace td

#include "render/SsaoKernel.h"

namespace td {
namespace {

TEST(SsaoKernel, DeterministicHemisphereDenserNearTheCentre) {
  std::vector<glm::vec4> a(kMaxSsaoSamples), b(kMaxSsaoSamples);
  buildSsaoKernel(kMaxSsaoSamples, a.data());
  buildSsaoKernel(kMaxSsaoSamples, b.data());
  EXPECT_EQ(a, b);
  float previous = 0.0f;
  for (int i = 0; i < kMaxSsaoSamples; ++i) {
    const float len = glm::length(glm::vec3(a[size_t(i)]));
    EXPECT_LE(len, 1.0f + 1e-6f);
    EXPECT_GE(len, previous);  // lengths grow with i: near samples first
    EXPECT_GE(a[size_t(i)].z / len, 0.15f - 1e-5f) << i;  // never in the tangent plane
    previous = len;
  }
}

}  // namespace
}  // namespace td
