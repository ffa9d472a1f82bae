// Blinn-Phong over the lights that reach this object (thesis 2.3.1): per light an ambient,
// a diffuse and a specular term. Point lights fade smoothly to exactly 0 at their range.
#include "frame.glsl"

uniform int td_objectLightCount;
uniform ivec4 td_objectLights[TD_MAX_LIGHTS / 4];  // indices into td_lights

struct TdSurface {
  vec3 position, normal, toEye;  // world space, unit vectors
  vec3 albedo, ambient, specular;
  float shininess;
};

// Bounded at distance 0 (1 / (1 + d^2) <= 1) and exactly 0 at `range`.
float td_attenuation(float d, float range) {
  float x = clamp(d / range, 0.0, 1.0);
  float window = 1.0 - x * x * x * x;
  return window * window / (1.0 + d * d);
}

void td_accumulateLight(TdSurface s, TdLight light, inout vec3 ambient, inout vec3 direct) {
  vec3 toLight = light.position.xyz - s.position * light.position.w;
  float attenuation = light.position.w > 0.5 ? td_attenuation(length(toLight), light.diffuse.a) : 1.0;
  vec3 L = td_safeNormalize(toLight, s.normal);
  vec3 H = td_safeNormalize(L + s.toEye, s.normal);
  float nl = max(dot(s.normal, L), 0.0);
  float nh = max(dot(s.normal, H), 0.0);
  // pow(0, 0) is undefined in GLSL (and -0 gives NaN through log2): guard both, and treat a
  // zero exponent as "no falloff".
  float spec = (nl > 0.0 && nh > 0.0) ? pow(nh, max(s.shininess, 1e-4)) : 0.0;
  ambient += light.ambient.rgb * s.ambient * s.albedo;
  direct += attenuation * (light.diffuse.rgb * s.albedo * nl + light.specular.rgb * s.specular * spec);
}

// Forward: the lights the renderer found in range of this object. The renderer picks a
// variant by their number: with TD_LIGHT_COUNT=N the loop has a constant bound and unrolls
// (a loop bounded by a uniform, with a break, keeps compilers from unrolling and is costly on
// software rasterisers such as SwiftShader, which run it masked); with TD_LIGHTS_IN_ORDER
// the object's lights are the frame's first N and are read without the index list. Without
// TD_LIGHT_COUNT (more lights than the renderer makes variants for): the general loop.
vec3 td_shade(TdSurface s) {
  vec3 ambient = vec3(0.0), direct = vec3(0.0);
#ifdef TD_LIGHT_COUNT
  for (int k = 0; k < TD_LIGHT_COUNT; ++k) {
#ifdef TD_LIGHTS_IN_ORDER
    td_accumulateLight(s, td_lights[k], ambient, direct);
#else
    td_accumulateLight(s, td_lights[td_objectLights[k / 4][k % 4]], ambient, direct);
#endif
  }
#else
  for (int k = 0; k < TD_MAX_LIGHTS; ++k) {
    if (k >= td_objectLightCount) break;
    td_accumulateLight(s, td_lights[td_objectLights[k / 4][k % 4]], ambient, direct);
  }
#endif
  return ambient + direct;
}

// Deferred: every light of the frame, skipping per pixel the point lights out of range; the
// ambient part apart, for ambient occlusion. TD_FRAME_LIGHT_COUNT=N: the frame's light count
// as a constant, as for td_shade.
void td_shadeAllSplit(TdSurface s, out vec3 ambient, out vec3 direct) {
  ambient = vec3(0.0);
  direct = vec3(0.0);
#ifdef TD_FRAME_LIGHT_COUNT
  for (int k = 0; k < TD_FRAME_LIGHT_COUNT; ++k) {
#else
  for (int k = 0; k < TD_MAX_LIGHTS; ++k) {
    if (k >= td_lightCount.x) break;
#endif
    TdLight light = td_lights[k];
    if (light.position.w > 0.5 && distance(light.position.xyz, s.position) > light.diffuse.a) continue;
    td_accumulateLight(s, light, ambient, direct);
  }
}
