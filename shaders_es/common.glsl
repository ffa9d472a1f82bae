// Shared helpers, GLSL ES 3.00 like every body here; the platform adds the prologue.

// Lighting happens in linear RGB; the framebuffer receives sRGB-encoded values. A non-finite
// input becomes black, so NaN/Inf never reach the framebuffer.
vec3 td_outputColor(vec3 linear) {
  bvec3 bad = bvec3(isnan(linear.x) || isinf(linear.x), isnan(linear.y) || isinf(linear.y),
                    isnan(linear.z) || isinf(linear.z));
  vec3 c = clamp(mix(linear, vec3(0.0), bvec3(bad)), 0.0, 1.0);
  vec3 lo = c * 12.92;
  vec3 hi = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
  return mix(hi, lo, lessThanEqual(c, vec3(0.0031308)));
}
