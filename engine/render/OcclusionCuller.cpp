#include "OcclusionCuller.h"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

#include "Shader.h"
#include "platform/gl.h"

namespace td {

OcclusionCuller::OcclusionCuller(const platform::Capabilities& caps)
    : target_(caps.occlusionQueryConservative.available ? GL_ANY_SAMPLES_PASSED_CONSERVATIVE
                                                        : GL_ANY_SAMPLES_PASSED) {}

OcclusionCuller::~OcclusionCuller() {
  for (auto& [serial, mesh] : meshes_)
    for (auto& shape : mesh.shapes)
      for (Slot& s : shape)
        if (s.query) glDeleteQueries(1, &s.query);
}

void OcclusionCuller::beginFrame(const glm::vec3& eye, const glm::dvec3& worldEye, float far) {
  ++frame_;
  issued_ = read_ = 0;
  boxes_.clear();
  // A cut (a new view, a teleport): last frame's results say nothing about this one.
  restarted_ = !haveEye_ || glm::length(worldEye - lastWorldEye_) > double(jumpFraction) * double(far);
  lastEye_ = eye;
  lastWorldEye_ = worldEye;
  haveEye_ = true;
  for (auto& [serial, mesh] : meshes_)
    for (auto& shape : mesh.shapes)
      for (Slot& s : shape) {
        if (s.pending) {
          // Never waits: a result not back yet is read on a later frame.
          GLuint available = 0;
          glGetQueryObjectuiv(s.query, GL_QUERY_RESULT_AVAILABLE, &available);
          if (available) {
            GLuint passed = 0;
            glGetQueryObjectuiv(s.query, GL_QUERY_RESULT, &passed);
            s.visible = passed != 0;
            s.pending = false;
            ++read_;
          }
        }
        if (restarted_) s.visible = true;
      }
}

OcclusionCuller::Slot& OcclusionCuller::slot(uint64_t meshSerial, size_t shape, size_t shapes,
                                             uint32_t chunk, size_t chunks) {
  MeshState& m = meshes_[meshSerial];
  m.lastUsed = frame_;
  if (m.shapes.size() < shapes) m.shapes.resize(shapes);
  auto& s = m.shapes[shape];
  if (s.size() < chunks) s.resize(chunks);
  return s[chunk];
}

bool OcclusionCuller::shouldDraw(Slot& s, const Bounds& box, float near) {
  const bool seenLastFrame = s.lastInFrustum + 1 == frame_;
  s.lastInFrustum = frame_;
  if (s.visible || !seenLastFrame) return true;
  // A box the near plane may clip (or that holds the eye) cannot be tested reliably.
  const glm::vec3 d = glm::max(glm::max(box.min - lastEye_, lastEye_ - box.max), glm::vec3(0.0f));
  return glm::dot(d, d) < 16.0f * near * near;
}

bool OcclusionCuller::beginDrawQuery(Slot& s) {
  if (s.pending) return false;
  if (!s.query) glGenQueries(1, &s.query);
  glBeginQuery(target_, s.query);
  s.pending = true;
  ++issued_;
  return true;
}

void OcclusionCuller::endDrawQuery() { glEndQuery(target_); }

void OcclusionCuller::queueBox(Slot& s, const Bounds& box) {
  if (!s.pending) boxes_.push_back({&s, box});
}

int OcclusionCuller::drawBoxes(const Shader& program, unsigned vao, bool reversedDepth) {
  if (boxes_.empty()) return 0;
  glUseProgram(program.program());
  glBindVertexArray(vao);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);  // a box seen from inside or clipped still shows its far faces
  glDepthFunc(reversedDepth ? GL_GEQUAL : GL_LEQUAL);  // a box flush with the surface in front of it counts as visible
  const GLint minLocation = program.uniform("td_boxMin"), maxLocation = program.uniform("td_boxMax");
  for (const Box& b : boxes_) {
    // Grown a little so that rounding never hides a box that touches a visible surface.
    const glm::vec3 extent = b.box.max - b.box.min;
    const glm::vec3 grow(1e-3f * std::max({extent.x, extent.y, extent.z}) + 1e-4f);
    const glm::vec3 lo = b.box.min - grow, hi = b.box.max + grow;
    glUniform3fv(minLocation, 1, glm::value_ptr(lo));
    glUniform3fv(maxLocation, 1, glm::value_ptr(hi));
    beginDrawQuery(*b.slot);
    glDrawArrays(GL_TRIANGLES, 0, 36);
    endDrawQuery();
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glEnable(GL_CULL_FACE);
  glDepthFunc(reversedDepth ? GL_GREATER : GL_LESS);
  glBindVertexArray(0);
  glUseProgram(0);
  return int(boxes_.size());
}

void OcclusionCuller::endFrame() {
  for (auto it = meshes_.begin(); it != meshes_.end();) {
    if (frame_ - it->second.lastUsed <= kForgetAfterFrames) {
      ++it;
      continue;
    }
    for (auto& shape : it->second.shapes)
      for (Slot& s : shape)
        if (s.query) glDeleteQueries(1, &s.query);
    it = meshes_.erase(it);
  }
}

}  // namespace td
