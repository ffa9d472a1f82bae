// Every case the bad-input battery of the untrusted-files issue found, with its outcome: refused
// by name (file, cause, limit and id) or loaded within the limits, each in at most 2 s and
// 512 MB on the test machine (the issue's bound; a sanitizer build is given ten times the time
// and twice the memory). The costs are measured around each case and printed.
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "CraftedCache.h"
#include "ErrorAssertions.h"
#include "assets/Dds.h"
#include "assets/MeshCache.h"
#include "assets/ModelLoader.h"
#include "assets/ObjLoader.h"
#include "core/Image.h"
#include "core/InputLimits.h"
#include "core/JsonReader.h"
#include "render/Texture.h"
#include "scene/GuiText.h"
#include "builders/ModelTextures.h"
#include "builders/SceneFile.h"

namespace td {
namespace {

namespace fs = std::filesystem;

#if defined(__SANITIZE_ADDRESS__)
constexpr double kSlowdown = 10, kMemoryFactor = 2;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr double kSlowdown = 10, kMemoryFactor = 2;
#else
constexpr double kSlowdown = 1, kMemoryFactor = 1;
#endif
#else
constexpr double kSlowdown = 1, kMemoryFactor = 1;
#endif

long peakRssKb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

// Runs one case and checks its cost: wall time, and how far it raised the process's peak
// resident memory (a case cannot raise the peak by more than it used; one that used less
// than an earlier peak shows 0, so the check can only miss, never wrongly fail).
template <typename F>
void withinBudget(const char* name, F&& f) {
  const long before = peakRssKb();
  const auto start = std::chrono::steady_clock::now();
  f();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double growthMb = double(peakRssKb() - before) / 1024.0;
  std::printf("[ cost     ] %s: %.3f s, peak RSS +%.0f MB\n", name, seconds, growthMb);
  EXPECT_LE(seconds, 2.0 * kSlowdown) << name;
  EXPECT_LE(growthMb, 512.0 * kMemoryFactor) << name;
}

fs::path tempDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("teardrop-untrusted-" + std::to_string(getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void writeFile(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

ModelLoadOptions noCache() {
  ModelLoadOptions o;
  o.cache = CachePolicy::Off;
  return o;
}

// --- Amplification in the mesh cache ---------------------------------------------------------

std::string parseCrafted(const test::CraftedCache& c, ObjLoadReport* report = nullptr) {
  const std::vector<uint8_t> bytes = test::craftCache(c);
  EXPECT_FALSE(bytes.empty());
  PackedMesh mesh;
  std::string error;
  withinBudget("cache", [&] {
    EXPECT_FALSE(parseMeshCache(bytes.data(), bytes.size(), "crafted.tdmesh", mesh, error, report));
  });
  return error;
}

TEST(UntrustedCache, TwoHundredRecordsNamingOneMebibyteStringAreRefusedBeforeCopying) {
  // Found: 498 MB to read, each record copying the string.
  const std::string error = parseCrafted({200, 0, size_t(1) << 20});
  EXPECT_EQ(test::withoutId(error, ErrorId::InputLimit),
            "crafted.tdmesh: a name or path of 1048576 bytes is over the limit of 65536 "
            "(cache.string-bytes)");
}

TEST(UntrustedCache, TwoThousandNamesAndTexturePathsOfAMebibyteAreRefused) {
  // Found: 8.1 GB, 36 s and 2.1 GB of log (every texture path quoted whole).
  const std::string error = parseCrafted({1, 2000, size_t(1) << 20});
  EXPECT_EQ(errorIdOf(error), ErrorId::InputLimit) << error;
  EXPECT_NE(error.find("(cache.string-bytes)"), std::string::npos) << error;
  EXPECT_LT(error.size(), 200u);
}

TEST(UntrustedCache, ManyRecordsUnderTheStringLimitAreRefusedByTheirTotal) {
  // Each reference counts: 2000 records x 60 KiB is 117 MiB of copies from a 240 KB file.
  const std::string error = parseCrafted({2000, 0, size_t(60) << 10});
  EXPECT_EQ(errorIdOf(error), ErrorId::InputLimit) << error;
  EXPECT_NE(error.find("each reference counted), over the limit of 67108864 "
                       "(cache.strings-total-bytes)"),
            std::string::npos)
      << error;
}

TEST(UntrustedCache, AHundredThousandRecordsLoadWithinTheLimitsOrAreRefusedByTheRecordLimit) {
  // Found: a 23 MB file of 100000 records aborted at 11.8 GB. With short names they are
  // plain data: loaded, at a cost linear in the file.
  const std::vector<uint8_t> bytes = test::craftCache({100000, 0, 8});
  ASSERT_FALSE(bytes.empty());
  PackedMesh mesh;
  std::string error;
  withinBudget("cache 100000 records", [&] {
    ASSERT_TRUE(parseMeshCache(bytes.data(), bytes.size(), "crafted.tdmesh", mesh, error, nullptr))
        << error;
  });
  EXPECT_EQ(mesh.shapes.size(), 100000u);
  EXPECT_EQ(mesh.shapes[99999].name, "nnnnnnnn");
  // Over cache.records: refused before a record is read.
  InputLimits fewer = inputLimits();
  fewer.cacheRecords = 50000;
  ScopedInputLimits scope(fewer);
  PackedMesh none;
  EXPECT_FALSE(parseMeshCache(bytes.data(), bytes.size(), "crafted.tdmesh", none, error, nullptr));
  EXPECT_EQ(test::withoutId(error, ErrorId::InputLimit),
            "crafted.tdmesh: 200000 materials, shapes and chunks is over the limit of 50000 "
            "(cache.records)");
}

// --- Image bombs ---------------------------------------------------------------------------------

std::vector<uint8_t> tgaHeader(int w, int h) {
  std::vector<uint8_t> t(18, 0);
  t[2] = 2;  // uncompressed true-colour
  t[12] = uint8_t(w), t[13] = uint8_t(w >> 8), t[14] = uint8_t(h), t[15] = uint8_t(h >> 8);
  t[16] = 32;
  return t;
}

std::vector<uint8_t> bmpHeader(int w, int h) {
  std::vector<uint8_t> b(54, 0);
  const auto put = [&](size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i) b[at + size_t(i)] = uint8_t(v >> (8 * i));
  };
  b[0] = 'B', b[1] = 'M';
  put(2, 54), put(10, 54), put(14, 40), put(18, uint32_t(w)), put(22, uint32_t(h));
  b[26] = 1, b[28] = 24;
  return b;
}

std::string decodeFailure(const std::vector<uint8_t>& bytes) {
  Image image;
  std::string error;
  withinBudget("image", [&] {
    EXPECT_FALSE(decodeImage(bytes.data(), bytes.size(), "bomb.img", image, error));
  });
  EXPECT_TRUE(image.pixels.empty());
  return error;
}

TEST(UntrustedImage, HeadersOf18To54BytesClaiming16000SquaredAreRefusedNotDecodedAsBlack) {
  // Found: 4.3 GB and 16-21 s each, accepted as black.
  for (const auto& header : {tgaHeader(16000, 16000), bmpHeader(16000, 16000)}) {
    const std::string error = decodeFailure(header);
    EXPECT_EQ(errorIdOf(error), ErrorId::ImageTooLarge) << error;
    EXPECT_NE(error.find("16000x16000 pixels is over the budget of 67108864 pixels (image.pixels)"),
              std::string::npos)
        << error;
  }
  // PNM and PSD are not compiled in: refused as unknown, never allocated.
  const std::string pnm = "P6\n16000 16000\n255\n";
  std::vector<uint8_t> psd = {'8', 'B', 'P', 'S', 0, 1, 0, 0, 0, 0, 0, 0, 0, 3, 0, 0, 0x3e, 0x80,
                              0, 0, 0x3e, 0x80, 0, 8, 0, 3};
  for (const auto& other : {std::vector<uint8_t>(pnm.begin(), pnm.end()), psd})
    EXPECT_EQ(errorIdOf(decodeFailure(other)), ErrorId::ImageDecode);
}

TEST(UntrustedImage, AHeaderWithinThePixelBudgetButFarBeyondItsBytesIsRefused) {
  // 4000 x 4000 (16 Mpx, 64 MB of RGBA) from 18 bytes: image.expansion.
  const std::string error = decodeFailure(tgaHeader(4000, 4000));
  EXPECT_EQ(errorIdOf(error), ErrorId::ImageTooLarge) << error;
  EXPECT_NE(error.find("(image.expansion)"), std::string::npos) << error;
  // A real image far more compressed than anything a photo is still loads: 512 x 512 of one
  // colour, a PNG of a few hundred bytes.
  const fs::path dir = tempDir("flat");
  Image flat;
  flat.width = flat.height = 512;
  flat.pixels.assign(size_t(512) * 512 * 4, 200);
  std::string werror;
  ASSERT_TRUE(writePng((dir / "flat.png").string(), flat, werror)) << werror;
  Image back;
  ASSERT_TRUE(loadImage((dir / "flat.png").string(), back, werror)) << werror;
  EXPECT_EQ(back.width, 512);
}

TEST(UntrustedImage, AMegabytePngZlibBombOf16384SquaredIsRefusedFromItsHeader) {
  // Found: 4.5 GB and 22 s. The IHDR claims 16384 x 16384; 1 MB of IDAT follows.
  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  const auto chunk = [&](const char* type, const std::vector<uint8_t>& data) {
    const uint32_t n = uint32_t(data.size());
    for (int i = 3; i >= 0; --i) png.push_back(uint8_t(n >> (8 * i)));
    png.insert(png.end(), type, type + 4);
    png.insert(png.end(), data.begin(), data.end());
    png.insert(png.end(), 4, 0);  // CRC (never reached)
  };
  chunk("IHDR", {0, 0, 0x40, 0, 0, 0, 0x40, 0, 8, 6, 0, 0, 0});
  chunk("IDAT", std::vector<uint8_t>(size_t(1) << 20, 0));
  chunk("IEND", {});
  const std::string error = decodeFailure(png);
  EXPECT_EQ(errorIdOf(error), ErrorId::ImageTooLarge) << error;
  EXPECT_NE(error.find("16384x16384 pixels is over the budget"), std::string::npos) << error;
}

// --- Oversized images ---------------------------------------------------------------------------

TEST(UntrustedImage, A20000By1PngIsRefusedByNameAndShowsThePlaceholder) {
  // Found: past the context's 16384, it aborted the whole render with "GL error 0x501",
  // naming no file. Past image.side it is refused at load, by name, and the material shows
  // the placeholder; with the side raised it loads and Texture::upload scales it down to the
  // context's limit (tests/gl/OversizedTextureTest.cpp).
  const fs::path dir = tempDir("wide");
  Image wide;
  wide.width = 20000;
  wide.height = 1;
  wide.pixels.assign(size_t(20000) * 4, 255);
  std::string error;
  const std::string path = (dir / "wide.png").string();
  ASSERT_TRUE(writePng(path, wide, error)) << error;
  ModelTextures textures;
  std::string warning;
  std::shared_ptr<Texture> t;
  withinBudget("20000x1 png", [&] { t = textures.load(path, ColorSpace::Srgb, warning); });
  EXPECT_EQ(t->name(), "placeholder");
  EXPECT_EQ(errorIdOf(warning), ErrorId::ImageTooLarge) << warning;
  EXPECT_NE(warning.find("'" + path + "'"), std::string::npos) << warning;
  EXPECT_NE(warning.find("20000x1 pixels is over the limit of 16384 per side (image.side)"),
            std::string::npos)
      << warning;
}

TEST(UntrustedImage, AModelsTexturesShareOneBudgetAndEachFileIsDecodedOnce) {
  const fs::path dir = tempDir("budget");
  Image img;
  img.width = img.height = 64;
  img.pixels.assign(size_t(64) * 64 * 4, 90);
  std::string error;
  for (const char* n : {"a.png", "b.png", "c.png"})
    ASSERT_TRUE(writePng((dir / n).string(), img, error)) << error;
  InputLimits two = inputLimits();
  two.modelTextureBytes = 2 * 64 * 64 * 4;  // two of the three
  ScopedInputLimits scope(two);
  ModelTextures textures;
  std::string warning;
  const auto a = textures.load((dir / "a.png").string(), ColorSpace::Srgb, warning);
  EXPECT_TRUE(warning.empty()) << warning;
  EXPECT_EQ(textures.load((dir / "a.png").string(), ColorSpace::Srgb, warning), a) << "once";
  textures.load((dir / "b.png").string(), ColorSpace::Srgb, warning);
  EXPECT_TRUE(warning.empty()) << warning;
  EXPECT_EQ(textures.bytes(), 2 * 64 * 64 * 4);
  const auto c = textures.load((dir / "c.png").string(), ColorSpace::Srgb, warning);
  EXPECT_EQ(c->name(), "placeholder");
  EXPECT_EQ(errorIdOf(warning), ErrorId::InputLimit) << warning;
  EXPECT_NE(warning.find("over the limit of 32768 (model.texture-bytes)"), std::string::npos)
      << warning;
}

// --- Text ----------------------------------------------------------------------------------------

const GuiText* firstText(Scene& scene) {
  for (const auto& o : scene.objects())
    if (const GuiText* g = o->getComponent<GuiText>()) return g;
  return nullptr;
}

TEST(UntrustedText, GuiTextOf5And50MegabytesIsCutToTheLimitWithAShortWarning) {
  // Found: 5 MB cost 2 GB and 4.8 s; 50 MB aborted (std::bad_alloc) at 5.8 GB.
  for (const size_t megabytes : {5u, 50u}) {
    const std::string json = R"({"objects": [{"name": "t", "gui_text": {"text": ")" +
                             std::string(megabytes << 20, 'w') + R"("}}]})";
    Scene scene;
    SceneFileSettings settings;
    std::string error;
    withinBudget(megabytes == 5 ? "gui_text 5 MB" : "gui_text 50 MB", [&] {
      ASSERT_TRUE(loadSceneText(json, "text.json", "", scene, settings, error, noCache())) << error;
    });
    const GuiText* g = firstText(scene);
    ASSERT_NE(g, nullptr);
    EXPECT_EQ(g->text.size(), size_t(65536));
    ASSERT_EQ(settings.warnings.size(), 2u);  // the text, and no camera
    const std::string& w = settings.warnings[0];
    EXPECT_LT(w.size(), 500u) << "the warning quotes at most 200 characters";
    EXPECT_NE(w.find("text.json:1:"), std::string::npos) << w.substr(0, 300);
    EXPECT_NE(w.find(std::to_string(megabytes << 20) +
                     " characters is over the limit of 65536 (text.chars)"),
              std::string::npos)
        << w.substr(0, 300);
    EXPECT_EQ(errorIdOf(w), ErrorId::InputLimit) << w.substr(0, 300);
  }
}

