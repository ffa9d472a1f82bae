#pragma once
// A small, valid TrueType font written from scratch (no third-party bytes), for the font tests
// (tests/unit/FontValidationTest.cpp corrupts single fields of it) and the `font` fuzz target's
// seeds (fuzz/make_seeds.cpp). Six glyphs reach every path of stb_truetype's TrueType reader:
//   0 .notdef  a box with a hole (two contours, 1- and 2-byte coordinates, repeated flags)
//   1 space    no outline
//   2 'A'      a triangle (on-curve points only)
//   3 'O'      a rounded box starting on an off-curve point, and a contour of off-curve points
//   4 'B'      a composite of glyphs 2, 3, 3 and 0 with each kind of transform
//   5 'C'      a composite of glyph 4 (two levels)
// and 'kern' or GPOS pair adjustment (format 1 pairs, format 2 classes) for the pairs AO, OA.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace td::tinyfont {

enum Glyph : uint16_t { kNotdef, kSpace, kA, kO, kB, kC, kGlyphCount };

enum class Kerning { None, Kern, GposPairs, GposClasses };

struct Options {
  int cmapFormat = 4;  // 0, 4, 6, 12 or 13
  bool longLoca = false;
  Kerning kerning = Kerning::Kern;
  bool collection = false;  // wrapped in a one-font 'ttcf' collection
  // Composite glyphs appended after 'C', each holding the one before: glyph 5 + k is k + 2
  // composite levels deep.
  int compositeChain = 0;
};

class Bytes {
 public:
  std::vector<uint8_t> b;
  size_t size() const { return b.size(); }
  Bytes& u8(uint32_t v) { b.push_back(uint8_t(v)); return *this; }
  Bytes& u16(uint32_t v) { return u8(v >> 8).u8(v); }
  Bytes& s16(int32_t v) { return u16(uint32_t(uint16_t(int16_t(v)))); }
  Bytes& u32(uint32_t v) { return u16(v >> 16).u16(v & 0xFFFF); }
  Bytes& add(const Bytes& o) { b.insert(b.end(), o.b.begin(), o.b.end()); return *this; }
  Bytes& tag(const char* t) { for (int i = 0; i < 4; ++i) u8(uint8_t(t[i])); return *this; }
  void pad4() { while (b.size() % 4) b.push_back(0); }
};

inline uint32_t readU16(const std::vector<uint8_t>& f, size_t at) {
  return (uint32_t(f[at]) << 8) | f[at + 1];
}
inline uint32_t readU32(const std::vector<uint8_t>& f, size_t at) {
  return (readU16(f, at) << 16) | readU16(f, at + 2);
}
inline void writeU16(std::vector<uint8_t>& f, size_t at, uint32_t v) {
  f[at] = uint8_t(v >> 8), f[at + 1] = uint8_t(v);
}
inline void writeU32(std::vector<uint8_t>& f, size_t at, uint32_t v) {
  writeU16(f, at, v >> 16), writeU16(f, at + 2, v & 0xFFFF);
}

// The directory record of `tag` in a font written by font() (or any .ttf / one-font .ttc):
// its position in the file; the table's offset and length are at +8 and +12.
inline size_t tableRecord(const std::vector<uint8_t>& f, const char* tag) {
  const size_t start = std::memcmp(f.data(), "ttcf", 4) == 0 ? readU32(f, 12) : 0;
  const uint32_t tables = readU16(f, start + 4);
  for (uint32_t t = 0; t < tables; ++t) {
    const size_t record = start + 12 + 16 * t;
    if (std::memcmp(f.data() + record, tag, 4) == 0) return record;
  }
  return 0;
}
inline size_t tableOffset(const std::vector<uint8_t>& f, const char* tag) {
  return readU32(f, tableRecord(f, tag) + 8);
}
inline size_t tableLength(const std::vector<uint8_t>& f, const char* tag) {
  return readU32(f, tableRecord(f, tag) + 12);
}
// Where glyph g's bytes start in the file (short or long loca, as 'head' says).
inline size_t glyphOffset(const std::vector<uint8_t>& f, uint32_t g) {
  const size_t loca = tableOffset(f, "loca"), glyf = tableOffset(f, "glyf");
  const bool longLoca = readU16(f, tableOffset(f, "head") + 50) == 1;
  return glyf + (longLoca ? readU32(f, loca + 4 * g) : 2 * readU16(f, loca + 2 * g));
}

struct Point {
  int x, y;
  bool on;
};
using Contour = std::vector<Point>;

