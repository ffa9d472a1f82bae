// Glyph coverage from the atlas (one channel) as opacity; colour in linear RGB.
#include "common.glsl"

in vec2 v_uv;
in vec4 v_color;

uniform sampler2D td_atlas;

layout(location = 0) out vec4 o_color;

void main() {
  float coverage = texture(td_atlas, v_uv).r;
  // Over the finished picture: a UI colour, encoded only (no exposure or tone map).
  o_color = vec4(td_encodeSrgb(clamp(v_color.rgb, 0.0, 1.0)), v_color.a * coverage);
}
