#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <tuple>

#include <gtest/gtest.h>

#include "text/FontAtlas.h"

namespace td {
namespace {

namespace fs = std::filesystem;
// Debian's fonts-dejavu-core, the engine's default font (not copied into the repository).
const std::string kDejaVu = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

std::unique_ptr<FontAtlas> loadDejaVu(int atlasSize = 1024) {
  std::string error;
  auto atlas = FontAtlas::load(kDejaVu, error, atlasSize);
  EXPECT_NE(atlas, nullptr) << error;
  return atlas;
}

std::vector<uint8_t> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A quad's rectangle in atlas texels (its UVs scaled back up).
struct Rect {
  int x0, y0, x1, y1;
  auto operator<=>(const Rect&) const = default;
};
Rect atlasRect(const GlyphQuad& q, int atlasSize) {
  const auto s = static_cast<float>(atlasSize);
  return {static_cast<int>(std::lround(q.u0 * s)), static_cast<int>(std::lround(q.v0 * s)),
          static_cast<int>(std::lround(q.u1 * s)), static_cast<int>(std::lround(q.v1 * s))};
}

TEST(FontAtlas, MissingFileFailsNamingThePath) {
  std::string error;
  EXPECT_EQ(FontAtlas::load("/nonexistent/dir/missing.ttf", error), nullptr);
  EXPECT_EQ(error.rfind("/nonexistent/dir/missing.ttf: ", 0), 0u) << error;
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
}

TEST(FontAtlas, NonFontFileFailsNamingThePath) {
  const fs::path dir = fs::temp_directory_path() / "teardrop-font-tests";
  fs::create_directories(dir);
  const std::string path = (dir / "not-a-font.ttf").string();
  std::ofstream(path) << "This is a text file that only claims to be a font by its name.\n";
  std::string error;
  EXPECT_EQ(FontAtlas::load(path, error), nullptr);
  EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
  EXPECT_NE(error.find("not a TrueType/OpenType font"), std::string::npos) << error;

  error.clear();
  EXPECT_EQ(FontAtlas::fromMemory({}, "empty.ttf", error), nullptr);
  EXPECT_EQ(error.rfind("empty.ttf: ", 0), 0u) << error;
}

TEST(FontAtlas, TruncatedFontIsRejectedBeforeStbReadsPastTheEnd) {
  std::vector<uint8_t> bytes = readBytes(kDejaVu);
  ASSERT_GT(bytes.size(), 4096u);
  bytes.resize(4096);  // the table directory survives, the tables it points at do not
  std::string error;
  EXPECT_EQ(FontAtlas::fromMemory(std::move(bytes), "cut.ttf", error), nullptr);
  EXPECT_EQ(error.rfind("cut.ttf: truncated font file", 0), 0u) << error;
}

TEST(FontAtlas, RejectsAtlasSizesOutsideTheRange) {
  std::string error;
  EXPECT_EQ(FontAtlas::load(kDejaVu, error, 4), nullptr);
  EXPECT_NE(error.find("atlas size 4"), std::string::npos) << error;
}

TEST(FontAtlas, LoadsDejaVuWithAnEmptyAtlas) {
  auto atlas = loadDejaVu(256);
  ASSERT_NE(atlas, nullptr);
  EXPECT_EQ(atlas->name(), kDejaVu);
  EXPECT_EQ(atlas->size(), 256);
  EXPECT_EQ(atlas->pixels().size(), 256u * 256u);
  EXPECT_EQ(atlas->glyphCount(), 0u);
  EXPECT_EQ(atlas->version(), 0u);
}

TEST(FontAtlas, HelloGivesFiveQuadsLeftToRight) {
  auto atlas = loadDejaVu();
  ASSERT_NE(atlas, nullptr);
  const TextLayout text = atlas->layout("Hello", 32, 10, 20);
  ASSERT_EQ(text.quads.size(), 5u);
  EXPECT_EQ(text.droppedGlyphs, 0);
  for (size_t i = 1; i < text.quads.size(); ++i)
    EXPECT_GT(text.quads[i].x0, text.quads[i - 1].x0) << "glyph " << i;
  EXPECT_GT(text.width, 0);
  EXPECT_NEAR(text.height, atlas->lineHeight(32), 1e-4);
  // The pixel size spans ascent to descent (as stbtt_ScaleForPixelHeight and FontStash), and
  // DejaVu Sans's hhea line gap is 0, so its lines are exactly the pixel size apart.
  EXPECT_NEAR(atlas->lineHeight(32), 32.0f, 1e-3);
  for (const GlyphQuad& q : text.quads) {
    // Whole pixels, inside the text box, drawn 1:1 from the atlas.
    EXPECT_EQ(q.x0, std::round(q.x0));
    EXPECT_EQ(q.y0, std::round(q.y0));
    EXPECT_GE(q.x0, 10 - 2);
    EXPECT_LE(q.x1, 10 + text.width + 2);
    EXPECT_GE(q.y0, 20);
    EXPECT_LE(q.y1, 20 + text.height);
    const Rect r = atlasRect(q, atlas->size());
    EXPECT_EQ(r.x1 - r.x0, q.x1 - q.x0);
    EXPECT_EQ(r.y1 - r.y0, q.y1 - q.y0);
  }
  // The two l's are the same bitmap.
  EXPECT_EQ(atlasRect(text.quads[2], atlas->size()), atlasRect(text.quads[3], atlas->size()));
  EXPECT_EQ(atlas->glyphCount(), 4u);  // H e l o
}

TEST(FontAtlas, RepeatedLayoutRasterisesNothingNew) {
  auto atlas = loadDejaVu();
  ASSERT_NE(atlas, nullptr);
  const TextLayout first = atlas->layout("Hello", 24);
  const size_t glyphs = atlas->glyphCount();
  const uint64_t version = atlas->version();
  EXPECT_GT(version, 0u);
  const TextLayout second = atlas->layout("Hello", 24);
  EXPECT_EQ(atlas->glyphCount(), glyphs);
  EXPECT_EQ(atlas->version(), version);
  ASSERT_EQ(second.quads.size(), first.quads.size());
  for (size_t i = 0; i < first.quads.size(); ++i) {
    EXPECT_EQ(second.quads[i].x0, first.quads[i].x0);
    EXPECT_EQ(second.quads[i].u0, first.quads[i].u0);
  }
  // 24.3 rounds to the same 24 px glyphs.
  atlas->layout("Hello", 24.3f);
  EXPECT_EQ(atlas->version(), version);
}

TEST(FontAtlas, NewSizeAddsGlyphs) {
  auto atlas = loadDejaVu();
  ASSERT_NE(atlas, nullptr);
  atlas->layout("Hello", 24);
  const size_t glyphs = atlas->glyphCount();
  const uint64_t version = atlas->version();
  const TextLayout bigger = atlas->layout("Hello", 48);
  EXPECT_EQ(atlas->glyphCount(), 2 * glyphs);
  EXPECT_GT(atlas->version(), version);
  EXPECT_GT(bigger.width, atlas->layout("Hello", 24).width * 1.8f);
}

TEST(FontAtlas, NewlineMovesTheNextLineDownByTheLineHeight) {
  auto atlas = loadDejaVu();
  ASSERT_NE(atlas, nullptr);
  const TextLayout text = atlas->layout("A\nA", 30, 5, 7);
  ASSERT_EQ(text.quads.size(), 2u);
  EXPECT_EQ(text.quads[1].x0, text.quads[0].x0);  // back to the left edge
  // Baselines are rounded to whole pixels, so the step is the line height within 1 px.
  EXPECT_NEAR(text.quads[1].y0 - text.quads[0].y0, atlas->lineHeight(30), 1.0f);
  EXPECT_NEAR(text.height, 2 * atlas->lineHeight(30), 1e-4);
  EXPECT_NEAR(text.width, atlas->layout("A", 30).width, 1e-4);
}

TEST(FontAtlas, WhitespaceAdvancesWithoutAQuad) {
  auto atlas = loadDejaVu();
  ASSERT_NE(atlas, nullptr);
  const TextLayout spaced = atlas->layout("a b", 20);
  EXPECT_EQ(spaced.quads.size(), 2u);
  EXPECT_GT(spaced.width, atlas->layout("ab", 20).width);
  const TextLayout tabbed = atlas->layout("a\tb", 20);
  EXPECT_EQ(tabbed.quads.size(), 2u);
  EXPECT_GT(tabbed.width, spaced.width);
  EXPECT_EQ(atlas->layout("   ", 20).quads.size(), 0u);
  EXPECT_EQ(atlas->layout("a\r\nb", 20).quads.size(), 2u);  // '\r' is ignored
}

TEST(FontAtlas, KerningTightensAV) {
  auto atlas = loadDejaVu();
  ASSERT_NE(atlas, nullptr);
  const float a = atlas->layout("A", 40).width;
  const float v = atlas->layout("V", 40).width;
  const float av = atlas->layout("AV", 40).width;
  EXPECT_LT(av, a + v - 1.0f);  // DejaVu Sans kerns A-V by about 0.05 em
}

TEST(FontAtlas, UnknownCodepointDrawsTheMissingGlyph) {
  auto atlas = loadDejaVu();
  ASSERT_NE(atlas, nullptr);
  // U+10FFFD (plane 16 private use) is not in DejaVu Sans.
  const TextLayout text = atlas->layout("\xF4\x8F\xBF\xBD", 24);
  ASSERT_EQ(text.quads.size(), 1u);
  EXPECT_GT(text.width, 0);
  EXPECT_GT(text.quads[0].x1, text.quads[0].x0);
  // Every codepoint the font lacks shares glyph 0's one bitmap.
  const TextLayout other = atlas->layout("\xF3\xB0\x80\x80", 24);  // U+F0000
  ASSERT_EQ(other.quads.size(), 1u);
  EXPECT_EQ(atlasRect(other.quads[0], atlas->size()), atlasRect(text.quads[0], atlas->size()));
}

TEST(FontAtlas, InvalidUtf8BecomesReplacementCharacters) {
  auto atlas = loadDejaVu();
  ASSERT_NE(atlas, nullptr);
  const TextLayout ff = atlas->layout("\xFF", 24);
  ASSERT_EQ(ff.quads.size(), 1u);
  const Rect replacement = atlasRect(ff.quads[0], atlas->size());
  EXPECT_EQ(atlasRect(atlas->layout("\xEF\xBF\xBD", 24).quads.at(0), atlas->size()), replacement);
  // One U+FFFD per maximal ill-formed subsequence.
  EXPECT_EQ(atlas->layout("\xE2\x82", 24).quads.size(), 1u);          // truncated
  EXPECT_EQ(atlas->layout("\xC0\xAF", 24).quads.size(), 2u);          // overlong '/'
  EXPECT_EQ(atlas->layout("\xED\xA0\x80", 24).quads.size(), 3u);      // a UTF-16 surrogate
  EXPECT_EQ(atlas->layout("\xF4\x90\x80\x80", 24).quads.size(), 4u);  // above U+10FFFF
  EXPECT_EQ(atlas->layout("a\x80" "b", 24).quads.size(), 3u);         // stray continuation
  EXPECT_EQ(atlas->layout("\xC3\xA9", 24).quads.size(), 1u);          // a valid é
}

TEST(FontAtlas, GlyphRectanglesHaveInkAndNeverOverlap) {
  auto atlas = loadDejaVu(512);
  ASSERT_NE(atlas, nullptr);
  std::string ascii;
  for (char c = '!'; c <= '~'; ++c) ascii += c;
  std::set<Rect> rects;
  for (const float size : {11.0f, 16.0f, 23.0f, 37.0f}) {
    const TextLayout text = atlas->layout(ascii + "\xC3\xA9\xE2\x82\xAC", size);  // + é €
    EXPECT_EQ(text.droppedGlyphs, 0);
    for (const GlyphQuad& q : text.quads) rects.insert(atlasRect(q, atlas->size()));
  }
  const uint64_t version = atlas->version();
  EXPECT_EQ(rects.size(), atlas->glyphCount());  // no clear happened: all are still there
  const std::vector<uint8_t>& pixels = atlas->pixels();
  for (const Rect& r : rects) {
    ASSERT_GE(r.x0, 1);
    ASSERT_GE(r.y0, 1);
    ASSERT_LE(r.x1, atlas->size() - 1);
    ASSERT_LE(r.y1, atlas->size() - 1);
    int ink = 0;
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) ink += pixels[static_cast<size_t>(y) * atlas->size() + x];
    EXPECT_GT(ink, 0) << r.x0 << "," << r.y0;
  }
  // At least 1 texel of padding between any two glyphs: grown by 1, they still do not meet.
  for (auto a = rects.begin(); a != rects.end(); ++a)
    for (auto b = std::next(a); b != rects.end(); ++b) {
      const bool apart = a->x1 + 1 <= b->x0 || b->x1 + 1 <= a->x0 || a->y1 + 1 <= b->y0 ||
                         b->y1 + 1 <= a->y0;
      EXPECT_TRUE(apart) << "(" << a->x0 << "," << a->y0 << ")-(" << a->x1 << "," << a->y1
                         << ") meets (" << b->x0 << "," << b->y0 << ")-(" << b->x1 << ","
                         << b->y1 << ")";
    }
  EXPECT_EQ(atlas->version(), version);
}

TEST(FontAtlas, FullAtlasIsClearedAndRefilledForTheCurrentCall) {
  auto atlas = loadDejaVu(64);
  ASSERT_NE(atlas, nullptr);
  // About a dozen 20 px glyphs fit in 64 x 64; keep asking for new ones until a clear happens.
  const std::string letters = "ABCDEFGHIJKLMNOPQRSTUVWXYZ";
  bool cleared = false;
  for (size_t i = 0; i + 3 <= letters.size(); i += 3) {
    const size_t before = atlas->glyphCount();
    const uint64_t version = atlas->version();
    const TextLayout text = atlas->layout(letters.substr(i, 3), 20);
    EXPECT_EQ(text.quads.size(), 3u);
    EXPECT_EQ(text.droppedGlyphs, 0);
    EXPECT_GT(atlas->version(), version);
    if (atlas->glyphCount() < before + 3) {
      cleared = true;
      EXPECT_EQ(atlas->glyphCount(), 3u);  // only this call's glyphs survive the clear
    }
  }
  EXPECT_TRUE(cleared);
}

TEST(FontAtlas, OneCallThatCannotFitDropsGlyphs) {
  auto atlas = loadDejaVu(64);
  ASSERT_NE(atlas, nullptr);
  const TextLayout text = atlas->layout("ABCDEFGHIJ KLMNOP", 30);
  EXPECT_GT(text.droppedGlyphs, 0);
  EXPECT_GT(text.quads.size(), 0u);
  EXPECT_EQ(text.quads.size() + static_cast<size_t>(text.droppedGlyphs), 16u);
  EXPECT_GT(text.width, 0);
  // Drawn glyphs keep their places in the line: each one's rectangle is still valid.
  for (const GlyphQuad& q : text.quads) {
    EXPECT_GE(q.u0, 0);
    EXPECT_LE(q.u1, 1);
    EXPECT_GE(q.v0, 0);
    EXPECT_LE(q.v1, 1);
  }
  // The same call again finds its surviving glyphs and does not thrash the atlas.
  const uint64_t version = atlas->version();
  const TextLayout again = atlas->layout("ABCDEFGHIJ KLMNOP", 30);
  EXPECT_EQ(again.droppedGlyphs, text.droppedGlyphs);
  EXPECT_EQ(atlas->version(), version);
}

TEST(FontAtlas, GlyphLargerThanTheAtlasIsDroppedWithoutClearing) {
  auto atlas = loadDejaVu(64);
  ASSERT_NE(atlas, nullptr);
  atlas->layout("ab", 16);
  const size_t glyphs = atlas->glyphCount();
  const uint64_t version = atlas->version();
  const TextLayout huge = atlas->layout("W", 200);
  EXPECT_EQ(huge.quads.size(), 0u);
  EXPECT_EQ(huge.droppedGlyphs, 1);
  EXPECT_GT(huge.width, 100);
  EXPECT_EQ(atlas->glyphCount(), glyphs);
  EXPECT_EQ(atlas->version(), version);
}

TEST(FontAtlas, EmptyTextAndBadSizesLayOutNothing) {
  auto atlas = loadDejaVu();
  ASSERT_NE(atlas, nullptr);
  for (const float size : {0.0f, -5.0f, NAN, INFINITY}) {
    const TextLayout text = atlas->layout("Hello", size);
    EXPECT_TRUE(text.quads.empty()) << size;
    EXPECT_EQ(text.width, 0) << size;
    EXPECT_EQ(text.height, 0) << size;
  }
  const TextLayout empty = atlas->layout("", 20);
  EXPECT_TRUE(empty.quads.empty());
  EXPECT_EQ(empty.height, 0);
  EXPECT_EQ(atlas->glyphCount(), 0u);
  EXPECT_EQ(atlas->layout("x", 1e9f).quads.size(), 0u);  // clamped to 4096 px, then too big
}

}  // namespace
}  // namespace td
