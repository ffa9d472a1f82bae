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
};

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

// Forward: the lights the renderer found in range of this object.
vec3 td_shade(TdSurface s) {
  vec3 ambient = vec3(0.0), direct = vec3(0.0);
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
