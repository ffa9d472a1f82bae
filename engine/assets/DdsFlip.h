#pragma once
#include "Dds.h"

namespace td {

// DDS (like PNG) stores the top row first, while GL's texture origin is the bottom-left; the
// engine flips every image once at upload so UV (0,0) is the image's bottom-left, as OBJ and
// GL expect. Uncompressed levels flip row by row. BC levels flip block rows and, inside each
// 4x4 block, the rows of colour (and alpha) indices: exact when a level's height is a
// multiple of 4 or under 4; otherwise its rows are flipped within whole blocks, leaving the
// image shifted by the (4 - height % 4) padding rows of the last block row.
void flipVertically(DdsImage& image);

}  // namespace td
