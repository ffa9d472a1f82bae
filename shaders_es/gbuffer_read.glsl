// Reading the G-buffer written through gbuffer.glsl, at a pixel.
#include "frame.glsl"
uniform highp usampler2D td_gbufferPacked;
#ifdef TD_GBUFFER_COMPACT
uniform highp sampler2D td_gbufferDepth;  // positions are reconstructed from depth
#elif defined(TD_GBUFFER_POSITION_BITS)
uniform highp usampler2D td_gbufferPosition;
#else
uniform highp sampler2D td_gbufferPosition;
#endif

#ifdef TD_GBUFFER_COMPACT
// A pixel's centre and its stored depth back to clip space (for the inverse view-projection).
// Reversed depth (TD_DEPTH_REVERSED, DepthMode) is clip depth in [0, 1] as stored, near at 1
// and the background cleared to 0; standard depth maps [0, 1] to [-1, 1], background at 1.
vec4 td_clipFromDepth(ivec2 p, vec2 size, float depth) {
#ifdef TD_DEPTH_REVERSED
  float z = depth;
#else
  float z = depth * 2.0 - 1.0;
#endif
  return vec4((vec2(p) + 0.5) / size * 2.0 - 1.0, z, 1.0);
}
bool td_depthIsSurface(float depth) {
#ifdef TD_DEPTH_REVERSED
  return depth > 0.0;
#else
  return depth < 1.0;
#endif
}
#endif

struct TdGSample {
  uint model;
  float receivesShadows;  // 0 where the surface's object does not receive shadows
  vec3 albedo, normal, emissive;
  float specular;  // Phong's specular level; metallic for TD_MODEL_PBR
  float occlusion;  // TD_MODEL_PBR: the occlusion texture's value (5 bits); else 1
  vec4 position;  // world xyz, shininess (TD_MODEL_PBR: perceptual roughness)
};

TdGSample td_readGBuffer(ivec2 p) {
  uvec4 g = texelFetch(td_gbufferPacked, p, 0);
  TdGSample s;
  s.model = g.w & TD_MODEL_MASK;
  s.occlusion = s.model == TD_MODEL_PBR ? float((g.w >> 2) & 31u) / 31.0 : 1.0;
  s.receivesShadows = (g.w & TD_MODEL_NO_SHADOWS) == 0u ? 1.0 : 0.0;
  vec2 a = unpackHalf2x16(g.x), b = unpackHalf2x16(g.y), c = unpackHalf2x16(g.z);
  s.albedo = vec3(a, b.x);
#ifdef TD_GBUFFER_COMPACT
  s.normal = td_octDecode(unpackSnorm2x16(g.z));
#else
  s.normal = td_safeNormalize(vec3(b.y, c), vec3(0.0, 1.0, 0.0));
#endif
  s.specular = float((g.w >> 8) & 255u) / 255.0;
  s.emissive = vec3(float((g.w >> 27) & 31u) / 31.0, float((g.w >> 21) & 63u) / 63.0,
                    float((g.w >> 16) & 31u) / 31.0);
#ifdef TD_GBUFFER_COMPACT
  // Pixel centre and stored depth back to clip space, then through the inverse projection.
  vec2 size = vec2(textureSize(td_gbufferPacked, 0));
  float depth = texelFetch(td_gbufferDepth, p, 0).r;
  vec4 world = td_inverseViewProjection * td_clipFromDepth(p, size, depth);
  s.position = vec4(world.xyz / world.w, b.y);
#elif defined(TD_GBUFFER_POSITION_BITS)
  s.position = uintBitsToFloat(texelFetch(td_gbufferPosition, p, 0));
#else
  s.position = texelFetch(td_gbufferPosition, p, 0);
#endif
  return s;
}

// Only the position (world xyz, w >= 0: shininess) or, where no surface was drawn, w < 0: one
// fetch where td_readGBuffer makes two, for passes that need nothing else (SSAO's samples).
// The renderer clears the position target's w to -1; compact positions come from depth, whose
// clear value (1, or 0 when reversed) marks the background.
vec4 td_readPosition(ivec2 p) {
#ifdef TD_GBUFFER_COMPACT
  vec2 size = vec2(textureSize(td_gbufferDepth, 0));
  float depth = texelFetch(td_gbufferDepth, p, 0).r;
  vec4 world = td_inverseViewProjection * td_clipFromDepth(p, size, depth);
  return vec4(world.xyz / world.w, td_depthIsSurface(depth) ? 0.0 : -1.0);
#elif defined(TD_GBUFFER_POSITION_BITS)
  return uintBitsToFloat(texelFetch(td_gbufferPosition, p, 0));
#else
  return texelFetch(td_gbufferPosition, p, 0);
#endif
}
