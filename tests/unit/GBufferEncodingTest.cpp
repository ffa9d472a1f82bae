// The precision each G-buffer layout keeps, measured against float32 on the CPU with the same
// encodings the shaders use (gbuffer.glsl / gbuffer_read.glsl). The bounds asserted here are
// the numbers stated in docs/gbuffer.md.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/packing.hpp>

namespace td {
namespace {

glm::vec2 octEncode(glm::vec3 n) {
  n /= (std::abs(n.x) + std::abs(n.y) + std::abs(n.z));
  glm::vec2 e(n.x, n.y);
  if (n.z < 0.0f)
    e = (1.0f - glm::abs(glm::vec2(n.y, n.x))) * glm::vec2(e.x >= 0 ? 1.0f : -1.0f, e.y >= 0 ? 1.0f : -1.0f);
  return e;
}

glm::vec3 octDecode(glm::vec2 e) {
  glm::vec3 n(e.x, e.y, 1.0f - std::abs(e.x) - std::abs(e.y));
  const float t = std::max(-n.z, 0.0f);
  n.x += n.x >= 0 ? -t : t;
  n.y += n.y >= 0 ? -t : t;
  return glm::normalize(n);
}

float angleDegrees(glm::vec3 a, glm::vec3 b) {
  return glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f)));
}

// Deterministic directions covering the sphere (a Fibonacci lattice).
std::vector<glm::vec3> directions(int n) {
  std::vector<glm::vec3> out;
  for (int i = 0; i < n; ++i) {
    const float z = 1.0f - 2.0f * (float(i) + 0.5f) / float(n);
    const float r = std::sqrt(1.0f - z * z), phi = 2.39996323f * float(i);
    out.push_back({r * std::cos(phi), r * std::sin(phi), z});
  }
  return out;
}

TEST(GBufferEncoding, WideHalfNormalsStayWithinAFewHundredthsOfADegree) {
  float worst = 0;
  for (const glm::vec3& n : directions(200000)) {
    const glm::vec2 xy = glm::unpackHalf2x16(glm::packHalf2x16({n.x, n.y}));
    const glm::vec2 yz = glm::unpackHalf2x16(glm::packHalf2x16({n.z, 0.0f}));
    worst = std::max(worst, angleDegrees(n, {xy.x, xy.y, yz.x}));
  }
  std::printf("wide (3 x half) normal: max %.4f degrees\n", worst);
  EXPECT_LT(worst, 0.05f);
}

TEST(GBufferEncoding, CompactOctahedralNormalsAreAtLeastAsGoodInTwoThirdsTheBits) {
  float worst = 0;
  for (const glm::vec3& n : directions(200000)) {
    const glm::vec2 e = glm::unpackSnorm2x16(glm::packSnorm2x16(octEncode(n)));
    worst = std::max(worst, angleDegrees(n, octDecode(e)));
  }
  std::printf("compact (octahedral 2 x snorm16) normal: max %.4f degrees\n", worst);
  EXPECT_LT(worst, 0.035f);  // measured 0.028: the worst texels sit on the octahedron's folds
}

TEST(GBufferEncoding, PositionTargetsErrors) {
  // RGBA32F is float32 itself: exact. RGBA16F keeps 11 significant bits.
  float worstHalf = 0;
  for (float d : {0.5f, 2.0f, 10.0f, 50.0f}) {
    for (const glm::vec3& dir : directions(2000)) {
      const glm::vec3 p = dir * d;
      const glm::vec2 a = glm::unpackHalf2x16(glm::packHalf2x16({p.x, p.y}));
      const glm::vec2 b = glm::unpackHalf2x16(glm::packHalf2x16({p.z, 0.0f}));
      worstHalf = std::max(worstHalf, glm::length(glm::vec3(a.x, a.y, b.x) - p) / d);
    }
  }
  std::printf("RGBA16F position: max relative error %.6f (of the distance from the origin)\n", worstHalf);
  EXPECT_LT(worstHalf, 1.0f / 1024.0f);
}

// Compact: the position comes back from a 24-bit depth value through the inverse projection.
// The error grows with the square of the distance (perspective depth is ~1/z).
TEST(GBufferEncoding, CompactPositionsFromDepth24) {
  const glm::mat4 proj = glm::perspective(glm::radians(45.0f), 16.0f / 9.0f, 0.1f, 1000.0f);
  const glm::mat4 inv = glm::inverse(proj);
  const float distances[] = {1.0f, 10.0f, 100.0f};
  const float bounds[] = {1e-5f, 1e-4f, 0.005f};  // world units (measured 0, 1.2e-5, 0.0027)
  for (int k = 0; k < 3; ++k) {
    float worst = 0;
    for (float x : {-0.6f, 0.0f, 0.4f}) {
      const glm::vec4 view(x * distances[k], 0.2f * distances[k], -distances[k], 1.0f);
      const glm::vec4 clip = proj * view;
      const double ndcZ = double(clip.z) / double(clip.w);
      // A DEPTH_COMPONENT24 buffer stores window depth (ndc * 0.5 + 0.5) in 24 bits.
      const double stored = std::round((ndcZ * 0.5 + 0.5) * 16777215.0) / 16777215.0;
      const glm::vec4 back = inv * glm::vec4(clip.x / clip.w, clip.y / clip.w, float(stored * 2.0 - 1.0), 1.0f);
      worst = std::max(worst, glm::length(glm::vec3(back) / back.w - glm::vec3(view)));
    }
    std::printf("compact position at %.0f units (near 0.1, far 1000): max error %.6f\n", distances[k], worst);
    EXPECT_LT(worst, bounds[k]) << distances[k];
  }
}

}  // namespace
}  // namespace td