TEST(UntrustedText, TheLimitCountsCharactersNotBytes) {
  InputLimits three = inputLimits();
  three.textChars = 3;
  ScopedInputLimits scope(three);
  Scene scene;
  SceneFileSettings settings;
  std::string error;
  ASSERT_TRUE(loadSceneText(R"({"objects": [{"name": "t", "gui_text": {"text": "\u00e9\u00e9\u00e9\u00e9"}}]})",
                            "t.json", "", scene, settings, error, noCache()))
      << error;
  EXPECT_EQ(firstText(scene)->text, "\xC3\xA9\xC3\xA9\xC3\xA9");
  Scene short_;
  ASSERT_TRUE(loadSceneText(R"({"objects": [{"name": "t", "gui_text": {"text": "abc"}}]})", "t.json",
                            "", short_, settings, error, noCache()));
  EXPECT_EQ(firstText(short_)->text, "abc");
  for (const std::string& w : settings.warnings)  // only the missing camera
    EXPECT_EQ(w.find("text.chars"), std::string::npos) << w;
}

TEST(UntrustedText, WarningsQuoteAFiftyMegabyteKeyBy200Characters) {
  // Found: each warning repeated the whole 50 MB key into the log.
  const std::string json =
      R"({"objects": [{"name": "o", ")" + std::string(size_t(50) << 20, 'k') + R"(": 1}]})";
  Scene scene;
  SceneFileSettings settings;
  std::string error;
  withinBudget("50 MB key", [&] {
    ASSERT_TRUE(loadSceneText(json, "key.json", "", scene, settings, error, noCache())) << error;
  });
  ASSERT_EQ(settings.warnings.size(), 2u);  // the key, and no camera
  EXPECT_LT(settings.warnings[0].size(), 1000u);
  EXPECT_NE(settings.warnings[0].find("unknown key"), std::string::npos);
  EXPECT_NE(settings.warnings[0].find("(52428800 bytes)"), std::string::npos);
}

