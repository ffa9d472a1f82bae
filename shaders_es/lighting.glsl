// Blinn-Phong over the lights that reach this object: per light an ambient,
// a diffuse and a specular term. Point lights fade smoothly to exactly 0 at their range.
#include "frame.glsl"

uniform int td_objectLightCount;
uniform ivec4 td_objectLights[TD_MAX_LIGHTS / 4];  // indices into td_lights

struct TdSurface {
  vec3 position, normal, toEye;  // world space, unit vectors
  vec3 albedo, ambient, specular;
  float shininess;
  float receivesShadows;  // 1: light 0's sun shadow darkens it (TD_SHADOWS), 0: never
  // Metallic-roughness surfaces (pbr.frag; deferred pixels of model TD_MODEL_PBR): albedo is
  // the base colour, and ambient collects the sky's radiance instead of Phong's ambient light.
  float metallic, roughness;  // roughness perceptual, clamped by td_pbrRoughness
  bool pbr;
};

// ---- Metallic-roughness (glTF 2.0; docs/pbr.md) ----
// TD_PBR (pbr.frag) makes every light of the loops below shade metallic-roughness; TD_PBR_MODEL
// (the deferred lighting variant of a frame that draws pbr materials) chooses per pixel.
// Phong-only programs compile neither, so their code and cost stay as they were.
#if defined(TD_PBR) || defined(TD_PBR_MODEL)
const float TD_PI = 3.14159265358979;
// Perceptual roughness below 0.045 makes alpha^2 ~ 4e-6 and GGX's peak 1 / (pi alpha^2)
// ~ 8e4: finite in float32 even under the 1e6 lights of the hard-case tests (Filament clamps
// at the same value for the same reason). A NaN roughness becomes 1 (max/min may drop it).
float td_pbrRoughness(float r) {
  return isnan(r) ? 1.0 : clamp(r, 0.045, 1.0);
}
vec3 td_pbrF0(TdSurface s) { return mix(vec3(0.04), s.albedo, s.metallic); }

// One light's Cook-Torrance GGX specular and Lambert diffuse. The light's diffuse colour is
// its radiance for both lobes (one colour per light, as glTF's lights have), scaled by pi so
// that a white Lambertian facing a light of colour c reflects c, as Phong's diffuse does:
// pbr and Phong objects share a scene's lights at the same brightness.
void td_pbrLight(TdSurface s, TdLight light, vec3 L, float attenuation, inout vec3 ambient,
                 inout vec3 direct) {
  ambient += light.ambient.rgb;  // the sky's radiance (td_pbrAmbient)
  float NoL = dot(s.normal, L);
  vec3 H = td_safeNormalize(L + s.toEye, s.normal);
  // N.V near 0 at silhouettes (and below 0 for interpolated normals) would divide by 0 in the
  // visibility term: Filament's clamp.
  float NoV = max(dot(s.normal, s.toEye), 1e-4);
  float nl = clamp(NoL, 0.0, 1.0);
  float NoH = clamp(dot(s.normal, H), 0.0, 1.0);
  float LoH = clamp(dot(L, H), 0.0, 1.0);
  float a = s.roughness * s.roughness;
  float a2 = a * a;
  // Trowbridge-Reitz / GGX distribution.
  float d = NoH * NoH * (a2 - 1.0) + 1.0;
  float D = a2 / (TD_PI * d * d);
  // Height-correlated Smith GGX visibility (Heitz 2014), V = G / (4 N.L N.V).
  float gv = nl * sqrt(NoV * NoV * (1.0 - a2) + a2);
  float gl = NoV * sqrt(nl * nl * (1.0 - a2) + a2);
  float V = 0.5 / max(gv + gl, 1e-7);
  // Schlick's Fresnel.
  float f = pow(1.0 - LoH, 5.0);
  vec3 F = td_pbrF0(s) + (vec3(1.0) - td_pbrF0(s)) * f;
  vec3 diffuseColor = s.albedo * (1.0 - s.metallic);
  vec3 brdf = diffuseColor + TD_PI * D * V * F;  // pi (Lambert + specular)
  direct += attenuation * light.diffuse.rgb * brdf * nl;
}

// The sky: radiance `sky` (the lights' ambient colours summed, the setting Phong uses) above
// the horizon and TD_PBR_GROUND of it below, blended over a band whose width follows the lobe.
#define TD_PBR_GROUND 0.4
vec3 td_pbrSky(vec3 sky, float up, float width) {
  return sky * mix(TD_PBR_GROUND, 1.0, clamp(0.5 + 0.5 * up / width, 0.0, 1.0));
}

