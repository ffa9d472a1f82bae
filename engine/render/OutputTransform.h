#pragma once
#include <glm/glm.hpp>

#include "OutputSettings.h"

namespace td {

// The output transform on the CPU, as shaders_es/common.glsl does it on the GPU: for clear
// colours (the background where nothing is drawn) and as the tests' reference.
float encodeSrgb(float linear);  // exact sRGB curve of a value clamped to [0, 1]; NaN gives 0
glm::vec3 toneMap(glm::vec3 c, ToneMap t);
// exposure x linear, tone mapped, clamped and encoded; non-finite channels become 0.
glm::vec3 outputTransform(glm::vec3 linear, const OutputSettings& s);
// The same before the encode: the picture's light in [0, 1] (TD_OUTPUT_DISPLAY_LINEAR).
glm::vec3 displayLight(glm::vec3 linear, const OutputSettings& s);
// The exposure as the shaders get it: finite and in [0, kMaxExposure] (1 for NaN).
float safeExposure(float exposure);

}  // namespace td
