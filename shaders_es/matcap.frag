// Spherical environment mapping: the reflected eye vector indexes a matcap, an image of a lit
// sphere, with the classic SEM formula m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2).
#include "common.glsl"

in vec3 v_viewPos;
in vec3 v_viewNormal;

uniform sampler2D matcap;

layout(location = 0) out vec4 o_color;

void main() {
  vec3 e = td_safeNormalize(v_viewPos, vec3(0.0, 0.0, -1.0));
  vec3 n = td_safeNormalize(v_viewNormal, vec3(0.0, 0.0, 1.0));
  if (!gl_FrontFacing) n = -n;
  vec3 r = reflect(e, n);
  // m is 0 only for r = (0, 0, -1), a reflection straight away from the eye: clamp it.
  float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
  vec2 uv = r.xy / max(m, 1e-6) + 0.5;
  o_color = vec4(td_outputColor(texture(matcap, uv).rgb), 1.0);
}
