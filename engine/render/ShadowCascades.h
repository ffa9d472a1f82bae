#pragma once
#include <cstdint>
#include <cmath>
#include <string>

#include <glm/glm.hpp>

#include "EffectMode.h"
#include "assets/MeshData.h"

namespace td {

// Sun shadows (--shadows auto|on|off, docs/shadows.md). Auto: a directional light that asks
// for shadows (Light::castShadows) casts them when it gives at least half of the frame's
// direct light (the scene's one strong light); on: the brightest directional light casts,
// asked or not; off: none.
using ShadowMode = EffectMode;
inline const char* shadowModeName(ShadowMode m) { return effectModeName(m); }
inline bool parseShadowMode(const std::string& name, ShadowMode& out) { return parseEffectMode(name, out); }

inline constexpr int kMaxShadowCascades = 4;
inline constexpr int kMaxShadowFilter = 7;       // PCF taps per side
inline constexpr int kMaxShadowResolution = 4096;
inline constexpr int64_t kDefaultShadowCasterBudget = 8'000'000;
inline constexpr int64_t kMaxShadowCasterBudget = 1'000'000'000;

// The defaults are the knee of the report's shadows section (docs/report/index.html#shadows):
// the cheapest setting within 10% of the best mean error against ray-traced sun visibility.
// There, texels matter most and a wide filter only blurs edges the sun draws sharp.
struct ShadowSettings {
  ShadowMode mode = ShadowMode::Auto;
  int cascades = 3;        // 1..kMaxShadowCascades, each a square of `resolution` texels
  int resolution = 2048;   // texels per cascade side (clamped to the context's texture size)
  // Percentage-closer filtering: taps per side of a square around the pixel's shadow-map
  // texel, each a hardware 2x2 comparison (1 = one bilinear tap: the narrowest edge).
  int filter = 1;
  float distance = 0.0f;   // shadows end this far from the eye (0: the camera's far plane)
  // Auto's cost budget: the most triangles the caster pass may draw in one frame (summed over
  // the cascades; 0: no budget). Over it, auto draws no shadow and says so; `on` ignores it.
  // A triangle budget rather than a time one: a depth-only triangle costs two orders of
  // magnitude more on llvmpipe than on a GPU, so a time measured here would bind nowhere else.
  // docs/shadows.md has the city's counts.
  int64_t casterBudget = kDefaultShadowCasterBudget;
  // Split placement: 0 = uniform in distance, 1 = logarithmic (equal texel density ratio).
  float splitLambda = 0.75f;
  // Receivers look up the map from a point moved along their normal by this many of the
  // cascade's texels (the texel's depth slope is what causes acne on lit, tilted surfaces).
  float normalOffsetTexels = 1.5f;
  // Casters are drawn with glPolygonOffset(slopeBias, constantBias): the remaining acne on
  // surfaces almost parallel to the light, without moving shadows off their casters.
  float slopeBias = 1.5f;
  float constantBias = 2.0f;
};

// One cascade: world to the light's clip volume ([-1, 1] in x, y and z; z = -1 nearest the
// light), the view distance it ends at, and the world size of one of its texels.
struct ShadowCascade {
  glm::mat4 viewProjection{1.0f};
  float splitFar = 0.0f;
  float texelWorld = 0.0f;
};

// What the camera sees, for fitting cascades to it.
struct ShadowView {
  glm::mat4 cameraWorld{1.0f};  // the camera's world matrix (no scale): eye and axes
  // Where (0, 0, 0) of the space the view, casters and cascades are given in lies in the world
  // (camera-relative rendering: the eye): texel snapping happens in world space, so the grid
  // stays put while the space moves with the camera.
  glm::dvec3 spaceOrigin{0.0};
  float fovYRadians = 0.785398f;
  float aspect = 1.0f;
  float nearPlane = 0.1f, farPlane = 1000.0f;
};

// The smallest 2^(k/8) at or above `distance`: where the cascades end when the last receiver
// decides it (fitShadowCascades), so their sizes change in 9% steps, not with every move.
float quantizedShadowEnd(float distance);
// The largest 2^(k/8) at or below `distance` (where they begin).
float quantizedShadowStart(float distance);

// Split distances along the view (practical scheme: `lambda` between uniform and
// logarithmic), the last one at `end`. Writes `count` values, increasing.
void shadowSplits(float nearPlane, float end, int count, float lambda, float out[]);

// Fits `count` cascades to the view, each around the bounding sphere of its slice of the
// view frustum (a size that does not change as the camera turns) and snapped to whole texels
// in the light's plane (so shadow edges do not shimmer while the camera moves). Their depth
// range reaches from the slice's far side to the nearest caster towards the light, so
// casters outside the view still shadow what is in it. `towardsLight` is a unit vector.
// False when nothing can be fitted (no finite view or light direction).
// How far from the eye the receivers in view lie: the nearest point and the farthest corner of
// their boxes (empty: nothing known, the near and far planes stand).
struct ReceiverDepths {
  float nearest = INFINITY, farthest = -INFINITY;
  bool empty() const { return !(nearest <= farthest); }
  // Adds a box (world space) seen from `view`.
  void add(const ShadowView& view, const Bounds& box);
};

// The cascades cover the receivers' depths only: they begin at the nearest receiver (rounded
// down by quantizedShadowStart) when that lies past the near plane, and end at the farthest
// (rounded up by quantizedShadowEnd) when that comes before the far plane or
// settings.distance, so a town seen from above, or a small scene under a far plane of 1000,
// spends its texels on itself.
bool fitShadowCascades(const ShadowView& view, const glm::vec3& towardsLight, const Bounds& casters,
                       const ReceiverDepths& receivers, const ShadowSettings& settings, int count,
                       ShadowCascade out[]);

}  // namespace td
