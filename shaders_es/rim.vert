// Rim lighting shares Phong's vertex stage.
#include "phong.vert"
