#include "Texture.h"

#include <algorithm>

#include "platform/gl.h"

namespace td {

Texture::Texture(Image image, std::string name, ColorSpace space)
    : image_(std::move(image)), name_(std::move(name)), space_(space) {}

Texture::~Texture() { release(); }

void Texture::release() {
  if (id_) glDeleteTextures(1, &id_);
  if (memory_) memory_->textureBytes -= bytes_;
  id_ = 0;
  bytes_ = 0;
  memory_ = nullptr;
}

std::shared_ptr<Texture> Texture::fromFile(const std::string& path, std::string& error,
                                           ColorSpace space) {
  Image img;
  if (!loadImage(path, img, error)) return nullptr;
  return std::make_shared<Texture>(std::move(img), path, space);
}

std::shared_ptr<Texture> Texture::checker(int size, int cells, glm::u8vec4 a, glm::u8vec4 b) {
  Image img;
  img.width = img.height = size;
  img.pixels.resize(static_cast<size_t>(size) * size * 4);
  const int cell = std::max(1, size / std::max(1, cells));
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const glm::u8vec4 c = ((x / cell + y / cell) % 2) ? b : a;
      uint8_t* p = &img.pixels[(static_cast<size_t>(y) * size + x) * 4];
      p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = c.a;
    }
  return std::make_shared<Texture>(std::move(img), "checker");
}

unsigned Texture::bind(unsigned unit, GpuMemory& memory) {
  glActiveTexture(GL_TEXTURE0 + unit);
  if (!id_ && image_.width > 0 && image_.height > 0) {
    glGenTextures(1, &id_);
    glBindTexture(GL_TEXTURE_2D, id_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Colour images are sRGB-encoded; sampling decodes them to linear for lighting. Data
    // (normals) must not be decoded.
    const GLenum internal = space_ == ColorSpace::Srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8;
    glTexImage2D(GL_TEXTURE_2D, 0, internal, image_.width, image_.height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, image_.pixels.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    // A full mip chain adds a third to the base level.
    bytes_ = static_cast<int64_t>(image_.width) * image_.height * 4 * 4 / 3;
    memory_ = &memory;
    memory_->textureBytes += bytes_;
  }
  glBindTexture(GL_TEXTURE_2D, id_);
  return id_;
}

}  // namespace td
