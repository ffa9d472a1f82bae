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
    // Sizes follow the output (never a hard-coded resolution), unless the target has its own.
    const bool ownSize = d.width > 0 && d.height > 0;
    const int w = ownSize ? d.width : std::max(1, int(std::lround(width * d.scale)));
    const int h = ownSize ? d.height : std::max(1, int(std::lround(height * d.scale)));
    wanted[name] = true;
    Target& t = targets_[name];
    if (t.texture && t.format == d.format && t.width == w && t.height == h && t.compare == d.compare) continue;
    release(t);
    changed = true;
    t.format = d.format;
    t.width = w;
    t.height = h;
    t.compare = d.compare;
    glGenTextures(1, &t.texture);
    glBindTexture(GL_TEXTURE_2D, t.texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(f.internalFormat), w, h, 0, f.pixelFormat, f.type, nullptr);
    // Read with texelFetch or as exact texels: no filtering (integer and 32-bit float targets
    // are not filterable on GLES anyway). Comparison reads filter the 2x2 results instead.
    const GLint filter = d.compare ? GL_LINEAR : GL_NEAREST;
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

void GraphTargets::beginPass(const RenderGraph& graph, const std::string& pass) {
  pass_ = pass;
  declared_ = graph.declaredNames(pass);
}

void GraphTargets::endPass() {
  pass_.clear();
  declared_.clear();
}

unsigned GraphTargets::texture(const std::string& name, std::string& error) const {
  if (!pass_.empty() && std::find(declared_.begin(), declared_.end(), name) == declared_.end()) {
    error = "render graph: pass '" + pass_ + "' uses '" + name + "', which it did not declare";
    return 0;
  }
  const unsigned t = allocated(name);
  if (!t) error = "render graph: the frame has no target '" + name + "'";
  return t;
}

unsigned GraphTargets::allocated(const std::string& name) const {
  auto it = targets_.find(name);
  return it == targets_.end() ? 0 : it->second.texture;
}

bool GraphTargets::size(const std::string& name, int& width, int& height) const {
  auto it = targets_.find(name);
  if (it == targets_.end()) return false;
  width = it->second.width, height = it->second.height;
  return true;
}

unsigned GraphTargets::framebuffer(const std::vector<std::string>& colors, const std::string& depth,
                                   std::string& error) {
  // Every name is checked, cached or not: a pass must have declared what it draws into.
  std::vector<unsigned> colorTextures;
  for (const auto& c : colors) {
    colorTextures.push_back(texture(c, error));
    if (!colorTextures.back()) return 0;
  }
  const unsigned depthTexture = depth.empty() ? 0 : texture(depth, error);
  if (!depth.empty() && !depthTexture) return 0;
  std::string key = depth;
  for (const auto& c : colors) key += "|" + c;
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
  if (!depth.empty())
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depthTexture, 0);
  // Depth only (a shadow map): no colour is drawn or read.
  if (buffers.empty()) buffers.push_back(GL_NONE);
  glDrawBuffers(GLsizei(buffers.size()), buffers.data());
  if (colors.empty()) glReadBuffer(GL_NONE);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    error = "framebuffer (" + key + ") is incomplete (status " + std::to_string(status) + ")";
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
