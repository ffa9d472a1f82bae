#include "FontAtlas.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include <stb/stb_truetype.h>

#include "FontValidation.h"
#include "core/ErrorId.h"
#include "core/MappedFile.h"

namespace td {
namespace {

constexpr int kPadding = 1;  // empty texels around every glyph, so bilinear taps stay inside
constexpr int kMinAtlasSize = 16, kMaxAtlasSize = 8192;
constexpr int kMaxPixelSize = 4096;  // far beyond any atlas; keeps stb's box maths in int range
constexpr uint32_t kReplacement = 0xFFFD;

// 0 for sizes that lay out nothing; else the rounded pixel size glyphs are cached at.
int pixelSizeFor(float size) {
  if (!std::isfinite(size) || size <= 0) return 0;
  return std::clamp(static_cast<int>(std::lround(size)), 1, kMaxPixelSize);
}

uint64_t pairKey(uint32_t high, uint32_t low) { return (uint64_t{high} << 32) | low; }

// UTF-8 to codepoints. Each maximal ill-formed subsequence (Unicode 15, 3.9 "U+FFFD
// substitution of maximal subparts") becomes one U+FFFD: overlongs, surrogates, values above
// U+10FFFF, stray continuation bytes and truncated sequences included.
std::vector<uint32_t> decodeUtf8(const std::string& text) {
  std::vector<uint32_t> out;
  out.reserve(text.size());
  const size_t n = text.size();
  size_t i = 0;
  while (i < n) {
    const auto b = static_cast<uint8_t>(text[i]);
    if (b < 0x80) {
      out.push_back(b);
      ++i;
      continue;
    }
    size_t length = 0;
    uint32_t cp = 0;
    uint8_t lo = 0x80, hi = 0xBF;  // the range allowed for the next byte
    if (b >= 0xC2 && b <= 0xDF) {
      length = 2, cp = b & 0x1Fu;
    } else if (b >= 0xE0 && b <= 0xEF) {
      length = 3, cp = b & 0x0Fu;
      if (b == 0xE0) lo = 0xA0;  // overlong
      if (b == 0xED) hi = 0x9F;  // surrogates
    } else if (b >= 0xF0 && b <= 0xF4) {
      length = 4, cp = b & 0x07u;
      if (b == 0xF0) lo = 0x90;  // overlong
      if (b == 0xF4) hi = 0x8F;  // above U+10FFFF
    } else {
      out.push_back(kReplacement);
      ++i;
      continue;
    }
    size_t j = 1;
    for (; j < length && i + j < n; ++j) {
      const auto c = static_cast<uint8_t>(text[i + j]);
      if (c < lo || c > hi) break;
      cp = (cp << 6) | (c & 0x3Fu);
      lo = 0x80, hi = 0xBF;
    }
    out.push_back(j == length ? cp : kReplacement);
    i += j;
  }
  return out;
}

}  // namespace

FontAtlas::FontAtlas(std::vector<uint8_t> ttf, std::string name, int atlasSize)
    : ttf_(std::move(ttf)),
      font_(std::make_unique<stbtt_fontinfo>()),
      name_(std::move(name)),
      atlasSize_(atlasSize),
      pixels_(static_cast<size_t>(atlasSize) * atlasSize, 0),
      shelfX_(kPadding),
      shelfY_(kPadding) {}

FontAtlas::~FontAtlas() = default;

std::unique_ptr<FontAtlas> FontAtlas::load(const std::string& path, std::string& error,
                                           int atlasSize) {
  // MappedFile refuses what is not a regular file (/dev/zero would never end), and the size
  // is checked before a byte is copied.
  const std::shared_ptr<const MappedFile> file = MappedFile::open(path, error, false);
  if (!file) return nullptr;
  if (file->size() > uint64_t(inputLimits().fontFileBytes)) {
    error = withErrorId(ErrorId::FontInvalid,
                        path + ": font file of " + std::to_string(file->size()) + " bytes is " +
                            overLimit(&InputLimits::fontFileBytes));
    return nullptr;
  }
  return fromMemory(std::vector<uint8_t>(file->data(), file->data() + file->size()), path, error,
                    atlasSize);
}

std::unique_ptr<FontAtlas> FontAtlas::fromMemory(std::vector<uint8_t> ttf,
                                                 const std::string& name, std::string& error,
                                                 int atlasSize) {
  if (atlasSize < kMinAtlasSize || atlasSize > kMaxAtlasSize) {
    error = name + ": atlas size " + std::to_string(atlasSize) + " is outside " +
            std::to_string(kMinAtlasSize) + ".." + std::to_string(kMaxAtlasSize);
    return nullptr;
  }
  // stb_truetype reads the font without bounds checks: every range it will read is checked
  // first (FontValidation.h), so nothing it does later reads outside the bytes.
  if (std::string cause = validateFont(ttf.data(), ttf.size()); !cause.empty()) {
    error = withErrorId(ErrorId::FontInvalid, name + ": " + cause);
    return nullptr;
  }
  std::unique_ptr<FontAtlas> atlas(new FontAtlas(std::move(ttf), name, atlasSize));
  const int start = stbtt_GetFontOffsetForIndex(atlas->ttf_.data(), 0);
  if (!stbtt_InitFont(atlas->font_.get(), atlas->ttf_.data(), start)) {
    error = withErrorId(ErrorId::FontInvalid,
                        name + ": not a usable font (a required table such as cmap, head, hhea, "
                               "hmtx or loca/glyf is missing)");
    return nullptr;
  }
  if (atlas->font_->numGlyphs <= 0) {
    error = withErrorId(ErrorId::FontInvalid, name + ": not a usable font (no glyphs)");
    return nullptr;
  }
  stbtt_GetFontVMetrics(atlas->font_.get(), &atlas->ascent_, &atlas->descent_, &atlas->lineGap_);
  if (atlas->ascent_ - atlas->descent_ <= 0) {
    error = withErrorId(ErrorId::FontInvalid,
                        name + ": not a usable font (ascent " + std::to_string(atlas->ascent_) +
                            " is not above descent " + std::to_string(atlas->descent_) + ")");
    return nullptr;
  }
  return atlas;
}

float FontAtlas::lineHeight(float size) const {
  const int px = pixelSizeFor(size);
  if (px == 0) return 0;
  return static_cast<float>(ascent_ - descent_ + lineGap_) *
         stbtt_ScaleForPixelHeight(font_.get(), static_cast<float>(px));
}

FontAtlas::Glyph& FontAtlas::glyph(int glyphIndex, int pixelSize, float scale) {
  const uint64_t key = pairKey(static_cast<uint32_t>(pixelSize), static_cast<uint32_t>(glyphIndex));
  auto [it, added] = glyphs_.try_emplace(key);
  Glyph& g = it->second;
  if (added) {
    g.glyphIndex = glyphIndex;
    g.pixelSize = pixelSize;
    int advance = 0, leftBearing = 0;
    stbtt_GetGlyphHMetrics(font_.get(), glyphIndex, &advance, &leftBearing);
    g.advance = static_cast<float>(advance) * scale;
    if (!stbtt_IsGlyphEmpty(font_.get(), glyphIndex)) {
      int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
      stbtt_GetGlyphBitmapBox(font_.get(), glyphIndex, scale, scale, &x0, &y0, &x1, &y1);
      g.offsetX = x0, g.offsetY = y0;
      g.width = std::max(0, x1 - x0), g.height = std::max(0, y1 - y0);
      g.outlineFarOutsideBox = !outlineNearBox(glyphIndex, scale, x0, y0, x1, y1);
    }
  }
  return g;
}

// stb_truetype sizes the bitmap from the glyph's box in 'glyf' but flattens the outline as it
// is, each curve into up to 65536 segments, as many as its size in pixels needs. A malformed
// font with a box of a pixel and control points 32000 units away at a large scale would ask
// for gigabytes of segments. An outline within the atlas's size of its box bounds that work by
// the atlas, as for any glyph that fits; real fonts stray a few units (DejaVu: 32 at most).
bool FontAtlas::outlineNearBox(int glyphIndex, float scale, int x0, int y0, int x1, int y1) const {
  stbtt_vertex* vertices = nullptr;
  const int count = stbtt_GetGlyphShape(font_.get(), glyphIndex, &vertices);
  const float slack = static_cast<float>(atlasSize_);
  bool near = true;
  auto check = [&](float x, float y) {  // font units to the bitmap's pixels (y down)
    const float px = x * scale, py = -y * scale;
    near = near && px >= x0 - slack && px <= x1 + slack && py >= y0 - slack && py <= y1 + slack;
  };
  for (int i = 0; i < count && near; ++i) {
    check(vertices[i].x, vertices[i].y);
    if (vertices[i].type == STBTT_vcurve || vertices[i].type == STBTT_vcubic)
      check(vertices[i].cx, vertices[i].cy);
  }
  stbtt_FreeShape(font_.get(), vertices);
  return near;
}

int FontAtlas::kerning(int previousGlyph, int glyphIndex) {
  const uint64_t key = pairKey(static_cast<uint32_t>(previousGlyph), static_cast<uint32_t>(glyphIndex));
  auto [it, added] = kerning_.try_emplace(key, 0);
  if (added) it->second = stbtt_GetGlyphKernAdvance(font_.get(), previousGlyph, glyphIndex);
  return it->second;
}

void FontAtlas::clearAtlas() {
  std::fill(pixels_.begin(), pixels_.end(), uint8_t{0});
  for (auto& [key, g] : glyphs_) g.atlasX = g.atlasY = -1;
  inAtlas_ = 0;
  shelfX_ = shelfY_ = kPadding;
  shelfHeight_ = 0;
  ++version_;
}

bool FontAtlas::pack(Glyph& g) {
  int x = shelfX_, y = shelfY_, shelfHeight = shelfHeight_;
  if (x + g.width + kPadding > atlasSize_) {  // this shelf is full: open one below it
    y += shelfHeight + kPadding;
    x = kPadding;
    shelfHeight = 0;
  }
  if (x + g.width + kPadding > atlasSize_ || y + g.height + kPadding > atlasSize_) return false;
  g.atlasX = x, g.atlasY = y;
  shelfX_ = x + g.width + kPadding;
  shelfY_ = y;
  shelfHeight_ = std::max(shelfHeight, g.height);
  uint8_t* target = pixels_.data() + static_cast<size_t>(y) * atlasSize_ + x;
  stbtt_MakeGlyphBitmap(font_.get(), target, g.width, g.height, atlasSize_,
                        stbtt_ScaleForPixelHeight(font_.get(), static_cast<float>(g.pixelSize)),
                        stbtt_ScaleForPixelHeight(font_.get(), static_cast<float>(g.pixelSize)),
                        g.glyphIndex);
  ++inAtlas_;
  return true;
}

TextLayout FontAtlas::layout(const std::string& utf8, float size, float x, float y) {
  TextLayout result;
  const int px = pixelSizeFor(size);
  if (px == 0 || utf8.empty()) return result;
  const float scale = stbtt_ScaleForPixelHeight(font_.get(), static_cast<float>(px));
  const float ascent = static_cast<float>(ascent_) * scale;
  const float lineH = lineHeight(static_cast<float>(px));
  const float spaceAdvance = glyph(stbtt_FindGlyphIndex(font_.get(), ' '), px, scale).advance;

  // Pass 1: pen positions, and the inked glyphs this call needs.
  struct Placed {
    Glyph* glyph;
    float x, y;  // rounded pen position on the baseline
  };
  std::vector<Placed> placed;
  float penX = x, widest = 0;
  int line = 0, previous = -1;
  auto baseline = [&] { return std::round(y + ascent + static_cast<float>(line) * lineH); };
  for (const uint32_t cp : decodeUtf8(utf8)) {
    if (cp == '\n') {
      widest = std::max(widest, penX - x);
      penX = x;
      ++line;
      previous = -1;
      continue;
    }
    if (cp == '\t') {
      penX += 4 * spaceAdvance;
      previous = -1;
      continue;
    }
    if (cp < 0x20 || cp == 0x7F) continue;  // other controls have nothing to draw
    const int index = stbtt_FindGlyphIndex(font_.get(), static_cast<int>(cp));  // 0 if missing
    Glyph& g = glyph(index, px, scale);
    if (previous >= 0) penX += static_cast<float>(kerning(previous, index)) * scale;
    if (g.width > 0 && g.height > 0) placed.push_back({&g, std::round(penX), baseline()});
    penX += g.advance;
    previous = index;
  }
  widest = std::max(widest, penX - x);
  result.width = widest;
  result.height = static_cast<float>(line + 1) * lineH;

  // Pass 2: put the missing bitmaps into the atlas, tallest first (shelves waste less).
  // First-appearance order before the stable sort keeps the packing independent of addresses.
  std::vector<Glyph*> needed;
  std::unordered_set<const Glyph*> seen;
  for (const Placed& p : placed)
    if (seen.insert(p.glyph).second) needed.push_back(p.glyph);
  std::stable_sort(needed.begin(), needed.end(),
                   [](const Glyph* a, const Glyph* b) { return a->height > b->height; });
  auto fitsEmptyAtlas = [&](const Glyph& g) {
    return !g.outlineFarOutsideBox && g.width + 2 * kPadding <= atlasSize_ && g.height + 2 * kPadding <= atlasSize_;
  };
  const uint64_t versionBefore = version_;
  bool added = false;
  auto packMissing = [&] {
    bool allFit = true;
    for (Glyph* g : needed) {
      if (g->inAtlas() || !fitsEmptyAtlas(*g)) continue;  // too big ones can never fit
      if (pack(*g))
        added = true;
      else
        allFit = false;
    }
    return allFit;
  };
  if (!packMissing()) {
    // Clearing only helps if the atlas holds glyphs this call does not use.
    const size_t neededInAtlas = static_cast<size_t>(
        std::count_if(needed.begin(), needed.end(), [](const Glyph* g) { return g->inAtlas(); }));
    if (inAtlas_ > neededInAtlas) {
      clearAtlas();
      packMissing();
    }
  }
  if (added && version_ == versionBefore) ++version_;

  // Pass 3: quads for what is in the atlas.
  result.quads.reserve(placed.size());
  const float texel = 1.0f / static_cast<float>(atlasSize_);
  for (const Placed& p : placed) {
    const Glyph& g = *p.glyph;
    if (!g.inAtlas()) {
      ++result.droppedGlyphs;
      continue;
    }
    GlyphQuad q;
    q.x0 = p.x + static_cast<float>(g.offsetX);
    q.y0 = p.y + static_cast<float>(g.offsetY);
    q.x1 = q.x0 + static_cast<float>(g.width);
    q.y1 = q.y0 + static_cast<float>(g.height);
    q.u0 = static_cast<float>(g.atlasX) * texel;
    q.v0 = static_cast<float>(g.atlasY) * texel;
    q.u1 = static_cast<float>(g.atlasX + g.width) * texel;
    q.v1 = static_cast<float>(g.atlasY + g.height) * texel;
    result.quads.push_back(q);
  }
  return result;
}

}  // namespace td
