// The limits every input is checked against (core/InputLimits.h, docs/limits.md), the one way
// files are opened (MappedFile: regular files only, never blocking, bounded by size), the
// quoting of file strings in messages, and the confinement of a model's files to its folder.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "ErrorAssertions.h"
#include "assets/Dds.h"
#include "assets/MeshCache.h"
#include "assets/ObjLoader.h"
#include "core/Image.h"
#include "core/InputLimits.h"
#include "core/JsonReader.h"
#include "core/MappedFile.h"
#include "core/PathConfinement.h"
#include "core/QuotedText.h"
#include "text/FontAtlas.h"

namespace td {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("teardrop-limits-" + std::to_string(getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void writeFile(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

TEST(InputLimits, NamesAreUniqueDefaultsPositiveAndTheStructStartsAtThem) {
  std::set<std::string_view> names;
  const InputLimits fresh;
  for (const InputLimitInfo& info : allInputLimits()) {
    EXPECT_TRUE(names.insert(info.name).second) << info.name;
    EXPECT_GT(info.defaultValue, 0) << info.name;
    EXPECT_EQ(fresh.*info.field, info.defaultValue) << info.name;
    EXPECT_EQ(&inputLimitInfo(info.field), &info) << info.name;
    EXPECT_FALSE(info.what.empty()) << info.name;
  }
}

TEST(InputLimits, DocsListEveryLimitAndNoOther) {
  std::ifstream in(std::string(TEARDROP_TEST_DIR) + "/../docs/limits.md");
  ASSERT_TRUE(in) << "docs/limits.md";
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  // | `name` | default (...) | `id` | what |
  std::set<std::string> documented;
  const std::regex row(R"(\n\| `([a-z0-9.-]+)` \| (\d+)[^|]*\| `([a-z0-9.-]+)` \|)");
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), row); it != std::sregex_iterator(); ++it)
    documented.insert((*it)[1].str() + "=" + (*it)[2].str() + " " + (*it)[3].str());
  std::set<std::string> defined;
  for (const InputLimitInfo& info : allInputLimits())
    defined.insert(std::string(info.name) + "=" + std::to_string(info.defaultValue) + " " +
                   std::string(errorIdName(info.id)));
  EXPECT_EQ(documented, defined);
  EXPECT_NE(doc.find("--input-limit"), std::string::npos);
  EXPECT_NE(doc.find("--allow-outside-paths"), std::string::npos);
}

TEST(InputLimits, AssignmentsParseWithBinarySuffixesAndBadOnesAreNamed) {
  InputLimits limits;
  std::string error;
  ASSERT_TRUE(parseInputLimit("image.pixels=100M", limits, error)) << error;
  EXPECT_EQ(limits.imagePixels, int64_t(100) << 20);
  ASSERT_TRUE(parseInputLimit("file.obj-bytes=8G", limits, error)) << error;
  EXPECT_EQ(limits.objFileBytes, int64_t(8) << 30);
  ASSERT_TRUE(parseInputLimit("text.chars=12", limits, error)) << error;
  EXPECT_EQ(limits.textChars, 12);
  for (const char* bad : {"image.pixels", "image.pixels=", "image.pixels=0", "image.pixels=-4",
                          "image.pixels=12X", "image.pixels=9999999999G", "no.such=1"}) {
    EXPECT_FALSE(parseInputLimit(bad, limits, error)) << bad;
    EXPECT_EQ(errorIdOf(error), ErrorId::OptionInvalid) << error;
    EXPECT_NE(error.find(bad), std::string::npos) << error;
  }
  EXPECT_NE(error.find("known: file.scene-bytes"), std::string::npos) << error;
  EXPECT_EQ(limits.imagePixels, int64_t(100) << 20) << "a refused assignment changes nothing";
}

TEST(InputLimits, ScopedLimitsApplyToNewOptionStructsAndAreRestored) {
  const int64_t before = inputLimits().imageSide;
  {
    InputLimits small;
    small.imageSide = 77;
    small.parentDepth = 5;
    small.objLineBytes = 99;
    ScopedInputLimits scope(small);
    EXPECT_EQ(ImageLimits{}.maxSide, 77);
    EXPECT_EQ(ObjLoadOptions{}.maxLineBytes, 99u);
  }
  EXPECT_EQ(inputLimits().imageSide, before);
  EXPECT_EQ(ImageLimits{}.maxSide, before);
}

// --- Quoting --------------------------------------------------------------------------------

TEST(QuotedText, ShortTextIsQuotedWholeAndLongTextIsCutWithItsLength) {
  EXPECT_EQ(quotedText("brick"), "'brick'");
  EXPECT_EQ(quotedText("a\nb\tc"), "'a?b?c'");  // one message stays one line
  const std::string big(50u << 20, 'k');
  const std::string q = quotedText(big);
  EXPECT_LT(q.size(), kQuotedChars + 40);
  EXPECT_EQ(q.rfind("'" + std::string(kQuotedChars, 'k') + "...'", 0), 0u) << q.substr(0, 300);
  EXPECT_NE(q.find("(52428800 bytes)"), std::string::npos) << q.substr(kQuotedChars);
  // A cut never splits a UTF-8 character: 'é' is two bytes.
  std::string accents;
  for (int i = 0; i < 300; ++i) accents += "\xC3\xA9";
  EXPECT_EQ(cappedText("a/b.png"), "a/b.png");
  EXPECT_EQ(cappedText(big), q);
  const std::string qa = quotedText(accents, 5);
  EXPECT_EQ(qa.rfind("'\xC3\xA9\xC3\xA9...'", 0), 0u) << qa;
}

// --- The one way files are opened -------------------------------------------------------------

// A FIFO given as any input: refused at once by what it is. Without the stat before opening,
// open() blocks until a writer comes; the alarm makes such a regression a failure, not a hang.
TEST(MappedFile, AFifoIsRefusedAtOnceByWhatItIsNeverOpened) {
  const fs::path dir = tempDir("fifo");
  const std::string fifo = (dir / "pipe.obj").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  alarm(20);
  std::string error;
  EXPECT_EQ(MappedFile::open(fifo, error), nullptr);
  alarm(0);
  EXPECT_EQ(test::withoutId(error, ErrorId::FileNotRegular),
            fifo + ": cannot read: it is a FIFO (a named pipe), not a regular file");
}

TEST(MappedFile, DevicesAndDirectoriesAreNamedByWhatTheyAreWithoutAStaleErrno) {
  std::string error;
  errno = ENOENT;  // what a previous failed call might have left
  EXPECT_EQ(MappedFile::open("/dev/zero", error), nullptr);
  EXPECT_EQ(test::withoutId(error, ErrorId::FileNotRegular),
            "/dev/zero: cannot read: it is a character device, not a regular file");
  EXPECT_EQ(error.find("No such file"), std::string::npos) << error;
  EXPECT_EQ(MappedFile::open("/tmp", error), nullptr);
  EXPECT_EQ(test::withoutId(error, ErrorId::FileNotRegular),
            "/tmp: cannot read: it is a directory, not a regular file");
  EXPECT_EQ(MappedFile::open("/nonexistent/teardrop/x", error), nullptr);
  EXPECT_EQ(test::withoutId(error, ErrorId::FileNotFound),
            "/nonexistent/teardrop/x: cannot open: No such file or directory");
}

TEST(MappedFile, TheSizeLimitIsCheckedBeforeMapping) {
  const fs::path dir = tempDir("size");
  const std::string path = (dir / "big.obj").string();
  writeFile(path, "v 0 0 0\n");
  fs::resize_file(path, uint64_t(5) << 30);  // sparse: over the 4 GiB default, never read
  std::string error;
  EXPECT_EQ(MappedFile::open(path, error, false, &InputLimits::objFileBytes), nullptr);
  EXPECT_EQ(test::withoutId(error, ErrorId::InputLimit),
            path + ": 5368709120 bytes is over the limit of 4294967296 (file.obj-bytes)");
  EXPECT_NE(MappedFile::open(path, error, false), nullptr) << "no limit named: mapped";
}

TEST(MappedFile, AReadPastTheStatedSizeOrShortOfItIsAnError) {
  const fs::path dir = tempDir("grow");
  const std::string path = (dir / "f.bin").string();
  writeFile(path, std::string(100, 'x'));
  const int fd = ::open(path.c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  std::vector<uint8_t> buffer(200);
  std::string error;
  // Measured at 60 bytes, and there are 100: the file grew after it was measured.
  EXPECT_FALSE(readStatedSize(fd, buffer.data(), 60, path, error));
  EXPECT_EQ(test::withoutId(error, ErrorId::FileChanged),
            path + ": it grew while it was read (60 bytes when opened)");
  ASSERT_EQ(lseek(fd, 0, SEEK_SET), 0);
  EXPECT_FALSE(readStatedSize(fd, buffer.data(), 150, path, error));
  EXPECT_EQ(test::withoutId(error, ErrorId::FileChanged),
            path + ": it shrank while it was read (150 bytes when opened)");
  ASSERT_EQ(lseek(fd, 0, SEEK_SET), 0);
  EXPECT_TRUE(readStatedSize(fd, buffer.data(), 100, path, error)) << error;
  ::close(fd);
}

// Every file-size limit, through the loader of its kind: a sparse file one byte over a limit
// lowered to 4 KiB is refused by name before a byte is read.
TEST(InputLimits, EveryFileSizeLimitIsCheckedByItsLoader) {
  const fs::path dir = tempDir("kinds");
  InputLimits small;
  const int64_t limit = 4096;
  small.sceneFileBytes = small.objFileBytes = small.mtlFileBytes = small.cacheFileBytes =
      small.imageFileBytes = small.ddsFileBytes = small.fontFileBytes = small.shaderFileBytes = limit;
  ScopedInputLimits scope(small);
  const auto over = [&](const std::string& name) {
    const std::string p = (dir / name).string();
    writeFile(p, "x");
    fs::resize_file(p, uint64_t(limit) + 1);
    return p;
  };
  struct Case {
    const char* limit;
    ErrorId id;
    std::string error;
  };
  std::vector<Case> cases;
  {
    JsonValue v;
    Case c{"file.scene-bytes", ErrorId::InputLimit, {}};
    EXPECT_FALSE(readJsonFile(over("s.json"), v, c.error));
    cases.push_back(c);
  }
  {
    PackedMesh mesh;
    Case c{"file.obj-bytes", ErrorId::InputLimit, {}};
    EXPECT_FALSE(loadObjPacked(over("m.obj"), {}, mesh, c.error));
    cases.push_back(c);
  }
  {
    PackedMesh mesh;
    Case c{"file.cache-bytes", ErrorId::InputLimit, {}};
    EXPECT_FALSE(readMeshCache(over("m.tdmesh"), mesh, c.error));
    cases.push_back(c);
  }
  {
    Image image;
    Case c{"file.image-bytes", ErrorId::ImageTooLarge, {}};
    EXPECT_FALSE(loadImage(over("t.png"), image, c.error));
    cases.push_back(c);
  }
  {
    DdsImage image;
    Case c{"file.dds-bytes", ErrorId::InputLimit, {}};
    EXPECT_FALSE(loadDds(over("t.dds"), image, c.error));
    cases.push_back(c);
  }
  {
    Case c{"file.font-bytes", ErrorId::FontInvalid, {}};
    EXPECT_EQ(FontAtlas::load(over("f.ttf"), c.error), nullptr);
    cases.push_back(c);
  }
  {
    std::string text;
    Case c{"file.shader-bytes", ErrorId::InputLimit, {}};
    EXPECT_FALSE(readTextFile(over("s.frag"), text, c.error, &InputLimits::shaderFileBytes));
    cases.push_back(c);
  }
  for (const Case& c : cases) {
    EXPECT_EQ(errorIdOf(c.error), c.id) << c.error;
    EXPECT_NE(c.error.find("4097 bytes is over the limit of 4096 (" + std::string(c.limit) + ")"),
              std::string::npos)
        << c.error;
  }
  // The MTL limit: the library is skipped with a warning, the model loads.
  writeFile(dir / "m2.obj", "mtllib big.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  writeFile(dir / "big.mtl", "newmtl a\n");
  fs::resize_file(dir / "big.mtl", uint64_t(limit) + 1);
  PackedMesh mesh;
  ObjLoadReport report;
  std::string error;
  ASSERT_TRUE(loadObjPacked((dir / "m2.obj").string(), {}, mesh, error, &report)) << error;
  EXPECT_NE(report.warnings.find("4097 bytes is over the limit of 4096 (file.mtl-bytes)"),
            std::string::npos)
      << report.warnings;
  EXPECT_EQ(errorIdOf(report.warnings), ErrorId::InputLimit) << report.warnings;
}

// --- Confinement --------------------------------------------------------------------------------

TEST(PathConfinement, InsideAfterDotDotAndSymlinksOnlyUnlessAllowed) {
  const fs::path dir = tempDir("confine");
  fs::create_directories(dir / "model/textures");
  fs::create_directories(dir / "secret");
  fs::create_directories(dir / "model-b");
  writeFile(dir / "secret/key.png", "x");
  fs::create_symlink(dir / "secret/key.png", dir / "model/textures/link.png");
  const PathConfinement c((dir / "model").string(), false);
  std::string why;
  EXPECT_TRUE(c.allows((dir / "model/textures/a.png").string(), why));
  EXPECT_TRUE(c.allows((dir / "model/textures/../a.png").string(), why));
  EXPECT_TRUE(c.allows((dir / "model/missing/x.png").string(), why)) << "absent files resolve too";
  EXPECT_FALSE(c.allows((dir / "model/../secret/key.png").string(), why));
  EXPECT_EQ(errorIdOf(why), ErrorId::PathOutside) << why;
  EXPECT_NE(why.find("resolves to '" + (dir / "secret/key.png").string() + "'"), std::string::npos)
      << why;
  EXPECT_FALSE(c.allows((dir / "model/textures/link.png").string(), why)) << "a symlink out";
  EXPECT_FALSE(c.allows("/etc/passwd", why));
  EXPECT_FALSE(c.allows((dir / "model-b/x.png").string(), why)) << "a sibling sharing a prefix";
  const PathConfinement open((dir / "model").string(), true);
  EXPECT_TRUE(open.allows("/etc/passwd", why));
}

TEST(Image, DownscaledAveragesEachBoxAndKeepsSizesInRange) {
  Image wide;
  wide.width = 6;
  wide.height = 1;
  for (int x = 0; x < 6; ++x)
    for (int c = 0; c < 4; ++c) wide.pixels.push_back(uint8_t(x * 40));
  const Image half = downscaled(wide, 3, 1);
  ASSERT_EQ(half.width, 3);
  ASSERT_EQ(half.pixels.size(), 12u);
  EXPECT_EQ(half.pixels[0], 20);   // (0 + 40) / 2
  EXPECT_EQ(half.pixels[4], 100);  // (80 + 120) / 2
  EXPECT_EQ(half.pixels[8], 180);
  const Image one = downscaled(wide, 0, 0);  // clamped to 1 x 1: the mean of all
  EXPECT_EQ(one.width, 1);
  EXPECT_EQ(one.pixels[0], 100);
}

}  // namespace
}  // namespace td