// A simple glyph as TrueType stores it: flags compressed with repeats, each coordinate a byte
// (with a sign flag), nothing (same as before) or a word.
inline Bytes simpleGlyph(const std::vector<Contour>& contours) {
  int xMin = 1 << 20, yMin = 1 << 20, xMax = -(1 << 20), yMax = -(1 << 20);
  for (const Contour& c : contours)
    for (const Point& p : c)
      xMin = std::min(xMin, p.x), xMax = std::max(xMax, p.x), yMin = std::min(yMin, p.y),
      yMax = std::max(yMax, p.y);
  Bytes g;
  g.s16(int(contours.size())).s16(xMin).s16(yMin).s16(xMax).s16(yMax);
  int last = -1;
  for (const Contour& c : contours) g.u16(uint32_t(last += int(c.size())));
  g.u16(0);  // no instructions
  std::vector<uint8_t> flags;
  Bytes xs, ys;
  int px = 0, py = 0;
  for (const Contour& c : contours)
    for (const Point& p : c) {
      uint8_t f = p.on ? 1 : 0;
      const int dx = p.x - px, dy = p.y - py;
      if (dx == 0) f |= 16;
      else if (dx >= -255 && dx <= 255) f |= 2 | (dx > 0 ? 16 : 0), xs.u8(uint32_t(dx < 0 ? -dx : dx));
      else xs.s16(dx);
      if (dy == 0) f |= 32;
      else if (dy >= -255 && dy <= 255) f |= 4 | (dy > 0 ? 32 : 0), ys.u8(uint32_t(dy < 0 ? -dy : dy));
      else ys.s16(dy);
      flags.push_back(f);
      px = p.x, py = p.y;
    }
  for (size_t i = 0; i < flags.size();) {
    size_t run = 1;
    while (i + run < flags.size() && flags[i + run] == flags[i] && run < 256) ++run;
    if (run > 1) g.u8(flags[i] | 8).u8(uint32_t(run - 1));
    else g.u8(flags[i]);
    i += run;
  }
  g.add(xs).add(ys);
  return g;
}

inline Bytes glyphData(uint16_t glyph) {
  switch (glyph) {
    case kNotdef:
      return simpleGlyph({{{50, 0, true}, {50, 700, true}, {450, 700, true}, {450, 0, true}},
                          {{100, 50, true}, {400, 50, true}, {400, 650, true}, {100, 650, true}}});
    case kA:
      return simpleGlyph({{{0, 0, true}, {250, 700, true}, {500, 0, true}}});
    case kO:
      return simpleGlyph({{{0, 0, false}, {250, 0, true}, {500, 0, false}, {500, 350, true},
                           {500, 700, false}, {250, 700, true}, {0, 700, false}, {0, 350, true}},
                          {{150, 350, false}, {250, 500, false}, {350, 350, false}, {250, 200, false}}});
    case kB: {
      Bytes g;
      g.s16(-1).s16(0).s16(-100).s16(700).s16(800);
      g.u16(2 | 32).u16(kA).u8(0).u8(0);                          // byte offsets
      g.u16(1 | 2 | 8 | 32).u16(kO).s16(100).s16(-20).s16(8192);  // word offsets, one scale
      g.u16(2 | 64 | 32).u16(kO).u8(10).u8(20).s16(16384).s16(8192);           // x and y scales
      g.u16(2 | 128).u16(kNotdef).u8(0).u8(0).s16(16384).s16(0).s16(4096).s16(16384);  // 2x2
      return g;
    }
    case kC: {
      Bytes g;
      g.s16(-1).s16(0).s16(-100).s16(720).s16(800);
      g.u16(2).u16(kB).u8(20).u8(0);
      return g;
    }
    case kSpace:
      return {};  // no outline
    default: {  // the composite chain
      Bytes g;
      g.s16(-1).s16(0).s16(-100).s16(720).s16(800);
      g.u16(2).u16(glyph - 1u).u8(0).u8(0);
      return g;
    }
  }
}