// Karis' analytic fit of the split-sum environment BRDF (Physically Based Shading on Mobile,
// 2014): the specular reflectance F0 * A + B integrated over the lobe, by roughness and N.V.
vec3 td_pbrEnvironmentBrdf(vec3 F0, float roughness, float NoV) {
  vec4 r = roughness * vec4(-1.0, -0.0275, -0.572, 0.022) + vec4(1.0, 0.0425, 1.04, -0.04);
  float a004 = min(r.x * r.x, exp2(-9.28 * NoV)) * r.x + r.y;
  vec2 ab = vec2(-1.04, 1.04) * a004 + r.zw;
  return F0 * ab.x + ab.y;
}

// The ambient light of a metallic-roughness surface under the sky of radiance `sky`: diffuse
// from the hemisphere's irradiance over the normal (exact for a Lambertian: the cosine-weighted
// share of sky is (1 + n.y) / 2), specular from the sky along the reflection vector weighted
// by the environment BRDF, and the diffuse given only what the specular leaves (1 - E), so a
// white dielectric under a uniform sky reflects exactly the sky (the furnace test).
vec3 td_pbrAmbient(TdSurface s, vec3 sky) {
  float NoV = max(dot(s.normal, s.toEye), 1e-4);
  vec3 E = td_pbrEnvironmentBrdf(td_pbrF0(s), s.roughness, NoV);
  vec3 R = reflect(-s.toEye, s.normal);
  vec3 diffuse = s.albedo * (1.0 - s.metallic) * td_pbrSky(sky, s.normal.y, 1.0) * (vec3(1.0) - E);
  // A mirror shows a sharp horizon, a rough lobe the diffuse's smooth blend.
  vec3 specular = td_pbrSky(sky, R.y, max(s.roughness, 0.05)) * E;
  return diffuse + specular;
}
#endif

#if defined(TD_PBR)
#define TD_PBR_DISPATCH(call) { call; return; }
#elif defined(TD_PBR_MODEL)
#define TD_PBR_DISPATCH(call) if (s.pbr) { call; return; }
#else
#define TD_PBR_DISPATCH(call)
#endif

#ifdef TD_SHADOWS
#include "shadow.glsl"
// Light 0 is the shadow-casting sun whenever TD_SHADOWS is defined (the renderer puts it
// first); its direct term is scaled by what of it reaches the surface.
#define TD_SUN_VISIBILITY mix(1.0, td_sunVisibility(s.position, s.normal), s.receivesShadows)
#else
#define TD_SUN_VISIBILITY 1.0
#endif

// Bounded at distance 0 (1 / (1 + d^2) <= 1) and exactly 0 at `range`.
float td_attenuation(float d, float range) {
  float x = clamp(d / range, 0.0, 1.0);
  float window = 1.0 - x * x * x * x;
  return window * window / (1.0 + d * d);
}

// One light's terms, given the unit vector towards it and its attenuation.
void td_addLight(TdSurface s, TdLight light, vec3 L, float attenuation, inout vec3 ambient,
                 inout vec3 direct) {
  TD_PBR_DISPATCH(td_pbrLight(s, light, L, attenuation, ambient, direct))
  vec3 H = td_safeNormalize(L + s.toEye, s.normal);
  float nl = max(dot(s.normal, L), 0.0);
  float nh = max(dot(s.normal, H), 0.0);
  // pow(0, 0) is undefined in GLSL (and -0 gives NaN through log2): guard both, and treat a
  // zero exponent as "no falloff". A select, not a branch (see td_safeNormalize).
  float spec = mix(0.0, pow(max(nh, 1e-30), max(s.shininess, 1e-4)), all(bvec2(nl > 0.0, nh > 0.0)));
  ambient += light.ambient.rgb * s.ambient * s.albedo;
  direct += attenuation * (light.diffuse.rgb * s.albedo * nl + light.specular.rgb * s.specular * spec);
}

// The same without the specular term, for lights whose specular colour is black (the
// variants know): the half vector and the pow() are most of a light's cost.
void td_addDiffuse(TdSurface s, TdLight light, vec3 L, float attenuation, inout vec3 ambient,
                   inout vec3 direct) {
  // Metallic-roughness has one colour per light: a black specular colour changes nothing.
  TD_PBR_DISPATCH(td_pbrLight(s, light, L, attenuation, ambient, direct))
  float nl = max(dot(s.normal, L), 0.0);
  ambient += light.ambient.rgb * s.ambient * s.albedo;
  direct += attenuation * (light.diffuse.rgb * s.albedo * nl);
}

// Directional lights take their visibility (1, or the sun shadow's for light 0).
void td_directionalDiffuse(TdSurface s, TdLight light, float visibility, inout vec3 ambient,
                           inout vec3 direct) {
  td_addDiffuse(s, light, td_safeNormalize(light.position.xyz, s.normal), visibility, ambient, direct);
}

void td_pointDiffuse(TdSurface s, TdLight light, inout vec3 ambient, inout vec3 direct) {
  vec3 toLight = light.position.xyz - s.position;
  td_addDiffuse(s, light, td_safeNormalize(toLight, s.normal),
                td_attenuation(length(toLight), light.diffuse.a), ambient, direct);
}