// --- Files that never end ------------------------------------------------------------------------

TEST(UntrustedFiles, DevZeroAsASceneOrDdsIsRefusedByWhatItIs) {
  // Found: read until std::bad_alloc, 13-52 s and 4-8 GB, exit 134 naming no file.
  std::string error;
  Scene scene;
  SceneFileSettings settings;
  withinBudget("/dev/zero scene", [&] {
    EXPECT_FALSE(loadSceneFile("/dev/zero", scene, settings, error, noCache()));
  });
  EXPECT_EQ(test::withoutId(error, ErrorId::FileNotRegular),
            "/dev/zero: cannot read: it is a character device, not a regular file");
  DdsImage dds;
  EXPECT_FALSE(loadDds("/dev/zero", dds, error));
  EXPECT_EQ(test::withoutId(error, ErrorId::FileNotRegular),
            "/dev/zero: cannot read: it is a character device, not a regular file");
}

TEST(UntrustedFiles, DeviceMaterialLibrariesAreRefusedEvenWhereOutsidePathsAreAllowed) {
  // Found: `mtllib` on /dev/zero read until memory ran out; on /dev/urandom it never ended.
  const fs::path dir = tempDir("devices");
  for (const char* device : {"/dev/zero", "/dev/urandom"}) {
    writeFile(dir / "m.obj", std::string("mtllib ") + device + "\n" + kTriangle + "f 1 2 3\n");
    for (const bool allow : {false, true}) {
      ObjLoadOptions options;
      options.allowOutsidePaths = allow;
      PackedMesh mesh;
      ObjLoadReport report;
      std::string error;
      withinBudget(device, [&] {
        ASSERT_TRUE(loadObjPacked((dir / "m.obj").string(), options, mesh, error, &report)) << error;
      });
      EXPECT_EQ(mesh.triangleCount(), 1u);
      if (allow) {
        EXPECT_NE(report.warnings.find(std::string(device) + ": cannot read the material library "
                                       "(cannot read: it is a character device"),
                  std::string::npos)
            << report.warnings;
      } else {
        EXPECT_EQ(errorIdOf(report.warnings), ErrorId::PathOutside) << report.warnings;
      }
    }
  }
}

