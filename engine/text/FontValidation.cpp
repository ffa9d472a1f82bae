#include "FontValidation.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <sstream>
#include <type_traits>
#include <unordered_set>
#include <vector>

// Each check below names the stb_truetype 1.26 function whose reads it covers. stb addresses
// the file with `data + offset` and never compares an offset with a length, so "inside" here
// means inside the table (as the table directory gives it), which is inside the file.
namespace td {
namespace {

template <typename... Parts>
std::string cat(const Parts&... parts) {
  std::ostringstream out;
  (out << ... << parts);
  return out.str();
}

std::string codepoint(uint32_t cp) {
  std::ostringstream out;
  out << "U+" << std::uppercase << std::hex << std::setw(4) << std::setfill('0') << cp;
  return out.str();
}

// A byte range [begin, end) of the file.
struct Span {
  uint64_t begin = 0, end = 0;
  uint64_t size() const { return end - begin; }
  bool holds(uint64_t at, uint64_t bytes) const {
    return at >= begin && at <= end && bytes <= end - at;
  }
};

// A table as stbtt__find_table finds it: the first directory record with the tag. stb takes
// an offset of 0 for a missing table.
struct Table {
  const char* tag = "";
  Span span;
  bool present() const { return span.begin != 0; }
};

constexpr uint32_t kMaxCodepoint = 0x10FFFF;  // FontAtlas decodes UTF-8 to at most this

// The range of a glyph's outline coordinates (control points included) as stb holds them.
struct Box {
  bool empty = true;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  void add(double x, double y) {
    if (empty) {
      x0 = x1 = x, y0 = y1 = y, empty = false;
    } else {
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  }
};

// A composite's component: its glyph and transform, [a b c d e f] as stb_truetype's mtx.
struct Component {
  uint32_t glyph;
  double matrix[6];
};

// stbtt__GetGlyphShapeTT places a component's vertices (x, y and the control point) with
//   x' = |(a, b)| (a x + c y + e),  y' = |(c, d)| (b x + d y + f)
// and converts the floats to 16-bit ints, which is undefined for values outside -32768..32767.
// The transform is affine, so the child's box corners bound the results; they must stay 1
// unit inside the range (stb computes in float, this in double). Adds them to `into`.
bool transformInto(Box& into, const Box& child, const double* m) {
  if (child.empty) return true;  // stb skips components without vertices
  const double sx = std::sqrt(m[0] * m[0] + m[1] * m[1]), sy = std::sqrt(m[2] * m[2] + m[3] * m[3]);
  for (const double x : {child.x0, child.x1})
    for (const double y : {child.y0, child.y1}) {
      const double tx = sx * (m[0] * x + m[2] * y + m[4]), ty = sy * (m[1] * x + m[3] * y + m[5]);
      if (!(std::fabs(tx) <= 32766 && std::fabs(ty) <= 32766)) return false;
      into.add(std::trunc(tx), std::trunc(ty));
    }
  return true;
}

constexpr uint64_t kMaxCompositePoints = 65535;  // maxp's maxCompositePoints is 16-bit

class FontChecker {
 public:
  FontChecker(const uint8_t* data, uint64_t size) : d_(data), size_(size) {}

  std::string run() {
    if (size_ > uint64_t(inputLimits().fontFileBytes))
      return cat("font file of ", size_, " bytes is ", overLimit(&InputLimits::fontFileBytes));
    if (std::string cause = checkDirectory(); !cause.empty()) return cause;
    if (!checkTables() || !checkHead() || !checkMaxp() || !checkHorizontalMetrics() ||
        !checkGlyphs() || !checkCmap() || !checkKern() || !checkGpos())
      return error_;
    return {};
  }

 private:
  uint32_t u8(uint64_t at) const { return d_[at]; }
  uint32_t u16(uint64_t at) const { return (uint32_t{d_[at]} << 8) | d_[at + 1]; }
  int32_t s16(uint64_t at) const { return static_cast<int16_t>(u16(at)); }
  uint32_t u32(uint64_t at) const {
    return (uint32_t{d_[at]} << 24) | (uint32_t{d_[at + 1]} << 16) | (uint32_t{d_[at + 2]} << 8) |
           d_[at + 3];
  }

  bool fail(const std::string& cause) {
    error_ = "invalid font: " + cause;
    return false;
  }
  // A read of `bytes` at `at` that must lie in `span`, else the error `what` (a string, or a
  // function making it: most checks pass, and building their messages would cost more than
  // the checks).
  template <typename Message>
  bool need(const Span& span, uint64_t at, uint64_t bytes, const Message& what) {
    if (span.holds(at, bytes)) return true;
    if constexpr (std::is_invocable_v<Message>)
      return fail(what());
    else
      return fail(what);
  }