// The mapping: ' ' 1, 'A' 2, 'B' 4, 'C' 5, 'O' 3 (and U+1F600 3 in formats 12 and 13).
inline Bytes cmapSubtable(int format) {
  Bytes s;
  if (format == 0) {
    s.u16(0).u16(262).u16(0);
    for (uint32_t c = 0; c < 256; ++c)
      s.u8(c == ' ' ? kSpace : c == 'A' ? kA : c == 'B' ? kB : c == 'C' ? kC : c == 'O' ? kO : 0);
  } else if (format == 6) {
    const uint32_t first = ' ', count = 'O' - ' ' + 1;
    s.u16(6).u16(10 + 2 * count).u16(0).u16(first).u16(count);
    for (uint32_t c = first; c < first + count; ++c)
      s.u16(c == ' ' ? kSpace : c == 'A' ? kA : c == 'B' ? kB : c == 'C' ? kC : c == 'O' ? kO : 0);
  } else if (format == 12 || format == 13) {
    const std::array<std::array<uint32_t, 3>, 5> groups =
        format == 12 ? std::array<std::array<uint32_t, 3>, 5>{{{' ', ' ', kSpace}, {'A', 'A', kA},
                                                              {'B', 'C', kB}, {'O', 'O', kO},
                                                              {0x1F600, 0x1F600, kO}}}
                     : std::array<std::array<uint32_t, 3>, 5>{{{' ', ' ', kSpace}, {'A', 'A', kA},
                                                              {'B', 'B', kB}, {'C', 'O', kO},
                                                              {0x1F600, 0x1F64F, kO}}};
    s.u16(uint32_t(format)).u16(0).u32(16 + 12 * uint32_t(groups.size())).u32(0).u32(uint32_t(groups.size()));
    for (const auto& g : groups) s.u32(g[0]).u32(g[1]).u32(g[2]);
  } else {  // 4: a delta segment, a glyphIdArray segment, a delta segment, the 0xFFFF end
    const uint16_t ends[] = {' ', 'C', 'O', 0xFFFF}, starts[] = {' ', 'A', 'O', 0xFFFF};
    const int16_t deltas[] = {int16_t(kSpace - ' '), 0, int16_t(kO - 'O'), 1};
    const uint32_t segments = 4;
    s.u16(4).u16(16 + 8 * segments + 6).u16(0).u16(2 * segments).u16(8).u16(2).u16(0);
    for (uint16_t e : ends) s.u16(e);
    s.u16(0);
    for (uint16_t st : starts) s.u16(st);
    for (int16_t d : deltas) s.s16(d);
    // Segment 1's idRangeOffset points from itself to glyphIdArray (after the other two).
    s.u16(0).u16(2 * (segments - 1)).u16(0).u16(0);
    s.u16(kA).u16(kB).u16(kC);
  }
  return s;
}

inline Bytes cmapTable(int format) {
  Bytes t;
  const bool full = format == 12 || format == 13;
  // A Macintosh record first (stb skips it), then the Unicode one stb keeps.
  t.u16(0).u16(2).u16(1).u16(0).u32(20).u16(full ? 3 : format == 4 ? 3 : 0).u16(full ? 10 : format == 4 ? 1 : 3).u32(20);
  t.add(cmapSubtable(format));
  return t;
}

inline Bytes kernTable() {
  Bytes t;
  t.u16(0).u16(1);                                  // version, one subtable
  t.u16(0).u16(14 + 2 * 6).u16(1);                  // its version, length, coverage
  t.u16(2).u16(12).u16(1).u16(0);                   // nPairs, searchRange, entrySelector, rangeShift
  t.u16(kA).u16(kO).s16(-50).u16(kO).u16(kA).s16(-40);
  return t;
}

// GPOS 1.0 with empty script and feature lists and one pair adjustment lookup.
inline Bytes gposTable(bool classes) {
  Bytes sub;
  if (!classes) {
    // Format 1: coverage [A, O] (format 1); pair sets A: (O, -50), O: (A, -40).
    sub.u16(1).u16(26).u16(4).u16(0).u16(2).u16(14).u16(20);
    sub.u16(1).u16(kO).s16(-50);        // pair set 0 at 14
    sub.u16(1).u16(kA).s16(-40);        // pair set 1 at 20
    sub.u16(1).u16(2).u16(kA).u16(kO);  // coverage at 26
  } else {
    // Format 2: coverage A..B (format 2, one range); class 1 of A and B (format 1), class 1
    // of O (format 2); the 2 x 2 matrix gives class 1 then class 1 -30.
    sub.u16(2).u16(24).u16(4).u16(0).u16(34).u16(46).u16(2).u16(2);
    sub.s16(0).s16(0).s16(0).s16(-30);               // matrix at 16
    sub.u16(2).u16(1).u16(kA).u16(kB).u16(0);        // coverage at 24
    sub.u16(1).u16(kA).u16(3).u16(1).u16(0).u16(1);  // class def 1 at 34: A 1, O 0, B 1
    sub.u16(2).u16(1).u16(kO).u16(kO).u16(1);        // class def 2 at 46: O 1
  }
  Bytes t;
  t.u16(1).u16(0).u16(10).u16(12).u16(14);  // version, script list, feature list, lookup list
  t.u16(0);                                   // script list: none
  t.u16(0);                                   // feature list: none
  t.u16(1).u16(4);                            // lookup list: one lookup at +4
  t.u16(2).u16(0).u16(1).u16(8);              // the lookup: type 2, flags, one subtable at +8
  t.add(sub);
  return t;
}

