#pragma once
#include <string>

#include "Context.h"
#include "TextureFormat.h"

namespace td::platform {

// The output image of a headless context: an FBO with an RGBA8 colour and a 32-bit float depth
// renderbuffer (Capabilities::formats.sceneDepth), both renderable in GL 4.2 core and GLES 3.0.
class OffscreenOutput {
 public:
  ~OffscreenOutput();
  // `colorFormat`: RGBA8, RGBA16F or RGBA32F (the caller checked it is renderable).
  bool allocate(int width, int height, TextureFormat colorFormat, std::string& error);
  bool allocate(int width, int height, std::string& error) {
    return allocate(width, height, format_, error);
  }
  TextureFormat colorFormat() const { return format_; }
  unsigned framebuffer() const { return fbo_; }
  int width() const { return width_; }
  int height() const { return height_; }
  std::vector<OwnedTarget> targets() const;

 static constexpr TextureFormat kDepthFormat = TextureFormat::Depth32F;

 private:
  void release();
  unsigned fbo_ = 0, color_ = 0, depth_ = 0;
  int width_ = 0, height_ = 0;
  TextureFormat format_ = TextureFormat::RGBA8;
};

}  // namespace td::platform