  // stbtt_GetFontOffsetForIndex and stbtt__find_table: the header, the collection header and
  // the table directory. Also refuses tables that end past the file.
  std::string checkDirectory() {
    if (size_ < 12)
      return cat("not a font file (", size_, " bytes, too short for a header)");
    const bool collection = std::memcmp(d_, "ttcf", 4) == 0;
    if (collection && size_ < 16) return "not a font file (truncated font collection header)";
    const uint32_t tag = u32(0);
    const bool font = tag == 0x00010000 || tag == 0x31000000 /* "1\0\0\0" */ ||
                      std::memcmp(d_, "typ1", 4) == 0 || std::memcmp(d_, "OTTO", 4) == 0 ||
                      std::memcmp(d_, "true", 4) == 0;
    if (font) {
      fontStart_ = 0;
    } else if (collection && (u32(4) == 0x00010000 || u32(4) == 0x00020000) &&
               static_cast<int32_t>(u32(8)) > 0) {
      fontStart_ = u32(12);
    } else {
      return "not a TrueType/OpenType font (unknown file tag)";
    }
    if (fontStart_ + 12 > size_) return "not a font file (table directory past the end of the file)";
    tableCount_ = u16(fontStart_ + 4);
    if (tableCount_ == 0) return "not a font file (no tables)";
    if (fontStart_ + 12 + 16ull * tableCount_ > size_)
      return "not a font file (table directory past the end of the file)";
    for (uint32_t t = 0; t < tableCount_; ++t) {
      const uint64_t record = fontStart_ + 12 + 16ull * t;
      if (uint64_t{u32(record + 8)} + u32(record + 12) > size_)
        return "truncated font file (table '" +
               std::string(reinterpret_cast<const char*>(d_ + record), 4) +
               "' ends past the end of the file)";
    }
    return {};
  }

  Table find(const char* tag) const {
    Table table;
    table.tag = tag;
    for (uint32_t t = 0; t < tableCount_; ++t) {
      const uint64_t record = fontStart_ + 12 + 16ull * t;
      if (std::memcmp(d_ + record, tag, 4) != 0) continue;
      table.span.begin = u32(record + 8);
      table.span.end = table.span.begin + u32(record + 12);
      break;
    }
    return table;
  }

  // stbtt_InitFont: which tables it looks up, and which it needs.
  bool checkTables() {
    cmap_ = find("cmap"), loca_ = find("loca"), head_ = find("head"), glyf_ = find("glyf");
    hhea_ = find("hhea"), hmtx_ = find("hmtx"), kern_ = find("kern"), gpos_ = find("GPOS");
    maxp_ = find("maxp");
    // Without 'glyf' stb_truetype takes the font for CFF and runs its charstrings: refused,
    // because what those programs read is not validated here (FontValidation.h).
    if (!glyf_.present()) {
      if (find("CFF ").present() || find("CFF2").present() || std::memcmp(d_, "OTTO", 4) == 0)
        return fail("CFF outlines are not accepted (only TrueType 'glyf' outlines are)");
      return fail("no 'glyf' table (only TrueType outlines are accepted)");
    }
    for (const Table* t : {&cmap_, &head_, &hhea_, &hmtx_, &loca_, &maxp_})
      if (!t->present()) return fail(cat("no '", t->tag, "' table"));
    return true;
  }

  bool tableAtLeast(const Table& t, uint64_t bytes, const char* why) {
    if (t.span.size() >= bytes) return true;
    return fail(cat("'", t.tag, "' is ", t.span.size(), " bytes; ", why, " reads ", bytes));
  }

  // stbtt_InitFont reads indexToLocFormat (byte 50); ScaleForMappingEmToPixels unitsPerEm (18);
  // GetFontBoundingBox the box (36..43). The table is 54 bytes.
  bool checkHead() {
    if (!tableAtLeast(head_, 54, "stb_truetype")) return false;
    indexToLocFormat_ = u16(head_.span.begin + 50);
    if (indexToLocFormat_ > 1)
      return fail(cat("'head' indexToLocFormat is ", indexToLocFormat_,
                      ", neither 0 (short offsets) nor 1 (long)"));
    return true;
  }

  // stbtt_InitFont: numGlyphs at byte 4 bounds every glyph index stb accepts.
  bool checkMaxp() {
    if (!tableAtLeast(maxp_, 6, "stb_truetype")) return false;
    numGlyphs_ = u16(maxp_.span.begin + 4);
    if (numGlyphs_ == 0) return fail("'maxp' says the font has no glyphs");
    return true;
  }

  // GetFontVMetrics and ScaleForPixelHeight read hhea bytes 4..9; GetGlyphHMetrics reads
  // numberOfHMetrics (34) and then, for glyph g < numGlyphs, hmtx 4g (a long metric) or, past
  // the long metrics, the last advance 4(L-1) and the bearing 4L + 2(g-L).
  bool checkHorizontalMetrics() {
    if (!tableAtLeast(hhea_, 36, "stb_truetype")) return false;
    const uint64_t longMetrics = u16(hhea_.span.begin + 34);
    if (longMetrics == 0)
      return fail("'hhea' numberOfHMetrics is 0 (stb_truetype would read the advance before 'hmtx')");
    const uint64_t bytes = longMetrics >= numGlyphs_
                               ? 4ull * numGlyphs_
                               : 4 * longMetrics + 2 * (numGlyphs_ - longMetrics);
    if (hmtx_.span.size() < bytes)
      return fail(cat("'hmtx' is ", hmtx_.span.size(), " bytes; ", numGlyphs_, " glyphs with ",
                      longMetrics, " long metrics need ", bytes));
    return true;
  }

