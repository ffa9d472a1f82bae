// Sun shadows: the visibility of light 0 (a directional light) from cascaded shadow maps,
// laid side by side in one depth atlas (SunShadows, docs/shadows.md). Included by
// lighting.glsl when the renderer defines TD_SHADOWS:
//   TD_SHADOW_FILTER=N  percentage-closer filtering over N x N taps, each a hardware 2x2
//                       comparison (so N = 1 is a bilinear-filtered hard edge);
//   TD_SHADOW_POSITION_ERROR=E  positions carry a relative error E (the deferred pass over
//                       an RGBA16F position target: 2^-11).
#include "frame.glsl"

uniform highp sampler2DShadow td_shadowMap;

#ifndef TD_SHADOW_FILTER
#define TD_SHADOW_FILTER 3
#endif

// 1 where the sun reaches `position`, 0 where a caster blocks it, between at filtered edges.
// Past the last cascade everything is lit, faded over its last tenth so the end does not show.
float td_sunVisibility(vec3 position, vec3 normal) {
  float viewDepth = -(td_view * vec4(position, 1.0)).z;
  int cascades = int(td_shadowParams.x);
  float end = td_shadowSplits[cascades - 1];
  if (!(viewDepth < end)) return 1.0;  // also NaN: unshadowed, never black
  int c = int(viewDepth > td_shadowSplits.x) + int(viewDepth > td_shadowSplits.y) +
          int(viewDepth > td_shadowSplits.z);
  c = min(c, cascades - 1);
  vec3 receiver = position + normal * td_shadowNormalOffset[c];
#ifdef TD_SHADOW_POSITION_ERROR
  // Positions read back from a half-float G-buffer are off by up to this fraction of their
  // largest coordinate. Moved that much more towards the sun (light 0), the surface does not
  // shadow itself, and its shadow-map texel (the edge as the sun sees it) stays put; the cost
  // is a depth bias that grows with the distance from the world's origin, which can loosen
  // contact shadows far from it (camera-relative positions would remove it).
  receiver += td_lights[0].position.xyz *
              (3.0 * TD_SHADOW_POSITION_ERROR * max(max(abs(position.x), abs(position.y)), abs(position.z)));
#endif
  vec4 s = td_shadowMatrix[c] * vec4(receiver, 1.0);
  // Taps stay inside this cascade's tile of the atlas (half a texel in from its edges).
  vec2 texel = td_shadowParams.yz;
  float tile = 1.0 / float(cascades);
  vec2 lo = vec2(float(c) * tile, 0.0) + texel * 0.5;
  vec2 hi = vec2(float(c + 1) * tile, 1.0) - texel * 0.5;
  float depth = clamp(s.z, 0.0, 1.0);
  float lit = 0.0;
  // Taps centred on the lookup for any count (an even one straddles it). An explicit level:
  // the lookups run in non-uniform control flow, where implicit derivatives are undefined.
  const float kCentre = 0.5 * float(TD_SHADOW_FILTER - 1);
  for (int y = 0; y < TD_SHADOW_FILTER; ++y)
    for (int x = 0; x < TD_SHADOW_FILTER; ++x) {
      vec2 at = clamp(s.xy + (vec2(float(x), float(y)) - kCentre) * texel, lo, hi);
      lit += textureLod(td_shadowMap, vec3(at, depth), 0.0);
    }
  lit /= float(TD_SHADOW_FILTER * TD_SHADOW_FILTER);
  float fade = clamp((end - viewDepth) / (0.1 * end), 0.0, 1.0);
  return mix(1.0, lit, fade);
}
