// Basic shader (thesis 4.2, codes 2 and 3): a flat colour, or a texture modulated by it.
#include "common.glsl"

in vec2 v_uv;

uniform vec3 u_color;
#ifdef TD_TEXTURED
uniform sampler2D u_texture;
#endif

layout(location = 0) out vec4 o_color;

void main() {
  vec3 color = u_color;
#ifdef TD_TEXTURED
  color *= texture(u_texture, v_uv).rgb;
#endif
  o_color = vec4(td_outputColor(color), 1.0);
}