inline Bytes headTable(bool longLoca) {
  Bytes t;
  t.u32(0x00010000).u32(0x00010000).u32(0).u32(0x5F0F3CF5).u16(0).u16(1000);
  for (int i = 0; i < 16; ++i) t.u8(0);  // created, modified
  t.s16(0).s16(-200).s16(1000).s16(800).u16(0).u16(8).s16(2).s16(longLoca ? 1 : 0).s16(0);
  return t;
}

inline Bytes hheaTable() {
  Bytes t;
  t.u32(0x00010000).s16(800).s16(-200).s16(0).u16(700).s16(0).s16(0).s16(700);
  t.s16(1).s16(0).s16(0);
  for (int i = 0; i < 5; ++i) t.s16(0);  // reserved, metricDataFormat
  t.u16(3);                              // numberOfHMetrics: glyphs 3.. share the last advance
  return t;
}

inline Bytes hmtxTable(uint32_t glyphs) {
  Bytes t;
  t.u16(500).s16(50).u16(250).s16(0).u16(520).s16(0);
  for (uint32_t g = 3; g < glyphs; ++g) t.s16(0);  // left side bearings of glyphs 3..
  return t;
}

inline Bytes maxpTable(uint32_t glyphs) {
  Bytes t;
  t.u32(0x00010000).u16(glyphs).u16(12).u16(2).u16(16).u16(2).u16(2);
  for (int i = 0; i < 6; ++i) t.u16(0);
  t.u16(4).u16(2);  // maxComponentElements, maxComponentDepth
  return t;
}

inline uint32_t checksum(const Bytes& t) {
  uint32_t sum = 0;
  for (size_t i = 0; i < t.size(); i += 4)
    for (size_t k = 0; k < 4; ++k) sum += uint32_t(i + k < t.size() ? t.b[i + k] : 0) << (24 - 8 * k);
  return sum;
}

inline std::vector<uint8_t> font(const Options& o = {}) {
  Bytes glyf, loca;
  const uint32_t glyphs = kGlyphCount + uint32_t(o.compositeChain);
  for (uint32_t g = 0; g < glyphs; ++g) {
    if (o.longLoca) loca.u32(uint32_t(glyf.size())); else loca.u16(uint32_t(glyf.size() / 2));
    glyf.add(glyphData(uint16_t(g)));
    while (glyf.size() % 2) glyf.u8(0);  // short offsets count words
  }
  if (o.longLoca) loca.u32(uint32_t(glyf.size())); else loca.u16(uint32_t(glyf.size() / 2));
  std::vector<std::pair<const char*, Bytes>> tables = {
      {"cmap", cmapTable(o.cmapFormat)}, {"glyf", glyf}, {"head", headTable(o.longLoca)},
      {"hhea", hheaTable()}, {"hmtx", hmtxTable(glyphs)}, {"loca", loca}, {"maxp", maxpTable(glyphs)}};
  if (o.kerning == Kerning::Kern) tables.push_back({"kern", kernTable()});
  if (o.kerning == Kerning::GposPairs || o.kerning == Kerning::GposClasses)
    tables.insert(tables.begin(), {"GPOS", gposTable(o.kerning == Kerning::GposClasses)});
  std::sort(tables.begin(), tables.end(),
            [](const auto& a, const auto& b) { return std::strncmp(a.first, b.first, 4) < 0; });
  const uint32_t header = o.collection ? 16 : 0;
  const uint32_t n = uint32_t(tables.size());
  Bytes out;
  if (o.collection) out.tag("ttcf").u32(0x00010000).u32(1).u32(header);
  uint32_t power = 1, log = 0;
  while (power * 2 <= n) power *= 2, ++log;
  out.u32(0x00010000).u16(n).u16(16 * power).u16(log).u16(16 * n - 16 * power);
  uint32_t at = header + 12 + 16 * n;
  for (auto& [tag, t] : tables) {
    out.tag(tag).u32(checksum(t)).u32(at).u32(uint32_t(t.size()));
    at += uint32_t((t.size() + 3) / 4 * 4);
  }
  for (auto& [tag, t] : tables) {
    out.add(t);
    out.pad4();
  }
  return out.b;
}

}  // namespace td::tinyfont
