// Depth-aware blur of the raw AO, separable: a 5-tap line along x (TD_BLUR_X) then along y,
// whose taps count only where the surface is the same one (within a depth-scaled distance of
// this pixel's tangent plane), so occlusion does not bleed across edges or creases. Two passes
// of 5 taps read 10 G-buffer texels per pixel where one 5x5 pass reads 25: the same support
// for 40% of the fetches; and a tap reads only the position (td_readPosition), not the packed
// target too.
#include "common.glsl"
#include "gbuffer.glsl"
#include "frame.glsl"
#include "gbuffer_read.glsl"
#include "ao_resolution.glsl"

uniform sampler2D td_aoRaw;  // the raw AO (first pass) or the first pass's result

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);  // an AO texel; its surface is the G-buffer's td_aoPixel(p)
  TdGSample c = td_readGBuffer(td_aoPixel(p));
  if (c.model == TD_MODEL_BACKGROUND) {
    o_color = vec4(1.0);
    return;
  }
#ifdef TD_BLUR_X
  const ivec2 axis = ivec2(1, 0);
#else
  const ivec2 axis = ivec2(0, 1);
#endif
  float depth = -(td_view * vec4(c.position.xyz, 1.0)).z;
  ivec2 size = textureSize(td_aoRaw, 0);
  float sum = 0.0, weight = 0.0;
  for (int i = -2; i <= 2; ++i) {
    ivec2 q = clamp(p + axis * i, ivec2(0), size - 1);
    vec4 s = td_readPosition(td_aoPixel(q));
    // A select, not branches (see td_safeNormalize in common.glsl).
    float w = float(all(bvec2(s.w >= 0.0, abs(dot(s.xyz - c.position.xyz, c.normal)) < 0.02 * depth + 0.01)));
    sum += w * texelFetch(td_aoRaw, q, 0).r;
    weight += w;
  }
  o_color = vec4(weight > 0.0 ? sum / weight : texelFetch(td_aoRaw, p, 0).r, 0.0, 0.0, 1.0);
}