void td_accumulateDirectional(TdSurface s, TdLight light, float visibility, inout vec3 ambient,
                              inout vec3 direct) {
  td_addLight(s, light, td_safeNormalize(light.position.xyz, s.normal), visibility, ambient, direct);
}

void td_accumulatePoint(TdSurface s, TdLight light, inout vec3 ambient, inout vec3 direct) {
  vec3 toLight = light.position.xyz - s.position;
  td_addLight(s, light, td_safeNormalize(toLight, s.normal),
              td_attenuation(length(toLight), light.diffuse.a), ambient, direct);
}

// A light of either kind (the general loop): the kind is read per light.
void td_accumulateLight(TdSurface s, TdLight light, float visibility, inout vec3 ambient,
                        inout vec3 direct) {
  if (light.position.w > 0.5) td_accumulatePoint(s, light, ambient, direct);
  else td_accumulateDirectional(s, light, visibility, ambient, direct);
}

// The renderer's variants for a known list of lights (up to 8), written out light by light:
//   TD_LIGHT_COUNT=N        how many;
//   TD_LIGHT_POINT_MASK=M   bit k set: light k is a point light (else directional);
//   TD_LIGHT_SPECULAR_MASK=M  bit k set: light k has a specular colour (else black: skipped);
//   TD_LIGHTS_IN_ORDER      light k is td_lights[k] (else td_lights[td_objectLights[k]]);
//   TD_PER_PIXEL_RANGE      point lights are skipped where the pixel is out of their range
//                           (the deferred pass, here and in its general loop; absent only
//                           when EngineOptions::lightRangeCulling is off).
// Constant indices and kinds matter on software rasterisers such as SwiftShader: an index
// from a loop counter is gathered lane by lane and both kinds would be evaluated; GPUs
// compile the same code to fewer instructions too.
#ifdef TD_LIGHT_COUNT
#ifdef TD_LIGHTS_IN_ORDER
#define TD_LIGHT(k) td_lights[k]
#else
#define TD_LIGHT(k) td_lights[td_objectLights[(k) / 4][(k) % 4]]
#endif
#define TD_DIRECTIONAL(k, f) f(s, TD_LIGHT(k), 1.0, ambient, direct)
#define TD_SUN(f) f(s, TD_LIGHT(0), TD_SUN_VISIBILITY, ambient, direct)
#ifdef TD_PER_PIXEL_RANGE
#define TD_POINT(k, f) \
  if (distance(TD_LIGHT(k).position.xyz, s.position) <= TD_LIGHT(k).diffuse.a) f(s, TD_LIGHT(k), ambient, direct)
