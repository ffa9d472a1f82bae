// Occlusion test boxes: a chunk's bounding box, corners from gl_VertexID (no buffers), drawn
// with colour and depth writes off inside an occlusion query (OcclusionCuller).
#include "frame.glsl"

uniform vec3 td_boxMin;
uniform vec3 td_boxMax;

// 12 triangles; corner bits: 1 = +x, 2 = +y, 4 = +z.
const int kCorners[36] = int[36](0, 2, 1, 1, 2, 3,  4, 5, 6, 5, 7, 6,  0, 1, 4, 1, 5, 4,
                                 2, 6, 3, 3, 6, 7,  0, 4, 2, 2, 4, 6,  1, 3, 5, 3, 7, 5);

void main() {
  int c = kCorners[gl_VertexID];
  vec3 corner = vec3(float(c & 1), float((c >> 1) & 1), float((c >> 2) & 1));
  gl_Position = td_viewProjection * vec4(mix(td_boxMin, td_boxMax, corner), 1.0);
}
