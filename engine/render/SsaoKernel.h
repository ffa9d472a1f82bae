#pragma once
#include <cstdint>
#include <string>

#include <glm/glm.hpp>

#include "EffectMode.h"
#include "GpuMemory.h"

namespace td {

constexpr int kMaxSsaoSamples = 256;  // the kernel buffer's size (TdSsao)

// How AO is estimated from the G-buffer. Hemisphere: kernel points in the normal's hemisphere
// tested against the depth buffer (shaders_es/ssao.frag). Horizon: per-pixel
// slices whose horizons are found by marching the depth and whose visible arc is integrated,
// cosine-weighted (GTAO, shaders_es/gtao.frag). Their errors against ray-traced AO and their
// costs are in the report's ao section.
enum class AoEstimator { Hemisphere, Horizon };
const char* aoEstimatorName(AoEstimator e);  // "hemisphere", "horizon"
bool parseAoEstimator(const std::string& name, AoEstimator& out);
inline constexpr int kMaxAoSlices = 8, kMaxAoSteps = 16;

// The AO radius a frame uses: NaN (no distance at all) gives the default 0.5; anything else is
// clamped to [kMinAoRadius, kMaxAoRadius] (0 or less the smallest, infinity the largest), so
// neither the kernel's scale nor the horizon march's step count becomes NaN or infinite.
inline constexpr float kMinAoRadius = 1e-3f, kMaxAoRadius = 1e6f;
inline float safeAoRadius(float r) { return r != r ? 0.5f : r < kMinAoRadius ? kMinAoRadius : r > kMaxAoRadius ? kMaxAoRadius : r; }

// The knobs of screen-space ambient occlusion: more samples cost time linearly and lower the
// noise; the radius is in world units (how far occluders count).
struct SsaoSettings {
  // Whether the ssao path's lit view computes AO (--ao auto|on|off). AO darkens only the
  // ambient term (deferred.frag: ambient * ao + direct), and in the G-buffer a surface reflects
  // at most all of the ambient light (albedo <= 1, ambient factor 1), so AO can change an
  // output channel by at most encode(A) - encode(0), A the frame's ambient light (the kept
  // lights' ambient colours summed, largest channel; the sRGB encode is concave). Auto skips
  // the AO passes when that bound is at most skipSteps 8-bit steps: at the default 1,
  // skipping changes no output value by more than the one step where rounding falls. The
  // report's aoskip section measures what skipping changes against the bound, and the time.
  EffectMode mode = EffectMode::Auto;
  float skipSteps = 1.0f;
  AoEstimator estimator = AoEstimator::Hemisphere;
  // Hemisphere: kernel points. 4 is the knee of the report's ao section: within 10% of the
  // best mean error against ray-traced AO among settings that do not flicker more than the
  // reference changes; more points lower the grain but not that error (the estimator's bias).
  int samples = 4;
  int slices = 2;    // horizon: slices a pixel (1..kMaxAoSlices)
  int steps = 4;     // horizon: depth reads per side of a slice (1..kMaxAoSteps)
  float radius = 0.5f;
  float bias = 0.02f;      // fraction of the radius: tolerance for depth precision
  // 0 = no darkening. 2: the kernel's fraction of occluded points is about half the occluded
  // fraction of cosine-weighted rays, so 2 matches ray-traced AO (the report's ao section
  // sweeps it; docs/ao-reference.md).
  float intensity = 2.0f;
  // The depth-aware blur after the raw pass (two separable 5-tap passes). Off, the lighting
  // reads the raw AO with the rotated kernel's per-pixel grain.
  bool blur = true;
  // The AO targets' format: R8 (1/255 steps), or R16F where half floats are colour-renderable
  // (R8 elsewhere). R16F resolves AO below an 8-bit step: what the report measures AO on.
  bool halfFloatTarget = false;
  // AO at half the output's width and height (a quarter of the pixels): each AO texel is
  // computed on the top-left G-buffer pixel of its 2x2 block, blurred at that size, and an
  // `ssao-upsample` pass brings it back to full size, weighting the four nearest texels by
  // distance and by whether they lie on this pixel's surface (so edges stay sharp). On by
  // default: the knee of the report's ao section (about half the AO passes' cost of full
  // resolution, within 10% of the best mean error, and less flicker).
  bool halfResolution = true;
};

// std140 block TdSsao (shaders_es/ssao.frag): kernel then parameters, all vec4.
struct GpuSsaoBlock {
  glm::vec4 samples[kMaxSsaoSamples];
  glm::vec4 params;  // radius, bias, intensity, count
};
static_assert(sizeof(GpuSsaoBlock) == (kMaxSsaoSamples + 1) * 16, "std140 layout");

// Kernel points in the unit hemisphere around +z, deterministic (the same picture on every
// run and machine), at least 0.15 above the tangent plane (no self-occlusion by samples lying
// in it), denser near the centre: length lerp(0.1, 1, (i / n)^2).
void buildSsaoKernel(int samples, glm::vec4* out);

// The TdSsao uniform buffer, rebuilt when the settings change.
class SsaoKernelBuffer {
 public:
  explicit SsaoKernelBuffer(GpuMemory& memory);
  ~SsaoKernelBuffer();
  SsaoKernelBuffer(const SsaoKernelBuffer&) = delete;
  SsaoKernelBuffer& operator=(const SsaoKernelBuffer&) = delete;
  void update(const SsaoSettings& s);  // uploads only on change; binds to its binding point
  uint64_t uploads() const { return uploads_; }

 private:
  unsigned buffer_ = 0;
  GpuMemory& memory_;
  SsaoSettings current_{};
  bool valid_ = false;
  uint64_t uploads_ = 0;
};

}  // namespace td
