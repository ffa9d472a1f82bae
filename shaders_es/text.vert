// GuiText glyph quads: pixel positions (y down from the top-left) to clip space.
layout(location = 0) in vec2 a_position;
layout(location = 2) in vec2 a_uv;
layout(location = 4) in vec4 a_color;

uniform vec2 td_viewportSize;

out vec2 v_uv;
out vec4 v_color;

void main() {
  v_uv = a_uv;
  v_color = a_color;
  vec2 ndc = a_position / max(td_viewportSize, vec2(1.0)) * 2.0 - 1.0;
  gl_Position = vec4(ndc.x, -ndc.y, 0.0, 1.0);
}
