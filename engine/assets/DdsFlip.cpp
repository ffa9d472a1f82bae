#include "DdsFlip.h"

#include <algorithm>
#include <cstring>

namespace td {

namespace {

// BC1 colour block: 2 x 16-bit endpoints, then 4 bytes of 2-bit indices, one byte per row.
void flipColorRows(uint8_t* block, int rows) {
  std::reverse(block + 4, block + 4 + rows);
}

// BC2 alpha: 8 bytes, 4-bit alpha per texel, two bytes per row.
void flipExplicitAlphaRows(uint8_t* block, int rows) {
  for (int r = 0; r < rows / 2; ++r)
    for (int b = 0; b < 2; ++b) std::swap(block[r * 2 + b], block[(rows - 1 - r) * 2 + b]);
}

// BC3 alpha: 2 endpoint bytes, then 48 bits of 3-bit indices, 12 bits per row.
void flipInterpolatedAlphaRows(uint8_t* block, int rows) {
  uint64_t bits = 0;
  for (int i = 0; i < 6; ++i) bits |= uint64_t(block[2 + i]) << (8 * i);
  uint64_t flipped = bits;
  for (int r = 0; r < rows; ++r) {
    const uint64_t row = (bits >> (12 * r)) & 0xFFF;
    flipped &= ~(uint64_t(0xFFF) << (12 * (rows - 1 - r)));
    flipped |= row << (12 * (rows - 1 - r));
  }
  for (int i = 0; i < 6; ++i) block[2 + i] = uint8_t(flipped >> (8 * i));
}

void flipBlockLevel(DdsLevel& level, DdsFormat format) {
  const int blockBytes = (format == DdsFormat::BC1 || format == DdsFormat::BC1A) ? 8 : 16;
  const int bw = std::max(1, (level.width + 3) / 4), bh = std::max(1, (level.height + 3) / 4);
  const int rows = level.height < 4 ? level.height : 4;
  const size_t rowBytes = size_t(bw) * blockBytes;
  std::vector<uint8_t> tmp(rowBytes);
  for (int y = 0; y < bh / 2; ++y) {
    uint8_t* a = level.data.data() + rowBytes * y;
    uint8_t* b = level.data.data() + rowBytes * (bh - 1 - y);
    std::memcpy(tmp.data(), a, rowBytes);
    std::memcpy(a, b, rowBytes);
    std::memcpy(b, tmp.data(), rowBytes);
  }
  for (int i = 0; i < bw * bh; ++i) {
    uint8_t* block = level.data.data() + size_t(i) * blockBytes;
    if (format == DdsFormat::BC2) {
      flipExplicitAlphaRows(block, rows);
      flipColorRows(block + 8, rows);
    } else if (format == DdsFormat::BC3) {
      flipInterpolatedAlphaRows(block, rows);
      flipColorRows(block + 8, rows);
    } else {
      flipColorRows(block, rows);
    }
  }
}

void flipPixelLevel(DdsLevel& level) {
  const size_t row = size_t(level.width) * 4;
  std::vector<uint8_t> tmp(row);
  for (int y = 0; y < level.height / 2; ++y) {
    uint8_t* a = level.data.data() + row * y;
    uint8_t* b = level.data.data() + row * (level.height - 1 - y);
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
}

}  // namespace

void flipVertically(DdsImage& image) {
  for (DdsLevel& level : image.levels) {
    if (image.compressed()) flipBlockLevel(level, image.format);
    else flipPixelLevel(level);
  }
}

}  // namespace td
