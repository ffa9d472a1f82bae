// Engine uniforms (the td_ prefix): one block per frame, shared by every program, plus the
// few values that change per draw. Materials never set these.
#define TD_MAX_LIGHTS 64

struct TdLight {
  vec4 position;  // w = 0: xyz = direction towards the light; w = 1: position
  vec4 diffuse;   // rgb = colour x intensity, a = range
  vec4 specular;
  vec4 ambient;
};

layout(std140) uniform TdFrame {
  mat4 td_view;
  mat4 td_projection;
  mat4 td_viewProjection;
  mat4 td_inverseViewProjection;  // clip to world: positions from depth (compact G-buffer)
  vec4 td_cameraPosition;
  ivec4 td_lightCount;
  mat4 td_shadowMatrix[4];     // sun shadows (shadow.glsl): world to atlas uv and depth
  vec4 td_shadowSplits;        // view distance each cascade ends at
  vec4 td_shadowNormalOffset;  // per cascade, world units along the receiver's normal
  vec4 td_shadowParams;        // x: cascades, y: 1 / atlas width, z: 1 / atlas height
  vec4 td_output;              // x: exposure (td_outputColor in common.glsl)
  TdLight td_lights[TD_MAX_LIGHTS];
};

uniform mat4 td_model;
uniform mat3 td_normalMatrix;
uniform float td_ignoresShadows;  // 1: no shadow falls on this object (receive_shadows off)
