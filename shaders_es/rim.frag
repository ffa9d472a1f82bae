// Rim lighting: Phong plus a glow where the surface turns away from the eye.
#define TD_RIM 1
#include "phong.frag"
