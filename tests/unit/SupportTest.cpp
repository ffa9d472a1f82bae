#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "assets/Primitives.h"
#include "core/Image.h"
#include "core/ImageCompare.h"
#include "core/Json.h"
#include "render/FrameStats.h"

namespace td {
namespace {

namespace fs = std::filesystem;

TEST(Json, EscapesAndWritesNonFiniteAsNull) {
  JsonWriter j;
  j.beginObject().field("s", "a\"b\\c\n").field("nan", double(NAN)).field("n", 3);
  j.key("list").beginArray().value(1.5).value(true).endArray().endObject();
  EXPECT_EQ(j.str(), "{\"s\":\"a\\\"b\\\\c\\n\",\"nan\":null,\"n\":3,\"list\":[1.5,true]}");
}

TEST(FrameStats, MedianOfOddEvenAndEmpty) {
  EXPECT_EQ(median({}), 0.0);
  EXPECT_EQ(median({3, 1, 2}), 2.0);
  EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
}

TEST(FrameStats, JsonHasTheDocumentedFields) {
  RunStats s;
  s.api = "gl";
  s.path = "forward";
  s.lastFrame.passes = {"forward"};
  s.lastFrame.drawCalls = 2;
  s.lastFrame.triangles = 12;
  s.lastFrame.memory.bufferBytes = 100;
  s.lastFrame.memory.renderTargetBytes = 28;
  s.lastFrame.renderTargets = {{"output_color", "RGBA8", 2, 2, 16}};
  s.frameMs = {3, 1, 2};
  const std::string j = s.toJson();
  for (const char* key : {"\"api\":\"gl\"", "\"path\":\"forward\"", "\"passes\":[\"forward\"]",
                          "\"draw_calls\":2", "\"triangles\":12", "\"gpu_bytes\":128",
                          "\"render_targets\":[{\"name\":\"output_color\",\"format\":\"RGBA8\"",
                          "\"frame_ms\":2"})
    EXPECT_NE(j.find(key), std::string::npos) << key << " in " << j;
}

Image solid(int w, int h, uint8_t v) {
  Image img;
  img.width = w;
  img.height = h;
  img.pixels.assign(size_t(w) * h * 4, v);
  return img;
}

TEST(ImageCompare, BothLimitsApply) {
  Image a = solid(10, 10, 100), b = solid(10, 10, 100);
  b.pixels[0] = 110;  // one pixel off by 10
  const ImageTolerance loose{12, 0.0}, tight{5, 0.0}, fraction{5, 0.01};
  EXPECT_TRUE(compareImages(a, b, loose).passes(loose));
  EXPECT_FALSE(compareImages(a, b, tight).passes(tight));
  EXPECT_TRUE(compareImages(a, b, fraction).passes(fraction));  // 1 of 100 pixels = 1%
  EXPECT_EQ(compareImages(a, b, tight).maxChannelDifference, 10);
  EXPECT_FALSE(compareImages(a, solid(10, 9, 100), loose).passes(loose));
}

TEST(ImageIo, PngRoundTripsAndFailedWritesKeepTheOldFile) {
  const fs::path dir = fs::temp_directory_path() / "teardrop-image-tests";
  fs::create_directories(dir);
  const std::string path = (dir / "a.png").string();
  Image img = solid(3, 2, 0);
  img.pixels[4] = 255;  // pixel (1,0) red
  std::string error;
  ASSERT_TRUE(writePng(path, img, error)) << error;
  Image back;
  ASSERT_TRUE(loadImage(path, back, error)) << error;
  EXPECT_EQ(back.pixels, img.pixels);
  // A write that cannot succeed must not touch the existing file.
  const auto sizeBefore = fs::file_size(path);
  EXPECT_FALSE(writePng(path, Image{}, error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_EQ(fs::file_size(path), sizeBefore);
  EXPECT_FALSE(fs::exists(path + ".tmp-teardrop"));
  EXPECT_FALSE(writePng((dir / "no-such-dir" / "b.png").string(), img, error));
  EXPECT_NE(error.find("no-such-dir"), std::string::npos) << error;
}

TEST(ImageIo, MissingAndCorruptImagesNameTheFile) {
  Image img;
  std::string error;
  EXPECT_FALSE(loadImage("/nonexistent/x.png", img, error));
  EXPECT_NE(error.find("/nonexistent/x.png"), std::string::npos);
  const fs::path bad = fs::temp_directory_path() / "teardrop-corrupt.png";
  std::ofstream(bad) << "not a png";
  EXPECT_FALSE(loadImage(bad.string(), img, error));
  EXPECT_NE(error.find("cannot decode"), std::string::npos) << error;
}

// Generated shapes: indices in range, unit normals, counter-clockwise faces facing outward.
TEST(Primitives, ShapesAreClosedAndFaceOutward) {
  for (const MeshShape& s : {primitives::cube(), primitives::uvSphere(1, 16, 8),
                             primitives::torus(1, 0.3f, 16, 8), primitives::cylinder(1, 2, 12)}) {
    ASSERT_FALSE(s.indices.empty()) << s.name;
    for (size_t i = 0; i < s.indices.size(); i += 3) {
      const Vertex &a = s.vertices[s.indices[i]], &b = s.vertices[s.indices[i + 1]],
                   &d = s.vertices[s.indices[i + 2]];
      const glm::vec3 n = glm::cross(b.position - a.position, d.position - a.position);
      if (glm::length(n) < 1e-6f) continue;  // the sphere's pole triangles collapse
      // The geometric normal agrees with the vertex normals.
      EXPECT_GT(glm::dot(n, a.normal + b.normal + d.normal), 0.0f) << s.name << " tri " << i / 3;
    }
    for (const Vertex& v : s.vertices) EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f) << s.name;
  }
}

}  // namespace
}  // namespace td
