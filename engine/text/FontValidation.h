#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/InputLimits.h"

namespace td {

// Fonts are untrusted input (a scene file's text object names any file), and stb_truetype reads
// a font's offsets and counts without bounds checks ("no security guarantees" on untrusted
// fonts). validateFont checks, before stbtt_InitFont sees the bytes, every byte range that
// stb_truetype 1.26 (Debian 12's libstb-dev) reads through the calls FontAtlas makes:
// InitFont, FindGlyphIndex, GetGlyphHMetrics, GetFontVMetrics, ScaleForPixelHeight,
// IsGlyphEmpty, GetGlyphBox, GetGlyphShape (every glyph, composites followed), and
// GetGlyphKernAdvance (GPOS pair adjustment, else 'kern'). docs/fuzzing.md lists the checks.
//
// The accepted format is TrueType outlines ('glyf' + 'loca'), as a .ttf or the first font of a
// .ttc. CFF outlines (.otf, 'OTTO') are refused: stb_truetype runs their Type 2 charstrings,
// a small program per glyph with subroutine calls, and proving what every one of them reads
// would mean writing a charstring interpreter of our own.
//
// Besides the bounds, it refuses what would make stb_truetype misbehave on bytes that are all
// in range: composite glyphs that contain themselves or nest deeper than kMaxCompositeDepth
// (stb recurses without a limit), composites expanding to more than 65535 points, cmap
// subtables or composite arguments stb asserts on, glyph indices from cmap at or past
// numGlyphs (stb would read hmtx past its end), and more GPOS pair-adjustment subtables than
// kMaxPairSubtables (stb walks them all for every kerning pair).
constexpr size_t kMaxFontFileBytes = size_t(InputLimits{}.fontFileBytes);  // the default of file.font-bytes
constexpr int kMaxCompositeDepth = 16;    // real fonts nest 1 to 3 levels (maxComponentDepth)
constexpr int kMaxPairSubtables = 4096;   // DejaVu Sans has 2 (in 16 lookups)

// Empty if stb_truetype may be given `data`; else the cause, e.g. "invalid font: glyph 123
// (glyf) has flags past its end" (the caller prefixes the file name).
std::string validateFont(const uint8_t* data, size_t size);

}  // namespace td
