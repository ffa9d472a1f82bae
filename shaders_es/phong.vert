// Phong shader, in world space so any number of lights can share it.
#include "frame.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec4 a_tangent;

out vec3 v_worldPos;
out vec3 v_normal;
out vec2 v_uv;
#ifdef TD_NORMAL_MAP
out vec4 v_tangent;  // xyz: world tangent (follows the surface: model matrix); w: handedness
#endif

void main() {
  vec4 world = td_model * vec4(a_position, 1.0);
  v_worldPos = world.xyz;
  v_normal = td_normalMatrix * a_normal;
  v_uv = a_uv;
#ifdef TD_NORMAL_MAP
  v_tangent = vec4(mat3(td_model) * a_tangent.xyz, a_tangent.w);
#endif
  gl_Position = td_viewProjection * world;
}
