// Deferred lighting (thesis 2.4.1, MainDeferredRenderer's second pass): reads the G-buffer at
// this pixel and shades it with every light of the frame, or shows one of its channels.
#include "common.glsl"
#include "gbuffer.glsl"
#include "lighting.glsl"

uniform highp usampler2D td_gbufferPacked;
#ifdef TD_GBUFFER_POSITION_BITS
uniform highp usampler2D td_gbufferPosition;
#else
uniform highp sampler2D td_gbufferPosition;
#endif
uniform int td_visMode;  // 0 lit, 1 normals, 2 positions, 3 albedo, 4 material
uniform vec3 td_background;


void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  uvec4 g = texelFetch(td_gbufferPacked, p, 0);
  uint model = g.w & 255u;
  if (model == TD_MODEL_BACKGROUND) {
    o_color = vec4(td_outputColor(td_visMode == 0 ? td_background : vec3(0.0)), 1.0);
    return;
  }
  vec2 a = unpackHalf2x16(g.x), b = unpackHalf2x16(g.y), c = unpackHalf2x16(g.z);
  vec3 albedo = vec3(a, b.x);
  vec3 normal = td_safeNormalize(vec3(b.y, c), vec3(0.0, 1.0, 0.0));
#ifdef TD_GBUFFER_POSITION_BITS
  vec4 position = uintBitsToFloat(texelFetch(td_gbufferPosition, p, 0));
#else
  vec4 position = texelFetch(td_gbufferPosition, p, 0);
#endif
  float specular = float((g.w >> 8) & 255u) / 255.0;
  vec3 emissive = vec3(float((g.w >> 27) & 31u) / 31.0, float((g.w >> 21) & 63u) / 63.0,
                       float((g.w >> 16) & 31u) / 31.0);

  vec3 color;
  if (td_visMode == 1) {
    color = normal * 0.5 + 0.5;
  } else if (td_visMode == 2) {
    color = fract(position.xyz * 0.25);  // 4-unit bands: position and its gradients
  } else if (td_visMode == 3) {
    color = albedo;
  } else if (td_visMode == 4) {
    color = model == TD_MODEL_LIT ? vec3(0.9, 0.55, 0.1) : vec3(0.2, 0.5, 0.95);
    color *= 0.4 + 0.6 * specular;
  } else if (model == TD_MODEL_UNLIT) {
    color = albedo;
  } else {
    TdSurface s;
    s.position = position.xyz;
    s.normal = normal;
    s.toEye = td_safeNormalize(td_cameraPosition.xyz - position.xyz, normal);
    s.albedo = albedo;
    s.ambient = vec3(1.0);
    s.specular = vec3(specular);
    s.shininess = position.w;
    color = td_shadeAll(s) + emissive;
  }
  // Visualisations are data, not light: shown as stored, without the sRGB encode.
#ifdef TD_LINEAR_OUTPUT
  o_color = vec4(td_outputColor(color), 1.0);
#else
  o_color = vec4(td_visMode == 0 ? td_outputColor(color) : clamp(color, 0.0, 1.0), 1.0);
#endif
}
