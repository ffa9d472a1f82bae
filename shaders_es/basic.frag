// Basic shader: a flat colour, or a texture modulated by it.
#include "common.glsl"
#include "gbuffer.glsl"

in vec2 v_uv;
#ifdef TD_GBUFFER
in vec3 v_worldPos;
in vec3 v_normal;
#endif

uniform vec3 color;
#ifdef TD_DIFFUSE_MAP
uniform sampler2D diffuseMap;
#endif

void main() {
  vec3 c = color;
#ifdef TD_DIFFUSE_MAP
  c *= texture(diffuseMap, v_uv).rgb;
#endif
#ifdef TD_GBUFFER
  vec3 n = td_safeNormalize(v_normal, vec3(0.0, 1.0, 0.0));
  td_writeGBuffer(c, gl_FrontFacing ? n : -n, v_worldPos, 0.0, 1.0, vec3(0.0), TD_MODEL_UNLIT);
#else
  o_color = vec4(td_outputColor(c), 1.0);
#endif
}
