#pragma once
#include <cstdint>

#include <glm/glm.hpp>

#include "GpuMemory.h"
#include "ShadowCascades.h"

namespace td {

constexpr int kMaxLights = 64;  // lights in the per-frame block

// One light as the shaders see it (std140: four vec4s).
struct GpuLight {
  glm::vec4 position;  // w = 0: xyz is the direction towards the light; w = 1: a position
  glm::vec4 diffuse;   // rgb: colour x intensity; a: range (point lights)
  glm::vec4 specular;  // rgb: colour x intensity; a: 1 when the light asks for shadows (CPU only)
  glm::vec4 ambient;   // rgb: colour x intensity
};

// The per-frame uniform block `TdFrame` (shaders_es/frame.glsl), in std140 layout: every member
// is a vec4 or a mat4, so the C++ and GLSL layouts agree without padding rules.
struct GpuFrameBlock {
  glm::mat4 view;
  glm::mat4 projection;
  glm::mat4 viewProjection;
  glm::mat4 inverseViewProjection;
  glm::vec4 cameraPosition;
  glm::ivec4 lightCount;  // x: number of lights in use
  // Sun shadows (shaders_es/shadow.glsl), read only by TD_SHADOWS programs; light 0 casts.
  // Per cascade: world to shadow-map atlas (xy) and depth (z), all in [0, 1].
  glm::mat4 shadowMatrix[kMaxShadowCascades];
  glm::vec4 shadowSplits;        // view distance at which each cascade ends
  glm::vec4 shadowNormalOffset;  // per cascade: how far receivers move along their normal
  glm::vec4 shadowParams;        // x: cascades, y: 1 / atlas width, z: 1 / atlas height
  glm::vec4 output;              // x: exposure (OutputSettings)
  GpuLight lights[kMaxLights];
};
static_assert(sizeof(GpuFrameBlock) == 4 * 64 + 16 + 16 + kMaxShadowCascades * 64 + 4 * 16 + kMaxLights * 64,
              "std140 layout");

// Owns the uniform buffer for TdFrame: written once per frame, read by every program.
class FrameUniforms {
 public:
  explicit FrameUniforms(GpuMemory& memory);
  ~FrameUniforms();
  FrameUniforms(const FrameUniforms&) = delete;
  FrameUniforms& operator=(const FrameUniforms&) = delete;
  // Uploads `block` (only its used lights) and binds it to the frame binding point.
  void upload(const GpuFrameBlock& block);
  uint64_t uploads() const { return uploads_; }

 private:
  unsigned buffer_ = 0;
  GpuMemory& memory_;
  uint64_t uploads_ = 0;
};

}  // namespace td
