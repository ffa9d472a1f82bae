// The output pass: the linear scene colour (RGBA16F, or SRGB8_ALPHA8 where half floats do not
// render, which the sampler decodes back to linear) through the output transform (exposure,
// tone map, sRGB encode: td_outputColor) into the picture.
#include "common.glsl"

uniform sampler2D td_sceneColor;

layout(location = 0) out vec4 o_color;

void main() {
  o_color = vec4(td_outputColor(texelFetch(td_sceneColor, ivec2(gl_FragCoord.xy), 0).rgb), 1.0);
}
