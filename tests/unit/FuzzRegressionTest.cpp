// Every input a fuzz target found a bug with (fuzz/corpus/TARGET/regression-*, docs/fuzzing.md)
// goes through the same engine call as in its target, here without sanitizers: it must end in
// a clean success or an error naming the input. ./teardrop fuzz replays them under ASan and
// UBSan; the bounds each one led to have their own tests (ImageTest, ObjLoaderTest, ...).
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "assets/Dds.h"
#include "assets/MeshCache.h"
#include "assets/ObjLoader.h"
#include "core/Image.h"
#include "builders/SceneFile.h"
#include "text/FontAtlas.h"

namespace td {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(TEARDROP_TEST_DIR) / ".." / "fuzz" / "corpus";

std::vector<fs::path> regressions(const std::string& target) {
  std::vector<fs::path> found;
  const fs::path dir = kCorpus / target;
  if (!fs::is_directory(dir)) return found;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind("regression-", 0) == 0) found.push_back(e.path());
  return found;
}

std::vector<uint8_t> bytesOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A failed call's error must name the input.
void expectClean(bool ok, const std::string& error, const std::string& name,
                 const fs::path& input) {
  if (!ok) EXPECT_NE(error.find(name), std::string::npos) << input << ": " << error;
}

TEST(FuzzRegressions, EveryImageInputEndsCleanly) {
  ASSERT_FALSE(regressions("image").empty()) << "no regression inputs in " << kCorpus;
  for (const fs::path& p : regressions("image")) {
    const std::vector<uint8_t> b = bytesOf(p);
    Image image;
    std::string error;
    const bool ok = decodeImage(b.data(), b.size(), "found.img", image, error);
    expectClean(ok, error, "found.img", p);
    if (ok) EXPECT_EQ(image.pixels.size(), size_t(image.width) * image.height * 4) << p;
  }
}

TEST(FuzzRegressions, EveryDdsInputEndsCleanly) {
  for (const fs::path& p : regressions("dds")) {
    const std::vector<uint8_t> b = bytesOf(p);
    DdsImage image;
    std::string error;
    expectClean(parseDds(b.data(), b.size(), "found.dds", image, error), error, "found.dds", p);
  }
}

TEST(FuzzRegressions, EveryObjMtlAndCacheInputEndsCleanly) {
  for (const fs::path& p : regressions("obj")) {
    const std::vector<uint8_t> b = bytesOf(p);
    PackedMesh mesh;
    std::string error;
    const bool ok = loadObjFromMemory(reinterpret_cast<const char*>(b.data()), b.size(),
                                      "found.obj", {}, mesh, error);
    expectClean(ok, error, "found.obj", p);
  }
  for (const fs::path& p : regressions("mtl")) {
    const std::vector<uint8_t> b = bytesOf(p);
    const std::string mtl(b.begin(), b.end());
    const std::string obj = "mtllib f.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m0\nf 1 2 3\n";
    PackedMesh mesh;
    std::string error;
    const bool ok = loadObjFromMemory(obj.data(), obj.size(), "found.obj", {}, mesh, error,
                                      nullptr, &mtl);
    expectClean(ok, error, "found.obj", p);
  }
  for (const fs::path& p : regressions("cache")) {
    const std::vector<uint8_t> b = bytesOf(p);
    PackedMesh mesh;
    std::string error;
    const bool ok = parseMeshCache(b.data(), b.size(), "found.tdmesh", mesh, error, nullptr);
    expectClean(ok, error, "found.tdmesh", p);
  }
}

TEST(FuzzRegressions, EverySceneInputEndsCleanly) {
  for (const fs::path& p : regressions("scene")) {
    const std::vector<uint8_t> b = bytesOf(p);
    ModelLoadOptions load;
    load.cache = CachePolicy::Off;
    Scene scene;
    SceneFileSettings settings;
    std::string error;
    const bool ok = loadSceneText(std::string(b.begin(), b.end()), "found.json",
                                  "/nonexistent-fuzz-scene", scene, settings, error, load);
    expectClean(ok, error, "found.json", p);
  }
}

TEST(FuzzRegressions, EveryFontInputEndsCleanly) {
  ASSERT_FALSE(regressions("font").empty()) << "no regression inputs in " << kCorpus;
  for (const fs::path& p : regressions("font")) {
    std::string error;
    auto atlas = FontAtlas::fromMemory(bytesOf(p), "found.ttf", error, 128);
    expectClean(atlas != nullptr, error, "found.ttf", p);
    if (atlas) atlas->layout("The quick brown fox AV To", 13);
  }
}

}  // namespace
}  // namespace td
