// Fuzzes fonts: FontAtlas::fromMemory (validateFont, then stb_truetype) must give a clean
// error naming the input, or a font that is safe to use. On what it accepts, it lays out text
// through the cmap (every codepoint of Basic Latin and Latin-1, some beyond, and some chosen by
// the input), kerning and rasterising into the atlas; then calls stb_truetype directly on the
// same bytes, as FontAtlas does, for glyphs the cmap may not reach: metrics, box, outline
// (composites followed) and a bitmap into a buffer of exactly the glyph's box, so a write
// outside the box is a heap overflow. Small pixel sizes keep a run fast.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include <stb/stb_truetype.h>

#include "text/FontAtlas.h"

namespace {

void appendUtf8(std::string& s, uint32_t cp) {
  if (cp < 0x80) {
    s += char(cp);
  } else if (cp < 0x800) {
    s += char(0xC0 | (cp >> 6)), s += char(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    s += char(0xE0 | (cp >> 12)), s += char(0x80 | ((cp >> 6) & 0x3F)), s += char(0x80 | (cp & 0x3F));
  } else {
    s += char(0xF0 | (cp >> 18)), s += char(0x80 | ((cp >> 12) & 0x3F));
    s += char(0x80 | ((cp >> 6) & 0x3F)), s += char(0x80 | (cp & 0x3F));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<uint8_t> bytes(data, data + size);
  std::string error;
  auto atlas = td::FontAtlas::fromMemory(bytes, "fuzz.ttf", error, 128);
  if (!atlas) {
    if (error.rfind("fuzz.ttf: ", 0) != 0) std::abort();
    return 0;
  }

  // Codepoints chosen by the input: its last bytes, read as 3-byte values below U+110000.
  std::vector<uint32_t> codepoints;
  for (uint32_t cp = 0x20; cp < 0x100; ++cp) codepoints.push_back(cp);
  for (uint32_t cp : {0x131u, 0x391u, 0x416u, 0x20ACu, 0xFB01u, 0xFFFDu, 0xFFFFu, 0x1F600u, 0x10FFFFu})
    codepoints.push_back(cp);
  for (size_t i = 0; i + 3 <= std::min<size_t>(size, 24); i += 3) {
    const uint8_t* p = data + size - 3 - i;
    const uint32_t cp = ((uint32_t(p[0]) << 16) | (uint32_t(p[1]) << 8) | p[2]) % 0x110000;
    if (cp < 0xD800 || cp > 0xDFFF) codepoints.push_back(cp);
  }
  std::string text;
  for (size_t i = 0; i < codepoints.size(); ++i) {
    appendUtf8(text, codepoints[i]);
    if (i % 40 == 39) text += '\n';
  }
  for (const float px : {7.0f, 13.0f}) {
    const td::TextLayout layout = atlas->layout(text, px, 1, 2);
    for (const td::GlyphQuad& q : layout.quads)
      if (!(q.u0 >= 0 && q.v0 >= 0 && q.u1 <= 1 && q.v1 <= 1 && q.u0 <= q.u1 && q.v0 <= q.v1))
        std::abort();
  }

  // stb_truetype on the same bytes, as FontAtlas::fromMemory set it up.
  stbtt_fontinfo info;
  if (!stbtt_InitFont(&info, bytes.data(), stbtt_GetFontOffsetForIndex(bytes.data(), 0)))
    std::abort();  // fromMemory accepted it
  const int glyphs = info.numGlyphs;
  for (const uint32_t cp : codepoints) {
    const int g = stbtt_FindGlyphIndex(&info, int(cp));
    if (g < 0 || g >= glyphs) std::abort();  // validateFont refuses cmaps that do this
  }
  // Every glyph when there are few, else 48 spread over the font and 16 chosen by the input.
  std::vector<int> sample;
  if (glyphs <= 64) {
    for (int g = 0; g < glyphs; ++g) sample.push_back(g);
  } else {
    for (int i = 0; i < 48; ++i) sample.push_back(int(int64_t(i) * glyphs / 48));
    for (size_t i = 0; i < 16 && 2 * i + 1 < size; ++i)
      sample.push_back(int(((data[2 * i] << 8) | data[2 * i + 1]) % glyphs));
  }
  const float scale = stbtt_ScaleForPixelHeight(&info, 11);
  for (const int g : sample) {
    int advance = 0, bearing = 0, x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    stbtt_GetGlyphHMetrics(&info, g, &advance, &bearing);
    stbtt_GetGlyphBox(&info, g, &x0, &y0, &x1, &y1);
    if (stbtt_IsGlyphEmpty(&info, g)) continue;
    stbtt_vertex* vertices = nullptr;
    stbtt_GetGlyphShape(&info, g, &vertices);
    stbtt_FreeShape(&info, vertices);
    stbtt_GetGlyphBitmapBox(&info, g, scale, scale, &x0, &y0, &x1, &y1);
    const int w = x1 - x0, h = y1 - y0;
    if (w <= 0 || h <= 0 || w > 64 || h > 64) continue;
    std::vector<uint8_t> bitmap(size_t(w) * size_t(h));
    stbtt_MakeGlyphBitmap(&info, bitmap.data(), w, h, w, scale, scale, g);
  }
  for (size_t i = 0; i < sample.size() && i < 16; ++i)
    for (size_t j = 0; j < sample.size() && j < 16; ++j)
      stbtt_GetGlyphKernAdvance(&info, sample[i], sample[j]);
  return 0;
}
