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

static GLenum internalFormat(const std::string& f) {
  if (f == "RGBA32F") return GL_RGBA32F;
  if (f == "RGBA16F") return GL_RGBA16F;
  return GL_RGBA8;
}

static uint64_t bytesPerPixel(const std::string& f) {
  return f == "RGBA32F" ? 16 : f == "RGBA16F" ? 8 : 4;
}

bool OffscreenOutput::allocate(int width, int height, const std::string& colorFormat,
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
    glRenderbufferStorage(GL_RENDERBUFFER, internalFormat(format_), width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      error = "offscreen output " + std::to_string(width) + "x" + std::to_string(height) + " " +
              format_ + " is incomplete (status " + std::to_string(status) + ")";
      return false;
    }
  }
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  return glGetError() == GL_NO_ERROR;
}

std::vector<OwnedTarget> OffscreenOutput::targets() const {
  const uint64_t pixels = static_cast<uint64_t>(width_) * static_cast<uint64_t>(height_);
  return {{"output_color", format_, width_, height_, pixels * bytesPerPixel(format_)},
          {"output_depth", "DEPTH_COMPONENT24", width_, height_, pixels * 4}};
}

}  // namespace td::platform
