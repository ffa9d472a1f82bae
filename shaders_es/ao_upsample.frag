// Half-resolution AO back to full size (TD_AO_HALF). Texel q holds AO computed at pixel 2q, so
// pixel p lies at p / 2 in texel units: on a texel for even coordinates, halfway between two
// (or four) for odd ones. The four nearest texels are weighted bilinearly and by whether the
// pixel they were computed at lies on this pixel's tangent plane (the blur's test), so AO does
// not bleed across an edge from a surface this pixel does not belong to; where none does, the
// nearest texel stands.
#include "common.glsl"
#include "gbuffer.glsl"
#include "frame.glsl"
#include "gbuffer_read.glsl"

uniform sampler2D td_aoSmall;  // the half-resolution AO (blurred, or raw without the blur)

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  TdGSample c = td_readGBuffer(p);
  if (c.model == TD_MODEL_BACKGROUND) {
    o_color = vec4(1.0);
    return;
  }
  ivec2 size = textureSize(td_aoSmall, 0);
  ivec2 q0 = p / 2;
  vec2 t = vec2(p - q0 * 2) * 0.5;  // 0 on a texel, 0.5 halfway
  float depth = -(td_view * vec4(c.position.xyz, 1.0)).z;
  float tolerance = 0.02 * depth + 0.01;
  float sum = 0.0, weight = 0.0;
  for (int i = 0; i < 4; ++i) {
    ivec2 o = ivec2(i & 1, i >> 1);
    ivec2 q = min(q0 + o, size - 1);
    vec2 b = mix(1.0 - t, t, vec2(o));
    vec4 s = td_readPosition(q * 2);
    // A select, not branches (see td_safeNormalize in common.glsl).
    float w = b.x * b.y * float(all(bvec2(s.w >= 0.0, abs(dot(s.xyz - c.position.xyz, c.normal)) < tolerance)));
    sum += w * texelFetch(td_aoSmall, q, 0).r;
    weight += w;
  }
  o_color = vec4(weight > 0.0 ? sum / weight : texelFetch(td_aoSmall, min(q0, size - 1), 0).r, 0.0, 0.0, 1.0);
}
