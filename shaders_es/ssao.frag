// Screen-space ambient occlusion: for each pixel, kernel points in the
// hemisphere around its normal (TdSsao block, up to 256) are projected into the G-buffer; a
// point counts as occluded when the surface seen there lies in front of it, above this
// pixel's tangent plane and within the radius. The kernel turns per pixel (interleaved
// gradient noise), and the blur pass that follows removes the resulting grain.
#include "common.glsl"
#include "gbuffer.glsl"
#include "frame.glsl"
#include "gbuffer_read.glsl"
#include "ao_resolution.glsl"

layout(std140) uniform TdSsao {
  vec4 td_ssaoSamples[256];  // xyz in tangent space (z along the normal), |xyz| <= 1
  vec4 td_ssaoParams;        // x radius (world units), y bias (fraction of radius), z intensity, w count
};

float td_viewDepth(vec3 world) { return -(td_view * vec4(world, 1.0)).z; }

// One kernel point `k` (tangent space) around P: how much it is occluded, 0..1.
float td_sampleOcclusion(vec3 k, vec3 P, vec3 N, vec3 T, vec3 B, float radius, float planeBias,
                         ivec2 size) {
  // Straight-line code ending in one select: early returns and `&&` become branches, which
  // SIMD software rasterisers (SwiftShader) run under masks (see td_safeNormalize).
  vec3 S = P + (T * k.x + B * k.y + N * k.z) * radius;
  vec4 clip = td_viewProjection * vec4(S, 1.0);
  vec2 uv = clip.xy / max(clip.w, 1e-6) * 0.5 + 0.5;
  bool onScreen = all(bvec3(clip.w > 1e-6, all(greaterThanEqual(uv, vec2(0.0))), all(lessThan(uv, vec2(1.0)))));
  vec4 q = td_readPosition(clamp(ivec2(uv * vec2(size)), ivec2(0), size - 1));
  vec3 Q = q.xyz;
  // In front of the sample point, and above the tangent plane: a flat or convex surface can
  // never occlude itself, whatever the angle or the depth precision (the RGBA16F fallback).
  bool inFront = td_viewDepth(Q) < clip.w - planeBias;
  bool abovePlane = dot(Q - P, N) > planeBias;
  float range = smoothstep(0.0, 1.0, radius / max(distance(Q, P), 1e-6));
  return mix(0.0, range, all(bvec4(onScreen, q.w >= 0.0, inFront, abovePlane)));
}

void main() {
  // The G-buffer pixel this AO texel stands for (itself, or its 2x2 block's at half size).
  ivec2 p = td_aoPixel(ivec2(gl_FragCoord.xy));
  TdGSample g = td_readGBuffer(p);
  if (g.model == TD_MODEL_BACKGROUND) {
    o_color = vec4(1.0);
    return;
  }
  vec3 P = g.position.xyz, N = g.normal;
  // Jimenez's interleaved gradient noise: a per-pixel angle with no texture and no pattern the
  // 4x4-ish blur cannot remove.
  float angle = 6.2831853 * fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
  vec3 helper = abs(N.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
  vec3 T0 = normalize(cross(helper, N)), B0 = cross(N, T0);
  vec3 T = cos(angle) * T0 + sin(angle) * B0, B = cross(N, T);

  float radius = td_ssaoParams.x;
  float planeBias = td_ssaoParams.y * radius;
  ivec2 size = textureSize(td_gbufferPacked, 0);
  float occlusion = 0.0;
#ifdef TD_SSAO_SAMPLES
  // The renderer's variant for this sample count (1, 2, 4 or a multiple of 8 up to 64),
  // written out sample by sample: constant kernel indices (see td_shadeListed).
  const int count = TD_SSAO_SAMPLES;
#define TD_AO(i) occlusion += td_sampleOcclusion(td_ssaoSamples[i].xyz, P, N, T, B, radius, planeBias, size)
#define TD_AO8(i) TD_AO(i); TD_AO(i + 1); TD_AO(i + 2); TD_AO(i + 3); TD_AO(i + 4); TD_AO(i + 5); TD_AO(i + 6); TD_AO(i + 7)
#if TD_SSAO_SAMPLES == 1
  TD_AO(0);
#elif TD_SSAO_SAMPLES == 2
  TD_AO(0); TD_AO(1);
#elif TD_SSAO_SAMPLES == 4
  TD_AO(0); TD_AO(1); TD_AO(2); TD_AO(3);
#else
#if TD_SSAO_SAMPLES >= 8
  TD_AO8(0);
#endif
#if TD_SSAO_SAMPLES >= 16
  TD_AO8(8);
#endif
#if TD_SSAO_SAMPLES >= 24
  TD_AO8(16);
#endif
#if TD_SSAO_SAMPLES >= 32
  TD_AO8(24);
#endif
#if TD_SSAO_SAMPLES >= 40
  TD_AO8(32);
#endif
#if TD_SSAO_SAMPLES >= 48
  TD_AO8(40);
#endif
#if TD_SSAO_SAMPLES >= 56
  TD_AO8(48);
#endif
#if TD_SSAO_SAMPLES >= 64
  TD_AO8(56);
#endif
#endif
#else
  int count = int(td_ssaoParams.w);
  for (int i = 0; i < 256; ++i) {
    if (i >= count) break;
    occlusion += td_sampleOcclusion(td_ssaoSamples[i].xyz, P, N, T, B, radius, planeBias, size);
  }
#endif
  float ao = 1.0 - td_ssaoParams.z * occlusion / float(max(count, 1));
  o_color = vec4(clamp(ao, 0.0, 1.0), 0.0, 0.0, 1.0);
}
