#include "FrameLights.h"

#include <cmath>

namespace td {
namespace {

bool black(const glm::vec4& c) { return !(c.r > 0.0f || c.g > 0.0f || c.b > 0.0f); }

}  // namespace

bool sphereOutside(const Frustum& f, const glm::vec3& centre, float radius) {
  if (!std::isfinite(centre.x) || !std::isfinite(centre.y) || !std::isfinite(centre.z) || !std::isfinite(radius))
    return false;
  for (const glm::vec4& p : f.planes) {
    const float length = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    if (!(length > 0.0f)) continue;
    if (p.x * centre.x + p.y * centre.y + p.z * centre.z + p.w < -radius * length) return true;
  }
  return false;
}

void chooseFrameLights(const std::vector<GpuLight>& lights, const Frustum& view, bool rangeCulling,
                       FrameLightChoice& c) {
  c.kept.clear();
  c.dark = c.outOfView = c.overCapacity = 0;
  for (const GpuLight& l : lights) {
    if (black(l.diffuse) && black(l.specular) && black(l.ambient)) {
      ++c.dark;
      continue;
    }
    // Point lights fade to exactly 0 at their range (lighting.glsl); their ambient term does
    // not fade, so only a light without one is certain to add nothing outside its sphere.
    const bool point = l.position.w > 0.5f;
    if (rangeCulling && point && black(l.ambient) && sphereOutside(view, glm::vec3(l.position), l.diffuse.a)) {
      ++c.outOfView;
      continue;
    }
    if (int(c.kept.size()) == kMaxLights) {
      ++c.overCapacity;
      continue;
    }
    c.kept.push_back(l);
  }
}

}  // namespace td
