// Basic shader (thesis 4.2, codes 2 and 3): a flat colour, or a texture modulated by it.
#include "common.glsl"

in vec2 v_uv;

uniform vec3 color;
#ifdef TD_DIFFUSE_MAP
uniform sampler2D diffuseMap;
#endif

layout(location = 0) out vec4 o_color;

void main() {
  vec3 c = color;
#ifdef TD_DIFFUSE_MAP
  c *= texture(diffuseMap, v_uv).rgb;
#endif
  o_color = vec4(td_outputColor(c), 1.0);
}
