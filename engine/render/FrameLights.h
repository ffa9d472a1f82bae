#pragma once
// Which of the scene's lights a frame uploads and shades, decided on the CPU before any
// shader variant is chosen: a light that cannot change a visible pixel is left out, so it
// neither costs a loop iteration nor pushes the frame into a larger (or the general) light
// variant. GL-free, unit-tested.
#include <cstdint>
#include <string>
#include <vector>

#include "FrameUniforms.h"
#include "Frustum.h"

namespace td {

struct FrameLightChoice {
  std::vector<GpuLight> kept;  // in scene order, at most the block's capacity
  int dark = 0;       // no colour left after intensity (0, negative or NaN): adds exactly nothing
  int outOfView = 0;  // point lights whose range sphere misses the view and that have no
                      // ambient term: exactly 0 on every visible pixel (range culling only)
  int overCapacity = 0;  // beyond kMaxLights, after the others were left out
};

// `lights` as the renderer converts them (colours already times intensity). Out-of-view point
// lights are left out only with `rangeCulling`: without it every light reaches every pixel
// (EngineOptions::lightRangeCulling), and its ambient term with it.
// `out` is cleared and refilled, so a renderer can keep one across frames (no allocation per
// frame once it has grown).
void chooseFrameLights(const std::vector<GpuLight>& lights, const Frustum& view, bool rangeCulling,
                       FrameLightChoice& out);

// The frame's sun: the index in `lights` (the kept ones) of the directional light whose
// shadow is drawn, or -1, and why either way (stats.effects "shadows"). Auto: the brightest
// directional light that asks for shadows (GpuLight::specular.a), when it gives at least
// kSunShareForShadows of the lights' diffuse luminance (the scene's one strong light: a fill
// light's shadow would cost a pass for a faint difference); on: the brightest directional
// light, asked or not; off: none.
inline constexpr float kSunShareForShadows = 0.5f;
int chooseShadowLight(const std::vector<GpuLight>& lights, ShadowMode mode, std::string& reason);

// Auto's cost rule, after the casters are collected: whether the caster pass's `triangles` fit
// `budget` (ShadowSettings::casterBudget). Appends the count and the budget to `reason`, the
// light's reason from chooseShadowLight.
bool shadowBudgetFits(int64_t triangles, int64_t budget, std::string& reason);

// Per light, as the shaders' variants and the draw list read it: a point light (else
// directional); a specular colour that is not black (a black one adds exactly nothing, so its
// variants leave the term out); whether a point light's sphere of influence touches a box
// (its closest point; a directional light reaches everything, an empty box nothing).
inline bool isPointLight(const GpuLight& l) { return l.position.w > 0.5f; }
inline bool hasSpecular(const GpuLight& l) { return l.specular.r != 0.0f || l.specular.g != 0.0f || l.specular.b != 0.0f; }
bool lightReaches(const GpuLight& light, const Bounds& box);

// Whether a sphere lies wholly outside one of the frustum's planes (conservative: false when
// unsure, e.g. non-finite input).
bool sphereOutside(const Frustum& f, const glm::vec3& centre, float radius);

}  // namespace td
