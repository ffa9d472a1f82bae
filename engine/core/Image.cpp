#include "Image.h"

#include <cerrno>
#include <cstdio>
#include <cstdint>
#include <cstring>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include "ErrorId.h"
#include "MappedFile.h"

namespace td {

namespace {

// stb_image grows its IDAT buffer to each chunk's length field before reading the chunk, so a
// 100-byte PNG claiming a 2 GiB chunk made it allocate 2 GiB (found by fuzz/image_fuzzer). No
// chunk can be longer than what is left of the input: the chunks are walked first, as stb_image
// walks them, up to IEND.
uint32_t bigEndian32(const uint8_t* p) {
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

bool isPng(const uint8_t* bytes, size_t size) {
  static const uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return size >= 8 && std::memcmp(bytes, kSignature, 8) == 0;
}

// The size in a PNG's IHDR, read here because stb_image's own check on it (over 2^30 bytes of
// pixels) fails with the message of whichever format it tried last.
bool pngSize(const uint8_t* bytes, size_t size, int64_t& w, int64_t& h) {
  if (!isPng(bytes, size) || size < 24 || std::memcmp(bytes + 12, "IHDR", 4) != 0) return false;
  w = bigEndian32(bytes + 16);
  h = bigEndian32(bytes + 20);
  return true;
}

bool pngChunksFit(const uint8_t* bytes, size_t size, std::string& cause) {
  if (!isPng(bytes, size)) return true;
  for (size_t at = 8; at <= size && size - at >= 8;) {
    const uint32_t length = bigEndian32(bytes + at);
    const size_t left = size - at - 8;  // after the length and the type
    if (length > left) {
      cause = "a PNG chunk at byte " + std::to_string(at) + " claims " + std::to_string(length) +
              " bytes, more than the " + std::to_string(left) + " left in the file";
      return false;
    }
    if (std::memcmp(bytes + at + 4, "IEND", 4) == 0) break;
    at += 8 + size_t(length) + 4;  // length, type, data, CRC
  }
  return true;
}

}  // namespace

bool decodeImage(const uint8_t* bytes, size_t size, const std::string& name, Image& out,
                 std::string& error, const ImageLimits& limits) {
  const auto fail = [&](const std::string& cause, ErrorId id = ErrorId::ImageDecode) {
    error = withErrorId(id, "cannot decode image '" + name + "': " + cause);
    return false;
  };
  // stb_image takes an int length; a file over 2 GiB is no texture we load.
  if (size > size_t(INT32_MAX)) return fail("the file is over 2 GiB", ErrorId::ImageTooLarge);
  const int length = int(size);
  const auto sizeCause = [&](int64_t w, int64_t h) -> std::string {
    const std::string pixels = std::to_string(w) + "x" + std::to_string(h) + " pixels";
    // stb_image "decoded" a 0 x 0 PNM (found by fuzz/image_fuzzer before PNM was left out):
    // an image with no pixels is refused whatever the format.
    if (w <= 0 || h <= 0) return pixels + ": the image is empty";
    if (w > limits.maxSide || h > limits.maxSide)
      return pixels + " is over the limit of " + std::to_string(limits.maxSide) +
             " per side (image.side)";
    if (w * h > limits.maxPixels)
      return pixels + " is over the budget of " + std::to_string(limits.maxPixels) +
             " pixels (image.pixels)";
    // Compressed formats decode to at most ~1032 bytes per byte (deflate) and uncompressed
    // ones hold their pixels, so a header claiming far more than its file can encode is no
    // image: stb_image would allocate and "decode" it as black.
    if (double(w) * double(h) * 4.0 > double(limits.maxExpansion) * double(size))
      return pixels + " (" + std::to_string(w * h * 4) + " bytes of RGBA) from a file of " +
             std::to_string(size) + " bytes is more than " + std::to_string(limits.maxExpansion) +
             " bytes per byte of file, " + overLimit(&InputLimits::imageExpansion, limits.maxExpansion);
    return "";
  };
  int64_t pngW = 0, pngH = 0;
  if (pngSize(bytes, size, pngW, pngH) && !sizeCause(pngW, pngH).empty())
    return fail(sizeCause(pngW, pngH), ErrorId::ImageTooLarge);
  int w = 0, h = 0, n = 0;
  if (!stbi_info_from_memory(bytes, length, &w, &h, &n)) return fail(stbi_failure_reason());
  if (const std::string cause = sizeCause(w, h); !cause.empty())
    return fail(cause, w <= 0 || h <= 0 ? ErrorId::ImageDecode : ErrorId::ImageTooLarge);
  std::string cause;
  if (!pngChunksFit(bytes, size, cause)) return fail(cause);
  stbi_uc* data = stbi_load_from_memory(bytes, length, &w, &h, &n, 4);
  if (!data) return fail(stbi_failure_reason());
  out.width = w;
  out.height = h;
  out.pixels.assign(data, data + static_cast<size_t>(w) * h * 4);
  stbi_image_free(data);
  return true;
}

bool loadImage(const std::string& path, Image& out, std::string& error,
               const ImageLimits& limits) {
  // Mapped, not read: MappedFile refuses what is not a regular file, so a scene naming
  // /dev/zero as a texture fails at once instead of reading until memory runs out.
  std::string cause;
  const std::shared_ptr<const MappedFile> file =
      MappedFile::open(path, cause, true, &InputLimits::imageFileBytes);
  if (!file) {
    if (cause.rfind(path + ": ", 0) == 0) cause.erase(0, path.size() + 2);
    error = "cannot open image '" + path + "': " + cause;  // the cause ends with its id
    return false;
  }
  return decodeImage(file->data(), file->size(), path, out, error, limits);
}

Image downscaled(const Image& image, int width, int height) {
  Image out;
  out.width = std::clamp(width, 1, std::max(image.width, 1));
  out.height = std::clamp(height, 1, std::max(image.height, 1));
  out.pixels.assign(size_t(out.width) * out.height * 4, 0);
  if (image.width <= 0 || image.height <= 0) return out;
  // Output x covers input columns [x * w / W, (x + 1) * w / W), at least one.
  const auto span = [](int i, int from, int to) {
    const int a = int(int64_t(i) * from / to);
    const int b = std::max(a + 1, int(int64_t(i + 1) * from / to));
    return std::pair<int, int>(a, b);
  };
  for (int y = 0; y < out.height; ++y) {
    const auto [y0, y1] = span(y, image.height, out.height);
    for (int x = 0; x < out.width; ++x) {
      const auto [x0, x1] = span(x, image.width, out.width);
      uint64_t sum[4] = {0, 0, 0, 0};
      for (int sy = y0; sy < y1; ++sy)
        for (int sx = x0; sx < x1; ++sx)
          for (int c = 0; c < 4; ++c) sum[c] += image.at(sx, sy)[c];
      const uint64_t n = uint64_t(y1 - y0) * uint64_t(x1 - x0);
      uint8_t* p = &out.pixels[(size_t(y) * out.width + x) * 4];
      for (int c = 0; c < 4; ++c) p[c] = uint8_t((sum[c] + n / 2) / n);
    }
  }
  return out;
}

static bool writeWithTemporary(const std::string& path, std::string& error,
                               const auto& writeTo) {
  const std::string tmp = path + ".tmp-teardrop";
  if (!writeTo(tmp)) {
    std::remove(tmp.c_str());
    error = withErrorId(ErrorId::FileWrite,
                        "cannot write '" + path + "': " + (errno ? std::strerror(errno) : "write failed"));
    return false;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    error = withErrorId(ErrorId::FileWrite, "cannot replace '" + path + "': " + std::strerror(errno));
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

bool writePng(const std::string& path, const Image& image, std::string& error) {
  if (image.width <= 0 || image.height <= 0) {
    error = withErrorId(ErrorId::FileWrite,
                        "cannot write '" + path + "': a PNG needs at least 1x1 pixels, the image is " +
                            std::to_string(image.width) + "x" + std::to_string(image.height));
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
