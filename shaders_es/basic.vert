// Basic shader: position to clip space, UV passed through.
#include "frame.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 2) in vec2 a_uv;

out vec2 v_uv;
#ifdef TD_GBUFFER
layout(location = 1) in vec3 a_normal;
out vec3 v_worldPos;
out vec3 v_normal;
#endif

void main() {
  v_uv = a_uv;
  vec4 world = td_model * vec4(a_position, 1.0);
#ifdef TD_GBUFFER
  v_worldPos = world.xyz;
  v_normal = td_normalMatrix * a_normal;
#endif
  gl_Position = td_viewProjection * world;
}
