// Fragment outputs of every material shader. Forward: one sRGB (or linear) colour. Deferred
// (TD_GBUFFER): the surface goes to the G-buffer instead, in the packed layout:
//   packed.x = half(albedo.r, albedo.g)     packed.y = half(albedo.b, normal.x)
//   packed.z = half(normal.y, normal.z)     packed.w = model (| no-shadows bit) | specular << 8 | emissive565 << 16
//   position = (world xyz, shininess), RGBA32F or RGBA16F; RGBA32UI as raw float bits
//   (TD_GBUFFER_POSITION_BITS) where no float target is colour-renderable.
// The compact layout (TD_GBUFFER_COMPACT) has no position target (positions come back from
// the depth buffer) and stores the normal octahedrally in 2 x 16 bits:
//   packed.x = half(albedo.r, albedo.g)     packed.y = half(albedo.b, shininess)
//   packed.z = snorm16(octahedral normal)   packed.w as above
// Metallic-roughness (pbr.frag) keeps metallic in the specular byte, perceptual roughness where
// Phong keeps its shininess, and its occlusion texture's value in bits 2-6 of the model byte
// (5 bits: it scales only the ambient light). docs/gbuffer.md has the table.
//   packed.w = model (bits 0-1) | occlusion5 << 2 (pbr) | no-shadows bit 7 | ...
#define TD_MODEL_BACKGROUND 0u
#define TD_MODEL_UNLIT 1u
#define TD_MODEL_LIT 2u
#define TD_MODEL_PBR 3u
#define TD_MODEL_MASK 3u
// Flag bit of the model byte: no shadow falls on this surface (td_ignoresShadows).
#define TD_MODEL_NO_SHADOWS 128u

// Octahedral normal encoding (Cigolle et al. 2014): the unit sphere folded onto a square.
vec2 td_octEncode(vec3 n) {
  n /= (abs(n.x) + abs(n.y) + abs(n.z));
  vec2 e = n.xy;
  if (n.z < 0.0) e = (1.0 - abs(n.yx)) * vec2(e.x >= 0.0 ? 1.0 : -1.0, e.y >= 0.0 ? 1.0 : -1.0);
  return e;
}
vec3 td_octDecode(vec2 e) {
  vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
  float t = max(-n.z, 0.0);
  n.xy += vec2(n.x >= 0.0 ? -t : t, n.y >= 0.0 ? -t : t);
  return normalize(n);
}

#ifdef TD_GBUFFER
layout(location = 0) out uvec4 o_packed;
#ifndef TD_GBUFFER_COMPACT
#ifdef TD_GBUFFER_POSITION_BITS
layout(location = 1) out uvec4 o_position;
#else
layout(location = 1) out vec4 o_position;
#endif
#endif

// Emissive (unlit colour added to the light, e.g. a rim glow) in 5-6-5 bits: enough for a
// glow, and it keeps the packed target at four words.
void td_writeGBuffer(vec3 albedo, vec3 normal, vec3 worldPos, float specularLevel,
                     float shininess, vec3 emissive, uint model) {
  vec3 a = clamp(albedo, vec3(0.0), vec3(65504.0));
  o_packed.x = packHalf2x16(a.rg);
#ifdef TD_GBUFFER_COMPACT
  o_packed.y = packHalf2x16(vec2(a.b, min(shininess, 65504.0)));
  o_packed.z = packSnorm2x16(td_octEncode(td_safeNormalize(normal, vec3(0.0, 1.0, 0.0))));
#else
  o_packed.y = packHalf2x16(vec2(a.b, normal.x));
  o_packed.z = packHalf2x16(normal.yz);
#endif
  uint spec = uint(clamp(specularLevel, 0.0, 1.0) * 255.0 + 0.5);
  uvec3 e = uvec3(clamp(emissive, vec3(0.0), vec3(1.0)) * vec3(31.0, 63.0, 31.0) + 0.5);
  o_packed.w = model | (spec << 8) | (e.b << 16) | (e.g << 21) | (e.r << 27);
#ifndef TD_GBUFFER_COMPACT
  // w >= 0 marks a surface (td_readPosition): the background is cleared to w = -1.
#ifdef TD_GBUFFER_POSITION_BITS
  o_position = uvec4(floatBitsToUint(worldPos), floatBitsToUint(max(shininess, 0.0)));
#else
  o_position = vec4(worldPos, max(shininess, 0.0));
#endif
#endif
}

// A metallic-roughness surface: metallic in 8 bits, roughness as the shininess is kept (float32,
// or half float in the compact layout and the RGBA16F fallback), occlusion in 5 bits.
void td_writeGBufferPbr(vec3 baseColor, vec3 normal, vec3 worldPos, float metallic, float roughness,
                        float occlusion, vec3 emissive, uint flags) {
  uint o = uint(clamp(occlusion, 0.0, 1.0) * 31.0 + 0.5);
  td_writeGBuffer(baseColor, normal, worldPos, metallic, roughness, emissive, TD_MODEL_PBR | (o << 2) | flags);
}
#else
layout(location = 0) out vec4 o_color;
#endif
