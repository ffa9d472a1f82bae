#pragma once
#include <cmath>
#include <optional>

#include <glm/glm.hpp>

#include "Component.h"
#include "assets/MeshData.h"
#include "render/RenderSettings.h"

namespace td {

// Perspective camera with the original defaults (docs/history.md): 45 degree vertical field of
// view, near 0.1, far 1000, aspect from the render target (setAspect is called by the renderer each frame).
class Camera final : public Component {
 public:
  using Component::Component;

  float fieldOfView() const { return fovDegrees_; }
  float aspect() const { return aspect_; }
  float nearPlane() const { return near_; }
  float farPlane() const { return far_; }
  // Vertical, degrees; drawn clamped to (0, 180). NaN or infinity is ignored.
  void setFieldOfView(float degrees) {
    if (std::isfinite(degrees)) fovDegrees_ = degrees;
  }
  // Kept 0 < near < far (near >= 1e-6, far > near); a NaN or infinite plane is ignored.
  void setClipPlanes(float nearPlane, float farPlane);
  // Near and far fitted to `bounds` (world space) from where the camera stands: far just past
  // the farthest corner, near kFitNearRatio of it (10^-4: the report's depth section finds no
  // z-fighting there in either depth mode). Empty bounds change nothing.
  static constexpr float kFitNearRatio = 1e-4f;
  void fitClipPlanes(const Bounds& bounds);
  // Refit every frame to what the scene draws (the renderer calls fitClipPlanes before the
  // frame's projection), so walking to the edge of a scene and turning back never clips it.
  // The web viewer's cameras do (setCamera, streetView); a camera placed by hand keeps its planes.
  bool clipPlanesFollowView = false;
  // A 0-height target keeps the previous aspect: 0 or infinity would poison the projection.
  void setAspectFromSize(int width, int height);

  // This camera's renderer and view, when it wants other than the engine's (a debug camera
  // showing normals, say). Unset: the engine's options decide.
  std::optional<RenderPath> renderPath;
  std::optional<VisMode> visMode;

  // GL's standard projection: clip depth in [-1, 1], the near plane at -1.
  glm::mat4 projectionMatrix() const;
  // With `reversedDepth`: clip depth in [0, 1] (clip control), the near plane at 1 and the far
  // plane at 0 (DepthMode). x and y are those of the standard projection.
  glm::mat4 projectionMatrix(bool reversedDepth) const;
  // With `infiniteFar`: nothing is clipped for distance (--far-plane infinite). Reversed, depth
  // is exactly near / distance, reaching 0 only at infinity; standard, the far plane sits a
  // hair inside clip depth 1 (kInfiniteFarEpsilon) so that the farthest surfaces still pass
  // GL_LESS against the cleared 1. farPlane() then bounds only what shadows and the occlusion
  // culler consider, not what is drawn.
  static constexpr float kInfiniteFarEpsilon = 1.0f / (1 << 20);
  glm::mat4 projectionMatrix(bool reversedDepth, bool infiniteFar) const;
  glm::mat4 viewMatrix() const;  // inverse of the owner's world matrix (without scale)

 private:
  float fovDegrees_ = 45.0f;
  float aspect_ = 16.0f / 9.0f;
  float near_ = 0.1f;
  float far_ = 1000.0f;
};

}  // namespace td
