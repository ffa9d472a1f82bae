// The AO values files the report's browser measurement trades with teardrop-ao-reference
// (bench/reference/AoValuesFile.h): a reference comes back exactly as written, pictures are
// read only at the size the reference has, and anything else is refused with the file's name.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "reference/AoValuesFile.h"

namespace td {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("teardrop-aovalues-" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}

void writeBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

AoReferenceImage threeByTwo() {
  AoReferenceImage r;
  r.width = 3;
  r.height = 2;
  r.ao = {1.0f, 0.25f, 0.123456789f, 0.0f, 0.5f, 1.0f};
  r.hit = {0, 1, 1, 1, 1, 0};
  return r;
}

TEST(AoValuesFile, AReferenceComesBackExactly) {
  const fs::path path = scratch("ref.bin");
  std::string error;
  ASSERT_TRUE(writeAoValues(path.string(), threeByTwo(), error)) << error;
  AoReferenceImage back;
  ASSERT_TRUE(readAoValues(path.string(), back, error)) << error;
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.ao, threeByTwo().ao);  // bit for bit: no rounding on the way
  EXPECT_EQ(back.hit, threeByTwo().hit);
  // Compared with itself through the values path, the error is zero.
  const AoError e = compareAoValues(back, back.ao);
  EXPECT_EQ(e.pixels, 4u);
  EXPECT_DOUBLE_EQ(e.meanAbs, 0.0);
}

TEST(AoValuesFile, RefusesOtherFiles) {
  const fs::path path = scratch("bad.bin");
  std::string error;
  AoReferenceImage out;
  writeBytes(path, "PNG not a reference");
  EXPECT_FALSE(readAoValues(path.string(), out, error));
  EXPECT_NE(error.find(path.string()), std::string::npos) << error;
  // The right magic with a size the bytes do not hold.
  ASSERT_TRUE(writeAoValues(path.string(), threeByTwo(), error)) << error;
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  writeBytes(path, bytes.substr(0, bytes.size() - 1));
  error.clear();
  EXPECT_FALSE(readAoValues(path.string(), out, error));
  EXPECT_NE(error.find("do not hold 3x2"), std::string::npos) << error;
  EXPECT_FALSE(readAoValues(scratch("missing.bin").string(), out, error));
}

TEST(AoValuesFile, PicturesMustHaveTheReferenceSize) {
  const fs::path path = scratch("ao.f32");
  const std::vector<float> six = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f};
  writeBytes(path, std::string(reinterpret_cast<const char*>(six.data()), six.size() * sizeof(float)));
  std::vector<float> out;
  std::string error;
  ASSERT_TRUE(readAoPicture(path.string(), 6, out, error)) << error;
  EXPECT_EQ(out, six);
  EXPECT_FALSE(readAoPicture(path.string(), 8, out, error));
  EXPECT_NE(error.find("expected 8 float32"), std::string::npos) << error;
}

}  // namespace
}  // namespace td
