#include "GraphTargets.h"

#include <algorithm>

#include <cmath>

#include "platform/gl.h"

namespace td {

int GraphTargets::bytesPerPixel(platform::TextureFormat format) { return platform::formatInfo(format).bytes; }

GraphTargets::~GraphTargets() {
  dropFramebuffers();
  for (auto& [name, t] : targets_) release(t);
}

void GraphTargets::release(Target& t) {
  if (t.texture) glDeleteTextures(1, &t.texture);
  memory_.renderTargetBytes -= t.bytes;
  t = Target{};
}

void GraphTargets::dropFramebuffers() {
  for (auto& [key, fbo] : framebuffers_) glDeleteFramebuffers(1, &fbo);
  framebuffers_.clear();
}

bool GraphTargets::realize(const RenderGraph& graph, const RenderGraph::Plan& plan, int width,
                           int height, std::string& error) {
  std::map<std::string, bool> wanted;
  bool changed = false;
  for (RenderGraph::Resource r : plan.textures) {
    const std::string& name = graph.name(r);
    const RenderGraph::TextureDesc& d = graph.desc(r);
    const platform::TextureFormatInfo& f = platform::formatInfo(d.format);
    if (d.compare && !f.depth) {
      error = std::string("render target '") + name + "': comparison sampling needs a depth format, not " + f.name;
      return false;
    }
    if (d.filtered && (f.depth || f.needs == platform::TextureFormatInfo::Needs::FloatTargets ||
                       d.format == platform::TextureFormat::RGBA32UI)) {
      error = std::string("render target '") + name + "': " + f.name + " cannot be sampled with filtering";
      return false;
    }
    // Sizes follow the output (never a hard-coded resolution), unless the target has its own.
    const bool ownSize = d.width > 0 && d.height > 0;
    const int w = ownSize ? d.width : std::max(1, int(std::lround(width * d.scale)));
    const int h = ownSize ? d.height : std::max(1, int(std::lround(height * d.scale)));
    wanted[name] = true;
    Target& t = targets_[name];
    if (t.texture && t.format == d.format && t.width == w && t.height == h && t.compare == d.compare &&
        t.filtered == d.filtered)
      continue;
    release(t);
    changed = true;
    t.format = d.format;
    t.width = w;
    t.height = h;
    t.compare = d.compare;
    t.filtered = d.filtered;
    glGenTextures(1, &t.texture);
    glBindTexture(GL_TEXTURE_2D, t.texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(f.internalFormat), w, h, 0, f.pixelFormat, f.type, nullptr);
    // Read with texelFetch or as exact texels: no filtering (integer and 32-bit float targets
    // are not filterable on GLES anyway), unless asked for. Comparison reads filter the 2x2
    // results instead.
    const GLint filter = d.compare || d.filtered ? GL_LINEAR : GL_NEAREST;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    if (d.compare) {
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    t.bytes = int64_t(w) * h * f.bytes;
    memory_.renderTargetBytes += t.bytes;
  }
  for (auto it = targets_.begin(); it != targets_.end();) {
    if (wanted.count(it->first)) {
      ++it;
      continue;
    }
    release(it->second);
    it = targets_.erase(it);
    changed = true;
  }
  if (!changed) return true;  // nothing made: no GL error to look for (and no round trip)
  dropFramebuffers();
  glBindTexture(GL_TEXTURE_2D, 0);
  return glGetError() == GL_NO_ERROR || (error = "allocating render targets failed", false);
}

void GraphTargets::beginPass(const RenderGraph& graph, int pass) {
  graph_ = &graph;
  pass_ = pass;
}

void GraphTargets::endPass() {
  graph_ = nullptr;
  pass_ = -1;
}

const GraphTargets::Target* GraphTargets::find(RenderGraph::Resource r, std::string& error) const {
  if (!graph_) {
    error = "render graph: a target was asked for while no pass runs";
    return nullptr;
  }
  if (r < 0 || size_t(r) >= graph_->resourceCount()) {
    error = "render graph: pass '" + graph_->passName(pass_) + "' uses resource #" + std::to_string(r) +
            ", which the frame's graph does not have";
    return nullptr;
  }
  const std::string& name = graph_->name(r);
  if (!graph_->declares(pass_, r)) {
    error = "render graph: pass '" + graph_->passName(pass_) + "' uses '" + name + "', which it did not declare";
    return nullptr;
  }
  auto it = targets_.find(name);
  if (it == targets_.end() || !it->second.texture) {
    error = "render graph: the frame has no target '" + name + "'";
    return nullptr;
  }
  return &it->second;
}

unsigned GraphTargets::texture(RenderGraph::Resource r, std::string& error) const {
  const Target* t = find(r, error);
  return t ? t->texture : 0;
}

unsigned GraphTargets::allocated(const std::string& name) const {
  auto it = targets_.find(name);
  return it == targets_.end() ? 0 : it->second.texture;
}

bool GraphTargets::size(RenderGraph::Resource r, int& width, int& height) const {
  std::string ignored;
  const Target* t = find(r, ignored);
  if (!t) return false;
  width = t->width, height = t->height;
  return true;
}

unsigned GraphTargets::framebuffer(const std::vector<RenderGraph::Resource>& colors,
                                   RenderGraph::Resource depth, std::string& error) {
  // Every resource is checked, cached or not: a pass must have declared what it draws into.
  std::vector<unsigned> colorTextures;
  for (RenderGraph::Resource c : colors) {
    colorTextures.push_back(texture(c, error));
    if (!colorTextures.back()) return 0;
  }
  const bool hasDepth = depth >= 0;
  const unsigned depthTexture = hasDepth ? texture(depth, error) : 0;
  if (hasDepth && !depthTexture) return 0;
  // Keyed by the textures themselves: a reallocated target drops every framebuffer anyway.
  std::string key = std::to_string(depthTexture);
  for (unsigned t : colorTextures) key += "|" + std::to_string(t);
  if (auto it = framebuffers_.find(key); it != framebuffers_.end()) return it->second;
  unsigned fbo = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  std::vector<GLenum> buffers;
  for (size_t i = 0; i < colors.size(); ++i) {
    glFramebufferTexture2D(GL_FRAMEBUFFER, GLenum(GL_COLOR_ATTACHMENT0 + i), GL_TEXTURE_2D,
                           colorTextures[i], 0);
    buffers.push_back(GLenum(GL_COLOR_ATTACHMENT0 + i));
  }
  if (hasDepth) glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depthTexture, 0);
  // Depth only (a shadow map): no colour is drawn or read.
  if (buffers.empty()) buffers.push_back(GL_NONE);
  glDrawBuffers(GLsizei(buffers.size()), buffers.data());
  if (colors.empty()) glReadBuffer(GL_NONE);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    std::string names = hasDepth ? graph_->name(depth) : "";
    for (RenderGraph::Resource c : colors) names += (names.empty() ? "" : ", ") + graph_->name(c);
    error = "framebuffer (" + names + ") is incomplete (status " + std::to_string(status) + ")";
    glDeleteFramebuffers(1, &fbo);
    return 0;
  }
  framebuffers_[key] = fbo;
  return fbo;
}

std::vector<RenderTargetStat> GraphTargets::stats() const {
  std::vector<RenderTargetStat> out;
  for (const auto& [name, t] : targets_)
    out.push_back({name, platform::formatName(t.format), t.width, t.height, t.bytes});
  return out;
}

}  // namespace td