// A FIFO as scene, model, MTL, texture and cache: refused at once, naming it. (Found: each
// blocked forever in open().) The alarm turns a regression into a failure, not a hang.
TEST(UntrustedFiles, FifosAsSceneModelMtlTextureAndCacheAreRefusedAtOnce) {
  const fs::path dir = tempDir("fifos");
  for (const char* name : {"scene.json", "model.obj", "lib.mtl", "tex.png", "mesh.tdmesh", "tex.dds"})
    ASSERT_EQ(mkfifo((dir / name).c_str(), 0600), 0) << name;
  const std::string fifoCause = "it is a FIFO (a named pipe), not a regular file";
  alarm(30);
  withinBudget("fifos", [&] {
    std::string error;
    Scene scene;
    SceneFileSettings settings;
    EXPECT_FALSE(loadSceneFile((dir / "scene.json").string(), scene, settings, error, noCache()));
    EXPECT_NE(error.find(fifoCause), std::string::npos) << error;
    PackedMesh mesh;
    EXPECT_FALSE(loadModel((dir / "model.obj").string(), noCache(), mesh, error));
    EXPECT_NE(error.find(fifoCause), std::string::npos) << error;
    EXPECT_FALSE(loadModel((dir / "mesh.tdmesh").string(), noCache(), mesh, error));
    EXPECT_NE(error.find(fifoCause), std::string::npos) << error;
    for (const char* tex : {"tex.png", "tex.dds"}) {
      std::string terror;
      EXPECT_EQ(Texture::fromFile((dir / tex).string(), terror), nullptr);
      EXPECT_EQ(errorIdOf(terror), ErrorId::FileNotRegular) << terror;
      EXPECT_NE(terror.find(fifoCause), std::string::npos) << terror;
    }
    // An OBJ beside them naming the MTL, with the cache beside it a FIFO too (read policy).
    writeFile(dir / "ok.obj", "mtllib lib.mtl\n" + kTriangle + "f 1 2 3\n");
    fs::remove(dir / "ok.tdmesh");
    ASSERT_EQ(mkfifo((dir / "ok.tdmesh").c_str(), 0600), 0);
    ModelLoadOptions read;
    read.cache = CachePolicy::Read;
    ObjLoadReport report;
    ASSERT_TRUE(loadModel((dir / "ok.obj").string(), read, mesh, error, &report)) << error;
    EXPECT_NE(report.warnings.find("lib.mtl: cannot read the material library (cannot read: " +
                                   fifoCause),
              std::string::npos)
        << report.warnings;
  });
  alarm(0);
}

