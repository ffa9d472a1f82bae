// Fuzzes the engine's image decoding (PNG, JPG, BMP, TGA and whatever else stb_image
// recognises) through decodeImage, with the header checks in front of it. The limits are
// smaller than the engine's (ImageLimits{}) so a run that decodes stays cheap; the check is
// the same code, and tests/unit/ImageTest.cpp covers the engine's own numbers.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/Image.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  td::ImageLimits limits;
  limits.maxSide = 4096;
  limits.maxPixels = int64_t(1) << 18;  // 512 x 512
  td::Image image;
  std::string error;
  const std::string name = "fuzz.img";
  if (!td::decodeImage(data, size, name, image, error, limits)) {
    if (error.rfind("cannot decode image '" + name + "': ", 0) != 0) std::abort();
    return 0;
  }
  if (image.width <= 0 || image.height <= 0 || image.width > limits.maxSide ||
      image.height > limits.maxSide || int64_t(image.width) * image.height > limits.maxPixels ||
      image.pixels.size() != size_t(image.width) * image.height * 4)
    std::abort();
  return 0;
}
