#include "SunShadows.h"

#include <algorithm>
#include <array>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "DrawTransforms.h"
#include "Drawables.h"
#include "Frustum.h"
#include "GpuMesh.h"
#include "scene/MeshRenderer.h"
#include "ShaderLibrary.h"
#include "platform/gl.h"
#include "scene/Camera.h"
#include "scene/Mesh.h"
#include "scene/Scene.h"

namespace td {

namespace {

// The meshes that cast: drawn, and not opted out (MeshRenderer::castShadows).
template <typename F>
void forEachCaster(Scene& scene, F&& f) {
  forEachDrawable(scene, [&](GameObject& object, Mesh& mesh, MeshRenderer& renderer) {
    if (renderer.castShadows) f(mesh, object.transform().worldMatrix());
  });
}

}  // namespace

bool SunShadows::prepare(Scene& scene, GpuMemory& memory, const Camera& camera,
                         const ShadowSettings& settings, int maxTextureSize, bool reversedDepth,
                         const RenderSpace& space, GpuFrameBlock& block, std::string& reason) {
  draws_.clear();
  casterTriangles_ = 0;
  settings_ = settings;
  cascades_ = std::clamp(settings.cascades, 1, kMaxShadowCascades);
  // The atlas is cascades x resolution wide: within the context's texture size, and within
  // 8192 texels where it states none (a 256 MiB atlas would be too much for a browser tab).
  const int widest = maxTextureSize > 0 ? maxTextureSize : 8192;
  const int largest = std::max(16, std::min(kMaxShadowResolution, widest / cascades_));
  resolution_ = std::clamp(settings.resolution, 16, largest);

  // One walk for the casters' bounds and where the receivers in view lie along the view: their
  // chunks inside the camera's frustum.
  ShadowView view;
  view.cameraWorld = glm::inverse(block.view);  // the camera in the frame's space: at its origin
  view.spaceOrigin = space.origin;
  view.fovYRadians = glm::radians(camera.fieldOfView());
  view.aspect = camera.aspect();
  view.nearPlane = camera.nearPlane();
  view.farPlane = camera.farPlane();
  const Frustum inView(block.viewProjection, reversedDepth);
  Bounds casters;
  ReceiverDepths receivers;
  bool anyReceiver = false;
  forEachDrawable(scene, [&](GameObject& object, Mesh& mesh, MeshRenderer& renderer) {
    if (!renderer.castShadows && !renderer.receiveShadows) return;
    const glm::mat4 model = space.matrix(object.transform().worldMatrix());
    if (renderer.castShadows) casters.expand(transformBounds(mesh.data()->bounds(), model));
    if (!renderer.receiveShadows) return;
    anyReceiver = true;
    for (const PackedShape& shape : mesh.data()->shapes)
      for (const MeshChunk& chunk : shape.chunks) {
        const Bounds box = transformBounds(chunk.bounds, model);
        if (inView.mayContain(box)) receivers.add(view, box);
      }
  });
  if (casters.empty()) {
    reason = "no object casts shadows";
    return false;
  }
  if (receivers.empty()) {
    reason = anyReceiver ? "no object that receives shadows is in view" : "no object receives shadows";
    return false;
  }
  ShadowSettings fitted = settings;
  fitted.resolution = resolution_;
  if (!fitShadowCascades(view, glm::vec3(block.lights[0].position), casters, receivers, fitted, cascades_, cascade_)) {
    reason = "the view or the sun's direction is not finite";
    return false;
  }

  // Per cascade, the casters' chunks its volume may contain; consecutive chunks of a shape
  // join one draw, as in the main pass.
  // A fixed array, no allocation per frame: unused cascades repeat the last one's volume.
  static_assert(kMaxShadowCascades == 4, "the cascade volumes below are written out for 4");
  const std::array<Frustum, kMaxShadowCascades> volumes = {
      Frustum(cascade_[0].viewProjection), Frustum(cascade_[std::min(1, cascades_ - 1)].viewProjection),
      Frustum(cascade_[std::min(2, cascades_ - 1)].viewProjection),
      Frustum(cascade_[std::min(3, cascades_ - 1)].viewProjection)};
  forEachCaster(scene, [&](Mesh& mesh, const glm::mat4& world) {
    const glm::mat4 model = space.matrix(world);
    const PackedMesh& packed = *mesh.data();
    const GpuMesh& gpu = mesh.gpu(memory);
    const glm::mat4 drawModel = drawModelMatrix(model, packed);
    for (size_t sh = 0; sh < gpu.shapes().size() && sh < packed.shapes.size(); ++sh) {
      const GpuMesh::Shape& shape = gpu.shapes()[sh];
      if (shape.indexCount == 0) continue;
      size_t runStart[kMaxShadowCascades] = {}, runCount[kMaxShadowCascades] = {};
      auto flush = [&](int c) {
        if (runCount[c] == 0) return;
        draws_.push_back({c, shape.vao, shape.indexType, shape.indexSize, drawModel, runStart[c], runCount[c]});
        runCount[c] = 0;
      };
      for (const MeshChunk& chunk : packed.shapes[sh].chunks) {
        const Bounds box = transformBounds(chunk.bounds, model);
        for (int c = 0; c < cascades_; ++c) {
          if (!volumes[size_t(c)].mayContain(box)) continue;
          if (runCount[c] > 0 && runStart[c] + runCount[c] != chunk.firstIndex) flush(c);
          if (runCount[c] == 0) runStart[c] = chunk.firstIndex;
          runCount[c] += chunk.indexCount;
        }
      }
      for (int c = 0; c < cascades_; ++c) flush(c);
    }
  });
  if (draws_.empty()) {
    reason = "no shadow caster reaches the sun's cascades";
    return false;
  }
  std::stable_sort(draws_.begin(), draws_.end(), [](const Draw& a, const Draw& b) { return a.cascade < b.cascade; });
  casterTriangles_ = 0;
  for (const Draw& d : draws_) casterTriangles_ += int64_t(d.indexCount / 3);

  // World to the atlas: clip [-1, 1] to [0, 1], then into cascade c's tile along x.
  for (int c = 0; c < kMaxShadowCascades; ++c) {
    if (c >= cascades_) {
      block.shadowMatrix[c] = glm::mat4(1.0f);
      block.shadowSplits[c] = block.shadowSplits[cascades_ - 1];
      block.shadowNormalOffset[c] = 0.0f;
      continue;
    }
    const float n = float(cascades_);
    const glm::mat4 tile = glm::translate(glm::mat4(1.0f), glm::vec3((0.5f + float(c)) / n, 0.5f, 0.5f)) *
                           glm::scale(glm::mat4(1.0f), glm::vec3(0.5f / n, 0.5f, 0.5f));
    block.shadowMatrix[c] = tile * cascade_[c].viewProjection;
    block.shadowSplits[c] = cascade_[c].splitFar;
    block.shadowNormalOffset[c] = cascade_[c].texelWorld * settings.normalOffsetTexels;
  }
  block.shadowParams = glm::vec4(float(cascades_), 1.0f / float(atlasWidth()), 1.0f / float(atlasHeight()), 0.0f);
  return true;
}

bool SunShadows::draw(ShaderLibrary& shaders, unsigned framebuffer, FrameStats& stats, std::string& error) {
  Shader* program = shaders.get("shadow", {}, error);
  if (!program) return false;
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, atlasWidth(), atlasHeight());
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  const GLfloat far = 1.0f;
  glClearBufferfv(GL_DEPTH, 0, &far);
  // Both faces cast: open meshes (a floor, a wall of one quad) shadow from either side.
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(settings_.slopeBias, settings_.constantBias);
  glUseProgram(program->program());
  const int viewProjection = program->uniform("td_shadowViewProjection");
  const int model = program->uniform("td_model");
  int cascade = -1;
  for (const Draw& d : draws_) {
    if (d.cascade != cascade) {
      cascade = d.cascade;
      glViewport(cascade * resolution_, 0, resolution_, resolution_);
      glUniformMatrix4fv(viewProjection, 1, GL_FALSE, glm::value_ptr(cascade_[cascade].viewProjection));
    }
    glUniformMatrix4fv(model, 1, GL_FALSE, glm::value_ptr(d.model));
    glBindVertexArray(d.vao);
    glDrawElements(GL_TRIANGLES, GLsizei(d.indexCount), d.indexType,
                   reinterpret_cast<const void*>(d.firstIndex * d.indexSize));
    ++stats.drawCalls;
    ++stats.shadows.draws;
    stats.shadows.triangles += int64_t(d.indexCount / 3);
  }
  glBindVertexArray(0);
  glUseProgram(0);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glEnable(GL_CULL_FACE);
  return true;
}

}  // namespace td