// --- Paths that leave the model's folder --------------------------------------------------------

struct Confined {
  fs::path dir;
  std::string obj;
};
Confined modelWithOutsideFiles(const std::string& mtllib) {
  Confined c{tempDir("confined"), {}};
  fs::create_directories(c.dir / "model");
  fs::create_directories(c.dir / "secret");
  writeFile(c.dir / "secret/outside.mtl", "newmtl stolen\nKd 1 0 0\nmap_Kd ../secret/key.png\n");
  writeFile(c.dir / "secret/key.png", "not even a png");
  c.obj = (c.dir / "model/m.obj").string();
  writeFile(c.obj, "mtllib " + mtllib + "\n" + kTriangle + "usemtl stolen\nf 1 2 3\n");
  return c;
}

TEST(UntrustedPaths, AnMtllibOutsideTheModelsFolderIsRefusedUnlessAllowed) {
  // Found: `mtllib ../secret/outside.mtl` was read, and its map_Kd resolved outside too.
  const Confined c = modelWithOutsideFiles("../secret/outside.mtl");
  PackedMesh mesh;
  ObjLoadReport report;
  std::string error;
  withinBudget("mtllib outside", [&] {
    ASSERT_TRUE(loadObjPacked(c.obj, {}, mesh, error, &report)) << error;
  });
  EXPECT_TRUE(mesh.materials.empty()) << "the library was not read";
  EXPECT_EQ(errorIdOf(report.warnings), ErrorId::PathOutside) << report.warnings;
  EXPECT_NE(report.warnings.find("mtllib '" + (c.dir / "model/").string() +
                                 "../secret/outside.mtl' is outside the model's folder"),
            std::string::npos)
      << report.warnings;
  // Allowed: read, and its texture (outside too) resolves and is not refused.
  ObjLoadOptions allow;
  allow.allowOutsidePaths = true;
  ASSERT_TRUE(loadObjPacked(c.obj, allow, mesh, error, &report)) << error;
  ASSERT_EQ(mesh.materials.size(), 1u);
  EXPECT_EQ(mesh.materials[0].name, "stolen");
  EXPECT_FALSE(mesh.materials[0].diffuseMapRefused);
  EXPECT_EQ(report.warnings.find("path.outside"), std::string::npos) << report.warnings;
}

