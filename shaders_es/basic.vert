// Basic shader (thesis 4.2, code 1): position to clip space, UV passed through.
#include "frame.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 2) in vec2 a_uv;

out vec2 v_uv;

void main() {
  v_uv = a_uv;
  gl_Position = td_viewProjection * (td_model * vec4(a_position, 1.0));
}
