#include "RenderOptionTable.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "Engine.h"

namespace td {

namespace {

bool toInt(const std::string& s, int least, int most, int& out) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end || v < least || v > most) return false;
  out = int(v);
  return true;
}

bool toInt64(const std::string& s, int64_t least, int64_t most, int64_t& out) {
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || *end || v < least || v > most) return false;
  out = int64_t(v);
  return true;
}

bool toFloat(const std::string& s, float least, float most, float& out) {
  char* end = nullptr;
  const float v = std::strtof(s.c_str(), &end);
  if (s.empty() || *end || !std::isfinite(v) || !(v >= least) || !(v <= most)) return false;
  out = v;
  return true;
}

std::string range(int least, int most) { return std::to_string(least) + " to " + std::to_string(most); }

bool toBool(const std::string& s, bool& out) {
  if (s == "1" || s == "true" || s == "on") return out = true, true;
  if (s == "0" || s == "false" || s == "off") return out = false, true;
  return false;
}

const std::vector<RenderOption> kTable = {
    {"path", "forward, deferred or ssao", "the render path (also --renderer, its older name)",
     [](const std::string& v, EngineOptions& o) { return parseRenderPath(v, o.renderPath); }, "renderer"},
    {"vis", "lit, normals, positions, albedo, material or ao", "what a deferred path shows",
     [](const std::string& v, EngineOptions& o) { return parseVisMode(v, o.visMode); }},
    {"gbuffer", "wide or compact", "the G-buffer layout (docs/gbuffer.md)",
     [](const std::string& v, EngineOptions& o) { return parseGBufferLayout(v, o.gbufferLayout); }},
    {"depth", "auto, reversed or standard", "the scene's depth: reversed-Z float depth where clip control exists (docs/depth.md)",
     [](const std::string& v, EngineOptions& o) { return parseDepthMode(v, o.depth); }},
    {"far-plane", "finite or infinite", "infinite: nothing is clipped for distance (docs/depth.md)",
     [](const std::string& v, EngineOptions& o) {
       if (v != "finite" && v != "infinite") return false;
       o.infiniteFar = v == "infinite";
       return true;
     }},
    {"offset", "X,Y,Z: three numbers", "test and debug: place the whole scene this far from the world's origin",
     [](const std::string& v, EngineOptions& o) {
       double x = 0, y = 0, z = 0;
       char tail = 0;
       if (std::sscanf(v.c_str(), "%lf,%lf,%lf%c", &x, &y, &z, &tail) != 3) return false;
       if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return false;
       o.worldOffset = glm::dvec3(x, y, z);
       return true;
     }},
    {"srgb", "fast or exact", "the 8-bit output's sRGB encode (docs/srgb.md)",
     [](const std::string& v, EngineOptions& o) {
       if (v != "fast" && v != "exact") return false;
       o.exactSrgb = v == "exact";
       return true;
     }},
    {"exposure", "a number from 0 to 65504", "linear light's scale before the tone map (1: as lit)",
     [](const std::string& v, EngineOptions& o) { return toFloat(v, 0.0f, kMaxExposure, o.output.exposure); }},
    {"tone-map", "none, neutral or aces", "highlights: clipped (none), Khronos PBR Neutral, or ACES filmic",
     [](const std::string& v, EngineOptions& o) { return parseToneMap(v, o.output.toneMap); }},
    {"hdr", "auto, on or off", "keep the scene colour linear (RGBA16F) for the output pass",
     [](const std::string& v, EngineOptions& o) { return parseEffectMode(v, o.output.hdr); }},
    {"aa", "auto, on or off", "post anti-aliasing (FXAA; auto: on for a lit picture; default off: its cost)",
     [](const std::string& v, EngineOptions& o) { return parseEffectMode(v, o.output.aa); }},
    {"fxaa-threshold", "a number from 0 to 1", "FXAA's relative luma contrast below which a pixel is kept",
     [](const std::string& v, EngineOptions& o) { return toFloat(v, 0.0f, 1.0f, o.output.fxaaThreshold); }},
    {"fxaa-subpixel", "a number from 0 to 1", "how much FXAA blends small details into their neighbourhood (0: edges only)",
     [](const std::string& v, EngineOptions& o) { return toFloat(v, 0.0f, 1.0f, o.output.fxaaSubpixel); }},
    {"occlusion", "auto, on or off", "occlusion culling of mesh chunks (docs/occlusion.md)",
     [](const std::string& v, EngineOptions& o) { return parseOcclusionMode(v, o.occlusion); }},
    {"occlusion-auto-chunks", range(1, kMaxAutoOcclusionChunks), "auto occlusion culling: on from this many chunks in view",
     [](const std::string& v, EngineOptions& o) { return toInt(v, 1, kMaxAutoOcclusionChunks, o.occlusionAutoChunks); }},
    {"shadows", "auto, on or off", "sun shadows (docs/shadows.md)",
     [](const std::string& v, EngineOptions& o) { return parseShadowMode(v, o.shadows.mode); }},
    {"shadow-cascades", range(1, kMaxShadowCascades), "shadow cascades",
     [](const std::string& v, EngineOptions& o) { return toInt(v, 1, kMaxShadowCascades, o.shadows.cascades); }},
    {"shadow-resolution", range(16, kMaxShadowResolution), "texels per cascade side",
     [](const std::string& v, EngineOptions& o) { return toInt(v, 16, kMaxShadowResolution, o.shadows.resolution); }},
    {"shadow-filter", range(1, kMaxShadowFilter), "PCF taps per side",
     [](const std::string& v, EngineOptions& o) { return toInt(v, 1, kMaxShadowFilter, o.shadows.filter); }},
    {"shadow-distance", "a distance in world units, 0 or more", "where shadows end (0: the last receiver or the far plane)",
     [](const std::string& v, EngineOptions& o) { return toFloat(v, 0.0f, 3.0e38f, o.shadows.distance); }},
    {"shadow-budget", "a triangle count from 0 to 1000000000 (0: no budget)",
     "auto shadows: the most triangles the caster pass may draw in a frame",
     [](const std::string& v, EngineOptions& o) {
       int64_t n = 0;
       if (!toInt64(v, 0, kMaxShadowCasterBudget, n)) return false;
       o.shadows.casterBudget = n;
       return true;
     }},
    {"ao", "auto, on or off", "ambient occlusion on the ssao path (auto: where it changes the picture)",
     [](const std::string& v, EngineOptions& o) { return parseEffectMode(v, o.ssao.mode); }},
    {"ao-skip-steps", "8-bit steps, 0 to 255", "auto AO: skipped when it can change an output by at most this",
     [](const std::string& v, EngineOptions& o) { return toFloat(v, 0.0f, 255.0f, o.ssao.skipSteps); }},
    {"ao-estimator", "hemisphere or horizon", "the AO estimator (docs/ao-reference.md)",
     [](const std::string& v, EngineOptions& o) { return parseAoEstimator(v, o.ssao.estimator); }},
    {"ao-samples", range(1, kMaxSsaoSamples), "hemisphere AO samples",
     [](const std::string& v, EngineOptions& o) { return toInt(v, 1, kMaxSsaoSamples, o.ssao.samples); }},
    {"ao-slices", range(1, kMaxAoSlices), "horizon AO slices",
     [](const std::string& v, EngineOptions& o) { return toInt(v, 1, kMaxAoSlices, o.ssao.slices); }},
    {"ao-steps", range(1, kMaxAoSteps), "horizon AO steps per side of a slice",
     [](const std::string& v, EngineOptions& o) { return toInt(v, 1, kMaxAoSteps, o.ssao.steps); }},
    {"ao-radius", "a positive distance in world units", "the AO radius",
     [](const std::string& v, EngineOptions& o) { return toFloat(v, 1e-3f, 3.0e38f, o.ssao.radius); }},
    {"ao-bias", "a fraction of the radius, from 0 to below 1", "depth differences AO ignores (acne on flat surfaces)",
     [](const std::string& v, EngineOptions& o) { return toFloat(v, 0.0f, 0.99999f, o.ssao.bias); }},
    {"ao-intensity", "a number, 0 or more (0: no darkening)", "how strongly AO darkens",
     [](const std::string& v, EngineOptions& o) { return toFloat(v, 0.0f, 3.0e38f, o.ssao.intensity); }},
    {"ao-resolution", "full or half", "AO computed at full or half width and height",
     [](const std::string& v, EngineOptions& o) {
       if (v != "full" && v != "half") return false;
       o.ssao.halfResolution = v == "half";
       return true;
     }},
    {"ao-blur", "1 or 0", "the depth-aware AO blur",
     [](const std::string& v, EngineOptions& o) { return toBool(v, o.ssao.blur); }},
    {"ao-target", "r8 or r16f", "the AO targets' format (r16f: below an 8-bit step, where half floats render)",
     [](const std::string& v, EngineOptions& o) {
       if (v != "r8" && v != "r16f") return false;
       o.ssao.halfFloatTarget = v == "r16f";
       return true;
     }},
};

}  // namespace

