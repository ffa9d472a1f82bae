#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace td {

// Tightly packed RGBA8, top row first.
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;
  const uint8_t* at(int x, int y) const { return &pixels[(static_cast<size_t>(y) * width + x) * 4]; }
};

// Loads PNG/JPG/BMP/TGA through stb_image as RGBA8. False with `error` naming the file.
bool loadImage(const std::string& path, Image& out, std::string& error);

// Writes a PNG atomically: to a temporary beside `path`, then renamed over it, so a failed
// write never replaces a good file with a truncated one.
bool writePng(const std::string& path, const Image& image, std::string& error);

// Writes `bytes` to `path` atomically (same temporary + rename).
bool writeFileAtomic(const std::string& path, const std::string& bytes, std::string& error);

}  // namespace td
