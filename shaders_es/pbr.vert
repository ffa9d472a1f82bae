// Metallic-roughness shares Phong's vertex stage: world position, normal, uv, and the tangent
// where a normal map is sampled (TD_NORMAL_MAP).
#include "phong.vert"
