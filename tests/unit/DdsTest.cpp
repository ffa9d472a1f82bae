#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/ErrorId.h"
#include "assets/Dds.h"

namespace td {
namespace {

namespace fs = std::filesystem;

constexpr uint32_t DDSD_CAPS = 0x1, DDSD_HEIGHT = 0x2, DDSD_WIDTH = 0x4, DDSD_PITCH = 0x8,
                   DDSD_PIXELFORMAT = 0x1000, DDSD_MIPMAPCOUNT = 0x20000;
constexpr uint32_t DDPF_ALPHAPIXELS = 0x1, DDPF_FOURCC = 0x4, DDPF_RGB = 0x40;
constexpr uint32_t DDSCAPS2_CUBEMAP = 0x200, DDSCAPS2_VOLUME = 0x200000;

constexpr uint32_t fourCC(const char (&s)[5]) {
  return uint32_t(uint8_t(s[0])) | uint32_t(uint8_t(s[1])) << 8 | uint32_t(uint8_t(s[2])) << 16 |
         uint32_t(uint8_t(s[3])) << 24;
}

// Every header field the parser looks at, so tests can write files the encoder never would.
struct RawHeader {
  uint32_t headerSize = 124, flags = DDSD_CAPS | DDSD_HEIGHT | DDSD_WIDTH | DDSD_PIXELFORMAT;
  uint32_t width = 4, height = 4, pitch = 0, mipCount = 0;
  uint32_t pfSize = 32, pfFlags = DDPF_FOURCC, fourCC = 0, bitCount = 0;
  uint32_t masks[4] = {0, 0, 0, 0};
  uint32_t caps2 = 0;
};

void put32(std::vector<uint8_t>& out, size_t offset, uint32_t value) {
  for (int i = 0; i < 4; ++i) out[offset + i] = uint8_t(value >> (8 * i));
}

std::vector<uint8_t> rawDds(const RawHeader& h, const std::vector<uint8_t>& data = {}) {
  std::vector<uint8_t> out(128 + data.size(), 0);
  std::copy(data.begin(), data.end(), out.begin() + 128);
  out[0] = 'D', out[1] = 'D', out[2] = 'S', out[3] = ' ';
  put32(out, 4, h.headerSize);
  put32(out, 8, h.flags);
  put32(out, 12, h.height);
  put32(out, 16, h.width);
  put32(out, 20, h.pitch);
  put32(out, 28, h.mipCount);
  put32(out, 76, h.pfSize);
  put32(out, 80, h.pfFlags);
  put32(out, 84, h.fourCC);
  put32(out, 88, h.bitCount);
  for (int i = 0; i < 4; ++i) put32(out, 92 + 4 * i, h.masks[i]);
  put32(out, 112, h.caps2);
  return out;
}

RawHeader dxt1(uint32_t width, uint32_t height) {
  RawHeader h;
  h.width = width, h.height = height, h.fourCC = fourCC("DXT1");
  return h;
}

RawHeader rgb(uint32_t bitCount, uint32_t r, uint32_t g, uint32_t b, uint32_t a = 0) {
  RawHeader h;
  h.pfFlags = DDPF_RGB | (a ? DDPF_ALPHAPIXELS : 0);
  h.bitCount = bitCount;
  h.masks[0] = r, h.masks[1] = g, h.masks[2] = b, h.masks[3] = a;
  return h;
}

std::vector<uint8_t> pattern(size_t size, uint8_t seed) {
  std::vector<uint8_t> bytes(size);
  for (size_t i = 0; i < size; ++i) bytes[i] = uint8_t(seed + i * 7);
  return bytes;
}

size_t bcLevelBytes(DdsFormat format, int w, int h) {
  const size_t block = format == DdsFormat::BC1 || format == DdsFormat::BC1A ? 8 : 16;
  return size_t(std::max(1, (w + 3) / 4)) * size_t(std::max(1, (h + 3) / 4)) * block;
}

DdsImage makeImage(DdsFormat format, int width, int height, int levelCount) {
  DdsImage image;
  image.format = format;
  image.width = width, image.height = height;
  int w = width, h = height;
  for (int k = 0; k < levelCount; ++k) {
    const size_t bytes =
        format == DdsFormat::RGBA8 ? size_t(w) * h * 4 : bcLevelBytes(format, w, h);
    image.levels.push_back({w, h, pattern(bytes, uint8_t(k * 31 + 1))});
    w = std::max(1, w / 2), h = std::max(1, h / 2);
  }
  return image;
}

void expectSameImage(const DdsImage& expected, const DdsImage& actual) {
  EXPECT_EQ(actual.format, expected.format);
  EXPECT_EQ(actual.width, expected.width);
  EXPECT_EQ(actual.height, expected.height);
  ASSERT_EQ(actual.levels.size(), expected.levels.size());
  for (size_t k = 0; k < expected.levels.size(); ++k) {
    EXPECT_EQ(actual.levels[k].width, expected.levels[k].width) << "level " << k;
    EXPECT_EQ(actual.levels[k].height, expected.levels[k].height) << "level " << k;
    EXPECT_EQ(actual.levels[k].data, expected.levels[k].data) << "level " << k;
  }
}

DdsImage roundTrip(const DdsImage& image) {
  const std::vector<uint8_t> file = encodeDds(image);
  DdsImage parsed;
  std::string error;
  EXPECT_TRUE(parseDds(file.data(), file.size(), "roundtrip.dds", parsed, error)) << error;
  return parsed;
}

// A rejection must name the file first, carry its id and say why (quoting the values).
void expectRejected(const std::vector<uint8_t>& file, const std::string& cause,
                    ErrorId id = ErrorId::DdsInvalid) {
  DdsImage image;
  std::string error;
  EXPECT_FALSE(parseDds(file.data(), file.size(), "bad.dds", image, error));
  EXPECT_EQ(error.rfind("bad.dds: ", 0), 0u) << error;
  EXPECT_EQ(errorIdName(errorIdOf(error)), errorIdName(id)) << error;
  EXPECT_NE(error.find(cause), std::string::npos) << "expected '" << cause << "' in: " << error;
}

TEST(Dds, FormatNames) {
  EXPECT_STREQ(ddsFormatName(DdsFormat::RGBA8), "RGBA8");
  EXPECT_STREQ(ddsFormatName(DdsFormat::BC1), "BC1 (DXT1)");
  EXPECT_STREQ(ddsFormatName(DdsFormat::BC1A), "BC1A (DXT1 with alpha)");
  EXPECT_STREQ(ddsFormatName(DdsFormat::BC2), "BC2 (DXT3)");
  EXPECT_STREQ(ddsFormatName(DdsFormat::BC3), "BC3 (DXT5)");
  DdsImage image;
  EXPECT_FALSE(image.compressed());
  image.format = DdsFormat::BC3;
  EXPECT_TRUE(image.compressed());
}

TEST(Dds, Rgba8RoundTripsWithThreeMipLevels) {
  const DdsImage image = makeImage(DdsFormat::RGBA8, 8, 4, 3);
  const DdsImage parsed = roundTrip(image);
  expectSameImage(image, parsed);
  ASSERT_EQ(parsed.levels.size(), 3u);
  EXPECT_EQ(parsed.levels[2].width, 2);
  EXPECT_EQ(parsed.levels[2].height, 1);
}

TEST(Dds, Bc1RoundTrips) {
  const DdsImage image = makeImage(DdsFormat::BC1, 16, 8, 1);
  const DdsImage parsed = roundTrip(image);
  expectSameImage(image, parsed);
  EXPECT_EQ(parsed.levels[0].data.size(), 4u * 2u * 8u);
}

TEST(Dds, Bc1NonMultipleOf4RoundTripsDownTo1x1) {
  const DdsImage image = makeImage(DdsFormat::BC1, 10, 6, 4);  // 10x6 5x3 2x1 1x1
  expectSameImage(image, roundTrip(image));
}

TEST(Dds, Bc1aAndBc2RoundTrip) {
  for (DdsFormat format : {DdsFormat::BC1A, DdsFormat::BC2}) {
    const DdsImage image = makeImage(format, 8, 8, 4);
    expectSameImage(image, roundTrip(image));
  }
}

TEST(Dds, Bc3NonMultipleOf4RoundTripsDownTo1x1) {
  const DdsImage image = makeImage(DdsFormat::BC3, 10, 6, 4);
  const DdsImage parsed = roundTrip(image);
  expectSameImage(image, parsed);
  ASSERT_EQ(parsed.levels.size(), 4u);
  // 3x2 blocks, 2x1, then a whole block each for 2x1 and 1x1.
  const size_t expected[4] = {96, 32, 16, 16};
  const int widths[4] = {10, 5, 2, 1}, heights[4] = {6, 3, 1, 1};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(parsed.levels[k].data.size(), expected[k]) << "level " << k;
    EXPECT_EQ(parsed.levels[k].width, widths[k]) << "level " << k;
    EXPECT_EQ(parsed.levels[k].height, heights[k]) << "level " << k;
  }
}

TEST(Dds, BgraMaskedFileIsConvertedToRgba) {
  RawHeader h = rgb(32, 0x00ff0000, 0x0000ff00, 0x000000ff, 0xff000000);
  h.width = 2, h.height = 1;
  // Stored B,G,R,A as D3DFMT_A8R8G8B8 does.
  const std::vector<uint8_t> file = rawDds(h, {0x30, 0x20, 0x10, 0x40, 0x03, 0x02, 0x01, 0x04});
  DdsImage image;
  std::string error;
  ASSERT_TRUE(parseDds(file.data(), file.size(), "bgra.dds", image, error)) << error;
  EXPECT_EQ(image.format, DdsFormat::RGBA8);
  ASSERT_EQ(image.levels.size(), 1u);
  EXPECT_EQ(image.levels[0].data,
            (std::vector<uint8_t>{0x10, 0x20, 0x30, 0x40, 0x01, 0x02, 0x03, 0x04}));
}

TEST(Dds, AlphaFirstMasksAreConvertedToRgba) {
  RawHeader h = rgb(32, 0x0000ff00, 0x00ff0000, 0xff000000, 0x000000ff);
  h.width = 1, h.height = 1;
  const std::vector<uint8_t> file = rawDds(h, {0x40, 0x10, 0x20, 0x30});  // A,R,G,B
  DdsImage image;
  std::string error;
  ASSERT_TRUE(parseDds(file.data(), file.size(), "argb.dds", image, error)) << error;
  EXPECT_EQ(image.levels[0].data, (std::vector<uint8_t>{0x10, 0x20, 0x30, 0x40}));
}

TEST(Dds, Rgb24GetsOpaqueAlpha) {
  RawHeader h = rgb(24, 0xff0000, 0x00ff00, 0x0000ff);
  h.width = 3, h.height = 2;  // 9-byte rows: tightly packed, not padded to 4
  std::vector<uint8_t> data;
  for (uint8_t i = 0; i < 6; ++i) data.insert(data.end(), {uint8_t(i + 100), uint8_t(i + 50), i});
  const std::vector<uint8_t> file = rawDds(h, data);
  DdsImage image;
  std::string error;
  ASSERT_TRUE(parseDds(file.data(), file.size(), "rgb24.dds", image, error)) << error;
  EXPECT_EQ(image.format, DdsFormat::RGBA8);
  ASSERT_EQ(image.levels[0].data.size(), 6u * 4u);
  for (uint8_t i = 0; i < 6; ++i) {
    EXPECT_EQ(image.levels[0].data[i * 4 + 0], i) << "pixel " << int(i);
    EXPECT_EQ(image.levels[0].data[i * 4 + 1], i + 50) << "pixel " << int(i);
    EXPECT_EQ(image.levels[0].data[i * 4 + 2], i + 100) << "pixel " << int(i);
    EXPECT_EQ(image.levels[0].data[i * 4 + 3], 255) << "pixel " << int(i);
  }
}

TEST(Dds, AlphaMaskIsIgnoredWithoutAlphaPixelsFlag) {
  RawHeader h = rgb(32, 0x000000ff, 0x0000ff00, 0x00ff0000, 0xff000000);
  h.pfFlags = DDPF_RGB;  // X8B8G8R8: the top byte is padding
  h.width = 1, h.height = 1;
  const std::vector<uint8_t> file = rawDds(h, {1, 2, 3, 0});
  DdsImage image;
  std::string error;
  ASSERT_TRUE(parseDds(file.data(), file.size(), "x8.dds", image, error)) << error;
  EXPECT_EQ(image.levels[0].data, (std::vector<uint8_t>{1, 2, 3, 255}));
}

TEST(Dds, MipCountFlagWithZeroCountMeansOneLevel) {
  RawHeader h = dxt1(4, 4);
  h.flags |= DDSD_MIPMAPCOUNT;
  const std::vector<uint8_t> file = rawDds(h, pattern(8, 1));
  DdsImage image;
  std::string error;
  ASSERT_TRUE(parseDds(file.data(), file.size(), "zero-mips.dds", image, error)) << error;
  EXPECT_EQ(image.levels.size(), 1u);
}

TEST(Dds, MipCountIsIgnoredWithoutTheFlag) {
  RawHeader h = dxt1(4, 4);
  h.mipCount = 3;  // no DDSD_MIPMAPCOUNT: one level, and no data is needed for the others
  const std::vector<uint8_t> file = rawDds(h, pattern(8, 1));
  DdsImage image;
  std::string error;
  ASSERT_TRUE(parseDds(file.data(), file.size(), "no-flag.dds", image, error)) << error;
  EXPECT_EQ(image.levels.size(), 1u);
}

TEST(Dds, RejectsWrongMagic) {
  std::vector<uint8_t> file = encodeDds(makeImage(DdsFormat::BC1, 4, 4, 1));
  file[3] = 'X';
  expectRejected(file, "magic");
  expectRejected(std::vector<uint8_t>{'D', 'D'}, "too short");
}

TEST(Dds, RejectsTruncatedHeader) {
  std::vector<uint8_t> file = encodeDds(makeImage(DdsFormat::BC1, 4, 4, 1));
  file.resize(100);
  expectRejected(file, "truncated header");
}

TEST(Dds, RejectsBadHeaderSize) {
  RawHeader h = dxt1(4, 4);
  h.headerSize = 128;
  expectRejected(rawDds(h, pattern(8, 0)), "bad header size 128");
}

TEST(Dds, RejectsBadPixelFormatSize) {
  RawHeader h = dxt1(4, 4);
  h.pfSize = 0;
  expectRejected(rawDds(h, pattern(8, 0)), "bad pixel format size 0");
}

TEST(Dds, RejectsZeroAndOversizedDimensions) {
  expectRejected(rawDds(dxt1(0, 4), pattern(8, 0)), "0x4 is outside 1..16384");
  expectRejected(rawDds(dxt1(4, 0), pattern(8, 0)), "4x0 is outside 1..16384");
  expectRejected(rawDds(dxt1(16385, 4)), "16385x4 is outside 1..16384");
  expectRejected(rawDds(dxt1(4, 0xffffffff)), "is outside 1..16384");
}

TEST(Dds, RejectsMipCountBeyondTheFullChain) {
  RawHeader h = dxt1(8, 4);  // 8x4 4x2 2x1 1x1
  h.flags |= DDSD_MIPMAPCOUNT;
  h.mipCount = 5;
  expectRejected(rawDds(h, pattern(64, 0)), "mip count 5 exceeds the full chain of 4");
}

TEST(Dds, AHeaderClaiming2To31MipsIsRefusedBeforeReadingAnyLevel) {
  RawHeader h = dxt1(16384, 16384);  // the largest size: a chain of 15 levels
  h.flags |= DDSD_MIPMAPCOUNT;
  h.mipCount = 0x80000000u;
  expectRejected(rawDds(h), "mip count 2147483648 exceeds the full chain of 15 levels");
}

TEST(Dds, RejectsDx10Header) {
  RawHeader h = dxt1(4, 4);
  h.fourCC = fourCC("DX10");
  expectRejected(rawDds(h, pattern(64, 0)), "DX10", ErrorId::DdsUnsupported);
  expectRejected(rawDds(h, pattern(64, 0)), "not supported", ErrorId::DdsUnsupported);
}

TEST(Dds, RejectsCubeMapsAndVolumes) {
  RawHeader cube = dxt1(4, 4);
  cube.caps2 = DDSCAPS2_CUBEMAP | 0xfc00;  // all six faces
  expectRejected(rawDds(cube, pattern(48, 0)), "cube maps are not supported", ErrorId::DdsUnsupported);
  RawHeader volume = dxt1(4, 4);
  volume.caps2 = DDSCAPS2_VOLUME;
  expectRejected(rawDds(volume, pattern(48, 0)), "volume textures are not supported", ErrorId::DdsUnsupported);
}

TEST(Dds, RejectsUnknownFourCCByName) {
  RawHeader h = dxt1(4, 4);
  h.fourCC = fourCC("ATI2");
  expectRejected(rawDds(h, pattern(16, 0)), "unknown FourCC 'ATI2'", ErrorId::DdsUnsupported);
  h.fourCC = 113;  // D3DFMT_A16B16G16R16F stored as a number
  expectRejected(rawDds(h, pattern(16, 0)), "unknown FourCC 'q\\x00\\x00\\x00'", ErrorId::DdsUnsupported);
}

TEST(Dds, RejectsUnsupportedBitCounts) {
  RawHeader h = rgb(16, 0xf800, 0x07e0, 0x001f);  // R5G6B5
  expectRejected(rawDds(h, pattern(32, 0)), "unsupported bit count 16", ErrorId::DdsUnsupported);
  h.bitCount = 0;
  expectRejected(rawDds(h, pattern(32, 0)), "unsupported bit count 0", ErrorId::DdsUnsupported);
}

TEST(Dds, RejectsPixelFormatsThatAreNeitherFourCCNorRgb) {
  RawHeader h = rgb(8, 0xff, 0, 0);
  h.pfFlags = 0x20000;  // DDPF_LUMINANCE
  expectRejected(rawDds(h, pattern(16, 0)), "unsupported pixel format flags 0x00020000", ErrorId::DdsUnsupported);
}

TEST(Dds, RejectsUnusableMasks) {
  expectRejected(rawDds(rgb(32, 0, 0xff00, 0xff0000), pattern(64, 0)), "zero R, G or B mask");
  expectRejected(rawDds(rgb(32, 0xf0f, 0xf000, 0xff0000), pattern(64, 0)),
                 "R mask 0x00000f0f is not contiguous");
  expectRejected(rawDds(rgb(24, 0xff, 0xff00, 0xff000000), pattern(48, 0)),
                 "B mask 0xff000000 does not fit in 24 bits");
  expectRejected(rawDds(rgb(32, 0xff, 0xff00, 0xff0000, 0xff), pattern(64, 0)),
                 "A mask 0x000000ff overlaps");
}

TEST(Dds, RejectsPaddedPitch) {
  RawHeader h = rgb(24, 0xff0000, 0xff00, 0xff);
  h.width = 3, h.height = 1;
  h.flags |= DDSD_PITCH;
  h.pitch = 12;  // DWORD-aligned rows; the data below would be read sheared
  expectRejected(rawDds(h, pattern(12, 0)), "pitch 12 is not the tightly packed row size 9");
}

TEST(Dds, RejectsTruncatedDataNamingTheLevel) {
  std::vector<uint8_t> file = encodeDds(makeImage(DdsFormat::RGBA8, 8, 4, 3));
  ASSERT_EQ(file.size(), 128u + 128u + 32u + 8u);
  file.pop_back();
  expectRejected(file, "needs 296 bytes for level 2 (2x1), file has 295");
}

TEST(Dds, HugeHeaderWithoutDataIsRejectedBeforeAllocating) {
  RawHeader h = rgb(32, 0xff, 0xff00, 0xff0000, 0xff000000);
  h.width = h.height = 16384;
  h.flags |= DDSD_MIPMAPCOUNT;
  h.mipCount = 15;
  expectRejected(rawDds(h), "needs 1073741952 bytes for level 0");
}

TEST(Dds, TruncatedAtEveryLengthAlwaysFailsCleanly) {
  RawHeader h24 = rgb(24, 0xff0000, 0xff00, 0xff);
  h24.width = 3, h24.height = 2;
  const std::vector<std::vector<uint8_t>> files = {
      encodeDds(makeImage(DdsFormat::RGBA8, 8, 4, 3)),
      encodeDds(makeImage(DdsFormat::BC1, 10, 6, 4)),
      encodeDds(makeImage(DdsFormat::BC3, 10, 6, 4)),
      rawDds(h24, pattern(18, 0)),
  };
  for (const std::vector<uint8_t>& file : files) {
    for (size_t length = 0; length < file.size(); ++length) {
      // An exactly sized copy, so a read past the end leaves the heap block.
      const std::vector<uint8_t> prefix(file.begin(), file.begin() + std::ptrdiff_t(length));
      DdsImage image;
      std::string error;
      ASSERT_FALSE(parseDds(prefix.data(), prefix.size(), "cut.dds", image, error))
          << "length " << length << " of " << file.size();
      ASSERT_EQ(error.rfind("cut.dds: ", 0), 0u) << error;
      EXPECT_TRUE(image.levels.empty()) << "a failed parse must leave the output untouched";
    }
  }
}

TEST(Dds, LoadsAFileFromDisk) {
  const fs::path dir = fs::temp_directory_path() / "teardrop-dds-tests";
  fs::create_directories(dir);
  const std::string path = (dir / "bc3.dds").string();
  const DdsImage image = makeImage(DdsFormat::BC3, 10, 6, 4);
  const std::vector<uint8_t> bytes = encodeDds(image);
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  DdsImage loaded;
  std::string error;
  ASSERT_TRUE(loadDds(path, loaded, error)) << error;
  expectSameImage(image, loaded);
}

TEST(Dds, LoadErrorsNameThePath) {
  DdsImage image;
  std::string error;
  EXPECT_FALSE(loadDds("/nonexistent/dir/missing.dds", image, error));
  EXPECT_EQ(error.rfind("/nonexistent/dir/missing.dds: cannot open: ", 0), 0u) << error;

  const std::string dir = fs::temp_directory_path().string();
  error.clear();
  EXPECT_FALSE(loadDds(dir, image, error));
  EXPECT_EQ(error.rfind(dir + ": ", 0), 0u) << error;
}

}  // namespace
}  // namespace td