  // stbtt__GetGlyfOffset: loca entries g and g+1 for every g < numGlyphs; the glyph is the
  // bytes between them, empty when they are equal.
  Span glyphSpan(uint32_t g) const {
    const uint64_t loca = loca_.span.begin;
    const uint64_t a = indexToLocFormat_ == 0 ? 2ull * u16(loca + 2ull * g) : u32(loca + 4ull * g);
    const uint64_t b =
        indexToLocFormat_ == 0 ? 2ull * u16(loca + 2ull * g + 2) : u32(loca + 4ull * g + 4);
    return {glyf_.span.begin + a, glyf_.span.begin + b};
  }

  bool checkGlyphs() {
    const uint64_t entry = indexToLocFormat_ == 0 ? 2 : 4;
    const uint64_t locaBytes = entry * (uint64_t{numGlyphs_} + 1);
    if (loca_.span.size() < locaBytes)
      return fail(cat("'loca' is ", loca_.span.size(), " bytes; ", numGlyphs_, " glyphs need ",
                      locaBytes, indexToLocFormat_ == 0 ? " (short offsets)" : " (long offsets)"));
    points_.assign(numGlyphs_, 0);
    composite_.assign(numGlyphs_, 0);
    componentsBegin_.assign(numGlyphs_ + 1, 0);
    components_.clear();
    box_.assign(numGlyphs_, Box{});
    for (uint32_t g = 0; g < numGlyphs_; ++g) {
      componentsBegin_[g] = static_cast<uint32_t>(components_.size());
      const Span s = glyphSpan(g);
      if (s.end < s.begin) return fail(cat("glyph ", g, " (loca) ends before it starts"));
      if (s.end > glyf_.span.end)
        return fail(cat("glyph ", g, " (loca) ends past the end of 'glyf'"));
      if (s.begin == s.end) continue;  // no outline (a space)
      if (!checkGlyph(g, s)) return false;
    }
    componentsBegin_[numGlyphs_] = static_cast<uint32_t>(components_.size());
    return checkComposites();
  }

  // IsGlyphEmpty reads numberOfContours (bytes 0..1), GetGlyphBox the box (2..9), and
  // stbtt__GetGlyphShapeTT the rest.
  bool checkGlyph(uint32_t g, const Span& s) {
    if (s.size() < 10)
      return fail(cat("glyph ", g, " (glyf) is ", s.size(), " bytes, shorter than its 10-byte header"));
    const int32_t contours = s16(s.begin);
    if (contours > 0) return checkSimpleGlyph(g, s, static_cast<uint32_t>(contours));
    if (contours < 0) return checkCompositeGlyph(g, s);
    return true;
  }

  // The reads of stbtt__GetGlyphShapeTT for numberOfContours > 0: the end points, the
  // instruction length, then one flag byte per run (plus a repeat count where flag bit 3 is
  // set), then the x and y coordinates (1 or 2 bytes each, or none, as the flags say).
  bool checkSimpleGlyph(uint32_t g, const Span& s, uint32_t contours) {
    const auto glyph = [g](const char* what) { return [g, what] { return cat("glyph ", g, " (glyf) ", what); }; };
    uint64_t at = s.begin + 10;
    if (!need(s, at, 2ull * contours + 2, glyph("has contour end points past its end")))
      return false;
    int64_t previous = -1;
    for (uint32_t c = 0; c < contours; ++c) {
      const int64_t end = u16(at + 2ull * c);
      // stb takes the last end point as the point count and walks contours by the others.
      if (end <= previous)
        return fail(cat("glyph ", g, " (glyf) has contour end points that do not increase (contour ", c,
                        " ends at point ", end, ", contour ", c - 1, " at ", previous, ")"));
      previous = end;
    }
    const uint64_t instructions = u16(at + 2ull * contours);
    at += 2ull * contours + 2;
    if (!need(s, at, instructions, glyph("has instructions past its end"))) return false;
    at += instructions;
    const uint32_t points = static_cast<uint32_t>(previous + 1);
    flags_.resize(points);
    uint32_t repeat = 0, flags = 0;
    for (uint32_t i = 0; i < points; ++i) {
      if (repeat == 0) {
        if (!need(s, at, 1, glyph("has flags past its end"))) return false;
        flags = u8(at++);
        if (flags & 8) {
          if (!need(s, at, 1, glyph("has flags past its end"))) return false;
          repeat = u8(at++);
        }
      } else {
        --repeat;
      }
      flags_[i] = static_cast<uint8_t>(flags);
    }
    uint64_t xBytes = 0, yBytes = 0;
    for (uint32_t i = 0; i < points; ++i) {
      const uint32_t f = flags_[i];
      xBytes += (f & 2) ? 1 : (f & 16) ? 0 : 2;
      yBytes += (f & 4) ? 1 : (f & 32) ? 0 : 2;
    }
    if (!need(s, at, xBytes, glyph("has x coordinates past its end"))) return false;
    if (!need(s, at + xBytes, yBytes, glyph("has y coordinates past its end"))) return false;
    // The coordinates as stb stores them (16-bit, of sums kept in 32 bits), for the range
    // check of composites. 0 is in the box: stb's line and move vertices have control point 0.
    Box box;
    box.add(0, 0);
    int32_t x = 0, y = 0;
    uint64_t xAt = at, yAt = at + xBytes;
    for (uint32_t i = 0; i < points; ++i) {
      const uint32_t f = flags_[i];
      if (f & 2) {
        x += (f & 16) ? int32_t(u8(xAt)) : -int32_t(u8(xAt));
        ++xAt;
      } else if (!(f & 16)) {
        x += s16(xAt);
        xAt += 2;
      }
      if (f & 4) {
        y += (f & 32) ? int32_t(u8(yAt)) : -int32_t(u8(yAt));
        ++yAt;
      } else if (!(f & 32)) {
        y += s16(yAt);
        yAt += 2;
      }
      box.add(static_cast<int16_t>(x), static_cast<int16_t>(y));
    }
    box_[g] = box;
    // A contour starting on an off-curve point makes stb look at the point after it; for a
    // contour of that one point, the next contour's (drawn wrong) or, for the last, a point
    // past the glyph's own (a heap read past stb's vertex array).
    uint32_t first = 0;
    for (uint32_t c = 0; c < contours; ++c) {
      const uint32_t end = u16(s.begin + 10 + 2ull * c);
      if (first == end && !(flags_[first] & 1))
        return fail(cat("glyph ", g, " (glyf) has a contour of one off-curve point (contour ", c, ")"));
      first = end + 1;
    }
    points_[g] = points;
    return true;
  }

