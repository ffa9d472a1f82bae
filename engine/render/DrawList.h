#pragma once
// What a scene pass draws this frame, decided on the CPU: which chunks are in view, which
// lights each object receives, the front-to-back order, which chunks the occlusion culler
// hides, and the index ranges the draws cover. GL-free and unit-tested (DrawListTest); the
// renderer's submitter only binds and draws what the list says (SceneRenderer::drawMeshes).
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "FrameStats.h"
#include "FrameUniforms.h"
#include "Frustum.h"
#include "OcclusionSlot.h"
#include "RenderSettings.h"
#include "assets/PackedMesh.h"

namespace td {

class GpuMesh;
class MeshRenderer;

// Forward programs come in variants by the number of lights an object receives (a constant
// loop bound; see td_shade in lighting.glsl), up to this many lights.
inline constexpr int kLightVariants = 8;

// The defines of the forward light variant for `count` lights: constant-count variants for
// 0..kLightVariants, none (the general program) past that. `inFrameOrder`: the object's lights
// are exactly the frame's first ones; mask bit k: its k-th light is a point light / has a
// specular colour.
std::vector<std::string> lightVariantDefines(int count, bool inFrameOrder, unsigned pointMask,
                                             unsigned specularMask);

// One drawn object as the list reads it. `renderer` and `gpu` are carried through for the
// submitter and never read here; `serial` keys the object's occlusion state (GpuMesh::serial).
struct DrawSource {
  glm::mat4 model{1.0f};
  const PackedMesh* packed = nullptr;
  const MeshRenderer* renderer = nullptr;
  const GpuMesh* gpu = nullptr;
  uint64_t serial = 0;
};

// The frame as the list needs it.
struct DrawView {
  glm::mat4 viewProjection{1.0f};
  bool zeroToOneDepth = false;  // its clip depth is [0, 1] (reversed depth: Frustum)
  glm::vec3 eye{0.0f};         // in the frame's space (camera-relative: the origin)
  glm::dvec3 worldEye{0.0};    // in the world (the occlusion culler's camera cuts)
  float nearPlane = 0.1f, farPlane = 100.0f;
  const GpuLight* lights = nullptr;  // the frame block's lights
  int lightCount = 0;
  bool lightRangeCulling = true;  // false: every light reaches every object
  OcclusionMode occlusion = OcclusionMode::Auto;
  int occlusionAutoChunks = kAutoOcclusionChunks;  // auto: culling runs from this many chunks in view
};

struct DrawList {
  struct Object {
    DrawSource source;
    glm::mat4 drawModel{1.0f};  // with the compact positions' grid (drawModelMatrix)
    glm::mat3 drawNormalMatrix{1.0f};
    glm::ivec4 lightIndex[kMaxLights / 4]{};  // the frame-block indices of its lights
    int lights = 0;
    std::vector<std::string> lightVariant;  // lightVariantDefines for its lights
  };
  // One contiguous index range drawn with one call. `query`: a chunk drawn alone inside its
  // occlusion query (no query of the chunk's in flight); null for plain runs.
  struct Run {
    uint32_t firstIndex = 0, indexCount = 0;
    OcclusionSlot* query = nullptr;
  };
  struct Shape {
    size_t object = 0, shape = 0;
    float distance2 = 0.0f;  // to the nearest chunk in view (the shapes' order)
    size_t firstChunk = 0, chunkCount = 0;  // drawn chunks in `chunks`, near to far
    size_t firstRun = 0, runCount = 0;      // in `runs`
  };
  struct Chunk {
    float distance2 = 0.0f;  // squared distance from the eye to its box (0 inside)
    uint32_t chunk = 0;
    Bounds box;  // world space
    OcclusionSlot* occlusion = nullptr;  // null when occlusion culling is off this frame
    bool hidden = false;  // occluded: not drawn, its box is tested instead
  };
  std::vector<Object> objects;
  std::vector<Shape> shapes;  // with something to draw, near to far
  std::vector<Chunk> chunks;  // per shape its drawn chunks, then its hidden ones
  std::vector<Run> runs;
  bool occlusionActive = false;

  // Rebuilds the list (cleared, not freed: no allocation per frame once it has grown). Counts
  // into `stats` what was drawn, culled, hidden and which lights reached nothing, and decides
  // "occlusion" with its reason. `occlusion` is consulted only when culling runs this frame;
  // null means it cannot (then it never runs).
  void build(const std::vector<DrawSource>& sources, const DrawView& view, ChunkOcclusion* occlusion,
             FrameStats& stats);

 private:
  void hideOccluded(ChunkOcclusion& occlusion, const DrawView& view, FrameStats& stats);
  void makeRuns();
};

}  // namespace td