TEST(UntrustedPaths, AnAbsoluteSystemPathAsMtllibIsRefused) {
  // Found: `mtllib /etc/passwd` was read silently.
  const Confined c = modelWithOutsideFiles("/etc/passwd");
  PackedMesh mesh;
  ObjLoadReport report;
  std::string error;
  ASSERT_TRUE(loadObjPacked(c.obj, {}, mesh, error, &report)) << error;
  EXPECT_EQ(errorIdOf(report.warnings), ErrorId::PathOutside) << report.warnings;
  EXPECT_NE(report.warnings.find("mtllib '/etc/passwd' is outside the model's folder"),
            std::string::npos)
      << report.warnings;
}

TEST(UntrustedPaths, ATextureOutsideTheFolderIsMarkedRefusedAndShowsThePlaceholder) {
  const fs::path dir = tempDir("texture-outside");
  fs::create_directories(dir / "model");
  writeFile(dir / "model/m.mtl", "newmtl a\nmap_Kd ../key.png\nnewmtl b\nmap_Kd /etc/passwd\n");
  writeFile(dir / "model/m.obj", "mtllib m.mtl\n" + kTriangle + "usemtl a\nf 1 2 3\n");
  PackedMesh mesh;
  ObjLoadReport report;
  std::string error;
  ASSERT_TRUE(loadObjPacked((dir / "model/m.obj").string(), {}, mesh, error, &report)) << error;
  ASSERT_EQ(mesh.materials.size(), 2u);
  EXPECT_TRUE(mesh.materials[0].diffuseMapRefused);
  EXPECT_TRUE(mesh.materials[1].diffuseMapRefused);
  EXPECT_NE(report.warnings.find("material 'b': texture '/etc/passwd' is outside"), std::string::npos)
      << report.warnings;
  // The cache keeps the paths, and its reader refuses them again.
  const std::string cache = (dir / "model/m.tdmesh").string();
  ASSERT_TRUE(writeMeshCache(cache, mesh, report, error)) << error;
  PackedMesh cached;
  ObjLoadReport cachedReport;
  ASSERT_TRUE(readMeshCache(cache, cached, error, &cachedReport)) << error;
  ASSERT_EQ(cached.materials.size(), 2u);
  EXPECT_TRUE(cached.materials[0].diffuseMapRefused);
  EXPECT_TRUE(cached.materials[1].diffuseMapRefused);
  EXPECT_EQ(errorIdOf(cachedReport.warnings), ErrorId::PathOutside) << cachedReport.warnings;
}

