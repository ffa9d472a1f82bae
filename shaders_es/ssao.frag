// Screen-space ambient occlusion (thesis 2.4.2, 3.1.6): for each pixel, kernel points in the
// hemisphere around its normal (TdSsao block, up to 256) are projected into the G-buffer; a
// point counts as occluded when the surface seen there lies in front of it, above this
// pixel's tangent plane and within the radius. The kernel turns per pixel (interleaved
// gradient noise), and the blur pass that follows removes the resulting grain.
#include "common.glsl"
#include "gbuffer.glsl"
#include "frame.glsl"
#include "gbuffer_read.glsl"

layout(std140) uniform TdSsao {
  vec4 td_ssaoSamples[256];  // xyz in tangent space (z along the normal), |xyz| <= 1
  vec4 td_ssaoParams;        // x radius (world units), y bias (fraction of radius), z intensity, w count
};

float td_viewDepth(vec3 world) { return -(td_view * vec4(world, 1.0)).z; }

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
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
#ifdef TD_SSAO_SAMPLES
  // The renderer's variant for this sample count: a constant bound (see td_shade).
  const int count = TD_SSAO_SAMPLES;
#else
  int count = int(td_ssaoParams.w);
#endif
  float depth = td_viewDepth(P);
  ivec2 size = textureSize(td_gbufferPacked, 0);
  float occlusion = 0.0;
#ifdef TD_SSAO_SAMPLES
  for (int i = 0; i < TD_SSAO_SAMPLES; ++i) {
#else
  for (int i = 0; i < 256; ++i) {
    if (i >= count) break;
#endif
    vec3 k = td_ssaoSamples[i].xyz;
    vec3 S = P + (T * k.x + B * k.y + N * k.z) * radius;
    vec4 clip = td_viewProjection * vec4(S, 1.0);
    if (clip.w <= 1e-6) continue;
    vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThanEqual(uv, vec2(1.0)))) continue;
    TdGSample q = td_readGBuffer(ivec2(uv * vec2(size)));
    if (q.model == TD_MODEL_BACKGROUND) continue;
    vec3 Q = q.position.xyz;
    // In front of the sample point, and above the tangent plane: a flat or convex surface can
    // never occlude itself, whatever the angle or the depth precision (the RGBA16F fallback).
    bool inFront = td_viewDepth(Q) < clip.w - planeBias;
    bool abovePlane = dot(Q - P, N) > planeBias;
    float range = smoothstep(0.0, 1.0, radius / max(distance(Q, P), 1e-6));
    occlusion += (inFront && abovePlane) ? range : 0.0;
  }
  float ao = 1.0 - td_ssaoParams.z * occlusion / float(max(count, 1));
  o_color = vec4(clamp(ao, 0.0, 1.0), 0.0, 0.0, 1.0);
}
