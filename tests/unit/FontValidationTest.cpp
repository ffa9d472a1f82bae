// Fonts are untrusted input: each test here corrupts one field of a small valid font
// (TinyTrueType.h) the way a malformed file would, and checks FontAtlas refuses it before
// stb_truetype reads out of bounds, with an error that names the file and the table or glyph.
// Without the validator each of these fonts loads, and stb_truetype then reads past a table
// (or the file), recurses forever or asserts.
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "TinyTrueType.h"
#include "core/ErrorId.h"
#include "text/FontAtlas.h"
#include "text/FontValidation.h"

namespace td {
namespace {

namespace fs = std::filesystem;
using namespace tinyfont;

// The error FontAtlas gives for `bytes`, or "(loaded)".
std::string loadError(std::vector<uint8_t> bytes) {
  std::string error;
  return FontAtlas::fromMemory(std::move(bytes), "bad.ttf", error) ? "(loaded)" : error;
}

// Refused as an invalid font, naming the file and then `where`: the table, subtable or glyph
// (the id is for programs; the rest of the words may change).
void expectRefused(std::vector<uint8_t> bytes, const std::string& where) {
  const std::string error = loadError(std::move(bytes));
  EXPECT_EQ(errorIdOf(error), ErrorId::FontInvalid) << error;
  EXPECT_EQ(error.rfind("bad.ttf: invalid font: " + where, 0), 0u) << error;
}

TEST(FontValidation, TheTinyFontLoadsInEveryCmapFormatAndKerningKind) {
  const float size = 100;  // 1000 units per em: one unit is 0.1 px
  for (const int format : {0, 4, 6, 12, 13})
    for (const Kerning kerning :
         {Kerning::None, Kerning::Kern, Kerning::GposPairs, Kerning::GposClasses})
      for (const bool collection : {false, true}) {
        Options o;
        o.cmapFormat = format, o.kerning = kerning, o.collection = collection;
        o.longLoca = format == 0;
        std::string error;
        auto atlas = FontAtlas::fromMemory(font(o), "tiny.ttf", error, 256);
        ASSERT_NE(atlas, nullptr) << "format " << format << ": " << error;
        const TextLayout text = atlas->layout("A B C O", size);
        EXPECT_EQ(text.quads.size(), 4u) << "format " << format;
        // Advances 520 (A) and 520 (O, past hhea's 3 long metrics), kerned by -50 ('kern',
        // GPOS pairs) or -30 (GPOS classes).
        const float kern = kerning == Kerning::None          ? 0
                           : kerning == Kerning::GposClasses ? -3.0f
                                                             : -5.0f;
        EXPECT_NEAR(atlas->layout("AO", size).width, 104 + kern, 1e-3) << "format " << format;
        size_t ink = 0;
        for (const uint8_t p : atlas->pixels()) ink += p > 0;
        EXPECT_GT(ink, 1000u);
      }
}

TEST(FontValidation, ACompositeChainUpToTheDepthLimitLoadsAndOnePastItIsRefused) {
  Options o;
  o.compositeChain = kMaxCompositeDepth - 2;  // 'B' is one level, 'C' two
  EXPECT_EQ(loadError(font(o)), "(loaded)");
  o.compositeChain = kMaxCompositeDepth - 1;
  expectRefused(font(o), "glyph " + std::to_string(kGlyphCount + o.compositeChain - 1) + " (glyf)");
}

TEST(FontValidation, AGlyphWhoseOutlineIsFarOutsideItsBoxIsDroppedNotRasterised) {
  // 'O' claims a box of 1 x 1 units, and 1 unit is 100 px (hhea's ascent 1, descent 0): its
  // bitmap fits the atlas, but its curves lie 50000 px away, where stb_truetype would flatten
  // each into thousands of segments. It is laid out (advance kept) and dropped.
  std::vector<uint8_t> f = font();
  const size_t box = glyphOffset(f, kO) + 2;
  writeU16(f, box + 4, 1), writeU16(f, box + 6, 1);  // xMax, yMax
  writeU16(f, tableOffset(f, "hhea") + 4, 1), writeU16(f, tableOffset(f, "hhea") + 6, 0);
  std::string error;
  auto atlas = FontAtlas::fromMemory(f, "far.ttf", error, 256);
  ASSERT_NE(atlas, nullptr) << error;
  const TextLayout text = atlas->layout("O", 100);
  EXPECT_EQ(text.droppedGlyphs, 1);
  EXPECT_TRUE(text.quads.empty());
  EXPECT_NEAR(text.width, 520 * 100, 1e-2);
}

TEST(FontValidation, LocaPointingPastGlyfIsRefused) {
  std::vector<uint8_t> f = font();
  const size_t loca = tableOffset(f, "loca");
  writeU16(f, loca + 2 * kGlyphCount, uint32_t(tableLength(f, "glyf") / 2 + 1));
  expectRefused(f, "glyph 5 (loca)");
}

TEST(FontValidation, LocaGoingBackwardsIsRefused) {
  std::vector<uint8_t> f = font();
  writeU16(f, tableOffset(f, "loca") + 2 * kO, 0);
  expectRefused(f, "glyph 2 (loca)");
}

TEST(FontValidation, AGlyphWhoseFlagsRunPastItsEndIsRefused) {
  // 'A' is 10 + 2 + 2 bytes of header, end point and instruction length, then its flags:
  // 0x31, then 0x1B with the repeat count 1. Ending the glyph before the repeat count (the
  // next glyph starting there) leaves the count outside it.
  std::vector<uint8_t> f = font();
  const size_t loca = tableOffset(f, "loca");
  writeU16(f, loca + 2 * kO, readU16(f, loca + 2 * kA) + 8);
  expectRefused(f, "glyph 2 (glyf)");
}

TEST(FontValidation, AGlyphWithMorePointsThanCoordinatesIsRefused) {
  std::vector<uint8_t> f = font();
  writeU16(f, glyphOffset(f, kNotdef) + 12, 200);  // second contour ends at point 200, not 7
  expectRefused(f, "glyph 0 (glyf)");
}

TEST(FontValidation, ContourEndPointsThatDoNotIncreaseAreRefused) {
  std::vector<uint8_t> f = font();
  writeU16(f, glyphOffset(f, kNotdef) + 10, 9);  // the first contour ends after the second
  expectRefused(f, "glyph 0 (glyf)");
}

TEST(FontValidation, InstructionsPastTheGlyphAreRefused) {
  std::vector<uint8_t> f = font();
  writeU16(f, glyphOffset(f, kA) + 12, 1000);
  expectRefused(f, "glyph 2 (glyf)");
}

TEST(FontValidation, AContourOfOneOffCurvePointIsRefused) {
  // 'O' is an 8-point contour and a 4-point one, all off-curve; ending the second contour at
  // its first point leaves a single off-curve point (stb then reads the point after it).
  std::vector<uint8_t> f = font();
  writeU16(f, glyphOffset(f, kO) + 12, 8);
  expectRefused(f, "glyph 3 (glyf)");
}

TEST(FontValidation, ACompositeGlyphThatContainsItselfIsRefused) {
  std::vector<uint8_t> f = font();
  writeU16(f, glyphOffset(f, kB) + 12, kB);  // its first component is itself
  expectRefused(f, "glyph 4 (glyf)");
  f = font();
  writeU16(f, glyphOffset(f, kB) + 12, kC);  // B holds C, which holds B
  expectRefused(f, "glyph 4 (glyf)");
}

TEST(FontValidation, ACompositeComponentPastNumGlyphsIsRefused) {
  std::vector<uint8_t> f = font();
  writeU16(f, glyphOffset(f, kB) + 12, 300);
  expectRefused(f, "glyph 4 (glyf)");
}

TEST(FontValidation, ACompositeComponentPlacedByMatchingPointsIsRefused) {
  std::vector<uint8_t> f = font();
  writeU16(f, glyphOffset(f, kB) + 10, 32);  // no ARGS_ARE_XY_VALUES: stb asserts
  expectRefused(f, "glyph 4 (glyf)");
}

TEST(FontValidation, ACompositeWhoseRecordsRunPastItsEndIsRefused) {
  std::vector<uint8_t> f = font();
  const size_t last = glyphOffset(f, kB) + 10 + 6 + 10 + 10;  // the fourth component's flags
  writeU16(f, last, 2 | 128 | 32);                            // "more components" after it
  expectRefused(f, "glyph 4 (glyf)");
}

TEST(FontValidation, ACompositePlacingPointsOutside16BitsIsRefused) {
  // stb converts each transformed point to a 16-bit int; past that range the conversion is
  // undefined (found by the font fuzz target: regression-composite-point-past-16-bits).
  std::vector<uint8_t> f = font();
  const size_t second = glyphOffset(f, kB) + 10 + 6;  // glyph 3 at a word offset, one scale
  writeU16(f, second + 4, 32700);                     // x offset
  writeU16(f, second + 8, 16384);                     // scale 1: 'O' reaches x = 500 + 32700
  expectRefused(f, "glyph 4 (glyf)");
  writeU16(f, second + 4, 32000);  // 32500 still fits
  EXPECT_EQ(loadError(f), "(loaded)");
}

TEST(FontValidation, ACmapFormat4SegCountLargerThanTheSubtableIsRefused) {
  std::vector<uint8_t> f = font();
  const size_t sub = tableOffset(f, "cmap") + 20;
  writeU16(f, sub + 6, 2 * 1000);
  expectRefused(f, "'cmap' format 4 subtable");
}

TEST(FontValidation, ACmapFormat4SearchThatLeavesTheSubtableIsRefused) {
  std::vector<uint8_t> f = font();
  writeU16(f, tableOffset(f, "cmap") + 20 + 12, 2 * 500);  // rangeShift of 500 segments
  expectRefused(f, "'cmap' format 4 subtable");
  f = font();
  writeU16(f, tableOffset(f, "cmap") + 20 + 8, 2 * 64);  // searchRange 64 for 4 segments
  writeU16(f, tableOffset(f, "cmap") + 20 + 10, 6);
  expectRefused(f, "'cmap' format 4 subtable");
}

TEST(FontValidation, ACmapFormat4GlyphIdArrayPastTheSubtableIsRefused) {
  std::vector<uint8_t> f = font();
  const size_t idRangeOffsets = tableOffset(f, "cmap") + 20 + 16 + 3 * 8;
  writeU16(f, idRangeOffsets + 2, 400);
  expectRefused(f, "'cmap' format 4 subtable");
}

TEST(FontValidation, ACmapMappingToAGlyphPastNumGlyphsIsRefused) {
  std::vector<uint8_t> f = font();
  const size_t deltas = tableOffset(f, "cmap") + 20 + 16 + 2 * 8;
  writeU16(f, deltas, uint32_t(100 - ' '));  // ' ' to glyph 100
  expectRefused(f, "'cmap' maps U+0020");
  Options o;
  o.cmapFormat = 12;
  f = font(o);
  writeU32(f, tableOffset(f, "cmap") + 20 + 16 + 12 * 4 + 8, 7);  // the U+1F600 group
  expectRefused(f, "'cmap' maps U+1F600");
}

TEST(FontValidation, CmapSubtablesLongerThanCmapAreRefused) {
  for (const int format : {0, 6, 12}) {
    Options o;
    o.cmapFormat = format;
    std::vector<uint8_t> f = font(o);
    const size_t sub = tableOffset(f, "cmap") + 20;
    if (format == 12)
      writeU32(f, sub + 12, 1000);  // numGroups
    else if (format == 6)
      writeU16(f, sub + 8, 1000);  // entryCount
    else
      writeU16(f, sub + 2, 1000);  // length
    expectRefused(f, "'cmap' ");
  }
}

TEST(FontValidation, ACmapFormatStbTruetypeAssertsOnIsRefused) {
  std::vector<uint8_t> f = font();
  writeU16(f, tableOffset(f, "cmap") + 20, 2);
  expectRefused(f, "'cmap' subtable for platform 3 encoding 1");
}

TEST(FontValidation, HmtxShorterThanTheGlyphsNeedIsRefused) {
  std::vector<uint8_t> f = font();
  writeU32(f, tableRecord(f, "hmtx") + 12, 16);
  expectRefused(f, "'hmtx'");
  f = font();
  writeU16(f, tableOffset(f, "hhea") + 34, 0);
  expectRefused(f, "'hhea'");
}

TEST(FontValidation, AKernPairCountPastTheTableIsRefused) {
  std::vector<uint8_t> f = font();
  writeU16(f, tableOffset(f, "kern") + 10, 1000);
  expectRefused(f, "'kern'");
}

TEST(FontValidation, GposOffsetsPastTheTableAreRefused) {
  Options o;
  o.kerning = Kerning::GposPairs;
  std::vector<uint8_t> f = font(o);
  writeU16(f, tableOffset(f, "GPOS") + 8, 0xFFF0);  // the lookup list
  expectRefused(f, "'GPOS' lookup list");

  f = font(o);
  const size_t sub = tableOffset(f, "GPOS") + 18 + 8;
  writeU16(f, sub + 2, 0xFFF0);  // the coverage table
  expectRefused(f, "'GPOS' lookup 0 subtable 0");

  f = font(o);
  writeU16(f, sub + 10, 0xFFF0);  // pair set 0
  expectRefused(f, "'GPOS' lookup 0 subtable 0");

  f = font(o);
  writeU16(f, sub + 14, 100);  // pair set 0 claims 100 pairs
  expectRefused(f, "'GPOS' lookup 0 subtable 0");

  o.kerning = Kerning::GposClasses;
  f = font(o);
  writeU16(f, sub + 12, 100);  // class1Count
  expectRefused(f, "'GPOS' lookup 0 subtable 0");

  f = font(o);
  writeU16(f, sub + 46 + 2, 100);  // class definition 2's range count
  expectRefused(f, "'GPOS' lookup 0 subtable 0");
}

TEST(FontValidation, CffOutlinesAreRefused) {
  std::vector<uint8_t> f = font();
  std::memcpy(f.data() + tableRecord(f, "glyf"), "CFF ", 4);
  std::memcpy(f.data(), "OTTO", 4);
  expectRefused(f, "CFF outlines are not accepted");
}

TEST(FontValidation, MissingOrShortRequiredTablesAreRefused) {
  std::vector<uint8_t> f = font();
  std::memcpy(f.data() + tableRecord(f, "maxp"), "maxq", 4);
  expectRefused(f, "no 'maxp' table");
  f = font();
  writeU32(f, tableRecord(f, "head") + 12, 40);
  expectRefused(f, "'head'");
  f = font();
  writeU16(f, tableOffset(f, "head") + 50, 2);
  expectRefused(f, "'head'");
  f = font();
  writeU32(f, tableRecord(f, "loca") + 12, 12);
  expectRefused(f, "'loca'");
}

TEST(FontValidation, FontFilesOverTheSizeLimitAreRefusedBeforeReading) {
  std::string error;
  std::vector<uint8_t> big = font();
  big.resize(kMaxFontFileBytes + 1);
  EXPECT_EQ(FontAtlas::fromMemory(std::move(big), "big.ttf", error), nullptr);
  EXPECT_EQ(errorIdOf(error), ErrorId::FontInvalid) << error;
  EXPECT_EQ(error.rfind("big.ttf: ", 0), 0u) << error;
  EXPECT_NE(error.find(" 33554433 "), std::string::npos) << error;  // the size and the limit
  EXPECT_NE(error.find(" 33554432 "), std::string::npos) << error;

  // A sparse file: its size is over the limit, but no byte of it is ever read.
  const fs::path dir = fs::temp_directory_path() / "teardrop-font-validation";
  fs::create_directories(dir);
  const std::string path = (dir / "sparse.ttf").string();
  std::ofstream(path, std::ios::binary).put(0);
  fs::resize_file(path, 40u << 20);
  EXPECT_EQ(FontAtlas::load(path, error), nullptr);
  EXPECT_EQ(errorIdOf(error), ErrorId::FontInvalid) << error;
  EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
  EXPECT_NE(error.find(" 41943040 "), std::string::npos) << error;
  fs::remove(path);
}

TEST(FontValidation, DevicesAndDirectoriesAreNotRead) {
  std::string error;
  EXPECT_EQ(FontAtlas::load("/dev/zero", error), nullptr);  // would never end
  EXPECT_EQ(errorIdOf(error), ErrorId::FileNotRegular) << error;
  EXPECT_EQ(error.rfind("/dev/zero: ", 0), 0u) << error;
  EXPECT_EQ(FontAtlas::load("/tmp", error), nullptr);
  EXPECT_EQ(errorIdOf(error), ErrorId::FileNotRegular) << error;
  EXPECT_EQ(error.rfind("/tmp: ", 0), 0u) << error;
}

}  // namespace
}  // namespace td
