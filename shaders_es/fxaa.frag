// Post anti-aliasing (passes/FxaaPass.cpp, docs/adding-a-pass.md): fast approximate
// anti-aliasing in the manner of Timothy Lottes' FXAA (its "quality" form), blending light as
// a pixel's coverage of two surfaces would. Its input is the picture's light (RGBA16F), read
// with bilinear filtering; where half floats do not render it is the encoded picture
// (TD_FXAA_ENCODED_INPUT: RGBA8), decoded texel by texel and blended by hand, so both give
// the same picture but for 8-bit rounding. Contrasts are judged on perceptual luma.
//  1. A pixel whose luma contrast with its four neighbours is below td_fxaaThreshold (relative
//     to the brightest, with a floor for the dark) is left as it is.
//  2. Otherwise the edge is horizontal or vertical, whichever the 3x3 second differences say,
//     and lies between this pixel and the neighbour across it with the larger luma step.
//  3. The edge is followed both ways along its length (samples on the edge line, up to
//     kSteps) until the luma leaves the edge's average; the pixel's distance to the nearer
//     end, over the edge's length, says how much of it the other side covers on a stair-step.
//  4. The pixel is resampled that far across the edge, or by the sub-pixel amount
//     (td_fxaaSubpixel: from the 3x3 average's contrast) when that is larger.
#include "common.glsl"

uniform sampler2D td_picture;    // the picture: its light, or encoded (TD_FXAA_ENCODED_INPUT)
uniform vec2 td_texel;           // 1 / its size
uniform float td_fxaaThreshold;  // the relative contrast below which a pixel is left alone
uniform float td_fxaaSubpixel;   // 0: edges only; up to 1: small details blended too

layout(location = 0) out vec4 o_color;

// One texel's light.
vec3 td_light(ivec2 p) {
  p = clamp(p, ivec2(0), textureSize(td_picture, 0) - 1);
  vec3 c = texelFetch(td_picture, p, 0).rgb;
#ifdef TD_FXAA_ENCODED_INPUT
  return mix(pow((c + 0.055) / 1.055, vec3(2.4)), c / 12.92, lessThanEqual(c, vec3(0.04045)));
#else
  return c;
#endif
}

// The light at `uv` between texel centres, blended bilinearly.
vec3 td_lightAt(vec2 uv) {
#ifdef TD_FXAA_ENCODED_INPUT
  vec2 p = uv / td_texel - 0.5;
  ivec2 i = ivec2(floor(p));
  vec2 f = p - floor(p);
  return mix(mix(td_light(i), td_light(i + ivec2(1, 0)), f.x),
             mix(td_light(i + ivec2(0, 1)), td_light(i + ivec2(1, 1)), f.x), f.y);
#else
  return texture(td_picture, uv).rgb;
#endif
}

// Perceptual luma: the square root of light's, close to the encoded curve FXAA's thresholds
// are for.
float td_luma(vec3 light) { return sqrt(max(dot(light, vec3(0.299, 0.587, 0.114)), 0.0)); }
float td_lumaAt(vec2 uv) { return td_luma(td_lightAt(uv)); }
float td_lumaOf(ivec2 p) { return td_luma(td_light(p)); }

vec4 td_written(vec3 light) { return vec4(td_encodeSrgb(clamp(light, 0.0, 1.0)), 1.0); }

const int kSteps = 12;

void main() {
  vec2 uv = gl_FragCoord.xy * td_texel;
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec3 centre = td_light(p);
  float m = td_luma(centre);
  float n = td_lumaOf(p + ivec2(0, 1)), s = td_lumaOf(p - ivec2(0, 1));
  float e = td_lumaOf(p + ivec2(1, 0)), w = td_lumaOf(p - ivec2(1, 0));
  float hi = max(m, max(max(n, s), max(e, w))), lo = min(m, min(min(n, s), min(e, w)));
  float range = hi - lo;
  if (range < max(1.0 / 12.0, hi * td_fxaaThreshold)) {
    o_color = td_written(centre);
    return;
  }
  float nw = td_lumaOf(p + ivec2(-1, 1)), ne = td_lumaOf(p + ivec2(1, 1));
  float sw = td_lumaOf(p - ivec2(1, 1)), se = td_lumaOf(p + ivec2(1, -1));
  // Sub-pixel: how far the 3x3 neighbourhood's average is from this pixel, eased.
  float average = (2.0 * (n + s + e + w) + nw + ne + sw + se) / 12.0;
  float sub = clamp(abs(average - m) / range, 0.0, 1.0);
  sub = (-2.0 * sub + 3.0) * sub * sub;
  float subOffset = sub * sub * td_fxaaSubpixel;
  // Orientation: luma changing along y means a horizontal edge.
  float alongY = abs(nw + sw - 2.0 * w) + 2.0 * abs(n + s - 2.0 * m) + abs(ne + se - 2.0 * e);
  float alongX = abs(nw + ne - 2.0 * n) + 2.0 * abs(w + e - 2.0 * m) + abs(sw + se - 2.0 * s);
  bool horizontal = alongY >= alongX;
  float side1 = horizontal ? s : w, side2 = horizontal ? n : e;
  float step1 = abs(side1 - m), step2 = abs(side2 - m);
  bool towards1 = step1 >= step2;
  float across = (horizontal ? td_texel.y : td_texel.x) * (towards1 ? -1.0 : 1.0);
  float edgeLuma = 0.5 * (m + (towards1 ? side1 : side2));
  float edgeStep = 0.25 * max(step1, step2);
  // Walk the edge line (half a pixel across, where the bilinear sample mixes both sides).
  vec2 onEdge = uv + (horizontal ? vec2(0.0, 0.5 * across) : vec2(0.5 * across, 0.0));
  vec2 along = horizontal ? vec2(td_texel.x, 0.0) : vec2(0.0, td_texel.y);
  float end1 = 0.0, end2 = 0.0, distance1 = float(kSteps), distance2 = float(kSteps);
  bool done1 = false, done2 = false;
  for (int i = 1; i <= kSteps; ++i) {
    if (!done1) {
      end1 = td_lumaAt(onEdge - along * float(i)) - edgeLuma;
      done1 = abs(end1) >= edgeStep;
      distance1 = float(i);
    }
    if (!done2) {
      end2 = td_lumaAt(onEdge + along * float(i)) - edgeLuma;
      done2 = abs(end2) >= edgeStep;
      distance2 = float(i);
    }
    if (done1 && done2) break;
  }
  if (!done1) end1 = 0.0;
  if (!done2) end2 = 0.0;
  // The nearer end must step the other way from this pixel for this pixel to lie on the
  // covered side of the stair; else it is not moved (but for the sub-pixel amount).
  bool nearer1 = distance1 < distance2;
  float endLuma = nearer1 ? end1 : end2;
  bool covered = (endLuma < 0.0) != (m - edgeLuma < 0.0);
  float edgeOffset = covered ? 0.5 - min(distance1, distance2) / (distance1 + distance2) : 0.0;
  float offset = max(edgeOffset, subOffset);
  vec2 resample = uv + (horizontal ? vec2(0.0, offset * across) : vec2(offset * across, 0.0));
  o_color = td_written(td_lightAt(resample));
}
