#pragma once
#include <memory>
#include <string>

#include <glm/glm.hpp>

#include "core/Image.h"
#include "GpuMemory.h"

namespace td {

// An RGBA8 texture with a full mip chain and trilinear filtering (thesis 4.1). The pixels are
// kept on the CPU until the renderer first needs the texture, so scenes can be built (and
// tested) without a GL context.
enum class ColorSpace {
  Srgb,    // colours (albedo, matcaps): decoded to linear when sampled
  Linear,  // data (normal maps, masks): sampled as stored
};

class Texture {
 public:
  explicit Texture(Image image, std::string name = "texture",
                   ColorSpace space = ColorSpace::Srgb);
  ~Texture();
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;

  // Loads PNG/JPG/BMP/TGA; null with `error` naming the file and the cause.
  static std::shared_ptr<Texture> fromFile(const std::string& path, std::string& error,
                                           ColorSpace space = ColorSpace::Srgb);
  // A generated two-colour checkerboard (`cells` per side), handy for UV checks.
  static std::shared_ptr<Texture> checker(int size, int cells, glm::u8vec4 a,
                                          glm::u8vec4 b);

  const std::string& name() const { return name_; }
  ColorSpace colorSpace() const { return space_; }
  int width() const { return image_.width; }
  int height() const { return image_.height; }
  // Uploads on first use; returns the GL name.
  unsigned bind(unsigned unit, GpuMemory& memory);

 private:
  void release();
  Image image_;
  std::string name_;
  ColorSpace space_;
  unsigned id_ = 0;
  int64_t bytes_ = 0;
  GpuMemory* memory_ = nullptr;
};

}  // namespace td