  // The reads of stbtt__GetGlyphShapeTT for numberOfContours < 0: component records (flags,
  // glyph index, offsets, a scale, a pair of scales or a 2x2 matrix) from byte 10, as long as
  // each has flag bit 5 (more components) set.
  bool checkCompositeGlyph(uint32_t g, const Span& s) {
    const auto glyph = [g](uint32_t c) { return [g, c] { return cat("glyph ", g, " (glyf) has component ", c, " past its end"); }; };
    composite_[g] = 1;
    uint64_t at = s.begin + 10;
    for (uint32_t c = 0;; ++c) {
      if (!need(s, at, 4, glyph(c))) return false;
      const uint32_t flags = u16(at), child = u16(at + 2);
      at += 4;
      // stb asserts on components placed by matching points (flag bit 1 clear), and reads
      // no offsets for them, so the records after would be misread.
      if (!(flags & 2))
        return fail(cat("glyph ", g, " (glyf) places component ", c,
                        " by matching points, which stb_truetype does not support"));
      const uint64_t offsets = (flags & 1) ? 4 : 2;
      const uint64_t scale = (flags & 8) ? 2 : (flags & 64) ? 4 : (flags & 128) ? 8 : 0;
      if (!need(s, at, offsets + scale, glyph(c)))
        return false;
      at += offsets + scale;
      if (child >= numGlyphs_)
        return fail(cat("glyph ", g, " (glyf) has component ", c, " glyph ", child, ", past the font's ",
                        numGlyphs_, " glyphs"));
      // The transform as stb builds it: signed offsets, then F2Dot14 scales.
      Component component{child, {1, 0, 0, 1, 0, 0}};
      uint64_t arg = at - offsets - scale;
      double* m = component.matrix;
      if (flags & 1) {
        m[4] = s16(arg), m[5] = s16(arg + 2);
      } else {
        m[4] = static_cast<int8_t>(u8(arg)), m[5] = static_cast<int8_t>(u8(arg + 1));
      }
      arg += offsets;
      if (flags & 8) {
        m[0] = m[3] = s16(arg) / 16384.0;
      } else if (flags & 64) {
        m[0] = s16(arg) / 16384.0, m[3] = s16(arg + 2) / 16384.0;
      } else if (flags & 128) {
        m[0] = s16(arg) / 16384.0, m[1] = s16(arg + 2) / 16384.0;
        m[2] = s16(arg + 4) / 16384.0, m[3] = s16(arg + 6) / 16384.0;
      }
      components_.push_back(component);
      if (!(flags & 32)) return true;
    }
  }

  // stb_truetype draws a composite by drawing each component, recursively and with no limit:
  // a composite that contains itself never ends (a stack overflow), a deep chain overflows
  // the stack too, and a tree of shared components multiplies its points at every level.
  bool checkComposites() {
    state_.assign(numGlyphs_, 0);
    height_.assign(numGlyphs_, 0);
    for (uint32_t g = 0; g < numGlyphs_; ++g)
      if (composite_[g] && !visitComposite(g, 1)) return false;
    return true;
  }

  // Depth-first over components; `depth` counts the composites on the path, so the recursion
  // stops at kMaxCompositeDepth levels.
  bool visitComposite(uint32_t g, int depth) {
    enum : uint8_t { kNew, kOnPath, kDone };
    if (state_[g] == kDone) return true;
    if (state_[g] == kOnPath) return fail(cat("glyph ", g, " (glyf) is a composite that contains itself"));
    if (depth > kMaxCompositeDepth)
      return fail(cat("glyph ", g, " (glyf): composite glyphs nest deeper than ",
                      kMaxCompositeDepth, " levels"));
    state_[g] = kOnPath;
    uint64_t points = 0;
    int height = 0;
    Box box;
    for (uint32_t i = componentsBegin_[g]; i < componentsBegin_[g + 1]; ++i) {
      const Component& component = components_[i];
      const uint32_t child = component.glyph;
      if (composite_[child]) {
        if (!visitComposite(child, depth + 1)) return false;
        height = std::max(height, height_[child]);
      }
      points += points_[child];
      if (points > kMaxCompositePoints)
        return fail(cat("glyph ", g, " (glyf): composite of more than ", kMaxCompositePoints,
                        " points"));
      if (!transformInto(box, box_[child], component.matrix))
        return fail(cat("glyph ", g, " (glyf) has component ", i - componentsBegin_[g],
                        " placed outside the 16-bit coordinates stb_truetype stores"));
    }
    box_[g] = box;
    if (height + 1 > kMaxCompositeDepth)
      return fail(cat("glyph ", g, " (glyf): composite glyphs nest deeper than ",
                      kMaxCompositeDepth, " levels"));
    height_[g] = height + 1;
    points_[g] = static_cast<uint32_t>(points);
    state_[g] = kDone;
    return true;
  }

