// Phong shader with its variants:
//   TD_DIFFUSE_MAP  the diffuse albedo comes from a texture;
//   TD_NORMAL_MAP   a tangent-space normal map perturbs the normal;
//   TD_RIM          adds rim lighting; the rim shader defines it.
#include "common.glsl"
#include "gbuffer.glsl"
#include "lighting.glsl"

in vec3 v_worldPos;
in vec3 v_normal;
in vec2 v_uv;
#ifdef TD_NORMAL_MAP
in vec4 v_tangent;
uniform sampler2D normalMap;  // linear, xyz in [0,1] encoding [-1,1]
uniform float normalScale;    // 0 flattens the map, 1 as authored
#endif

uniform vec3 diffuse;
uniform vec3 ambient;
uniform vec3 specular;
uniform float shininess;
#ifdef TD_DIFFUSE_MAP
uniform sampler2D diffuseMap;
#endif
#ifdef TD_RIM
uniform vec3 rimColor;
uniform float rimPower;
#endif

void main() {
  TdSurface s;
  s.position = v_worldPos;
  s.normal = td_safeNormalize(v_normal, vec3(0.0, 1.0, 0.0));
  s.normal *= gl_FrontFacing ? 1.0 : -1.0;
  s.toEye = td_safeNormalize(td_cameraPosition.xyz - v_worldPos, s.normal);
#ifdef TD_NORMAL_MAP
  // Gram-Schmidt against the interpolated normal, then the bitangent from the handedness.
  vec3 fallbackT = abs(s.normal.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
  vec3 T = td_safeNormalize(v_tangent.xyz - s.normal * dot(s.normal, v_tangent.xyz),
                            td_safeNormalize(cross(fallbackT, s.normal), fallbackT));
  vec3 B = cross(s.normal, T) * (v_tangent.w < 0.0 ? -1.0 : 1.0);
  vec3 m = texture(normalMap, v_uv).xyz * 2.0 - 1.0;
  m.xy *= normalScale;
  s.normal = td_safeNormalize(mat3(T, B, s.normal) * m, s.normal);
#endif
  s.albedo = diffuse;
#ifdef TD_DIFFUSE_MAP
  s.albedo *= texture(diffuseMap, v_uv).rgb;
#endif
  s.ambient = ambient;
  s.specular = specular;
  s.shininess = shininess;
  s.receivesShadows = 1.0 - td_ignoresShadows;
  vec3 emissive = vec3(0.0);
#ifdef TD_RIM
  float edge = 1.0 - max(dot(s.normal, s.toEye), 0.0);
  emissive = edge > 0.0 ? rimColor * pow(edge, max(rimPower, 1e-4)) : vec3(0.0);
#endif
#ifdef TD_GBUFFER
  // Deferred keeps one specular level (the colour's brightest channel) and an ambient factor
  // of 1: the packed layout has no room for more.
  td_writeGBuffer(s.albedo, s.normal, s.position, max(s.specular.r, max(s.specular.g, s.specular.b)),
                  s.shininess, emissive,
                  TD_MODEL_LIT | (td_ignoresShadows > 0.5 ? TD_MODEL_NO_SHADOWS : 0u));
#else
  o_color = vec4(td_outputColor(td_shade(s) + emissive), 1.0);
#endif
}