TEST(UntrustedPaths, ASceneFilesModelOutsideItsFolderIsAnErrorUnlessTheFileAllowsIt) {
  const Confined c = modelWithOutsideFiles("outside.mtl");
  fs::create_directories(c.dir / "scenes");
  const std::string text = R"({"objects": [{"name": "m", "mesh": {"model": "../model/m.obj"}}]})";
  Scene scene;
  SceneFileSettings settings;
  std::string error;
  EXPECT_FALSE(loadSceneText(text, "s.json", (c.dir / "scenes").string(), scene, settings, error,
                             noCache()));
  EXPECT_EQ(errorIdOf(error), ErrorId::PathOutside) << error;
  const std::string allowed =
      R"({"allow_outside_paths": true, "objects": [{"name": "m", "mesh": {"model": "../model/m.obj"}}]})";
  EXPECT_TRUE(loadSceneText(allowed, "s.json", (c.dir / "scenes").string(), scene, settings, error,
                            noCache()))
      << error;
}

// --- Depth of hierarchy --------------------------------------------------------------------------

TEST(UntrustedScene, AParentChainOfAHundredThousandIsRefusedByTheDepthLimitQuickly) {
  // Found: 19 s, the world matrices costing the square of the depth. The scene file stops at
  // scene.parent-depth; a chain built in code is linear (TransformTest).
  std::string json = R"({"objects": [{"name": "o0"})";
  for (int i = 1; i < 100000; ++i)
    json += R"(, {"name": "o)" + std::to_string(i) + R"(", "parent": "o)" + std::to_string(i - 1) + "\"}";
  json += "]}";
  Scene scene;
  SceneFileSettings settings;
  std::string error;
  withinBudget("100000 parents", [&] {
    EXPECT_FALSE(loadSceneText(json, "deep.json", "", scene, settings, error, noCache()));
  });
  EXPECT_EQ(errorIdOf(error), ErrorId::SceneParent) << error;
  EXPECT_NE(error.find("more than 1024 ancestors (scene.parent-depth)"), std::string::npos) << error;
}

// --- Messages ------------------------------------------------------------------------------------

TEST(UntrustedMessages, AFaceOfWordsNamesTheWordNotIndexZero) {
  const std::string text = kTriangle + "f a b c\n";
  PackedMesh mesh;
  std::string error;
  EXPECT_FALSE(loadObjFromMemory(text.data(), text.size(), "w.obj", {}, mesh, error));
  EXPECT_EQ(test::withoutId(error, ErrorId::ObjInvalid),
            "w.obj:4: face corner 1 is 'a', not a vertex index (expected v, v/vt, v//vn or "
            "v/vt/vn with integers)");
  const std::string zero = kTriangle + "f 1 0 2\n";
  EXPECT_FALSE(loadObjFromMemory(zero.data(), zero.size(), "z.obj", {}, mesh, error));
  EXPECT_EQ(test::withoutId(error, ErrorId::ObjInvalid),
            "z.obj:4: face vertex index 0 (OBJ indices start at 1)");
}

TEST(UntrustedMessages, ARateOutOfFloatRangeSaysSo) {
  Scene scene;
  SceneFileSettings settings;
  std::string error;
  EXPECT_FALSE(loadSceneText(
      R"({"objects": [{"name": "s", "scripts": [{"type": "spin", "degrees_per_second": 1e308}]}]})",
      "spin.json", "", scene, settings, error, noCache()));
  EXPECT_NE(error.find("degrees_per_second: 1e+308 is out of range for a float"), std::string::npos)
      << error;
  EXPECT_EQ(error.find("found a number"), std::string::npos) << error;
  EXPECT_FALSE(loadSceneText(
      R"({"objects": [{"name": "s", "scripts": [{"type": "spin", "degrees_per_second": "fast"}]}]})",
      "spin.json", "", scene, settings, error, noCache()));
  EXPECT_NE(error.find("degrees_per_second: expected a number, found a string"), std::string::npos)
      << error;
}

}  // namespace
}  // namespace td
