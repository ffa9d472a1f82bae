#pragma once
// The walk down the generated city's street that occlusion culling is measured on, and the
// per-frame error it is measured by: shared by teardrop-occlusion-bench (occlusion_walk.cpp)
// and the report's occlusion section (report/OcclusionSection.cpp), so both measure the same.
#include <algorithm>
#include <cmath>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>

#include "core/Image.h"
#include "core/JsonReader.h"

namespace td::bench {

// From the view's eye, `step` units a frame along the view's heading (levelled), turning
// ±25 degrees on a 4-second (240-frame) sine so side streets come into view and go.
// `lookAhead` and `lookDown` place the target: ahead on the turned heading, and below the eye
// (0 for the street's level gaze).
struct CityWalk {
  glm::vec3 eye{0.0f}, forward{0.0f, 0.0f, -1.0f};
  float step = 0.15f;  // 9 units a second at 60 fps: a run
  float lookAhead = 10.0f, lookDown = 0.0f;
  glm::vec3 at(int k) const { return eye + forward * (step * float(k)); }
  glm::vec3 target(int k) const {
    const float yaw = glm::radians(25.0f) * std::sin(glm::two_pi<float>() * float(k) / 240.0f);
    const glm::vec3 f(forward.x * std::cos(yaw) - forward.z * std::sin(yaw), 0.0f,
                      forward.x * std::sin(yaw) + forward.z * std::cos(yaw));
    return at(k) + f * lookAhead - glm::vec3(0.0f, lookDown, 0.0f);
  }
};

// The walk from the street camera gen-city writes (city.view.json: {"eye", "target"}).
inline bool readCityWalk(const std::string& viewPath, CityWalk& walk, std::string& error) {
  JsonValue v;
  if (!readJsonFile(viewPath, v, error)) return false;  // names the file (run gen-city into it)
  const JsonValue& eye = v.get("eye");
  const JsonValue& target = v.get("target");
  if (eye.size() != 3 || target.size() != 3)
    return error = viewPath + ": expected {\"eye\": [x,y,z], \"target\": [x,y,z]}", false;
  const glm::vec3 e(float(eye[0].asNumber()), float(eye[1].asNumber()), float(eye[2].asNumber()));
  const glm::vec3 t(float(target[0].asNumber()), float(target[1].asNumber()), float(target[2].asNumber()));
  walk.eye = e;
  walk.forward = glm::normalize(glm::vec3(t.x - e.x, 0.0f, t.z - e.z));
  return true;
}

// The share of pixels whose colour differs in any channel (alpha aside) between two frames of
// the same size: a chunk drawn a frame late shows as such pixels.
inline double differingPixelShare(const Image& a, const Image& b) {
  const size_t n = std::min(a.pixels.size(), b.pixels.size()) / 4;
  if (n == 0) return 0.0;
  size_t wrong = 0;
  for (size_t p = 0; p < n * 4; p += 4)
    wrong += a.pixels[p] != b.pixels[p] || a.pixels[p + 1] != b.pixels[p + 1] || a.pixels[p + 2] != b.pixels[p + 2];
  return double(wrong) / double(n);
}

}  // namespace td::bench
