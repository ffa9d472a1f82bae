#include "SunVisibility.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "EmbreeScene.h"

namespace td {

bool traceSunVisibility(const EmbreeScene& scene, const SunVisibilityOptions& o, SunVisibilityImage& out,
                        std::string& error) {
  const auto start = std::chrono::steady_clock::now();
  if (o.width <= 0 || o.height <= 0) return error = "sun visibility: empty image", false;
  const float length = glm::length(o.towardsSun);
  if (!(length > 0.0f)) return error = "sun visibility: no sun direction", false;
  const glm::vec3 sun = o.towardsSun / length;
  out.width = o.width;
  out.height = o.height;
  out.visible.assign(size_t(o.width) * o.height, 0.0f);
  out.hit.assign(size_t(o.width) * o.height, 0);
  const glm::mat4 inverse = glm::inverse(o.viewProjection);
  const int rays = std::max(1, o.rays);
  const float tanRadius = std::tan(std::max(o.angularRadius, 0.0f));
  const glm::vec3 helper = std::abs(sun.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  const glm::vec3 tx = glm::normalize(glm::cross(helper, sun)), ty = glm::cross(sun, tx);
  forEachRow(o.height, o.threads, [&](int y) {
    for (int x = 0; x < o.width; ++x) {
      glm::vec3 p, n;
      if (!scene.primaryHit(inverse, x, y, o.width, o.height, p, n)) continue;
      const size_t k = size_t(y) * o.width + x;
      out.hit[k] = 1;
      if (glm::dot(n, sun) <= 0.0f) continue;  // turned away: the surface shadows itself
      int open = 0;
      for (int i = 0; i < rays; ++i) {
        // Vogel's spiral over the disc: even coverage for any count, the same on every run.
        const float r = rays > 1 ? std::sqrt((float(i) + 0.5f) / float(rays)) * tanRadius : 0.0f;
        const float phi = 2.39996323f * float(i);
        const glm::vec3 d = glm::normalize(sun + (tx * std::cos(phi) + ty * std::sin(phi)) * r);
        open += !scene.occluded(p + n * o.offset, d, 1e30f);
      }
      out.visible[k] = float(open) / float(rays);
    }
  });
  out.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return true;
}

}  // namespace td
