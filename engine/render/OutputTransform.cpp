#include "OutputTransform.h"

#include <algorithm>
#include <cmath>

namespace td {

float encodeSrgb(float c) {
  c = std::clamp(std::isfinite(c) ? c : 0.0f, 0.0f, 1.0f);
  return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

glm::vec3 toneMap(glm::vec3 c, ToneMap t) {
  switch (t) {
    case ToneMap::None: return c;
    case ToneMap::Neutral: {
      const float x = std::min({c.r, c.g, c.b});
      const float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
      c -= offset;
      const float peak = std::max({c.r, c.g, c.b});
      const float start = 0.76f, d = 0.24f;
      if (peak < start) return c;
      const float newPeak = 1.0f - d * d / (peak + d - start);
      c *= newPeak / peak;
      const float g = 1.0f - 1.0f / (0.15f * (peak - newPeak) + 1.0f);
      return glm::mix(c, glm::vec3(newPeak), g);
    }
    case ToneMap::Aces: return (c * (2.51f * c + 0.03f)) / (c * (2.43f * c + 0.59f) + 0.14f);
  }
  return c;
}

float safeExposure(float exposure) {
  if (std::isnan(exposure)) return 1.0f;
  return std::clamp(exposure, 0.0f, kMaxExposure);
}

glm::vec3 displayLight(glm::vec3 linear, const OutputSettings& s) {
  for (int i = 0; i < 3; ++i) linear[i] = std::isfinite(linear[i]) ? std::max(linear[i], 0.0f) : 0.0f;
  return glm::clamp(toneMap(linear * safeExposure(s.exposure), s.toneMap), 0.0f, 1.0f);
}

glm::vec3 outputTransform(glm::vec3 linear, const OutputSettings& s) {
  const glm::vec3 c = displayLight(linear, s);
  return {encodeSrgb(c.r), encodeSrgb(c.g), encodeSrgb(c.b)};
}

}  // namespace td
