// Sun shadows' caster pass: depth only, from the light (SunShadows). td_shadowViewProjection
// is one cascade's; td_model is the object's (compact positions' grid included).
#include "frame.glsl"

layout(location = 0) in vec3 a_position;

uniform mat4 td_shadowViewProjection;

void main() {
  gl_Position = td_shadowViewProjection * (td_model * vec4(a_position, 1.0));
}
