#include "ObjWriter.h"

#include <cstring>
#include <vector>

#include "core/AtomicFile.h"

namespace td::city {
namespace {

// Stage names are compared by pointer in ProgressThrottle: one constant each.
constexpr const char* kStageWrite = "write";

// Text: integers formatted by hand into a large buffer, written in 4 MiB blocks.

char* putUint(char* p, uint64_t v) {
  char digits[20];
  int n = 0;
  do {
    digits[n++] = char('0' + v % 10);
    v /= 10;
  } while (v);
  while (n) *p++ = digits[--n];
  return p;
}
uint64_t uintLength(uint64_t v) {
  uint64_t n = 1;
  while (v >= 10) v /= 10, ++n;
  return n;
}

// n / 512 in [0, 1] written exactly: every such value has at most 9 decimals (1/512 = 0.001953125).
std::string fraction512(int n) {
  if (n <= 0) return "0";
  if (n >= 512) return "1";
  std::string digits = std::to_string(uint64_t(n) * 1953125u);
  digits.insert(0, 9 - digits.size(), '0');
  while (digits.back() == '0') digits.pop_back();
  return "0." + digits;
}

// Sixteenths of a block as exact decimals: "12", "-3.5", "0.0625" (every k/16 has at most four
// decimals, so the text is exact and needs no float formatting).
constexpr const char* kSixteenths[16] = {"",  "0625", "125", "1875", "25", "3125", "375", "4375",
                                         "5", "5625", "625", "6875", "75", "8125", "875", "9375"};
char* putSixteenths(char* p, int64_t v) {
  if (v < 0) *p++ = '-';
  const uint64_t a = uint64_t(v < 0 ? -v : v);
  p = putUint(p, a / 16);
  if (const char* f = kSixteenths[a % 16]; *f) {
    *p++ = '.';
    while (*f) *p++ = *f++;
  }
  return p;
}
uint64_t sixteenthsLength(int64_t v) {
  const uint64_t a = uint64_t(v < 0 ? -v : v);
  return (v < 0) + uintLength(a / 16) + (a % 16 ? 1 + std::strlen(kSixteenths[a % 16]) : 0);
}

// The vertex written for a point, in sixteenths: x and z centred on the town, y up from its
// floor.
struct PointText {
  int64_t x, y, z;
};
PointText pointText(uint64_t point, int width, int depth) {
  const int64_t mask = (int64_t(1) << 21) - 1;
  return {int64_t(point >> 42) - width / 2 * 16, int64_t(point & mask),
          int64_t((point >> 21) & mask) - depth / 2 * 16};
}
uint64_t vertexLineLength(const PointText& p) {  // "v x y z\n"
  return 5 + sixteenthsLength(p.x) + sixteenthsLength(p.y) + sixteenthsLength(p.z);
}
// A corner's texcoord index: four per tile, in corner order.
uint64_t texcoordIndex(const Quad& q, int c) { return uint64_t(q.tile) * 4 + c + 1; }
uint64_t faceLineLength(const Quad& q) {
  uint64_t n = 2;  // "f" and "\n"
  for (int c = 0; c < 4; ++c)
    n += 3 + uintLength(q.corner[c] + 1ull) + uintLength(texcoordIndex(q, c)) +
         uintLength(q.direction + 1u);
  return n;
}

class BlockWriter {
 public:
  BlockWriter(AtomicFileWriter& file, ProgressThrottle& progress, uint64_t total)
      : file_(file), progress_(progress), total_(total), buffer_(kBlock + kLine) {}
  // Room for one line of at most kLine bytes; hand back its end to advance().
  char* line() {
    if (used_ > kBlock) flush();
    return buffer_.data() + used_;
  }
  void advance(char* end) { used_ = size_t(end - buffer_.data()); }
  void text(const std::string& s) {
    if (s.size() <= kLine) {
      char* p = line();
      std::memcpy(p, s.data(), s.size());
      advance(p + s.size());
      return;
    }
    flush();
    file_.write(s);
    written_ += s.size();
  }
  void flush() {
    file_.write(buffer_.data(), used_);
    written_ += used_;
    used_ = 0;
    progress_.report(kStageWrite, written_, total_, "bytes");
  }
  uint64_t written() const { return written_; }

