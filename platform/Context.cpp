#include "Context.h"

#include <cstring>

#include "gl.h"

namespace td::platform {

bool Context::readOutput(std::vector<uint8_t>& rgba) const {
  const int w = width(), h = height();
  rgba.assign(static_cast<size_t>(w) * h * 4, 0);
  if (w == 0 || h == 0) return true;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, outputFramebuffer());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  // GL's rows start at the bottom; images start at the top.
  const size_t row = static_cast<size_t>(w) * 4;
  std::vector<uint8_t> tmp(row);
  for (int y = 0; y < h / 2; ++y) {
    uint8_t* a = rgba.data() + row * y;
    uint8_t* b = rgba.data() + row * (h - 1 - y);
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
  return glGetError() == GL_NO_ERROR;
}

}  // namespace td::platform
