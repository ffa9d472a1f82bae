#include "OffscreenOutput.h"

#include "gl.h"

namespace td::platform {

OffscreenOutput::~OffscreenOutput() { release(); }

void OffscreenOutput::release() {
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (color_) glDeleteRenderbuffers(1, &color_);
  if (depth_) glDeleteRenderbuffers(1, &depth_);
  fbo_ = color_ = depth_ = 0;
}

bool OffscreenOutput::allocate(int width, int height, TextureFormat colorFormat,
                               std::string& error) {
  format_ = colorFormat;
  if (width < 0 || height < 0) {
    error = "output size " + std::to_string(width) + "x" + std::to_string(height) + " is negative";
    return false;
  }
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (width > maxSize || height > maxSize) {
    error = "output size " + std::to_string(width) + "x" + std::to_string(height) +
            " exceeds GL_MAX_RENDERBUFFER_SIZE " + std::to_string(maxSize);
    return false;
  }
  release();
  width_ = width;
  height_ = height;
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  // A 0x0 output has no storage: the FBO stays incomplete and the renderer draws nothing.
  if (width > 0 && height > 0) {
    glGenRenderbuffers(1, &color_);
    glBindRenderbuffer(GL_RENDERBUFFER, color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GLenum(formatInfo(format_).internalFormat), width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GLenum(formatInfo(kDepthFormat).internalFormat), width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      error = "offscreen output " + std::to_string(width) + "x" + std::to_string(height) + " " +
              formatName(format_) + " is incomplete (status " + std::to_string(status) + ")";
      return false;
    }
  }
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  return glGetError() == GL_NO_ERROR;
}

std::vector<OwnedTarget> OffscreenOutput::targets() const {
  const uint64_t pixels = static_cast<uint64_t>(width_) * static_cast<uint64_t>(height_);
  const TextureFormatInfo& depth = formatInfo(kDepthFormat);
  return {{"output_color", formatName(format_), width_, height_, pixels * uint64_t(formatInfo(format_).bytes)},
          {"output_depth", depth.name, width_, height_, pixels * uint64_t(depth.bytes)}};
}

}  // namespace td::platform
