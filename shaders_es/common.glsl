// Shared helpers, GLSL ES 3.00 like every body here; the platform adds the prologue.
#include "frame.glsl"

// Normalises, or returns `fallback` for a zero/NaN/huge vector (degenerate normals, a light at
// the surface point): normalize(0) is undefined and would poison the pixel.
// Written as a select (mix with a bvec), not `a && b ? x : y`: the short-circuit and the
// ternary become branches, which SIMD software rasterisers (SwiftShader) run both sides of
// under masks; this costs 16% of a forward city frame there. Same results.
vec3 td_safeNormalize(vec3 v, vec3 fallback) {
  float len2 = dot(v, v);
  bool ok = all(bvec2(len2 > 1e-24, len2 < 1e30));
  return mix(fallback, v * inversesqrt(max(len2, 1e-24)), bvec3(ok));
}

// sRGB encoding of linear values in [0, 1].
vec3 td_encodeSrgb(vec3 c) {
  vec3 lo = c * 12.92;
#ifdef TD_SRGB_EXACT
  vec3 hi = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
#else
  // The default: the sRGB curve from three square roots (Ian Taylor's fit) instead of pow(),
  // which costs exp2 and log2 per channel (a quarter of a forward frame under SwiftShader).
  // At most 0.00097 (0.25/255) from the exact curve: an 8-bit output differs by 1 in 1.6% of
  // values, never by more (docs/srgb.md; Output.FastSrgbIsWithinOneStepOfExact).
  vec3 s1 = sqrt(c), s2 = sqrt(s1), s3 = sqrt(s2);
  vec3 hi = 0.662002687 * s1 + 0.684122060 * s2 - 0.323583601 * s3 - 0.0225411470 * c;
#endif
  return mix(hi, lo, lessThanEqual(c, vec3(0.0031308)));
}

// The tone map (TD_TONE_MAP, OutputSettings::toneMap; engine/render/OutputTransform.cpp is the
// same on the CPU): none clips at 1; 1 is Khronos PBR Neutral, which leaves colours below 0.76
// as they are (but for a small offset near black) and rolls highlights off towards white; 2
// is Narkowicz's fit of the ACES filmic curve.
vec3 td_toneMap(vec3 c) {
#ifndef TD_TONE_MAP
  return c;
#elif TD_TONE_MAP == 1
  float x = min(c.r, min(c.g, c.b));
  float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
  c -= offset;
  float peak = max(c.r, max(c.g, c.b));
  const float start = 0.76, d = 0.24;
  if (peak < start) return c;
  float newPeak = 1.0 - d * d / (peak + d - start);
  c *= newPeak / peak;
  float g = 1.0 - 1.0 / (0.15 * (peak - newPeak) + 1.0);
  return mix(c, vec3(newPeak), g);
#elif TD_TONE_MAP == 2
  return (c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14);
#else
  return c;
#endif
}

// The output transform: lighting happens in linear RGB, and the picture a person sees is
// that light times the exposure (td_output.x, OutputSettings::exposure), tone mapped, clamped
// and sRGB-encoded. A non-finite value becomes black, so NaN/Inf never reach the framebuffer.
// It runs in the output pass when the scene colour is kept linear (RGBA16F), else folded into
// the passes that write the picture (SceneRenderer: the same function either way).
// TD_OUTPUT_DISPLAY_LINEAR stops before the encode (the FXAA pass encodes).
// TD_LINEAR_OUTPUT (the scene colour target, float targets of tests and references) keeps
// linear HDR values, clamped only to the largest half float (65504) so RGBA16F targets never
// overflow to Inf. GLSL does not promise that min() and max() pass NaN on, and the clamp
// hides Inf, so tests that must see what the lighting computed ask for TD_LINEAR_UNCLAMPED
// (EngineOptions::unclampedLinearOutput, into RGBA32F outputs only): the value as it is.
vec3 td_outputColor(vec3 linear) {
#if defined(TD_LINEAR_OUTPUT) && defined(TD_LINEAR_UNCLAMPED)
  return linear;
#elif defined(TD_LINEAR_OUTPUT)
  return min(max(linear, vec3(0.0)), vec3(65504.0));
#else
  bvec3 bad = bvec3(uvec3(isnan(linear)) | uvec3(isinf(linear)));  // no short-circuit
  vec3 c = clamp(td_toneMap(max(mix(linear, vec3(0.0), bad), vec3(0.0)) * td_output.x), 0.0, 1.0);
#ifdef TD_OUTPUT_DISPLAY_LINEAR
  // Into the anti-aliasing pass's RGBA16F input: the picture's light, which FXAA blends where
  // light adds up, and encodes as it writes.
  return c;
#else
  return td_encodeSrgb(c);
#endif
#endif
}
