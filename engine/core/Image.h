#pragma once
#include <algorithm>
#include <climits>
#include <cstdint>
#include <string>
#include <vector>

#include "InputLimits.h"

namespace td {

// Tightly packed RGBA8, top row first.
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;
  const uint8_t* at(int x, int y) const { return &pixels[(static_cast<size_t>(y) * width + x) * 4]; }
};

// What an image header may claim before decoding is refused. Checked from the header alone
// (stbi_info_from_memory), because a PNG or JPG of a few hundred bytes can claim 100000 x
// 100000 pixels: 40 GB of RGBA8 that stb_image would try to allocate and fill.
// The defaults are the process's InputLimits (docs/limits.md) when the struct is made.
struct ImageLimits {
  // image.side: the per-side limit of the DDS reader (engine/assets/Dds.cpp) and of
  // GL_MAX_TEXTURE_SIZE on the drivers we run on; a larger image could not be uploaded as one
  // texture anyway (Texture::upload scales one past the context's own limit down).
  int maxSide = int(std::min<int64_t>(inputLimits().imageSide, INT32_MAX));
  // image.pixels: 64 Mpx = 256 MiB of RGBA8 (~340 MiB on the GPU with mips): an 8192 x 8192
  // texture, above anything the scenes use, and what a WebGL tab can still afford.
  int64_t maxPixels = inputLimits().imagePixels;
  // image.expansion: decoded RGBA8 bytes per byte of the file, so a few bytes of header
  // claiming millions of pixels (a TGA or BMP "accepted as black") are refused too.
  int64_t maxExpansion = inputLimits().imageExpansion;
};

// Decodes PNG/JPG/BMP/TGA bytes through stb_image as RGBA8. False with `error` naming `name`
// ("cannot decode image 'NAME': cause"), also when the header is over `limits`.
bool decodeImage(const uint8_t* bytes, size_t size, const std::string& name, Image& out,
                 std::string& error, const ImageLimits& limits = {});

// Reads the file, then decodeImage with the path as the name.
bool loadImage(const std::string& path, Image& out, std::string& error,
               const ImageLimits& limits = {});

// `image` reduced to `width` x `height` (each no larger than the image's), every output pixel
// the mean of the input pixels its box covers. The bytes are averaged as stored (sRGB as
// sRGB): this is the fallback for a texture past the context's limit, not a mip generator.
Image downscaled(const Image& image, int width, int height);

// Writes a PNG atomically: to a temporary beside `path`, then renamed over it, so a failed
// write never replaces a good file with a truncated one.
bool writePng(const std::string& path, const Image& image, std::string& error);

// Writes `bytes` to `path` atomically (same temporary + rename).
bool writeFileAtomic(const std::string& path, const std::string& bytes, std::string& error);

}  // namespace td
