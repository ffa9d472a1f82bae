#include "Atlas.h"

#include <algorithm>

#include "citygen/city/Blocks.h"
#include "citygen/city/Random.h"

namespace td::city {
namespace {

constexpr uint32_t kAtlasSeed = 0x7EA4D409u;

struct Texel {
  int r, g, b, a = 255;
};
Texel tone(int r, int g, int b, int delta, int a = 255) {
  auto c = [](int v) { return std::clamp(v, 0, 255); };
  return {c(r + delta), c(g + delta), c(b + delta), a};
}
int jitter(uint32_t h, int amplitude) { return int(h % uint32_t(2 * amplitude + 1)) - amplitude; }

// Value noise in [0, 255] that wraps at the tile's edge, so neighbouring blocks show no seam.
int tileNoise(int tile, int salt, int x, int y, int cell) {
  const int periods = kTilePixels / cell, cx = x / cell, cy = y / cell;
  const int fx = x % cell, fy = y % cell;
  auto at = [&](int i, int k) {
    return int(hash(kAtlasSeed + salt, tile, (cx + i) % periods, (cy + k) % periods) >> 24);
  };
  return (at(0, 0) * (cell - fx) * (cell - fy) + at(1, 0) * fx * (cell - fy) +
          at(0, 1) * (cell - fx) * fy + at(1, 1) * fx * fy) /
         (cell * cell);
}

Texel dirtTexel(uint32_t n) {
  const int speck = (n >> 8) % 9 == 0 ? -26 : (n >> 8) % 13 == 0 ? 18 : 0;
  return tone(134, 96, 67, jitter(n, 12) + speck);
}

Texel drawTexel(int tile, int x, int y) {
  const uint32_t n = hash(kAtlasSeed, tile, x, y);
  const bool border = x == 0 || y == 0 || x == kTilePixels - 1 || y == kTilePixels - 1;
  switch (tile) {
    case kTileGrassTop:
      return tone(96, 160, 56, jitter(n, 16) + ((n >> 8) % 7 == 0 ? -22 : 0));
    case kTileGrassSide: {
      const int fringe = 3 + int(hash(kAtlasSeed + 1, tile, x) % 3);
      return y < fringe ? tone(96, 160, 56, jitter(n, 14)) : dirtTexel(n);
    }
    case kTileDirt:
      return dirtTexel(n);
    case kTileStone:
      return tone(128, 128, 128, (tileNoise(tile, 0, x, y, 4) - 128) / 5 + jitter(n, 7));
    case kTileSand:
      return tone(219, 207, 161, jitter(n, 9) + ((n >> 8) % 11 == 0 ? -18 : 0));
    case kTileGravel: {
      static constexpr int kShades[4] = {22, -4, -24, 38};
      return tone(128, 120, 118,
                  kShades[hash(kAtlasSeed, tile, x / 2, y / 2 + 99) % 4] + jitter(n, 6));
    }
    case kTileCobble: {
      const int row = y / 4, stone = (x + row * 3) / 5;
      if (y % 4 == 0 || (x + row * 3) % 5 == 0) return tone(78, 78, 78, jitter(n, 6));
      return tone(132, 132, 132,
                  jitter(hash(kAtlasSeed, tile, stone, row + 50), 20) + jitter(n, 6) +
                      (y % 4 == 1 ? 10 : 0));
    }
    case kTilePlanks: {
      const int row = y / 4;
      if (y % 4 == 3) return tone(118, 92, 54, jitter(n, 5));
      const int joint = x == (row * 7 + 3) % kTilePixels ? -30 : 0;
      return tone(162, 130, 78, jitter(hash(kAtlasSeed, tile, row, 77), 10) + jitter(n, 7) + joint);
    }
    case kTileBrick: {
      const int row = y / 4, shifted = x + (row % 2) * 4;
      if (y % 4 == 3 || shifted % 8 == 7) return tone(184, 180, 172, jitter(n, 6));
      return tone(150, 72, 56, jitter(n, 9) + jitter(hash(kAtlasSeed, tile, shifted / 8, row), 10));
    }
    case kTileStoneBrick: {
      const int row = y / 8;
      if (y % 8 == 7 || (x + row * 8) % 16 == 15) return tone(92, 92, 92, jitter(n, 5));
      return tone(126, 126, 126, jitter(n, 8) + (y % 8 == 0 ? 12 : 0));
    }
    case kTilePlaster:
      return tone(226, 219, 198, jitter(n, 5) + (tileNoise(tile, 0, x, y, 4) - 128) / 20);
    case kTileTimber:
      if (x % 4 == 3) return tone(70, 46, 26, jitter(n, 5));
      return tone(98, 68, 40, jitter(n, 6) + jitter(hash(kAtlasSeed, tile, x / 4, 5), 8));
    case kTileRoofRed:
    case kTileRoofSlate: {
      const int shifted = x + ((y / 4) % 2) * 2;
      const int shade = y % 4 == 3 ? -35 : shifted % 4 == 0 ? -22 : y % 4 == 0 ? 12 : 0;
      return tile == kTileRoofRed ? tone(166, 64, 48, shade + jitter(n, 8))
                                  : tone(74, 82, 98, shade + jitter(n, 6));
    }
    case kTileLogSide:
      return tone(102, 80, 48,
                  jitter(hash(kAtlasSeed, tile, x, 3), 14) + jitter(n, 6) + (x % 4 == 0 ? -20 : 0));
    case kTileLogTop: {
      if (border) return tone(102, 80, 48, jitter(n, 8));
      const int d2 = (2 * x - 15) * (2 * x - 15) + (2 * y - 15) * (2 * y - 15);
      int r = 0;
      while ((r + 1) * (r + 1) <= d2) ++r;  // integer sqrt: no float rounding
      return tone(182, 148, 92, ((r / 2) % 3 == 0 ? -28 : 0) + jitter(n, 6));
    }
    case kTileWool:
      return tone(234, 236, 236, jitter(n, 5) + ((x + y) % 4 == 0 ? -6 : 0));
    case kTileDoorLower:
    case kTileDoorUpper: {
      const bool upper = tile == kTileDoorUpper;
      if (x == 0 || x == 15 || (upper ? y == 0 : y == 15)) return tone(72, 50, 30, jitter(n, 5));
      if (upper && x >= 3 && x <= 12 && y >= 3 && y <= 10) {
        if (x == 7 || x == 8 || y == 6 || y == 7) return tone(72, 50, 30, jitter(n, 5));
        return tone(176, 206, 220, jitter(n, 6));
      }
      if (!upper && x >= 11 && x <= 12 && y >= 1 && y <= 2) return tone(48, 48, 52, 0);
      return tone(140, 104, 62, jitter(n, 7) + (x % 5 == 0 ? -24 : 0));
    }
    case kTileWater: {
      const int wave = (tileNoise(tile, 0, x, y, 4) - 128) / 6;
      const int crest = tileNoise(tile, 1, x, y, 8) > 190 ? 26 : 0;
      return tone(44, 86, 196, wave + crest + jitter(n, 5));
    }
    case kTileGlass:
      if (border) return tone(222, 236, 240, jitter(n, 4));
      if ((x - y + 16) % 16 == 4 || (x - y + 16) % 16 == 5) return tone(236, 245, 250, 0, 150);
      return tone(180, 214, 230, jitter(n, 4), 70);
    case kTileTallGrass:
    case kTilePoppy:
    case kTileDandelion: {
      // Plants are cut out of a transparent ground; its colour is grass, for renderers that do
      // not test alpha (they show a green tuft).
      const Texel clear = tone(70, 120, 40, 0, 0);
      if (tile == kTileTallGrass) {
        const uint32_t blade = hash(kAtlasSeed + 2, tile, x);
        const int height = 5 + int(blade % 10);
        if (blade % 4 == 0 || kTilePixels - 1 - y >= height) return clear;
        return tone(84, 150, 48, jitter(n, 14) - (kTilePixels - 1 - y) * 2);
      }
      const int dx = 2 * x - 15, dy = 2 * y - 10;
      const int head = dx * dx + dy * dy;
      if (head <= 4) return tone(60, 40, 20, 0);
      if (head <= (tile == kTilePoppy ? 40 : 26))
        return tile == kTilePoppy ? tone(200, 30, 30, jitter(n, 12))
                                  : tone(240, 210, 40, jitter(n, 10));
      if ((x == 7 || x == 8) && y >= 8) return tone(60, 120, 40, jitter(n, 8));
      if ((y == 11 && (x == 5 || x == 6)) || (y == 12 && (x == 9 || x == 10)))
        return tone(64, 132, 44, jitter(n, 8));
      return clear;
    }
    case kTileLantern:
      if (border || x == 8 || y == 4) return tone(50, 50, 56, jitter(n, 4));
      return tone(250, 200, 90, jitter(n, 10));
    case kTileLeaves:
      // Holes are transparent (for alpha-tested renderers) in a dark leaf colour (for others).
      if ((n >> 12) % 7 == 0) return tone(34, 72, 22, 0, 0);
      return tone(56, 116, 36, jitter(n, 24));
    default:
      return tone(128, 128, 128, 0);  // unused tiles: neutral, so mip levels stay neutral
  }
}

}  // namespace

Image drawAtlas() {
  Image atlas;
  atlas.width = atlas.height = kAtlasPixels;
  atlas.pixels.resize(size_t(kAtlasPixels) * kAtlasPixels * 4);
  for (int py = 0; py < kAtlasPixels; ++py) {
    for (int px = 0; px < kAtlasPixels; ++px) {
      const int tile = (py / kTilePixels) * kAtlasTiles + px / kTilePixels;
      const Texel t = drawTexel(tile < kTileCount ? tile : -1, px % kTilePixels, py % kTilePixels);
      uint8_t* p = &atlas.pixels[(size_t(py) * kAtlasPixels + px) * 4];
      p[0] = uint8_t(t.r);
      p[1] = uint8_t(t.g);
      p[2] = uint8_t(t.b);
      p[3] = uint8_t(t.a);
    }
  }
  return atlas;
}

}  // namespace td::city
