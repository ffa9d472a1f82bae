#include "Image.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

namespace td {

bool loadImage(const std::string& path, Image& out, std::string& error) {
  int w = 0, h = 0, n = 0;
  stbi_uc* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (!data) {
    FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) {
      error = "cannot open image '" + path + "': " + std::strerror(errno);
    } else {
      std::fclose(f);
      error = "cannot decode image '" + path + "': " + stbi_failure_reason();
    }
    return false;
  }
  out.width = w;
  out.height = h;
  out.pixels.assign(data, data + static_cast<size_t>(w) * h * 4);
  stbi_image_free(data);
  return true;
}

static bool writeWithTemporary(const std::string& path, std::string& error,
                               const auto& writeTo) {
  const std::string tmp = path + ".tmp-teardrop";
  if (!writeTo(tmp)) {
    std::remove(tmp.c_str());
    error = "cannot write '" + path + "': " + (errno ? std::strerror(errno) : "write failed");
    return false;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    error = "cannot replace '" + path + "': " + std::strerror(errno);
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

bool writePng(const std::string& path, const Image& image, std::string& error) {
  if (image.width <= 0 || image.height <= 0) {
    error = "cannot write '" + path + "': a PNG needs at least 1x1 pixels, the image is " +
            std::to_string(image.width) + "x" + std::to_string(image.height);
    return false;
  }
  errno = 0;
  return writeWithTemporary(path, error, [&](const std::string& tmp) {
    return stbi_write_png(tmp.c_str(), image.width, image.height, 4, image.pixels.data(),
                          image.width * 4) != 0;
  });
}

bool writeFileAtomic(const std::string& path, const std::string& bytes, std::string& error) {
  errno = 0;
  return writeWithTemporary(path, error, [&](const std::string& tmp) {
    FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) return false;
    const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    return std::fclose(f) == 0 && ok;
  });
}

}  // namespace td
