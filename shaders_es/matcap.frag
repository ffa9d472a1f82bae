// Spherical environment mapping: the reflected eye vector indexes a matcap, an image of a lit
// sphere, with the classic SEM formula m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2).
#include "common.glsl"
#include "gbuffer.glsl"

in vec3 v_viewPos;
in vec3 v_viewNormal;
#ifdef TD_GBUFFER
in vec3 v_worldPos;
in vec3 v_worldNormal;
#endif

uniform sampler2D matcap;

void main() {
  vec3 e = td_safeNormalize(v_viewPos, vec3(0.0, 0.0, -1.0));
  vec3 n = td_safeNormalize(v_viewNormal, vec3(0.0, 0.0, 1.0));
  if (!gl_FrontFacing) n = -n;
  vec3 r = reflect(e, n);
  // m is 0 only for r = (0, 0, -1), a reflection straight away from the eye: clamp it.
  float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
  vec2 uv = r.xy / max(m, 1e-6) + 0.5;
  vec3 c = texture(matcap, uv).rgb;
#ifdef TD_GBUFFER
  vec3 wn = td_safeNormalize(v_worldNormal, vec3(0.0, 1.0, 0.0));
  td_writeGBuffer(c, gl_FrontFacing ? wn : -wn, v_worldPos, 0.0, 1.0, vec3(0.0), TD_MODEL_UNLIT);
#else
  o_color = vec4(td_outputColor(c), 1.0);
#endif
}