#else
#define TD_POINT(k, f) f(s, TD_LIGHT(k), ambient, direct)
#endif
void td_shadeListed(TdSurface s, inout vec3 ambient, inout vec3 direct) {
#if TD_LIGHT_COUNT > 0
#if (TD_LIGHT_POINT_MASK & 1) != 0 && (TD_LIGHT_SPECULAR_MASK & 1) != 0
  TD_POINT(0, td_accumulatePoint);
#elif (TD_LIGHT_POINT_MASK & 1) != 0
  TD_POINT(0, td_pointDiffuse);
#elif (TD_LIGHT_SPECULAR_MASK & 1) != 0
  TD_SUN(td_accumulateDirectional);
#else
  TD_SUN(td_directionalDiffuse);
#endif
#endif
#if TD_LIGHT_COUNT > 1
#if (TD_LIGHT_POINT_MASK & 2) != 0 && (TD_LIGHT_SPECULAR_MASK & 2) != 0
  TD_POINT(1, td_accumulatePoint);
#elif (TD_LIGHT_POINT_MASK & 2) != 0
  TD_POINT(1, td_pointDiffuse);
#elif (TD_LIGHT_SPECULAR_MASK & 2) != 0
  TD_DIRECTIONAL(1, td_accumulateDirectional);
#else
  TD_DIRECTIONAL(1, td_directionalDiffuse);
#endif
#endif
#if TD_LIGHT_COUNT > 2
#if (TD_LIGHT_POINT_MASK & 4) != 0 && (TD_LIGHT_SPECULAR_MASK & 4) != 0
  TD_POINT(2, td_accumulatePoint);
#elif (TD_LIGHT_POINT_MASK & 4) != 0
  TD_POINT(2, td_pointDiffuse);
#elif (TD_LIGHT_SPECULAR_MASK & 4) != 0
  TD_DIRECTIONAL(2, td_accumulateDirectional);
#else
  TD_DIRECTIONAL(2, td_directionalDiffuse);
#endif
#endif
#if TD_LIGHT_COUNT > 3
#if (TD_LIGHT_POINT_MASK & 8) != 0 && (TD_LIGHT_SPECULAR_MASK & 8) != 0
  TD_POINT(3, td_accumulatePoint);
#elif (TD_LIGHT_POINT_MASK & 8) != 0
  TD_POINT(3, td_pointDiffuse);
#elif (TD_LIGHT_SPECULAR_MASK & 8) != 0
  TD_DIRECTIONAL(3, td_accumulateDirectional);
#else
  TD_DIRECTIONAL(3, td_directionalDiffuse);
#endif
#endif
#if TD_LIGHT_COUNT > 4
#if (TD_LIGHT_POINT_MASK & 16) != 0 && (TD_LIGHT_SPECULAR_MASK & 16) != 0
  TD_POINT(4, td_accumulatePoint);
#elif (TD_LIGHT_POINT_MASK & 16) != 0
  TD_POINT(4, td_pointDiffuse);
#elif (TD_LIGHT_SPECULAR_MASK & 16) != 0
  TD_DIRECTIONAL(4, td_accumulateDirectional);
#else
  TD_DIRECTIONAL(4, td_directionalDiffuse);
#endif
#endif
#if TD_LIGHT_COUNT > 5
#if (TD_LIGHT_POINT_MASK & 32) != 0 && (TD_LIGHT_SPECULAR_MASK & 32) != 0
  TD_POINT(5, td_accumulatePoint);
#elif (TD_LIGHT_POINT_MASK & 32) != 0
  TD_POINT(5, td_pointDiffuse);
#elif (TD_LIGHT_SPECULAR_MASK & 32) != 0
  TD_DIRECTIONAL(5, td_accumulateDirectional);
#else
  TD_DIRECTIONAL(5, td_directionalDiffuse);
#endif
#endif
#if TD_LIGHT_COUNT > 6
#if (TD_LIGHT_POINT_MASK & 64) != 0 && (TD_LIGHT_SPECULAR_MASK & 64) != 0
  TD_POINT(6, td_accumulatePoint);
#elif (TD_LIGHT_POINT_MASK & 64) != 0
  TD_POINT(6, td_pointDiffuse);
#elif (TD_LIGHT_SPECULAR_MASK & 64) != 0
  TD_DIRECTIONAL(6, td_accumulateDirectional);
#else
  TD_DIRECTIONAL(6, td_directionalDiffuse);
#endif
#endif
#if TD_LIGHT_COUNT > 7
#if (TD_LIGHT_POINT_MASK & 128) != 0 && (TD_LIGHT_SPECULAR_MASK & 128) != 0
  TD_POINT(7, td_accumulatePoint);
#elif (TD_LIGHT_POINT_MASK & 128) != 0
  TD_POINT(7, td_pointDiffuse);
#elif (TD_LIGHT_SPECULAR_MASK & 128) != 0
  TD_DIRECTIONAL(7, td_accumulateDirectional);
#else
  TD_DIRECTIONAL(7, td_directionalDiffuse);
#endif
#endif
}
#endif

// Forward: the lights the renderer found in range of this object; the ambient part apart
// (for metallic-roughness, the sky's radiance: td_pbrAmbient).
void td_shadeSplit(TdSurface s, out vec3 ambient, out vec3 direct) {
  ambient = vec3(0.0);
  direct = vec3(0.0);
#ifdef TD_LIGHT_COUNT
  td_shadeListed(s, ambient, direct);
#else
  float sun = TD_SUN_VISIBILITY;
  for (int k = 0; k < TD_MAX_LIGHTS; ++k) {
    if (k >= td_objectLightCount) break;
    int index = td_objectLights[k / 4][k % 4];
    td_accumulateLight(s, td_lights[index], index == 0 ? sun : 1.0, ambient, direct);
  }
#endif
}

vec3 td_shade(TdSurface s) {
  vec3 ambient, direct;
  td_shadeSplit(s, ambient, direct);
  return ambient + direct;
}

// Deferred: every light of the frame, skipping per pixel the point lights out of range; the
// ambient part apart, for ambient occlusion.
void td_shadeAllSplit(TdSurface s, out vec3 ambient, out vec3 direct) {
  ambient = vec3(0.0);
  direct = vec3(0.0);
#ifdef TD_LIGHT_COUNT
  td_shadeListed(s, ambient, direct);
#else
  float sun = TD_SUN_VISIBILITY;
  for (int k = 0; k < TD_MAX_LIGHTS; ++k) {
    if (k >= td_lightCount.x) break;
    TdLight light = td_lights[k];
#ifdef TD_PER_PIXEL_RANGE
    if (light.position.w > 0.5 && distance(light.position.xyz, s.position) > light.diffuse.a) continue;
#endif
    td_accumulateLight(s, light, k == 0 ? sun : 1.0, ambient, direct);
  }
#endif
}
