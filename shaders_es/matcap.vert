// Spherical environment mapping (thesis 4.2, code 7): view-space position and normal; the
// lookup itself is per fragment, which keeps the reflection smooth on coarse meshes.
#include "frame.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

out vec3 v_viewPos;
out vec3 v_viewNormal;

void main() {
  vec4 view = td_view * (td_model * vec4(a_position, 1.0));
  v_viewPos = view.xyz;
  v_viewNormal = mat3(td_view) * (td_normalMatrix * a_normal);
  gl_Position = td_projection * view;
}
