#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace td {

class Scene;

// Triangles in world space: what the reference ray tracer sees.
struct TriangleSoup {
  std::vector<glm::vec3> positions;
  std::vector<uint32_t> indices;  // three per triangle
};

// Every drawable mesh of the scene (active, with an enabled Mesh and MeshRenderer), through its
// object's world matrix; compact positions decoded.
TriangleSoup soupFromScene(Scene& scene);

// Ray-traced ambient occlusion (Embree), the reference SSAO is judged against. For each pixel
// centre a primary ray finds the surface the rasteriser would show; from there `rays`
// cosine-distributed rays of length `radius` look for occluders:
//   AO = 1 - (occluded rays) / rays        (the cosine-weighted visibility within the radius)
// Pixels with no surface get 1 (what Teardrop's AO view shows for background).
struct AoReferenceOptions {
  int width = 0, height = 0;
  glm::mat4 viewProjection{1.0f};
  float radius = 0.5f;
  int rays = 256;       // per pixel; stratified over the hemisphere
  float offset = 1e-3f;  // ray origins leave the surface by this much (world units)
  int threads = 0;      // 0: hardware concurrency
};
struct AoReferenceImage {
  int width = 0, height = 0;
  std::vector<float> ao;     // row 0 = top
  std::vector<uint8_t> hit;  // 1 where a surface was found
  double milliseconds = 0;
};
bool traceAmbientOcclusion(const TriangleSoup& soup, const AoReferenceOptions& options,
                           AoReferenceImage& out, std::string& error);

// An AO picture (8-bit, row 0 = top, AO in the red channel as value / 255) against the
// reference over the pixels with a surface: the mean and the 95th percentile of |AO - ref|,
// and the same after the best affine fit a + b * AO (least squares; for engines whose AO
// has another strength or bias), with the correlation.
// ssim: the structural similarity of the two AO maps (7x7 windows over the whole picture,
// background included as 1 in both; 1 = the same structure).
struct AoError {
  double meanAbs = 0, p95Abs = 0;
  double fittedMeanAbs = 0, fitA = 0, fitB = 1, correlation = 0;
  double ssim = 0;
  size_t pixels = 0;
};
AoError compareAo(const AoReferenceImage& reference, const std::vector<uint8_t>& rgba, int width,
                  int height);
// The same for AO values as floats, one per pixel (row 0 = top): below an 8-bit step.
AoError compareAoValues(const AoReferenceImage& reference, const std::vector<float>& ao);

}  // namespace td
