#include "ShadowCascades.h"

#include <algorithm>
#include <cmath>

namespace td {

float quantizedShadowEnd(float distance) {
  if (!(distance > 0.0f) || !std::isfinite(distance)) return distance;
  return std::exp2(std::ceil(std::log2(distance) * 8.0f) / 8.0f);
}

float quantizedShadowStart(float distance) {
  if (!(distance > 0.0f) || !std::isfinite(distance)) return distance;
  return std::exp2(std::floor(std::log2(distance) * 8.0f) / 8.0f);
}

void ReceiverDepths::add(const ShadowView& view, const Bounds& box) {
  if (box.empty()) return;
  // Distances from the eye, not depths along the view: they do not change as the camera
  // turns, so neither do the cascades' sizes (only the set of receivers in view does).
  const glm::vec3 eye(view.cameraWorld[3]);
  const float closest = glm::length(glm::clamp(eye, box.min, box.max) - eye);
  float far = 0.0f;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 c{i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z};
    far = std::max(far, glm::length(c - eye));
  }
  if (!std::isfinite(closest) || !std::isfinite(far)) return;
  nearest = std::min(nearest, closest);
  farthest = std::max(farthest, far);
}

void shadowSplits(float nearPlane, float end, int count, float lambda, float out[]) {
  const float n = std::max(nearPlane, 1e-3f);
  const float f = std::max(end, n * 1.001f);
  const float l = std::clamp(lambda, 0.0f, 1.0f);
  for (int i = 1; i <= count; ++i) {
    const float t = float(i) / float(count);
    const float logarithmic = n * std::pow(f / n, t);
    const float uniform = n + (f - n) * t;
    out[i - 1] = l * logarithmic + (1.0f - l) * uniform;
  }
  out[count - 1] = f;  // exactly the end, whatever pow() rounded to
}

namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The light's axes: z towards the light, x and y across it. They depend on the light alone,
// never on the camera, so a texel grid snapped in them stays put while the camera moves.
void lightAxes(const glm::vec3& towardsLight, glm::vec3& x, glm::vec3& y) {
  const glm::vec3 reference = std::abs(towardsLight.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
  x = glm::normalize(glm::cross(reference, towardsLight));
  y = glm::cross(towardsLight, x);
}

}  // namespace

bool fitShadowCascades(const ShadowView& view, const glm::vec3& towardsLight, const Bounds& casters,
                       const ReceiverDepths& receivers, const ShadowSettings& settings, int count,
                       ShadowCascade out[]) {
  count = std::clamp(count, 1, kMaxShadowCascades);
  const glm::vec3 eye(view.cameraWorld[3]);
  const glm::vec3 forward = -glm::vec3(view.cameraWorld[2]);
  const float forwardLength = glm::length(forward);
  const float lightLength = glm::length(towardsLight);
  if (!finite(eye) || !finite(forward) || !(forwardLength > 0.0f) || !finite(towardsLight) ||
      !(lightLength > 0.0f) || !std::isfinite(view.fovYRadians) || !std::isfinite(view.aspect) ||
      !(view.farPlane > view.nearPlane))
    return false;
  const glm::vec3 dir = forward / forwardLength;
  const glm::vec3 L = towardsLight / lightLength;
  glm::vec3 ax, ay;
  lightAxes(L, ax, ay);

  float end = settings.distance > 0.0f ? std::min(settings.distance, view.farPlane) : view.farPlane;
  // In steps of an eighth of an octave: the cascades' sizes follow where they begin and end,
  // and a size that changed with every step of the camera would make the shadows' edges crawl.
  // A receiver at distance d lies at least d cos(a) along the view, a the angle from the view
  // axis to the frustum's corner: the first cascade begins there (depth and distance agree at
  // the far end, where the distance is the larger, so ending at it leaves nothing out).
  const float tanHalf = std::tan(std::clamp(view.fovYRadians, 1e-4f, 3.1f) * 0.5f);
  const float k2 = tanHalf * tanHalf * (1.0f + view.aspect * view.aspect);
  float begin = std::max(view.nearPlane, 0.0f);
  if (!receivers.empty()) {
    if (receivers.farthest > 0.0f) end = std::min(end, quantizedShadowEnd(receivers.farthest));
    const float nearestDepth = receivers.nearest / std::sqrt(1.0f + k2);
    if (nearestDepth > begin) begin = std::max(begin, quantizedShadowStart(nearestDepth));
  }
  end = std::max(end, std::max(begin, view.nearPlane) * 1.01f + 1e-6f);
  float splits[kMaxShadowCascades];
  shadowSplits(std::max(begin, 1e-3f), end, count, settings.splitLambda, splits);
  // k2: the square of half the diagonal of the view's cross-section per unit along the view.

  // The casters' extent towards the light: its nearest point bounds every cascade's depth.
  float castersTop = -INFINITY;
  if (!casters.empty())
    for (int i = 0; i < 8; ++i) {
      const glm::vec3 c{i & 1 ? casters.max.x : casters.min.x, i & 2 ? casters.max.y : casters.min.y,
                        i & 4 ? casters.max.z : casters.min.z};
      castersTop = std::max(castersTop, glm::dot(c, L));
    }

  const int resolution = std::clamp(settings.resolution, 16, kMaxShadowResolution);
  for (int i = 0; i < count; ++i) {
    const float n = i == 0 ? begin : splits[i - 1];
    const float f = splits[i];
    // The slice's bounding sphere: its centre on the view axis, equally far from the near and
    // far corners (or at the far face when the slice is wider than it is deep).
    const float zc = std::min(f, (1.0f + k2) * (f + n) * 0.5f);
    const float sphere = std::sqrt(std::max((f - zc) * (f - zc) + f * f * k2,
                                            (zc - n) * (zc - n) + n * n * k2));
    const glm::vec3 centre = eye + dir * zc;
    // Grown by what snapping can shift (a texel) and the filter's reach, so every tap of a
    // point in the slice lands inside the cascade's tile.
    const int margin = 1 + std::clamp(settings.filter, 1, kMaxShadowFilter) / 2;
    const float radius = sphere * float(resolution) / float(std::max(resolution - 2 * margin, 1));
    const float texel = 2.0f * radius / float(resolution);
    // Snapped to whole texels in the light's plane: the map moves in texel steps only.
    // In double, in world space: the space's own origin moves with the camera.
    const double ox = glm::dot(view.spaceOrigin, glm::dvec3(ax)), oy = glm::dot(view.spaceOrigin, glm::dvec3(ay));
    const double t = double(texel);
    const float cx = float(std::floor((double(glm::dot(centre, ax)) + ox) / t) * t - ox);
    const float cy = float(std::floor((double(glm::dot(centre, ay)) + oy) / t) * t - oy);
    const float cz = glm::dot(centre, L);
    const float zmin = cz - radius;
    const float zmax = std::max(cz + radius, castersTop) + texel;
    const float a = -2.0f / (zmax - zmin);
    glm::mat4 m(0.0f);
    m[0][0] = ax.x / radius, m[1][0] = ax.y / radius, m[2][0] = ax.z / radius, m[3][0] = -cx / radius;
    m[0][1] = ay.x / radius, m[1][1] = ay.y / radius, m[2][1] = ay.z / radius, m[3][1] = -cy / radius;
    m[0][2] = a * L.x, m[1][2] = a * L.y, m[2][2] = a * L.z, m[3][2] = 1.0f - a * zmin;
    m[3][3] = 1.0f;
    out[i].viewProjection = m;
    out[i].splitFar = f;
    out[i].texelWorld = texel;
  }
  return true;
}

}  // namespace td