  bool glyphInRange(uint64_t glyph, uint32_t cp) {
    if (glyph < numGlyphs_) return true;
    return fail(cat("'cmap' maps ", codepoint(cp), " to glyph ", glyph, ", past the font's ",
                    numGlyphs_, " glyphs"));
  }

  // stbtt_InitFont: the encoding records, of which stb keeps the last that is Unicode
  // (platform 0, any encoding; or Microsoft, 3, with encoding 1 or 10); then FindGlyphIndex
  // reads that subtable by its format.
  bool checkCmap() {
    const Span t = cmap_.span;
    if (!need(t, t.begin, 4, cat("'cmap' is ", t.size(), " bytes, shorter than its header")))
      return false;
    const uint32_t records = u16(t.begin + 2);
    if (!need(t, t.begin + 4, 8ull * records,
              cat("'cmap' lists ", records, " encoding records, past its end")))
      return false;
    int64_t chosen = -1;
    for (uint32_t i = 0; i < records; ++i) {
      const uint32_t platform = u16(t.begin + 4 + 8ull * i), encoding = u16(t.begin + 6 + 8ull * i);
      if (platform == 0 || (platform == 3 && (encoding == 1 || encoding == 10))) chosen = i;
    }
    if (chosen < 0) return fail("'cmap' has no Unicode subtable");
    const uint64_t record = t.begin + 4 + 8ull * static_cast<uint64_t>(chosen);
    const std::string which =
        cat("'cmap' subtable for platform ", u16(record), " encoding ", u16(record + 2));
    const uint64_t sub = t.begin + u32(record + 4);
    if (!need(t, sub, 4, which + " starts past the end of 'cmap'")) return false;
    const uint32_t format = u16(sub);
    if (format == 0 || format == 4 || format == 6) {
      const Span s{sub, sub + u16(sub + 2)};
      if (!need(t, s.begin, s.size(), cat(which, " (format ", format, ") is ", s.size(),
                                          " bytes, past the end of 'cmap'")))
        return false;
      return format == 0 ? checkCmap0(s) : format == 4 ? checkCmap4(s) : checkCmap6(s);
    }
    if (format == 12 || format == 13) {
      if (!need(t, sub, 8, which + " has its header past the end of 'cmap'")) return false;
      const Span s{sub, sub + u32(sub + 4)};
      if (!need(t, s.begin, s.size(), cat(which, " (format ", format, ") is ", s.size(),
                                          " bytes, past the end of 'cmap'")))
        return false;
      return checkCmap12(s, format);
    }
    // stb asserts on every other format (2, 8, 10, 14).
    return fail(cat(which, " has format ", format,
                    ", which stb_truetype does not read (0, 4, 6, 12 and 13 are)"));
  }

  // Format 0: a byte per codepoint below length - 6.
  bool checkCmap0(const Span& s) {
    if (s.size() <= 6) return true;  // stb finds no codepoint in it
    for (uint64_t cp = 0; cp < s.size() - 6; ++cp)
      if (!glyphInRange(u8(s.begin + 6 + cp), static_cast<uint32_t>(cp))) return false;
    return true;
  }

  // Format 6: entryCount (byte 8) glyph indices from firstCode (6).
  bool checkCmap6(const Span& s) {
    if (!need(s, s.begin, 10, "'cmap' format 6 subtable is shorter than its 10-byte header"))
      return false;
    const uint32_t first = u16(s.begin + 6), count = u16(s.begin + 8);
    if (!need(s, s.begin + 10, 2ull * count,
              cat("'cmap' format 6 subtable: entryCount ", count, " needs ", 10 + 2ull * count,
                  " bytes, the subtable has ", s.size())))
      return false;
    for (uint32_t i = 0; i < count; ++i)
      if (!glyphInRange(u16(s.begin + 10 + 2ull * i), first + i)) return false;
    return true;
  }

