#include "FontAtlas.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <unordered_set>

#include <stb/stb_truetype.h>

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

uint32_t readU32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}
uint32_t readU16(const uint8_t* p) { return (uint32_t{p[0]} << 8) | p[1]; }

// stb_truetype trusts the file: it reads table offsets without bounds checks. This catches what
// is not a font at all (wrong tag, truncated file, tables pointing past the end) before
// stbtt_InitFont dereferences anything. It is not a full sanitiser: load only fonts you trust.
std::string checkFontBytes(const std::vector<uint8_t>& ttf) {
  if (ttf.size() < 12)
    return "not a font file (" + std::to_string(ttf.size()) + " bytes, too short for a header)";
  if (std::memcmp(ttf.data(), "ttcf", 4) == 0 && ttf.size() < 16)
    return "not a font file (truncated font collection header)";
  const int start = stbtt_GetFontOffsetForIndex(ttf.data(), 0);
  if (start < 0) return "not a TrueType/OpenType font (unknown file tag)";
  const uint64_t size = ttf.size(), offset = static_cast<uint32_t>(start);
  if (offset + 12 > size) return "not a font file (table directory past the end of the file)";
  const uint32_t tables = readU16(ttf.data() + offset + 4);
  if (tables == 0) return "not a font file (no tables)";
  if (offset + 12 + 16ull * tables > size)
    return "not a font file (table directory past the end of the file)";
  for (uint32_t t = 0; t < tables; ++t) {
    const uint8_t* record = ttf.data() + offset + 12 + 16 * t;
    const uint64_t tableOffset = readU32(record + 8), tableLength = readU32(record + 12);
    if (tableOffset + tableLength > size)
      return "truncated font file (table '" + std::string(reinterpret_cast<const char*>(record), 4) +
             "' ends past the end of the file)";
  }
  return {};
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
  errno = 0;
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    error = path + ": cannot open (" + (errno ? std::strerror(errno) : "unknown error") + ")";
    return nullptr;
  }
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(file)),
                             std::istreambuf_iterator<char>());
  if (file.bad()) {
    error = path + ": read failed";
    return nullptr;
  }
  return fromMemory(std::move(bytes), path, error, atlasSize);
}

std::unique_ptr<FontAtlas> FontAtlas::fromMemory(std::vector<uint8_t> ttf,
                                                 const std::string& name, std::string& error,
                                                 int atlasSize) {
  if (atlasSize < kMinAtlasSize || atlasSize > kMaxAtlasSize) {
    error = name + ": atlas size " + std::to_string(atlasSize) + " is outside " +
            std::to_string(kMinAtlasSize) + ".." + std::to_string(kMaxAtlasSize);
    return nullptr;
  }
  if (std::string cause = checkFontBytes(ttf); !cause.empty()) {
    error = name + ": " + cause;
    return nullptr;
  }
  std::unique_ptr<FontAtlas> atlas(new FontAtlas(std::move(ttf), name, atlasSize));
  const int start = stbtt_GetFontOffsetForIndex(atlas->ttf_.data(), 0);
  if (!stbtt_InitFont(atlas->font_.get(), atlas->ttf_.data(), start)) {
    error = name + ": not a usable font (a required table such as cmap, head, hhea, hmtx, "
                   "loca/glyf or CFF is missing)";
    return nullptr;
  }
  if (atlas->font_->numGlyphs <= 0) {
    error = name + ": not a usable font (no glyphs)";
    return nullptr;
  }
  stbtt_GetFontVMetrics(atlas->font_.get(), &atlas->ascent_, &atlas->descent_, &atlas->lineGap_);
  if (atlas->ascent_ - atlas->descent_ <= 0) {
    error = name + ": not a usable font (ascent " + std::to_string(atlas->ascent_) +
            " is not above descent " + std::to_string(atlas->descent_) + ")";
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
    }
  }
  return g;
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
    return g.width + 2 * kPadding <= atlasSize_ && g.height + 2 * kPadding <= atlasSize_;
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
