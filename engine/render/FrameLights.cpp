#include "FrameLights.h"

#include <cmath>
#include <cstdio>

namespace td {
namespace {

bool black(const glm::vec4& c) { return !(c.r > 0.0f || c.g > 0.0f || c.b > 0.0f); }
float luminance(const glm::vec4& c) {
  const float y = 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
  return std::isfinite(y) && y > 0.0f ? y : 0.0f;
}

}  // namespace

bool lightReaches(const GpuLight& light, const Bounds& box) {
  if (!isPointLight(light)) return true;
  if (box.empty()) return false;
  const glm::vec3 p(light.position);
  const glm::vec3 closest = glm::clamp(p, box.min, box.max);
  const float range = light.diffuse.a;
  return glm::dot(closest - p, closest - p) <= range * range;
}

int chooseShadowLight(const std::vector<GpuLight>& lights, ShadowMode mode, std::string& reason) {
  if (mode == ShadowMode::Off) {
    reason = "off (the setting)";
    return -1;
  }
  int best = -1;
  bool anyAsks = false;
  float total = 0.0f;
  for (size_t i = 0; i < lights.size(); ++i) {
    const GpuLight& l = lights[i];
    total += luminance(l.diffuse);
    if (l.position.w > 0.5f) continue;  // point lights cast no shadows (yet)
    const bool asks = l.specular.a > 0.5f;
    anyAsks = anyAsks || asks;
    if (mode == ShadowMode::Auto && !asks) continue;
    if (best < 0 || luminance(l.diffuse) > luminance(lights[size_t(best)].diffuse)) best = int(i);
  }
  if (best < 0) {
    reason = mode == ShadowMode::On ? "on, but the frame has no directional light"
             : anyAsks ? "no directional light that asks for shadows reaches the view"
                       : "no light casts shadows";
    return -1;
  }
  const float share = total > 0.0f ? luminance(lights[size_t(best)].diffuse) / total : 0.0f;
  char why[160];
  if (mode == ShadowMode::On) {
    std::snprintf(why, sizeof why, "on (the setting): the brightest directional light casts (%.2f of the direct light)",
                  double(share));
  } else if (share < kSunShareForShadows) {
    std::snprintf(why, sizeof why, "auto: the sun asks for shadows but gives %.2f of the direct light < %.2f",
                  double(share), double(kSunShareForShadows));
    reason = why;
    return -1;
  } else {
    std::snprintf(why, sizeof why, "auto: the sun asks for shadows and gives %.2f of the direct light >= %.2f",
                  double(share), double(kSunShareForShadows));
  }
  reason = why;
  return best;
}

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

namespace td {

namespace {
std::string millions(int64_t n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, n >= 100000 ? "%.3g M" : "%.0f", n >= 100000 ? double(n) * 1e-6 : double(n));
  return buf;
}
}  // namespace

bool shadowBudgetFits(int64_t triangles, int64_t budget, std::string& reason) {
  const bool fits = triangles <= budget;
  reason += (fits ? "; its caster pass draws " : "; but its caster pass would draw ") + millions(triangles) +
            " triangles, " + (fits ? "within" : "over") + " the budget of " + millions(budget) + " (shadow-budget)";
  return fits;
}

}  // namespace td
