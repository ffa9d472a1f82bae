// Shared helpers, GLSL ES 3.00 like every body here; the platform adds the prologue.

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

// Lighting happens in linear RGB. The sRGB output (8-bit targets, the screen) is clamped and
// encoded, and a non-finite value becomes black, so NaN/Inf never reach the framebuffer.
// TD_LINEAR_OUTPUT (float targets: tests, references) keeps linear HDR values, clamped only
// to the largest half float (65504) so RGBA16F targets never overflow to Inf; NaN is not
// masked there, so a float readback proves the lighting itself stays finite.
vec3 td_outputColor(vec3 linear) {
#ifdef TD_LINEAR_OUTPUT
  return min(max(linear, vec3(0.0)), vec3(65504.0));
#else
  bvec3 bad = bvec3(uvec3(isnan(linear)) | uvec3(isinf(linear)));  // no short-circuit
  vec3 c = clamp(mix(linear, vec3(0.0), bad), 0.0, 1.0);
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
#endif
}
