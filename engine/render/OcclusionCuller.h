#pragma once
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

#include "OcclusionSlot.h"
#include "platform/Capabilities.h"

namespace td {

class Shader;

// Hides mesh chunks that the last frame's occlusion queries found covered by nearer ones.
//
// Each chunk that is drawn is drawn inside a query; each chunk believed hidden is not drawn,
// but its bounding box is tested against the depth buffer after everything else (a query
// with colour and depth writes off). Results are read a frame or more later, never waited
// for, so a chunk that comes into view behind a corner appears one frame late (the approach
// of Unreal's hardware occlusion queries). What limits that error:
//   - a chunk without a recent result (new, or outside the frustum last frame) is drawn;
//   - a chunk whose box holds the eye or crosses the near plane is drawn;
//   - a camera that moved more than `jumpFraction` of its far distance starts over.
// A still camera converges in two frames to exactly the picture without culling; the error
// while moving is measured in tests (OcclusionTest) and docs/occlusion.md.
class OcclusionCuller final : public ChunkOcclusion {
 public:
  explicit OcclusionCuller(const platform::Capabilities& caps);
  ~OcclusionCuller();
  OcclusionCuller(const OcclusionCuller&) = delete;
  OcclusionCuller& operator=(const OcclusionCuller&) = delete;

  using Slot = OcclusionSlot;

  // Reads the results that have arrived; starts over after a camera jump. `far` is the
  // camera's far distance.
  void beginFrame(const glm::vec3& eye, const glm::dvec3& worldEye, float far) override;
  // The chunk's state; `chunks` is the shape's chunk count (fixed for a mesh's lifetime).
  Slot& slot(uint64_t meshSerial, size_t shape, size_t shapes, uint32_t chunk, size_t chunks) override;
  // Whether the chunk (inside the frustum this frame, `box` in world space) is drawn; false
  // means it is hidden and should be tested with queueBox().
  bool shouldDraw(Slot& s, const Bounds& box, float near) override;
  // Wrap one chunk's draw in a query when none is in flight for it.
  bool beginDrawQuery(Slot& s);
  void endDrawQuery();
  // A hidden chunk's box, tested by drawBoxes() when no query is in flight for it.
  void queueBox(Slot& s, const Bounds& box) override;
  // Tests the queued boxes against the current depth buffer with `program`
  // (occlusion_box: td_boxMin/td_boxMax uniforms, 36 vertices from gl_VertexID, drawn with
  // `vao` bound). Restores colour/depth writes, culling and depth function.
  // `reversedDepth`: the frame's depth is reversed (DepthMode), nearer is greater.
  int drawBoxes(const Shader& program, unsigned vao, bool reversedDepth);
  // Drops the state of meshes not drawn for a while (their queries are deleted).
  void endFrame();
  static constexpr uint64_t kForgetAfterFrames = 300;

  int queriesIssued() const { return issued_; }
  int resultsRead() const override { return read_; }
  bool restarted() const override { return restarted_; }  // this frame started over (jump or first)

  // Knob: a move beyond this fraction of the far distance in one frame is a camera cut.
  float jumpFraction = 0.01f;

 private:
  struct MeshState {
    std::vector<std::vector<Slot>> shapes;
    uint64_t lastUsed = 0;
  };
  unsigned target_;  // GL_ANY_SAMPLES_PASSED(_CONSERVATIVE)
  std::unordered_map<uint64_t, MeshState> meshes_;  // nodes are stable: Slot& stays valid
  struct Box {
    Slot* slot;
    Bounds box;
  };
  std::vector<Box> boxes_;
  uint64_t frame_ = 0;
  glm::vec3 lastEye_{0.0f};     // in the frame's space
  glm::dvec3 lastWorldEye_{0.0};
  bool haveEye_ = false;
  bool restarted_ = true;
  int issued_ = 0, read_ = 0;
};

}  // namespace td
