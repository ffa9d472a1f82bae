// Horizon-based ambient occlusion (ground-truth AO, Jimenez et al. 2016, "Practical Real-Time
// Strategies for Accurate Indirect Occlusion"; the formulation of Intel's XeGTAO). Around each
// pixel, TD_GTAO_SLICES planes through the view vector (each turned per pixel); in each, the
// depth is marched TD_GTAO_STEPS times to both sides to find the highest horizon within the
// radius, and the arc between the two horizons, cosine-weighted about the normal projected into
// the slice, is integrated in closed form. The result is the cosine-weighted visibility within
// the radius: what the ray-traced reference (bench/reference) computes with rays.
#include "common.glsl"
#include "gbuffer.glsl"
#include "frame.glsl"
#include "gbuffer_read.glsl"
#include "ao_resolution.glsl"

// The same block as ssao.frag (one buffer serves both): only the parameters are read here.
layout(std140) uniform TdSsao {
  vec4 td_ssaoSamples[256];
  vec4 td_ssaoParams;  // x radius (world units), y bias (fraction of radius), z intensity, w unused
};

#ifndef TD_GTAO_SLICES
#define TD_GTAO_SLICES 2
#endif
#ifndef TD_GTAO_STEPS
#define TD_GTAO_STEPS 4
#endif

const float kPi = 3.14159265;
const float kHalfPi = 1.57079633;

// Jimenez's interleaved gradient noise: a per-pixel value with no texture.
float td_ign(vec2 p) { return fract(52.9829189 * fract(dot(p, vec2(0.06711056, 0.00583715)))); }

vec3 td_toView(vec3 world) { return (td_view * vec4(world, 1.0)).xyz; }

// The highest horizon (as the cosine of its angle from V) along one side of a slice, starting
// from the tangent plane's (`lowCos`). Occluders fade out over the last twentieth of the radius,
// so the horizon does not pop as a surface crosses it (the reference's rays stop hard there; a
// wider fade left creases lighter than the reference). Samples are whole pixels, up to half a pixel
// off the slice's line, so their direction is projected into the slice plane (normal `axis`);
// that projection lifts points of the pixel's own tangent plane above it, so only points more
// than `planeBias` above that plane (normal N) can raise the horizon: a flat surface stays open.
float td_horizonCos(ivec2 p, vec2 dir, float screenRadius, float jitter, vec3 P, vec3 V, vec3 N, vec3 axis,
                    float radius, float planeBias, float lowCos, ivec2 size) {
  float best = lowCos;
  for (int j = 0; j < TD_GTAO_STEPS; ++j) {
    float s = (float(j) + jitter) / float(TD_GTAO_STEPS);
    // Evenly spaced and at least a pixel apart. XeGTAO's squared spacing (denser near the
    // centre) missed more of the horizons of creases here, measured against the reference.
    float offset = max(s * screenRadius, float(j) + 1.0);
    ivec2 q = clamp(p + ivec2(floor(dir * offset + 0.5)), ivec2(0), size - 1);
    vec4 w = td_readPosition(q);
    vec3 H = td_toView(w.xyz) - P;
    float dist = length(H);
    vec3 inSlice = H - axis * dot(H, axis);
    float cosH = dot(inSlice, V) / max(length(inSlice), 1e-6);
    float weight = clamp((radius - dist) / (0.05 * radius), 0.0, 1.0) *
                   float(all(bvec2(w.w >= 0.0, dot(H, N) > planeBias)));
    best = max(best, mix(lowCos, cosH, weight));
  }
  return best;
}

void main() {
  // The G-buffer pixel this AO texel stands for (itself, or its 2x2 block's at half size).
  ivec2 p = td_aoPixel(ivec2(gl_FragCoord.xy));
  TdGSample g = td_readGBuffer(p);
  if (g.model == TD_MODEL_BACKGROUND) {
    o_color = vec4(1.0);
    return;
  }
  vec3 P = td_toView(g.position.xyz);
  vec3 N = td_safeNormalize(mat3(td_view) * g.normal, vec3(0.0, 0.0, 1.0));
  vec3 V = td_safeNormalize(-P, vec3(0.0, 0.0, 1.0));
  float radius = td_ssaoParams.x;
  float planeBias = td_ssaoParams.y * radius;
  ivec2 size = textureSize(td_gbufferPacked, 0);
  // The radius in pixels at this depth (td_projection[1][1] = 1 / tan(fov / 2)).
  float screenRadius = radius * 0.5 * float(size.y) * td_projection[1][1] / max(-P.z, 1e-6);
  float rotation = td_ign(gl_FragCoord.xy);
  float jitter = td_ign(gl_FragCoord.xy + vec2(17.0, 59.0));

  float visibility = 0.0, open = 0.0;
  for (int i = 0; i < TD_GTAO_SLICES; ++i) {
    float phi = (float(i) + rotation) * kPi / float(TD_GTAO_SLICES);
    vec2 dir = vec2(cos(phi), sin(phi));  // screen pixels, y up: the view's x and y
    vec3 direction = vec3(dir, 0.0);
    vec3 ortho = direction - dot(direction, V) * V;  // in the slice plane, perpendicular to V
    vec3 axis = td_safeNormalize(cross(ortho, V), vec3(1.0, 0.0, 0.0));
    vec3 projected = N - axis * dot(N, axis);
    float projectedLength = length(projected);
    float cosN = clamp(dot(projected, V) / max(projectedLength, 1e-6), -1.0, 1.0);
    float n = (dot(ortho, projected) >= 0.0 ? 1.0 : -1.0) * acos(cosN);
    // Horizons on the +dir and -dir sides, as angles from V (positive towards +dir), kept
    // within the hemisphere about the projected normal.
    float cos0 = td_horizonCos(p, dir, screenRadius, jitter, P, V, N, axis, radius, planeBias, cos(n + kHalfPi), size);
    float cos1 = td_horizonCos(p, -dir, screenRadius, jitter, P, V, N, axis, radius, planeBias, cos(n - kHalfPi), size);
    float h0 = n + clamp(acos(clamp(cos0, -1.0, 1.0)) - n, -kHalfPi, kHalfPi);
    float h1 = n + clamp(-acos(clamp(cos1, -1.0, 1.0)) - n, -kHalfPi, kHalfPi);
    // The cosine-weighted arc between the horizons, in closed form.
    float sinN = sin(n);
    float arc0 = 0.25 * (cosN + 2.0 * h0 * sinN - cos(2.0 * h0 - n));
    float arc1 = 0.25 * (cosN + 2.0 * h1 * sinN - cos(2.0 * h1 - n));
    visibility += projectedLength * (arc0 + arc1);
    // The same slice without occluders (horizons on the tangent plane): cos n + n sin n.
    open += projectedLength * (cosN + n * sinN);
  }
  // Over all slice angles the open integral is 1, but a few slices give a pixel more or less
  // than 1, and clamping that darkens open surfaces on average. Dividing by the open value of
  // the same slices makes every unoccluded pixel exactly 1.
  visibility = clamp(visibility / max(open, 1e-4), 0.0, 1.0);
  // Intensity 2 is the hemisphere estimator's calibration to the reference (SsaoSettings); this
  // estimator is calibrated as it stands, so it darkens by intensity / 2.
  float ao = 1.0 - (1.0 - visibility) * td_ssaoParams.z * 0.5;
  o_color = vec4(clamp(ao, 0.0, 1.0), 0.0, 0.0, 1.0);
}
