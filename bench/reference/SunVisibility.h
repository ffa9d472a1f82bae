#pragma once
// Ray-traced sun visibility (Embree), the reference sun shadows are judged against: for each
// pixel centre the primary ray finds the surface the rasteriser would show, and rays from it
// towards points spread over the sun's disc say how much of the sun nothing blocks (1 lit, 0
// blocked, between in the penumbra; a surface facing away from the sun is 0). Pixels without
// a surface have `hit` 0.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace td {

class EmbreeScene;

struct SunVisibilityOptions {
  int width = 0, height = 0;
  glm::mat4 viewProjection{1.0f};
  glm::vec3 towardsSun{0, 1, 0};  // unit
  float offset = 1e-3f;  // ray origins leave the surface by this much (world units)
  // The sun's disc: its angular radius (the real sun's, 0.265 degrees) and rays over it, in
  // a stratified spiral (1 ray: a point light, hard shadows).
  float angularRadius = 0.004625f;
  int rays = 16;
  int threads = 0;       // 0: hardware concurrency
};
struct SunVisibilityImage {
  int width = 0, height = 0;
  std::vector<float> visible;  // row 0 = top
  std::vector<uint8_t> hit;
  double milliseconds = 0;
};
bool traceSunVisibility(const EmbreeScene& scene, const SunVisibilityOptions& options,
                        SunVisibilityImage& out, std::string& error);

}  // namespace td
