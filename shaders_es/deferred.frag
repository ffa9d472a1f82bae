// Deferred lighting: reads the G-buffer at
// this pixel and shades it with every light of the frame, or shows one of its channels. With
// TD_SSAO the ambient light is multiplied by the (blurred) ambient occlusion.
#include "common.glsl"
#include "gbuffer.glsl"
#include "lighting.glsl"
#include "gbuffer_read.glsl"

uniform int td_visMode;  // 0 lit, 1 normals, 2 positions, 3 albedo, 4 material, 5 ao
uniform vec3 td_background;
#ifdef TD_SSAO
uniform sampler2D td_ao;
#endif

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  TdGSample g = td_readGBuffer(p);
  if (g.model == TD_MODEL_BACKGROUND) {
    o_color = vec4(td_outputColor(td_visMode == 0 ? td_background : vec3(td_visMode == 5 ? 1.0 : 0.0)), 1.0);
    return;
  }
  float ao = 1.0;
#ifdef TD_SSAO
  ao = texelFetch(td_ao, p, 0).r;
#endif
  vec3 color;
  if (td_visMode == 1) {
    color = g.normal * 0.5 + 0.5;
  } else if (td_visMode == 2) {
    // 4-unit bands of the position as the G-buffer holds it, relative to the eye (docs/depth.md):
    // position and its gradients. (Adding the eye back would put surfaces at whole multiples of
    // 4 units, such as a floor at y = 0, on the bands' jump, where a rounding flips 0 and 1.)
    color = fract(g.position.xyz * 0.25);
  } else if (td_visMode == 3) {
    color = g.albedo;
  } else if (td_visMode == 4) {
    // Lit orange, pbr green (brighter with metallic), unlit blue.
    vec3 hue = g.model == TD_MODEL_LIT ? vec3(0.9, 0.55, 0.1)
             : g.model == TD_MODEL_PBR ? vec3(0.3, 0.85, 0.35) : vec3(0.2, 0.5, 0.95);
    color = hue * (0.4 + 0.6 * g.specular);
  } else if (td_visMode == 5) {
    color = vec3(ao);
  } else if (g.model == TD_MODEL_UNLIT) {
    color = g.albedo;
  } else {
    TdSurface s;
    s.position = g.position.xyz;
    s.normal = g.normal;
    s.toEye = td_safeNormalize(td_cameraPosition.xyz - g.position.xyz, g.normal);
    s.albedo = g.albedo;
    s.ambient = vec3(1.0);
    s.specular = vec3(g.specular);
    s.shininess = g.position.w;
    s.receivesShadows = g.receivesShadows;
#ifdef TD_PBR_MODEL
    // Metallic-roughness pixels (the frame draws pbr materials): metallic where Phong keeps its
    // specular level, roughness where it keeps its shininess.
    s.pbr = g.model == TD_MODEL_PBR;
    s.metallic = g.specular;
    s.roughness = td_pbrRoughness(g.position.w);
#endif
    vec3 ambient, direct;
    td_shadeAllSplit(s, ambient, direct);
#ifdef TD_PBR_MODEL
    // The lights' ambient colours summed are the sky's radiance; the occlusion texture and AO
    // darken only that.
    if (s.pbr) ambient = td_pbrAmbient(s, ambient) * g.occlusion;
#endif
    color = ambient * ao + direct + g.emissive;
  }
  // Visualisations are data, not light: shown as stored, without the sRGB encode.
#ifdef TD_LINEAR_OUTPUT
  o_color = vec4(td_outputColor(color), 1.0);
#else
  o_color = vec4(td_visMode == 0 ? td_outputColor(color) : clamp(color, 0.0, 1.0), 1.0);
#endif
}
