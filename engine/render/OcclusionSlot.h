#pragma once
#include <cstddef>
#include <cstdint>

#include "assets/MeshData.h"

namespace td {

// One chunk's occlusion state, kept across frames by the occlusion culler (OcclusionCuller).
struct OcclusionSlot {
  unsigned query = 0;
  bool pending = false;        // a query is in flight; its result is not read yet
  bool visible = true;         // the last result (true until one says otherwise)
  uint64_t lastInFrustum = 0;  // the last frame it was inside the frustum
};

// The occlusion culler as the draw list sees it: the decisions, not the queries. The GL
// culler implements it (OcclusionCuller); the draw list's CPU tests give it a fake.
class ChunkOcclusion {
 public:
  virtual ~ChunkOcclusion() = default;
  // Reads the results that have arrived; starts over after a camera jump (`far`: the camera's
  // far distance). `eye` in the frame's space (boxes are given in it), `worldEye` in the world
  // (camera-relative rendering moves the frame's space with the eye: jumps are seen here).
  virtual void beginFrame(const glm::vec3& eye, const glm::dvec3& worldEye, float far) = 0;
  // The chunk's state; `chunks` is the shape's chunk count (fixed for a mesh's lifetime).
  virtual OcclusionSlot& slot(uint64_t meshSerial, size_t shape, size_t shapes, uint32_t chunk,
                              size_t chunks) = 0;
  // Whether the chunk (inside the frustum this frame, `box` in world space) is drawn; false
  // means it is hidden and its box is tested instead (queueBox).
  virtual bool shouldDraw(OcclusionSlot& s, const Bounds& box, float near) = 0;
  virtual void queueBox(OcclusionSlot& s, const Bounds& box) = 0;
  virtual bool restarted() const = 0;  // this frame started over (first frame, camera cut)
  virtual int resultsRead() const = 0;
};

}  // namespace td