  // Formats 12 and 13: numGroups (byte 12) groups of 12 bytes, binary searched. A group maps
  // its codepoints to consecutive glyphs from startGlyph (12) or all to startGlyph (13).
  bool checkCmap12(const Span& s, uint32_t format) {
    const std::string sub = cat("'cmap' format ", format, " subtable");
    if (!need(s, s.begin, 16, sub + " is shorter than its 16-byte header")) return false;
    const uint64_t groups = u32(s.begin + 12);
    if (!need(s, s.begin + 16, 12 * groups,
              cat(sub, ": numGroups ", groups, " needs ", 16 + 12 * groups,
                  " bytes, the subtable has ", s.size())))
      return false;
    for (uint64_t i = 0; i < groups; ++i) {
      const uint64_t group = s.begin + 16 + 12 * i;
      const uint32_t first = u32(group), last = u32(group + 4), glyph = u32(group + 8);
      if (first > last || first > kMaxCodepoint) continue;  // never matches a codepoint
      const uint64_t highest = format == 12 ? uint64_t{glyph} + (std::min(last, kMaxCodepoint) - first) : glyph;
      if (!glyphInRange(highest, format == 12 ? std::min(last, kMaxCodepoint) : first)) return false;
    }
    return true;
  }

  // Format 4: segCount segments in four arrays (endCode from byte 14, a pad, startCode,
  // idDelta, idRangeOffset), then glyphIdArray. stb's binary search uses the header's
  // searchRange, entrySelector and rangeShift as they are, so it is replayed here for every
  // BMP codepoint (stb answers 0 above U+FFFF), by ranges of codepoints that take the same path.
  bool checkCmap4(const Span& s) {
    if (!need(s, s.begin, 14, "'cmap' format 4 subtable is shorter than its 14-byte header"))
      return false;
    cmap4_ = s;
    segments_ = u16(s.begin + 6) >> 1;
    const uint64_t arrays = 16 + 8ull * segments_;
    if (s.size() < arrays)
      return fail(cat("'cmap' format 4 subtable: segCount ", segments_, " needs ", arrays,
                      " bytes, the subtable has ", s.size()));
    const uint32_t searchRange = u16(s.begin + 8) >> 1, entrySelector = u16(s.begin + 10);
    const uint64_t rangeShift = u16(s.begin + 12) >> 1;
    // stb loops entrySelector times per lookup; a real one is log2(segCount) <= 14.
    if (entrySelector > 15)
      return fail(cat("'cmap' format 4 subtable: entrySelector ", entrySelector,
                      " is more than log2 of any segCount"));
    const uint64_t endCode = s.begin + 14;
    uint32_t v = 0;
    if (!read4(endCode + rangeShift * 2, 0, "rangeShift", v)) return false;
    // Codepoints >= v start their search rangeShift segments further on.
    if (v > 0 && !search4(0, std::min<uint32_t>(v - 1, 0xFFFF), endCode - 2, searchRange, entrySelector))
      return false;
    if (v <= 0xFFFF &&
        !search4(v, 0xFFFF, endCode + rangeShift * 2 - 2, searchRange, entrySelector))
      return false;
    return true;
  }

  bool read4(uint64_t at, uint32_t cp, const char* field, uint32_t& value) {
    if (!cmap4_.holds(at, 2))
      return fail(cat("'cmap' format 4 subtable: looking up ", codepoint(cp), " reads ", field,
                      " at byte ", static_cast<int64_t>(at - cmap4_.begin), ", past its ",
                      cmap4_.size(), " bytes"));
    value = u16(at);
    return true;
  }

  // The codepoints lo..hi all at stb's search position `at` with `steps` halvings left.
  bool search4(uint32_t lo, uint32_t hi, uint64_t at, uint32_t range, uint32_t steps) {
    if (steps == 0) return segment4(lo, hi, at + 2);
    range >>= 1;
    uint32_t end = 0;
    const char* field = "endCode (searchRange and entrySelector do not match segCount)";
    if (!read4(at + range * 2ull, lo, field, end)) return false;
    // Codepoints above `end` move on by `range` segments.
    if (lo <= end && !search4(lo, std::min(hi, end), at, range, steps - 1)) return false;
    if (hi > end && !search4(std::max(lo, end + 1), hi, at + range * 2ull, range, steps - 1))
      return false;
    return true;
  }

  // stb's reads once the search has chosen segment `item` for the codepoints lo..hi.
  bool segment4(uint32_t lo, uint32_t hi, uint64_t at) {
    const uint64_t base = cmap4_.begin + 14;
    const uint32_t item = static_cast<uint16_t>((at - base) >> 1);
    uint32_t start = 0, last = 0, rangeOffset = 0, delta = 0;
    if (!read4(base + 2ull * segments_ + 2 + 2ull * item, lo, "startCode", start) ||
        !read4(base + 2ull * item, lo, "endCode", last))
      return false;
    lo = std::max(lo, start), hi = std::min(hi, last);
    if (lo > hi) return true;  // stb answers glyph 0
    const uint64_t rangeOffsetAt = base + 6ull * segments_ + 2 + 2ull * item;
    if (!read4(rangeOffsetAt, lo, "idRangeOffset", rangeOffset)) return false;
    if (rangeOffset == 0) {
      if (!read4(base + 4ull * segments_ + 2 + 2ull * item, lo, "idDelta", delta)) return false;
      for (uint32_t cp = lo; cp <= hi; ++cp)
        if (!glyphInRange(static_cast<uint16_t>(cp + delta), cp)) return false;
      return true;
    }
    // stb returns the glyphIdArray entry as it is (without idDelta).
    for (uint32_t cp = lo; cp <= hi; ++cp) {
      uint32_t glyph = 0;
      if (!read4(rangeOffsetAt + rangeOffset + 2ull * (cp - start), cp, "glyphIdArray", glyph) ||
          !glyphInRange(glyph, cp))
        return false;
    }
    return true;
  }

