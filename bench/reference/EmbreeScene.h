#pragma once
// A triangle soup as an Embree scene, for the report's ray-traced references (ambient
// occlusion, sun visibility): the primary ray through a pixel centre, and occlusion rays.
#include <functional>
#include <string>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include "AoReference.h"

namespace td {

class EmbreeScene {
 public:
  EmbreeScene() = default;
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  bool build(const TriangleSoup& soup, std::string& error);
  // The surface the rasteriser would show at pixel (x, y) of a width x height picture (row 0
  // at the top) under the inverse of its view-projection: the point and the geometric normal
  // turned to face the camera. False where the ray meets nothing.
  bool primaryHit(const glm::mat4& inverseViewProjection, int x, int y, int width, int height,
                  glm::vec3& point, glm::vec3& normal) const;
  // Whether anything lies along `dir` (unit) from `origin` within `length`.
  bool occluded(const glm::vec3& origin, const glm::vec3& dir, float length) const;

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

// Calls row(y) for every y in [0, height) on `threads` threads (0: one per core), each taking
// the next row from a shared counter: what both references do per pixel row.
void forEachRow(int height, int threads, const std::function<void(int y)>& row);

}  // namespace td
