#include "Mesher.h"

#include <algorithm>
#include <array>

#include "citygen/city/PointIndex.h"

namespace td::city {
namespace {

// Stage names are compared by pointer in ProgressThrottle: one constant each.
constexpr const char* kStageGenerate = "generate";

constexpr int kObjectTile = 64;  // blocks per object side: ~30k quads each at scale 1

// One face of the box [lo, hi] (sixteenths), corners as kCorners orders them.
Quad boxFace(PointIndex& index, const int lo[3], const int hi[3], int dir, uint8_t tile) {
  Quad q;
  for (int c = 0; c < 4; ++c) {
    const int* o = kCorners[dir][c];
    q.corner[c] =
        index.indexOf(packPoint(o[0] ? hi[0] : lo[0], o[1] ? hi[1] : lo[1], o[2] ? hi[2] : lo[2]));
  }
  q.tile = tile;
  q.direction = uint8_t(dir);
  return q;
}

// A plant: two diagonal planes through the block, each written with both windings so it shows
// from every side without a two-sided material (MTL has none).
void crossFaces(PointIndex& index, const Detail& d, std::vector<Quad>& out) {
  const int x0 = d.lo[0], x1 = d.hi[0], z0 = d.lo[2], z1 = d.hi[2], y0 = d.lo[1], y1 = d.hi[1];
  // Bottom-left to top-left of each plane, counter-clockwise seen from the first normal.
  const int planes[2][4][2] = {{{x0, z0}, {x1, z1}, {x1, z1}, {x0, z0}},
                               {{x1, z0}, {x0, z1}, {x0, z1}, {x1, z0}}};
  const uint8_t normals[2][2] = {{kNegXPosZ, kPosXNegZ}, {kNegXNegZ, kPosXPosZ}};
  for (int p = 0; p < 2; ++p) {
    uint32_t c[4];
    for (int i = 0; i < 4; ++i)
      c[i] = index.indexOf(packPoint(planes[p][i][0], i < 2 ? y0 : y1, planes[p][i][1]));
    out.push_back({{c[0], c[1], c[2], c[3]}, d.tile, normals[p][0]});
    out.push_back({{c[1], c[0], c[3], c[2]}, d.tile, normals[p][1]});
  }
}

}  // namespace

CityMesh meshWorld(const VoxelWorld& world, ProgressThrottle& progress) {
  const int w = world.width(), d = world.depth();
  // Per column: the highest non-air block and the height up to which it is solid from the
  // bottom; a block can only show a face between the lowest such height around it and the top.
  std::vector<int> top(size_t(w) * d), solid(size_t(w) * d);
  for (int z = 0; z < d; ++z) {
    for (int x = 0; x < w; ++x) {
      const uint8_t* c = world.columnBlocks(x, z);
      int t = kHeight - 1, s = 0;
      while (t >= 0 && c[t] == kAir) --t;
      while (s < kHeight && opaque(c[s])) ++s;
      top[size_t(z) * w + x] = t;
      solid[size_t(z) * w + x] = s;
    }
  }
  auto solidAt = [&](int x, int z) { return world.inside(x, z) ? solid[size_t(z) * w + x] : 0; };

  CityMesh mesh;
  const size_t columns = size_t(w) * d;
  PointIndex index(columns * 9);  // measured: ~9 points per column
  mesh.quads.reserve(columns * 8);
  std::array<std::vector<Quad>, kMaterialCount> pending;
  const int tilesX = (w + kObjectTile - 1) / kObjectTile,
            tilesZ = (d + kObjectTile - 1) / kObjectTile;
  std::vector<std::vector<uint32_t>> detailsOfTile(size_t(tilesX) * tilesZ);
  for (uint32_t i = 0; i < world.details().size(); ++i) {
    const Detail& detail = world.details()[i];
    detailsOfTile[size_t(detail.z / kObjectTile) * tilesX + detail.x / kObjectTile].push_back(i);
  }
  for (int tz = 0; tz < tilesZ; ++tz) {
    for (int tx = 0; tx < tilesX; ++tx) {
      for (auto& p : pending) p.clear();
      for (int z = tz * kObjectTile; z < std::min(d, (tz + 1) * kObjectTile); ++z) {
        for (int x = tx * kObjectTile; x < std::min(w, (tx + 1) * kObjectTile); ++x) {
          const uint8_t* column = world.columnBlocks(x, z);
          const int from = std::min({solid[size_t(z) * w + x] - 1, solidAt(x + 1, z),
                                     solidAt(x - 1, z), solidAt(x, z + 1), solidAt(x, z - 1)});
          for (int y = std::max(0, from); y <= top[size_t(z) * w + x]; ++y) {
            const uint8_t b = column[y];
            if (b == kAir) continue;
            for (int dir = 0; dir < 6; ++dir) {
              const int* s = kStep[dir];
              if (!facesToward(b, world.get(x + s[0], y + s[1], z + s[2]))) continue;
              const BlockTiles& t = kBlockTiles[b];
              const uint8_t tile = dir == kPosY ? t.top : dir == kNegY ? t.bottom : t.side;
              const int lo[3] = {x * 16, y * 16, z * 16},
                        hi[3] = {lo[0] + 16, lo[1] + 16, lo[2] + 16};
              pending[materialOf(b)].push_back(boxFace(index, lo, hi, dir, tile));
            }
          }
        }
      }
      for (uint32_t i : detailsOfTile[size_t(tz) * tilesX + tx]) {
        const Detail& detail = world.details()[i];
        if (detail.kind == Detail::kCross) {
          crossFaces(index, detail, pending[kMatLeaves]);
          continue;
        }
        const CityMaterial material = detail.kind == Detail::kPane ? kMatGlass : kMatBlocks;
        for (int dir = 0; dir < 6; ++dir)
          if (!(detail.hidden & (1 << dir)))
            pending[material].push_back(boxFace(index, detail.lo, detail.hi, dir, detail.tile));
      }
      CityObject object{tx, tz, {}};
      for (int m = 0; m < kMaterialCount; ++m) {
        object.count[m] = pending[m].size();
        mesh.quads.insert(mesh.quads.end(), pending[m].begin(), pending[m].end());
      }
      mesh.objects.push_back(object);
      progress.report(kStageGenerate, uint64_t(tz) * tilesX + tx + 1, uint64_t(tilesX) * tilesZ,
                      "tiles");
    }
  }
  mesh.points = index.takePoints();
  return mesh;
}

}  // namespace td::city