  // stbtt__GetGlyphKernInfoAdvance (and GetKerningTable): nTables (byte 2); if at least one,
  // the first subtable's coverage (8); if that is 1 (horizontal, format 0), nPairs (10) pairs
  // of 6 bytes from byte 18, binary searched.
  bool checkKern() {
    if (!kern_.present()) return true;
    const Span t = kern_.span;
    if (!need(t, t.begin, 4, cat("'kern' is ", t.size(), " bytes, shorter than its header")))
      return false;
    if (u16(t.begin + 2) == 0) return true;
    if (!need(t, t.begin, 12, cat("'kern' is ", t.size(), " bytes, shorter than its first subtable's header")))
      return false;
    if (u16(t.begin + 8) != 1) return true;  // not a subtable stb reads
    const uint64_t pairs = u16(t.begin + 10), bytes = 18 + 6 * pairs;
    // The subtable's own 16-bit length overflows in large real fonts; the table's is used.
    if (t.size() < bytes)
      return fail(cat("'kern' lists ", pairs, " pairs, which need ", bytes, " bytes; it has ",
                      t.size()));
    return true;
  }

  // stbtt__GetGlyphGPOSInfoAdvance: version 1.0 (bytes 0..3), the lookup list (offset at 8),
  // each lookup's type and subtable count (bytes 0..5), and for pair adjustment lookups
  // (type 2) every subtable: its coverage table, then by format the pair sets (1) or the
  // class definitions and the class matrix (2). All offsets are 16-bit from the structure
  // that holds them; every read must stay inside 'GPOS'.
  bool checkGpos() {
    if (!gpos_.present()) return true;
    const Span t = gpos_.span;
    if (!need(t, t.begin, 4, cat("'GPOS' is ", t.size(), " bytes, shorter than its header")))
      return false;
    if (u16(t.begin) != 1 || u16(t.begin + 2) != 0) return true;  // stb reads only 1.0
    if (!need(t, t.begin, 10, cat("'GPOS' is ", t.size(), " bytes, shorter than its header")))
      return false;
    const uint64_t list = t.begin + u16(t.begin + 8);
    if (!need(t, list, 2, "'GPOS' lookup list is past its end")) return false;
    const uint32_t lookups = u16(list);
    if (!need(t, list + 2, 2ull * lookups,
              cat("'GPOS' lookup list of ", lookups, " lookups is past its end")))
      return false;
    uint64_t pairSubtables = 0;
    std::unordered_set<uint64_t> checked;
    for (uint32_t i = 0; i < lookups; ++i) {
      const uint64_t lookup = list + u16(list + 2 + 2ull * i);
      if (!need(t, lookup, 6, [i] { return cat("'GPOS' lookup ", i, " is past its end"); }))
        return false;
      if (u16(lookup) != 2) continue;
      const uint32_t count = u16(lookup + 4);
      if (!need(t, lookup + 6, 2ull * count, [i, count] {
            return cat("'GPOS' lookup ", i, " lists ", count, " subtables past its end");
          }))
        return false;
      // stb walks every pair adjustment subtable for each kerning pair it is asked for.
      pairSubtables += count;
      if (pairSubtables > static_cast<uint64_t>(kMaxPairSubtables))
        return fail(cat("'GPOS' has more than ", kMaxPairSubtables,
                        " pair adjustment subtables (kMaxPairSubtables)"));
      for (uint32_t k = 0; k < count; ++k) {
        const uint64_t sub = lookup + u16(lookup + 6 + 2ull * k);
        if (checked.insert(sub).second &&
            !checkPairSubtable(sub, cat("'GPOS' lookup ", i, " subtable ", k)))
          return false;
      }
    }
    return true;
  }

  // The coverage indices stbtt__GetCoverageIndex can return for glyphs below numGlyphs, as
  // ranges [first, last]; format 1 is a sorted glyph array (index = position), format 2
  // glyph ranges with a start index. Other formats give none.
  bool coverageIndices(uint64_t at, const std::string& where,
                       std::vector<std::pair<uint64_t, uint64_t>>& out) {
    const Span& t = gpos_.span;
    out.clear();
    if (!need(t, at, 2, where + " has its coverage table past the end of 'GPOS'")) return false;
    const uint32_t format = u16(at);
    if (format != 1 && format != 2) return true;
    if (!need(t, at, 4, where + " has its coverage table past the end of 'GPOS'")) return false;
    const uint64_t count = u16(at + 2);
    if (!need(t, at + 4, (format == 1 ? 2 : 6) * count,
              cat(where, " has a coverage table of ", count,
                  format == 1 ? " glyphs" : " ranges", " past the end of 'GPOS'")))
      return false;
    if (format == 1) {
      if (count > 0) out.push_back({0, count - 1});
      return true;
    }
    for (uint64_t r = 0; r < count; ++r) {
      const uint64_t record = at + 4 + 6 * r;
      const uint32_t first = u16(record), last = u16(record + 2), index = u16(record + 4);
      if (first > last || first >= numGlyphs_) continue;
      out.push_back({index, index + std::min(last, numGlyphs_ - 1) - first});
    }
    return true;
  }

