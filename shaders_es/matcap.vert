// Spherical environment mapping: view-space position and normal; the
// lookup itself is per fragment, which keeps the reflection smooth on coarse meshes.
#include "frame.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

out vec3 v_viewPos;
out vec3 v_viewNormal;
#ifdef TD_GBUFFER
out vec3 v_worldPos;
out vec3 v_worldNormal;
#endif

void main() {
  vec4 world = td_model * vec4(a_position, 1.0);
#ifdef TD_GBUFFER
  v_worldPos = world.xyz;
  v_worldNormal = td_normalMatrix * a_normal;
#endif
  vec4 view = td_view * world;
  v_viewPos = view.xyz;
  v_viewNormal = mat3(td_view) * (td_normalMatrix * a_normal);
  gl_Position = td_projection * view;
}