const std::vector<RenderOption>& renderOptionTable() { return kTable; }

const RenderOption* findRenderOption(const std::string& name) {
  for (const RenderOption& r : kTable)
    if (name == r.name || (r.alias && name == r.alias)) return &r;
  return nullptr;
}

bool applyRenderOption(const std::string& name, const std::string& value, EngineOptions& o, std::string& error) {
  error.clear();
  const RenderOption* r = findRenderOption(name);
  if (!r) return false;
  if (r->apply(value, o)) return true;
  error = "--" + name + " " + value + ": expected " + r->expected;
  return false;
}

const std::string* RenderOverlay::value(const std::string& option) const {
  for (auto it = entries.rbegin(); it != entries.rend(); ++it)
    if (it->option == option) return &it->value;
  return nullptr;
}

void RenderOverlay::set(const std::string& option, const std::string& value, const std::string& where) {
  entries.push_back({option, value, where});
}

bool applyRenderOverlay(const RenderOverlay& overlay, EngineOptions& o, std::string& error) {
  // Into a copy first: a refused value leaves every setting as it was, not half applied.
  EngineOptions merged = o;
  for (const RenderOverlay::Entry& e : overlay.entries) {
    if (applyRenderOption(e.option, e.value, merged, error)) continue;
    if (error.empty()) error = "'" + e.option + "' is not a render setting";
    error = (e.where.empty() ? e.option : e.where) + ": " + error;
    return false;
  }
  o = std::move(merged);
  return true;
}

}  // namespace td