 private:
  static constexpr size_t kBlock = size_t(4) << 20, kLine = 256;
  AtomicFileWriter& file_;
  ProgressThrottle& progress_;
  uint64_t total_, written_ = 0;
  std::vector<char> buffer_;
  size_t used_ = 0;
};

std::string objectLine(const CityObject& o) {
  return "o tile_" + std::to_string(o.tileX) + "_" + std::to_string(o.tileZ) + "\n";
}
std::string usemtlLine(int m) { return std::string("usemtl ") + kMaterialNames[m] + "\n"; }

}  // namespace

bool writeObj(const std::string& path, const CityMesh& mesh, int width, int depth, uint32_t seed,
              ProgressThrottle& progress, uint64_t& bytes, std::string& error) {
  std::string header = "# Teardrop generated city (teardrop gen-city): seed " +
                       std::to_string(seed) + ", " + std::to_string(width) + " x " +
                       std::to_string(depth) + " blocks\n";
  header += "# 1 unit = 1 block, +Y up; each face a quad, counter-clockwise seen from outside\n";
  header += "# " + std::to_string(mesh.points.size()) + " positions, " +
            std::to_string(mesh.quads.size()) + " quads (" + std::to_string(mesh.quads.size() * 2) +
            " triangles), " + std::to_string(int(kMaterialCount)) + " materials, " +
            std::to_string(mesh.objects.size()) + " objects\n";
  header += "mtllib city.mtl\n";
  std::string attributes;
  for (int t = 0; t < kTileCount; ++t) {
    // Inset by half a texel so that filtering never reaches the neighbouring tile; the atlas's
    // top row is v = 1 (OBJ's v points up).
    const int c = t % kAtlasTiles, r = t / kAtlasTiles;
    const std::string u0 = fraction512(32 * c + 1), u1 = fraction512(32 * c + 31);
    const std::string vTop = fraction512(511 - 32 * r), vBottom = fraction512(481 - 32 * r);
    attributes += "vt " + u0 + " " + vBottom + "\nvt " + u1 + " " + vBottom + "\nvt " + u1 + " " +
                  vTop + "\nvt " + u0 + " " + vTop + "\n";
  }
  for (const auto& s : kStep)
    attributes += "vn " + std::to_string(s[0]) + " " + std::to_string(s[1]) + " " +
                  std::to_string(s[2]) + "\n";
  attributes +=
      "vn 0.7071068 0 0.7071068\nvn -0.7071068 0 -0.7071068\n"  // the Diagonal order
      "vn 0.7071068 0 -0.7071068\nvn -0.7071068 0 0.7071068\n";

  // The exact size first, so progress has a total and the stats need no second look.
  uint64_t total = header.size() + attributes.size();
  for (uint64_t p : mesh.points) total += vertexLineLength(pointText(p, width, depth));
  for (const Quad& q : mesh.quads) total += faceLineLength(q);
  for (const CityObject& o : mesh.objects) {
    total += objectLine(o).size();
    for (int m = 0; m < kMaterialCount; ++m)
      if (o.count[m]) total += usemtlLine(m).size();
  }

  AtomicFileWriter file(path);
  BlockWriter out(file, progress, total);
  out.text(header);
  for (uint64_t point : mesh.points) {
    const PointText v = pointText(point, width, depth);
    char* p = out.line();
    *p++ = 'v';
    *p++ = ' ';
    p = putSixteenths(p, v.x);
    *p++ = ' ';
    p = putSixteenths(p, v.y);
    *p++ = ' ';
    p = putSixteenths(p, v.z);
    *p++ = '\n';
    out.advance(p);
  }
  out.text(attributes);
  const Quad* q = mesh.quads.data();
  for (const CityObject& o : mesh.objects) {
    out.text(objectLine(o));
    for (int m = 0; m < kMaterialCount; ++m) {
      if (!o.count[m]) continue;
      out.text(usemtlLine(m));
      for (uint64_t i = 0; i < o.count[m]; ++i, ++q) {
        char* p = out.line();
        *p++ = 'f';
        for (int c = 0; c < 4; ++c) {
          *p++ = ' ';
          p = putUint(p, q->corner[c] + 1ull);
          *p++ = '/';
          p = putUint(p, texcoordIndex(*q, c));
          *p++ = '/';
          p = putUint(p, q->direction + 1u);
        }
        *p++ = '\n';
        out.advance(p);
      }
    }
  }
  out.flush();
  bytes = out.written();
  return file.commit(error);
}

std::string mtlText() {
  struct Look {
    const char* kd;
    const char* ks;
    int ns;
    const char* d;
    int illum;
  };
  // Water and glass: tinted, glossy and partly transparent; blocks and leaves: matte atlas.
  const Look looks[kMaterialCount] = {{"1 1 1", "0 0 0", 1, "1", 1},
                                      {"0.55 0.7 1", "0.6 0.6 0.6", 200, "0.8", 2},
                                      {"0.85 0.95 1", "0.8 0.8 0.8", 400, "0.5", 2},
                                      {"1 1 1", "0 0 0", 1, "1", 1}};
  std::string s = "# Teardrop generated city: the materials of city.obj, one atlas for all\n";
  for (int m = 0; m < kMaterialCount; ++m) {
    const Look& l = looks[m];
    s += std::string("\nnewmtl ") + kMaterialNames[m] + "\nKa 0.2 0.2 0.2\nKd " + l.kd + "\nKs " +
         l.ks + "\nNs " + std::to_string(l.ns) + "\nd " + l.d + "\nillum " +
         std::to_string(l.illum) + "\nmap_Kd city_atlas.png\n";
  }
  return s;
}

}  // namespace td::city
