#pragma once
#include "core/Image.h"

namespace td::city {

// The atlas: 16 x 16-texel tiles drawn from integer noise. It does not depend on the city's
// seed: it is the town's texture pack. Tile t sits at column t % kAtlasTiles, row t / kAtlasTiles;
// unused tiles are neutral grey.
Image drawAtlas();

}  // namespace td::city
