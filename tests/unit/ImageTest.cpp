#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <stb/stb_image_write.h>

#include "ErrorAssertions.h"
#include "core/Image.h"
#include "core/ImageCompare.h"

namespace td {
namespace {

// A 4x4 RGBA PNG made in memory by the engine's image writer library.
std::vector<uint8_t> smallPng() {
  std::vector<uint8_t> pixels(4 * 4 * 4);
  for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = uint8_t(i * 13);
  std::vector<uint8_t> png;
  stbi_write_png_to_func(
      [](void* out, void* data, int size) {
        auto* bytes = static_cast<uint8_t*>(data);
        static_cast<std::vector<uint8_t>*>(out)->insert(
            static_cast<std::vector<uint8_t>*>(out)->end(), bytes, bytes + size);
      },
      &png, 4, 4, 4, pixels.data(), 16);
  return png;
}

// An 8x8 baseline JPEG made in memory by the engine's image writer library.
std::vector<uint8_t> smallJpeg() {
  std::vector<uint8_t> pixels(8 * 8 * 3);
  for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = uint8_t(i * 7);
  std::vector<uint8_t> jpg;
  stbi_write_jpg_to_func(
      [](void* out, void* data, int size) {
        auto* bytes = static_cast<uint8_t*>(data);
        static_cast<std::vector<uint8_t>*>(out)->insert(
            static_cast<std::vector<uint8_t>*>(out)->end(), bytes, bytes + size);
      },
      &jpg, 8, 8, 3, pixels.data(), 90);
  return jpg;
}

void putBe32(std::vector<uint8_t>& b, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = uint8_t(v >> (24 - 8 * i));
}
void putLe(std::vector<uint8_t>& b, size_t at, uint32_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) b[at + i] = uint8_t(v >> (8 * i));
}

// The PNG with its IHDR (after the 8-byte signature and the chunk's length and type) claiming
// another size: the pixels stay 4x4, only the header lies.
std::vector<uint8_t> pngClaiming(uint32_t width, uint32_t height) {
  std::vector<uint8_t> png = smallPng();
  putBe32(png, 16, width);
  putBe32(png, 20, height);
  return png;
}

// An uncompressed 32-bit TGA header (18 bytes) with no pixels after it.
std::vector<uint8_t> tgaClaiming(uint16_t width, uint16_t height) {
  std::vector<uint8_t> tga(18, 0);
  tga[2] = 2;  // uncompressed true colour
  putLe(tga, 12, width, 2);
  putLe(tga, 14, height, 2);
  tga[16] = 32;
  return tga;
}

// A 24-bit BMP header (BITMAPFILEHEADER + BITMAPINFOHEADER) with no pixels after it.
std::vector<uint8_t> bmpClaiming(uint32_t width, uint32_t height) {
  std::vector<uint8_t> bmp(54, 0);
  bmp[0] = 'B', bmp[1] = 'M';
  putLe(bmp, 10, 54, 4);  // pixel data offset
  putLe(bmp, 14, 40, 4);  // info header size
  putLe(bmp, 18, width, 4);
  putLe(bmp, 22, height, 4);
  putLe(bmp, 26, 1, 2);   // planes
  putLe(bmp, 28, 24, 2);  // bits per pixel
  return bmp;
}

// A baseline JPEG up to its frame header (SOI, SOF0 with three components): enough for the
// size, nothing to decode.
std::vector<uint8_t> jpegClaiming(uint16_t width, uint16_t height) {
  std::vector<uint8_t> jpg = {0xFF, 0xD8, 0xFF, 0xC0, 0x00, 0x11, 0x08, 0, 0, 0, 0, 0x03,
                              0x01, 0x11, 0x00, 0x02, 0x11, 0x00, 0x03, 0x11, 0x00};
  jpg[7] = uint8_t(height >> 8), jpg[8] = uint8_t(height);
  jpg[9] = uint8_t(width >> 8), jpg[10] = uint8_t(width);
  return jpg;
}

std::string decodeError(const std::vector<uint8_t>& bytes, const ImageLimits& limits = {}) {
  Image image;
  std::string error;
  EXPECT_FALSE(decodeImage(bytes.data(), bytes.size(), "bomb.img", image, error, limits));
  EXPECT_TRUE(image.pixels.empty());
  return error;
}

TEST(Image, DecodesAPngFromMemory) {
  const std::vector<uint8_t> png = smallPng();
  Image image;
  std::string error;
  ASSERT_TRUE(decodeImage(png.data(), png.size(), "small.png", image, error)) << error;
  EXPECT_EQ(image.width, 4);
  EXPECT_EQ(image.height, 4);
  EXPECT_EQ(image.pixels.size(), 64u);
  EXPECT_EQ(image.at(1, 0)[0], uint8_t(4 * 13));
}

// The bounds: headers are checked before stb_image allocates anything (ImageLimits).
TEST(Image, HeadersClaimingMoreThanTheSideLimitAreRefusedBeforeDecoding) {
  const std::string cause = "100000x100000 pixels is over the limit of 16384 per side (image.side)";
  EXPECT_EQ(test::withoutId(decodeError(pngClaiming(100000, 100000)), ErrorId::ImageTooLarge),
            "cannot decode image 'bomb.img': " + cause);
  EXPECT_EQ(errorIdOf(decodeError(pngClaiming(16385, 1))), ErrorId::ImageTooLarge);
  EXPECT_NE(decodeError(pngClaiming(16385, 1)).find("16385x1"), std::string::npos);
  for (const auto& header : {tgaClaiming(65535, 65535), bmpClaiming(100000, 100000),
                             jpegClaiming(60000, 60000)})
    EXPECT_EQ(errorIdOf(decodeError(header)), ErrorId::ImageTooLarge) << decodeError(header);
  EXPECT_NE(decodeError(tgaClaiming(65535, 65535)).find("65535x65535"),
            std::string::npos);
  EXPECT_NE(decodeError(bmpClaiming(100000, 100000)).find("100000x100000"),
            std::string::npos);
  EXPECT_NE(decodeError(jpegClaiming(60000, 60000)).find("60000x60000"),
            std::string::npos);
}

TEST(Image, HeadersWithinTheSidesButOverThePixelBudgetAreRefused) {
  // 16384 x 16384 is 256 M pixels (1 GiB of RGBA8), four times the 64 M budget.
  const std::string error = decodeError(pngClaiming(16384, 16384));
  EXPECT_EQ(errorIdOf(error), ErrorId::ImageTooLarge) << error;
  EXPECT_NE(error.find("16384x16384"), std::string::npos) << error;
  EXPECT_NE(error.find("67108864"), std::string::npos) << error;
  EXPECT_EQ(errorIdOf(decodeError(tgaClaiming(16384, 8193))), ErrorId::ImageTooLarge);
}

TEST(Image, TheLimitsAreTheCallersToChoose) {
  ImageLimits tiny;
  tiny.maxSide = 3;
  EXPECT_NE(decodeError(smallPng(), tiny).find("4x4 pixels is over the limit of 3 per side"),
            std::string::npos);
  ImageLimits budget;
  budget.maxPixels = 15;
  EXPECT_NE(decodeError(smallPng(), budget).find("over the budget of 15 pixels"),
            std::string::npos);
}

// Found by fuzz/image_fuzzer: stb_image 2.27 took a Huffman table whose code counts sum past
// 256 and wrote the excess past its arrays (third_party/stb has 2.30, which refuses it).
// Here the table is an extra one that no scan uses, so without the check the image decodes.
TEST(Image, AJpegHuffmanTableOfMoreThan256CodesIsRefused) {
  const std::vector<uint8_t> jpg = smallJpeg();
  Image image;
  std::string error;
  ASSERT_TRUE(decodeImage(jpg.data(), jpg.size(), "ok.jpg", image, error)) << error;
  // DHT: length 2 + 17 + 257, class AC, table 3; 2 codes of 15 bits and 255 of 16 bits.
  std::vector<uint8_t> dht = {0xFF, 0xC4, 0x01, 0x14, 0x13};
  for (int i = 0; i < 16; ++i) dht.push_back(i == 14 ? 2 : i == 15 ? 255 : 0);
  for (int i = 0; i < 257; ++i) dht.push_back(uint8_t(i));
  std::vector<uint8_t> bad(jpg.begin(), jpg.begin() + 2);  // SOI
  bad.insert(bad.end(), dht.begin(), dht.end());
  bad.insert(bad.end(), jpg.begin() + 2, jpg.end());
  // stb_image refuses it while reading the header; its message is the last format's it tried.
  EXPECT_EQ(decodeError(bad).rfind("cannot decode image 'bomb.img': ", 0), 0u);
}

// Found by fuzz/image_fuzzer: stb_image sized its buffer from an IDAT chunk's length before
// reading it, 2 GiB for a PNG of 100 bytes.
TEST(Image, APngChunkLongerThanTheFileIsRefusedBeforeAllocating) {
  std::vector<uint8_t> png = smallPng();
  // The first chunk after IHDR (8 + 25 bytes in) is the IDAT: its length now claims 2 GiB.
  ASSERT_EQ(std::string(png.begin() + 37, png.begin() + 41), "IDAT");
  putBe32(png, 33, 0x7fffffff);
  const std::string error = decodeError(png);
  EXPECT_EQ(errorIdOf(error), ErrorId::ImageDecode) << error;
  EXPECT_EQ(error.rfind("cannot decode image 'bomb.img': ", 0), 0u) << error;
  EXPECT_NE(error.find("2147483647"), std::string::npos) << error;  // the claim it refused
}

// Found by fuzz/image_fuzzer: an empty IDAT chunk first made stb_image memcpy 0 bytes to a
// null buffer (undefined behaviour, caught by UBSan; the local change in third_party/stb).
// Empty chunks are legal: the image still decodes.
TEST(Image, AnEmptyIdatChunkBeforeTheDataIsAllowed) {
  const std::vector<uint8_t> png = smallPng();
  // 0-length IDAT with its CRC (of "IDAT"), between IHDR and the real IDAT at byte 33.
  const std::vector<uint8_t> empty = {0, 0, 0, 0, 'I', 'D', 'A', 'T', 0x35, 0xaf, 0x06, 0x1e};
  std::vector<uint8_t> withEmpty(png.begin(), png.begin() + 33);
  withEmpty.insert(withEmpty.end(), empty.begin(), empty.end());
  withEmpty.insert(withEmpty.end(), png.begin() + 33, png.end());
  Image image;
  std::string error;
  ASSERT_TRUE(decodeImage(withEmpty.data(), withEmpty.size(), "empty-idat.png", image, error))
      << error;
  EXPECT_EQ(image.width, 4);
}

// Found by fuzz/image_fuzzer: stb_image "decoded" a 0 x 0 PNM and overflowed an int reading
// a long PNM width. Only PNG, JPG, BMP and TGA are compiled in now (StbImplementation.cpp).
TEST(Image, FormatsTheEngineDoesNotReadAreRefused) {
  const std::vector<std::string> others = {"P6\n0 0\n255\n", "P6" + std::string(120, '9') + "8\r",
                                          std::string("GIF89a\1\0\1\0\0\0\0", 13),
                                          "#?RADIANCE\n"};
  for (const std::string& other : others) {
    const std::string error = decodeError(std::vector<uint8_t>(other.begin(), other.end()));
    EXPECT_EQ(errorIdOf(error), ErrorId::ImageDecode) << other << ": " << error;
    EXPECT_EQ(error.rfind("cannot decode image 'bomb.img': ", 0), 0u) << error;
  }
}

TEST(Image, GarbageAndTruncatedFilesFailNamingTheInput) {
  const std::vector<uint8_t> png = smallPng();
  // Every cut before the final IEND chunk (12 bytes) loses pixels.
  for (size_t n = 0; n + 12 < png.size(); ++n) {
    const std::vector<uint8_t> cut(png.begin(), png.begin() + long(n));
    EXPECT_EQ(decodeError(cut).rfind("cannot decode image 'bomb.img': ", 0), 0u) << n;
  }
}

TEST(Image, LoadErrorsNameThePath) {
  Image image;
  std::string error;
  EXPECT_FALSE(loadImage("/nonexistent/teardrop/x.png", image, error));
  EXPECT_EQ(error.rfind("cannot open image '/nonexistent/teardrop/x.png': ", 0), 0u) << error;
  EXPECT_FALSE(loadImage("/", image, error));
  EXPECT_EQ(errorIdOf(error), ErrorId::FileNotRegular) << error;
  EXPECT_NE(error.find("directory"), std::string::npos) << error;
  // A scene can name any path as a texture: a device that never ends is refused, not read.
  EXPECT_FALSE(loadImage("/dev/zero", image, error));
  EXPECT_EQ(errorIdOf(error), ErrorId::FileNotRegular) << error;
  EXPECT_EQ(error.rfind("cannot open image '/dev/zero': ", 0), 0u) << error;
}

}  // namespace
}  // namespace td

namespace td {
namespace {

// PSNR over the colour channels: equal pictures are infinite, one channel of one pixel off by
// 245 in a 2x1 picture gives a mean squared error of 245^2 / 6, alpha differences count
// for nothing, and pictures of different sizes are 0.
TEST(ImageCompare, PeakSignalToNoiseOverColourChannels) {
  Image a;
  a.width = 2, a.height = 1;
  a.pixels = {10, 20, 30, 255, 40, 50, 60, 255};
  Image b = a;
  EXPECT_TRUE(std::isinf(peakSignalToNoise(a, b)));
  b.pixels[3] = 0;
  EXPECT_TRUE(std::isinf(peakSignalToNoise(a, b)));
  b.pixels[0] = 255;  // 245 off
  const double expected = 10.0 * std::log10(255.0 * 255.0 / (245.0 * 245.0 / 6.0));
  EXPECT_NEAR(peakSignalToNoise(a, b), expected, 1e-9);
  Image c = a;
  c.width = 1, c.height = 2;
  EXPECT_EQ(peakSignalToNoise(a, c), 0.0);
}

}  // namespace
}  // namespace td
