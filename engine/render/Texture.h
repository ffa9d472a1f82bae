#pragma once
#include <memory>
#include <string>

#include <glm/glm.hpp>

#include "GpuMemory.h"
#include "assets/Dds.h"
#include "core/Image.h"
#include "platform/Capabilities.h"

namespace td {

// How a texture is sampled (glTF samplers; OBJ and scene files keep the default: repeat, trilinear).
enum class TextureWrap : uint8_t { Repeat, ClampToEdge, MirroredRepeat };
struct TextureSampling {
  TextureWrap wrapS = TextureWrap::Repeat, wrapT = TextureWrap::Repeat;
  bool nearestMagnification = false;  // else bilinear
  bool nearestMinification = false;   // nearest texel (and nearest level) instead of linear
  bool mipmaps = true;                // sample the mip chain when minified (trilinear)
  bool operator==(const TextureSampling&) const = default;
};

enum class ColorSpace {
  Srgb,    // colours (albedo, matcaps): decoded to linear when sampled
  Linear,  // data (normal maps, masks): sampled as stored
};

// A 2D texture with mipmaps and trilinear filtering: from PNG/JPG/BMP/TGA (a mip
// chain is generated) or DDS (its own mips; BC1-3 stay compressed on the GPU). The pixels stay
// on the CPU until the renderer first uploads the texture, so scenes can be built (and
// tested) without a GL context. Images are stored top row first, as files are; the upload
// flips them so UV (0,0) is the image's bottom-left, as OBJ and GL expect.
class Texture {
 public:
  Texture(Image image, std::string name, ColorSpace space = ColorSpace::Srgb);
  Texture(DdsImage image, std::string name, ColorSpace space = ColorSpace::Srgb);
  ~Texture();
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;

  // By extension: .dds through the DDS reader, anything else through stb_image. Null with
  // `error` naming the file and the cause.
  static std::shared_ptr<Texture> fromFile(const std::string& path, std::string& error,
                                           ColorSpace space = ColorSpace::Srgb);
  // For interactive use: the file, or (logging the error) the placeholder.
  static std::shared_ptr<Texture> fromFileOrPlaceholder(const std::string& path,
                                                        ColorSpace space = ColorSpace::Srgb);
  // Magenta/black checks that no real material uses: a missing texture is visible at once.
  static std::shared_ptr<Texture> placeholder();
  // A generated two-colour checkerboard (`cells` per side), handy for UV checks.
  static std::shared_ptr<Texture> checker(int size, int cells, glm::u8vec4 a, glm::u8vec4 b);

  const std::string& name() const { return name_; }
  ColorSpace colorSpace() const { return space_; }
  // Set before the first upload (a texture uploaded already keeps its sampling until the next).
  void setSampling(const TextureSampling& s) { sampling_ = s; }
  const TextureSampling& sampling() const { return sampling_; }
  int width() const;
  int height() const;
  // Bytes the texture holds on the CPU (what ModelTextures counts against model.texture-bytes).
  int64_t decodedBytes() const;
  // Creates the GL texture on first call. False with `error` when the context cannot take it
  // (BC data without S3TC support: names the file, the format and the missing extension).
  // The texture belongs to the renderer whose `memory` it was uploaded with, and may outlive
  // it: once that renderer (and its context) is gone, the GL name is dropped without a GL call
  // and the next upload, to another engine, makes the texture again.
  // `maxAnisotropy` > 1 turns on anisotropic filtering, where the context has it, up to the
  // context's limit; 1 (the default) is trilinear only.
  // An image past the context's GL_MAX_TEXTURE_SIZE is scaled down to fit first (a DDS drops
  // its levels that do not fit, or becomes the placeholder when none does), with a warning
  // naming the file and both sizes: one big texture never fails the frame.
  bool upload(const platform::Capabilities& caps, const std::shared_ptr<GpuMemory>& memory, std::string& error,
              float maxAnisotropy = 1.0f);
  bool uploaded() const { return id_ != 0 && !memory_.expired(); }
  void bind(unsigned unit) const;  // after upload()
  // Drops the GL texture (after a lost context: the next upload() makes it again).
  void releaseGpu() { release(); }

 private:
  void fitTo(int maxSize);
  bool uploadImage();
  bool uploadDds(const platform::Capabilities& caps, std::string& error);
  void release();
  Image image_;
  DdsImage dds_;
  bool isDds_ = false;
  std::string name_;
  ColorSpace space_;
  TextureSampling sampling_;
  unsigned id_ = 0;
  int64_t bytes_ = 0;
  std::weak_ptr<GpuMemory> memory_;  // the owning renderer's accounting; expired: it is gone
};

}  // namespace td
