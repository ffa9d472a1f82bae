// Reading the G-buffer written through gbuffer.glsl, at a pixel.
uniform highp usampler2D td_gbufferPacked;
#ifdef TD_GBUFFER_POSITION_BITS
uniform highp usampler2D td_gbufferPosition;
#else
uniform highp sampler2D td_gbufferPosition;
#endif

struct TdGSample {
  uint model;
  vec3 albedo, normal, emissive;
  float specular;
  vec4 position;  // world xyz, shininess
};

TdGSample td_readGBuffer(ivec2 p) {
  uvec4 g = texelFetch(td_gbufferPacked, p, 0);
  TdGSample s;
  s.model = g.w & 255u;
  vec2 a = unpackHalf2x16(g.x), b = unpackHalf2x16(g.y), c = unpackHalf2x16(g.z);
  s.albedo = vec3(a, b.x);
  s.normal = td_safeNormalize(vec3(b.y, c), vec3(0.0, 1.0, 0.0));
  s.specular = float((g.w >> 8) & 255u) / 255.0;
  s.emissive = vec3(float((g.w >> 27) & 31u) / 31.0, float((g.w >> 21) & 63u) / 63.0,
                    float((g.w >> 16) & 31u) / 31.0);
#ifdef TD_GBUFFER_POSITION_BITS
  s.position = uintBitsToFloat(texelFetch(td_gbufferPosition, p, 0));
#else
  s.position = texelFetch(td_gbufferPosition, p, 0);
#endif
  return s;
}
