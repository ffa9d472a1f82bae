#include "Context.h"

#include <algorithm>
#include <cstring>

#include "gl.h"

namespace td::platform {

namespace {
// GL's rows start at the bottom; images start at the top.
template <typename T>
void flipRows(std::vector<T>& pixels, int w, int h) {
  const size_t row = static_cast<size_t>(w) * 4;
  std::vector<T> tmp(row);
  for (int y = 0; y < h / 2; ++y) {
    T* a = pixels.data() + row * y;
    T* b = pixels.data() + row * (h - 1 - y);
    std::memcpy(tmp.data(), a, row * sizeof(T));
    std::memcpy(a, b, row * sizeof(T));
    std::memcpy(b, tmp.data(), row * sizeof(T));
  }
}
}  // namespace

bool Context::readOutput(std::vector<uint8_t>& rgba) const {
  const int w = width(), h = height();
  rgba.assign(static_cast<size_t>(w) * h * 4, 0);
  if (w == 0 || h == 0) return true;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, outputFramebuffer());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (hasFloatOutput()) {
    // ES only guarantees RGBA/FLOAT reads from float targets; convert like a display would.
    std::vector<float> f;
    if (!readOutputFloat(f)) return false;
    for (size_t i = 0; i < f.size(); ++i) {
      const float v = f[i] != f[i] ? 0.0f : std::min(std::max(f[i], 0.0f), 1.0f);
      rgba[i] = static_cast<uint8_t>(v * 255.0f + 0.5f);
    }
    return true;
  }
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  flipRows(rgba, w, h);
  return glGetError() == GL_NO_ERROR;
}

bool Context::readOutputFloat(std::vector<float>& rgba) const {
  if (!hasFloatOutput()) return false;
  const int w = width(), h = height();
  rgba.assign(static_cast<size_t>(w) * h * 4, 0.0f);
  if (w == 0 || h == 0) return true;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, outputFramebuffer());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rgba.data());
  flipRows(rgba, w, h);
  return glGetError() == GL_NO_ERROR;
}

}  // namespace td::platform
