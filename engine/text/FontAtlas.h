#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

struct stbtt_fontinfo;

namespace td {

// One glyph to draw. Positions are pixels in the space of layout()'s (x, y), y down; the
// rectangle is the glyph's coverage bitmap, already rounded to whole pixels so text is crisp
// when drawn 1:1. UVs address FontAtlas::pixels() with (0, 0) at its top-left texel corner
// and v growing downwards (row 0 of pixels() is v = 0): upload the rows as they are.
struct GlyphQuad {
  float x0, y0, x1, y1;
  float u0, v0, u1, v1;
};

struct TextLayout {
  std::vector<GlyphQuad> quads;
  // The box the pen covered: the widest line's advance (kerning included) by the number of
  // lines times the line height. Empty text is 0 x 0.
  float width = 0, height = 0;
  // Glyphs that had ink but did not fit in the atlas, even after it was cleared for this call
  // (or that are larger than the whole atlas, or whose outline reaches more than the atlas's
  // size outside the box the font gives for it). Their pen advance is kept, their quad is not.
  int droppedGlyphs = 0;
};

// A TrueType font (through stb_truetype; CFF outlines are refused, FontValidation.h says why)
// with a single-channel glyph atlas that is filled on demand by layout(). CPU only: the GPU copy of pixels() is the caller's, refreshed
// when version() changes. Not thread-safe: layout() writes the atlas.
//
// Glyphs are keyed by (glyph index, pixel size rounded to the nearest integer px, at least 1):
// integer sizes keep the cache small and make equal-looking sizes share bitmaps, and keying by
// glyph index (not codepoint) lets every codepoint the font lacks share its one missing glyph.
class FontAtlas {
 public:
  // Loads a font file; null with `error` = "PATH: cause" (missing file, not a regular file,
  // over kMaxFontFileBytes, not a font, a font validateFont refuses, bad atlas size).
  static std::unique_ptr<FontAtlas> load(const std::string& path, std::string& error,
                                         int atlasSize = 1024);
  // The same from bytes in memory; `name` stands for the path in errors and in name().
  static std::unique_ptr<FontAtlas> fromMemory(std::vector<uint8_t> ttf, const std::string& name,
                                               std::string& error, int atlasSize = 1024);
  ~FontAtlas();
  FontAtlas(const FontAtlas&) = delete;
  FontAtlas& operator=(const FontAtlas&) = delete;

  // Lays out UTF-8 `text` at pixel size `size` (the font's ascent-to-descent height, as
  // stbtt_ScaleForPixelHeight) with the pen starting at (x, y) = top-left of the first line.
  // Glyphs not yet in the atlas are rasterised now. '\n' starts a new line (lineHeight());
  // '\r' and other C0 controls are ignored; '\t' advances by four spaces. Glyphs without ink
  // (spaces) advance the pen but emit no quad. Codepoints the font lacks draw its missing
  // glyph (index 0); invalid UTF-8 becomes U+FFFD (one per maximal invalid subsequence).
  // Kerning applies between neighbouring glyphs of a line. A size that is not finite or is
  // <= 0 gives an empty layout; sizes above 4096 px are laid out at 4096 px.
  // When a new glyph does not fit, the atlas is cleared (every glyph evicted, version bumped)
  // and this call's glyphs are rasterised again; what still does not fit is dropped.
  TextLayout layout(const std::string& utf8, float size, float x = 0, float y = 0);

  // Distance between the baselines of two lines at `size`: (ascent - descent + lineGap) scaled.
  float lineHeight(float size) const;

  // The coverage atlas, size() x size() bytes, row 0 at the top.
  const std::vector<uint8_t>& pixels() const { return pixels_; }
  int size() const { return atlasSize_; }
  // Increments whenever pixels() changed (glyphs added or the atlas cleared).
  uint64_t version() const { return version_; }
  // Distinct (glyph, pixel size) bitmaps held in the atlas now (a clear evicts them all).
  size_t glyphCount() const { return inAtlas_; }
  const std::string& name() const { return name_; }

 private:
  struct Glyph {
    int glyphIndex = 0, pixelSize = 0;
    int offsetX = 0, offsetY = 0;  // bitmap top-left relative to the pen on the baseline
    int width = 0, height = 0;     // 0 x 0 for glyphs without ink
    float advance = 0;             // pen advance in pixels, before kerning
    int atlasX = -1, atlasY = -1;  // -1 while not in the atlas
    bool outlineFarOutsideBox = false;  // never rasterised: see outlineNearBox
    bool inAtlas() const { return atlasX >= 0; }
  };

  FontAtlas(std::vector<uint8_t> ttf, std::string name, int atlasSize);
  Glyph& glyph(int glyphIndex, int pixelSize, float scale);
  bool pack(Glyph& g);
  bool outlineNearBox(int glyphIndex, float scale, int x0, int y0, int x1, int y1) const;
  void clearAtlas();
  int kerning(int previousGlyph, int glyphIndex);

  std::vector<uint8_t> ttf_;  // stb_truetype reads from it for the atlas's whole life
  std::unique_ptr<stbtt_fontinfo> font_;
  std::string name_;
  int atlasSize_ = 0;
  std::vector<uint8_t> pixels_;
  uint64_t version_ = 0;
  size_t inAtlas_ = 0;
  int ascent_ = 0, descent_ = 0, lineGap_ = 0;  // font units
  std::unordered_map<uint64_t, Glyph> glyphs_;  // key: pixelSize << 32 | glyphIndex
  std::unordered_map<uint64_t, int> kerning_;   // key: glyph1 << 32 | glyph2, font units
  // Shelf packer: glyphs go left to right on the current shelf, a new shelf opens below it.
  int shelfX_ = 0, shelfY_ = 0, shelfHeight_ = 0;
};

}  // namespace td
