// Phong shader (thesis 2.3.1 and 4.2, code 5): ambient + diffuse + specular per light, with
// the Blinn half vector. Textured variant: the diffuse albedo comes from u_texture.
#include "common.glsl"

#define TD_MAX_LIGHTS 8

in vec3 v_worldPos;
in vec3 v_normal;
in vec2 v_uv;

uniform vec3 u_cameraPos;
uniform vec3 u_color;          // diffuse albedo
uniform vec3 u_ambient;
uniform vec3 u_specular;
uniform float u_specularPower;
#ifdef TD_TEXTURED
uniform sampler2D u_texture;
#endif

uniform int u_lightCount;
uniform vec4 u_lightVector[TD_MAX_LIGHTS];   // w = 0: direction to the light; w = 1: position
uniform vec3 u_lightAmbient[TD_MAX_LIGHTS];
uniform vec3 u_lightDiffuse[TD_MAX_LIGHTS];
uniform vec3 u_lightSpecular[TD_MAX_LIGHTS];
uniform float u_lightRange[TD_MAX_LIGHTS];

layout(location = 0) out vec4 o_color;

// Normalises, or returns `fallback` for a zero/NaN vector (degenerate normals, a light at the
// surface point): normalize(0) is undefined and would poison the pixel.
vec3 safeNormalize(vec3 v, vec3 fallback) {
  float len2 = dot(v, v);
  return (len2 > 1e-24 && !isinf(len2)) ? v * inversesqrt(len2) : fallback;
}

void main() {
  vec3 albedo = u_color;
#ifdef TD_TEXTURED
  albedo *= texture(u_texture, v_uv).rgb;
#endif
  vec3 N = safeNormalize(v_normal, vec3(0.0, 1.0, 0.0));
  vec3 V = safeNormalize(u_cameraPos - v_worldPos, N);
  if (!gl_FrontFacing) N = -N;

  vec3 color = vec3(0.0);
  for (int i = 0; i < TD_MAX_LIGHTS; ++i) {
    if (i >= u_lightCount) break;
    vec3 toLight = u_lightVector[i].xyz - v_worldPos * u_lightVector[i].w;
    float attenuation = 1.0;
    if (u_lightVector[i].w > 0.5) {
      // Bounded at distance 0 (1/(1+d^2) <= 1) and exactly 0 at the light's range.
      float d = length(toLight);
      float window = clamp(1.0 - pow(d / u_lightRange[i], 4.0), 0.0, 1.0);
      attenuation = window * window / (1.0 + d * d);
    }
    vec3 L = safeNormalize(toLight, N);
    vec3 H = safeNormalize(L + V, N);
    float nl = max(dot(N, L), 0.0);
    float nh = max(dot(N, H), 0.0);
    // pow(0, 0) is undefined in GLSL; a zero exponent means "no highlight falloff".
    float spec = (nl > 0.0 && nh > 0.0) ? pow(nh, max(u_specularPower, 1e-4)) : 0.0;
    color += u_lightAmbient[i] * u_ambient * albedo;
    color += attenuation * (u_lightDiffuse[i] * albedo * nl + u_lightSpecular[i] * u_specular * spec);
  }
  o_color = vec4(td_outputColor(color), 1.0);
}