  bool checkPairSubtable(uint64_t sub, const std::string& where) {
    const Span& t = gpos_.span;
    if (!need(t, sub, 4, where + " is past the end of 'GPOS'")) return false;
    const uint32_t format = u16(sub);
    std::vector<std::pair<uint64_t, uint64_t>> indices;
    if (!coverageIndices(sub + u16(sub + 2), where, indices)) return false;
    if (indices.empty()) return true;  // stb skips the subtable for every glyph
    if (format != 1 && format != 2) return true;  // stb stops there (kerning 0)
    if (!need(t, sub, 8, where + " is past the end of 'GPOS'")) return false;
    if (u16(sub + 4) != 4 || u16(sub + 6) != 0) return true;  // only x advances: else kerning 0
    return format == 1 ? checkPairSets(sub, where, indices) : checkClassPairs(sub, where);
  }

  // Format 1: stb reads the pair set offset at 10 + 2 * coverage index, and the pair count
  // there, before it compares the index with pairSetCount (8); within the count, it binary
  // searches pairs of 4 bytes (second glyph, x advance).
  bool checkPairSets(uint64_t sub, const std::string& where,
                     std::vector<std::pair<uint64_t, uint64_t>>& indices) {
    const Span& t = gpos_.span;
    if (!need(t, sub, 10, where + " is past the end of 'GPOS'")) return false;
    const uint32_t pairSets = u16(sub + 8);
    std::sort(indices.begin(), indices.end());
    uint64_t next = 0;  // indices below it are checked
    for (const auto& [first, last] : indices) {
      if (!need(t, sub + 10 + 2 * first, 2 * (last - first + 1),
                cat(where, " has pair set offsets for coverage index ", last,
                    " past the end of 'GPOS'")))
        return false;
      for (uint64_t c = std::max(first, next); c <= last; ++c) {
        const uint64_t set = sub + u16(sub + 10 + 2 * c);
        if (!need(t, set, 2, [&] { return cat(where, " has pair set ", c, " past the end of 'GPOS'"); }))
          return false;
        if (c < pairSets && !need(t, set + 2, 4ull * u16(set), [&] {
              return cat(where, " has pair set ", c, " of ", u16(set), " pairs past the end of 'GPOS'");
            }))
          return false;
      }
      next = std::max(next, last + 1);
    }
    return true;
  }

  // Format 2: the class definitions of the first (offset at 8) and second glyph (10), and a
  // class1Count (12) x class2Count (14) matrix of 2-byte x advances from byte 16.
  bool checkClassPairs(uint64_t sub, const std::string& where) {
    const Span& t = gpos_.span;
    if (!need(t, sub, 16, where + " is past the end of 'GPOS'")) return false;
    if (!checkClassDef(sub + u16(sub + 8), where + " class definition 1") ||
        !checkClassDef(sub + u16(sub + 10), where + " class definition 2"))
      return false;
    const uint64_t classes1 = u16(sub + 12), classes2 = u16(sub + 14);
    return need(t, sub + 16, 2 * classes1 * classes2,
                cat(where, " has a ", classes1, " x ", classes2,
                    " class matrix past the end of 'GPOS'"));
  }

  // stbtt__GetGlyphClass: format 1 is startGlyphID (2), glyphCount (4) and the classes (6);
  // format 2 is classRangeCount (2) ranges of 6 bytes from byte 4. Others read only the format.
  bool checkClassDef(uint64_t at, const std::string& where) {
    const Span& t = gpos_.span;
    if (!need(t, at, 2, where + " is past the end of 'GPOS'")) return false;
    const uint32_t format = u16(at);
    if (format == 1) {
      if (!need(t, at, 6, where + " is past the end of 'GPOS'")) return false;
      return need(t, at + 6, 2ull * u16(at + 4),
                  cat(where, " of ", u16(at + 4), " glyphs is past the end of 'GPOS'"));
    }
    if (format == 2) {
      if (!need(t, at, 4, where + " is past the end of 'GPOS'")) return false;
      return need(t, at + 4, 6ull * u16(at + 2),
                  cat(where, " of ", u16(at + 2), " ranges is past the end of 'GPOS'"));
    }
    return true;
  }

  const uint8_t* d_;
  uint64_t size_;
  uint64_t fontStart_ = 0;
  uint32_t tableCount_ = 0;
  Table cmap_, loca_, head_, glyf_, hhea_, hmtx_, kern_, gpos_, maxp_;
  uint32_t indexToLocFormat_ = 0, numGlyphs_ = 0;
  std::vector<uint8_t> flags_;               // one simple glyph's flags, per point
  std::vector<uint32_t> points_;             // per glyph: its points, composites expanded
  std::vector<uint8_t> composite_, state_;   // per glyph
  std::vector<int> height_;                  // composite levels at and below a glyph
  std::vector<uint32_t> componentsBegin_;   // per glyph: where its components start
  std::vector<Component> components_;
  std::vector<Box> box_;                     // per glyph: the range of stb's vertices
  Span cmap4_;
  uint32_t segments_ = 0;
  std::string error_;
};

}  // namespace

std::string validateFont(const uint8_t* data, size_t size) {
  return FontChecker(data, size).run();
}

}  // namespace td
