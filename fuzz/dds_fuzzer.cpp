// Fuzzes the DDS reader, then the vertical flip every DDS gets at upload (DdsFlip), on what
// it accepts: a clean success with consistent levels, or an error naming the file.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "assets/Dds.h"
#include "assets/DdsFlip.h"

namespace {

size_t levelBytes(const td::DdsImage& image, const td::DdsLevel& level) {
  if (!image.compressed()) return size_t(level.width) * level.height * 4;
  const size_t blocks =
      size_t(std::max(1, (level.width + 3) / 4)) * size_t(std::max(1, (level.height + 3) / 4));
  const bool bc1 = image.format == td::DdsFormat::BC1 || image.format == td::DdsFormat::BC1A;
  return blocks * (bc1 ? 8 : 16);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  td::DdsImage image;
  std::string error;
  if (!td::parseDds(data, size, "fuzz.dds", image, error)) {
    if (error.rfind("fuzz.dds: ", 0) != 0) std::abort();
    return 0;
  }
  if (image.levels.empty() || image.levels[0].width != image.width ||
      image.levels[0].height != image.height)
    std::abort();
  for (size_t i = 0; i < image.levels.size(); ++i) {
    const td::DdsLevel& l = image.levels[i];
    if (l.width != std::max(1, image.width >> i) || l.height != std::max(1, image.height >> i) ||
        l.data.size() != levelBytes(image, l))
      std::abort();
  }
  td::flipVertically(image);
  return 0;
}
