// glTF 2.0's metallic-roughness model (docs/pbr.md), forward or into the G-buffer. Variants:
//   TD_BASE_COLOR_MAP, TD_METALLIC_ROUGHNESS_MAP, TD_NORMAL_MAP, TD_OCCLUSION_MAP,
//   TD_EMISSIVE_MAP   the textures set (Material::defines);
//   TD_ALPHA_MASK     discard below alphaCutoff;  TD_ALPHA_BLEND  premultiplied alpha out;
//   TD_SCENE_DEPTH    blended surfaces drawn over the deferred paths' lit picture test the
//                     G-buffer's depth themselves (td_sceneDepth), since that picture's
//                     framebuffer (the output, say) has no such depth attached.
#define TD_PBR 1
#include "common.glsl"
#include "gbuffer.glsl"
#include "lighting.glsl"

in vec3 v_worldPos;
in vec3 v_normal;
in vec2 v_uv;
#ifdef TD_NORMAL_MAP
in vec4 v_tangent;
uniform sampler2D normalMap;  // linear, xyz in [0,1] encoding [-1,1]
#endif
#ifdef TD_BASE_COLOR_MAP
uniform sampler2D baseColorMap;  // sRGB: sampled linear
#endif
#ifdef TD_METALLIC_ROUGHNESS_MAP
uniform sampler2D metallicRoughnessMap;  // linear: G roughness, B metallic (glTF)
#endif
#ifdef TD_OCCLUSION_MAP
uniform sampler2D occlusionMap;  // linear: R
#endif
#ifdef TD_EMISSIVE_MAP
uniform sampler2D emissiveMap;  // sRGB
#endif
#ifdef TD_SCENE_DEPTH
uniform highp sampler2D td_sceneDepth;
uniform float td_depthReversed;  // 1: nearer is greater (DepthMode)
#endif

// Declared in every variant, so that a material sets the same parameters whatever textures it
// has (validation checks inactive uniforms against their declarations).
uniform vec4 baseColorFactor;  // linear RGBA
uniform float metallicFactor;
uniform float roughnessFactor;
uniform vec3 emissiveFactor;  // linear
uniform float normalScale;
uniform float occlusionStrength;
uniform float alphaCutoff;
uniform mat3 uvTransform;  // KHR_texture_transform, on the one uv set

void main() {
#ifdef TD_SCENE_DEPTH
  // The opaque surfaces' depth, as the depth test would compare it (GL_GREATER reversed).
  float opaque = texelFetch(td_sceneDepth, ivec2(gl_FragCoord.xy), 0).r;
  if (td_depthReversed > 0.5 ? gl_FragCoord.z <= opaque : gl_FragCoord.z >= opaque) discard;
#endif
  vec2 uv = (uvTransform * vec3(v_uv, 1.0)).xy;
  vec4 base = baseColorFactor;
#ifdef TD_BASE_COLOR_MAP
  base *= texture(baseColorMap, uv);
#endif
#ifdef TD_ALPHA_MASK
  // glTF: rendered where alpha >= cutoff, discarded below it.
  if (base.a < alphaCutoff) discard;
#endif
  float metallic = metallicFactor, roughness = roughnessFactor;
#ifdef TD_METALLIC_ROUGHNESS_MAP
  vec4 mr = texture(metallicRoughnessMap, uv);
  roughness *= mr.g;
  metallic *= mr.b;
#endif
  TdSurface s;
  s.position = v_worldPos;
  s.normal = td_safeNormalize(v_normal, vec3(0.0, 1.0, 0.0));
  // Back faces are drawn only for double-sided materials (the renderer culls them otherwise):
  // they are lit as the side the eye sees.
  s.normal *= gl_FrontFacing ? 1.0 : -1.0;
  s.toEye = td_safeNormalize(td_cameraPosition.xyz - v_worldPos, s.normal);
#ifdef TD_NORMAL_MAP
  // As phong.frag: Gram-Schmidt against the normal, bitangent from the handedness. A back face
  // turns the whole frame (T, B and N), so its shading normal is exactly the front's reversed,
  // as glTF asks of double-sided materials (flipping N alone would mirror the map's tilt).
  float face = gl_FrontFacing ? 1.0 : -1.0;
  vec3 fallbackT = abs(s.normal.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
  vec3 T = face * td_safeNormalize(v_tangent.xyz - s.normal * dot(s.normal, v_tangent.xyz),
                                   td_safeNormalize(cross(fallbackT, s.normal), fallbackT));
  vec3 B = cross(s.normal, T) * (v_tangent.w < 0.0 ? -1.0 : 1.0) * face;
  vec3 m = texture(normalMap, uv).xyz * 2.0 - 1.0;
  m.xy *= normalScale;
  s.normal = td_safeNormalize(mat3(T, B, s.normal) * m, s.normal);
#endif
  s.albedo = clamp(base.rgb, 0.0, 1.0);
  s.ambient = vec3(1.0);
  s.specular = vec3(0.0);
  s.shininess = 0.0;
  s.metallic = isnan(metallic) ? 0.0 : clamp(metallic, 0.0, 1.0);
  s.roughness = td_pbrRoughness(roughness);
  s.pbr = true;
  s.receivesShadows = 1.0 - td_ignoresShadows;
  float occlusion = 1.0;
#ifdef TD_OCCLUSION_MAP
  occlusion = 1.0 + occlusionStrength * (texture(occlusionMap, uv).r - 1.0);
#endif
  vec3 emissive = max(emissiveFactor, vec3(0.0));
#ifdef TD_EMISSIVE_MAP
  emissive *= texture(emissiveMap, uv).rgb;
#endif
#ifdef TD_GBUFFER
  td_writeGBufferPbr(s.albedo, s.normal, s.position, s.metallic, s.roughness, occlusion, emissive,
                     td_ignoresShadows > 0.5 ? TD_MODEL_NO_SHADOWS : 0u);
#else
  vec3 sky, direct;
  td_shadeSplit(s, sky, direct);
  vec3 color = td_pbrAmbient(s, sky) * occlusion + direct + emissive;
#ifdef TD_ALPHA_BLEND
  // Premultiplied: the blend is (1, 1 - source alpha), over whatever the output holds (encoded
  // light, or linear light where the frame keeps it linear).
  float alpha = clamp(base.a, 0.0, 1.0);
  o_color = vec4(td_outputColor(color) * alpha, alpha);
#else
  o_color = vec4(td_outputColor(color), 1.0);
#endif
#endif
}
