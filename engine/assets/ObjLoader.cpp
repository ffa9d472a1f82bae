#include "ObjLoader.h"
#include "core/ErrorId.h"

#include <sys/stat.h>
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <istream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <streambuf>

#include "MeshChunking.h"
#include "Tangents.h"
#include "core/Clock.h"
#include "core/MappedFile.h"
#include "core/PathConfinement.h"
#include "core/QuotedText.h"

namespace td {

namespace {

double msSince(int64_t startNs) { return double(monotonicNs() - startNs) / 1e6; }

std::string folderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

bool fileExists(const std::string& path) {
  struct stat st{};
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// tinyobjloader reads through an istream; this one reads the mapped file in place, and lets
// the callbacks see where the parser is (for line numbers and the lines the callback API
// skips, like `s`) and stop it early on an error. tinyobjloader copies each whole line into a
// std::string before parsing it, so lines are bounded: the get area is at most `maxLine` + 1
// bytes and ends just after a line break ('\n', or '\r' for old Mac files), so no line in it
// is longer; a stretch of `maxLine` + 1 bytes without a break stops the parse, and
// overlongLine() says where that line starts. One window covers many lines: the bound costs
// a backward scan per window, not a call per line.
class MemoryStreambuf : public std::streambuf {
 public:
  MemoryStreambuf(const char* begin, size_t size, size_t maxLine)
      : end_(begin + size), maxLine_(maxLine) {
    char* b = const_cast<char*>(begin);  // read-only: std::streambuf only reads the get area
    setg(b, b, b);
  }
  const char* position() const { return gptr(); }
  void stop() {
    stopped_ = true;
    char* e = const_cast<char*>(end_);
    setg(e, e, e);
  }
  const char* overlongLine() const { return overlong_; }

 protected:
  int_type underflow() override {
    const char* from = gptr();
    if (stopped_ || from >= end_) return traits_type::eof();
    const char* windowEnd = end_;  // the rest is no longer than a line may be
    if (size_t(end_ - from) > maxLine_) {
      windowEnd = lastBreakAfter(from, from + maxLine_ + 1, '\n');
      if (!windowEnd) windowEnd = lastBreakAfter(from, from + maxLine_ + 1, '\r');
      if (!windowEnd) {
        overlong_ = from;
        stop();
        return traits_type::eof();
      }
    }
    setg(const_cast<char*>(from), const_cast<char*>(from), const_cast<char*>(windowEnd));
    return traits_type::to_int_type(*from);
  }

 private:
  // Just after the last `c` in [from, to), or null.
  static const char* lastBreakAfter(const char* from, const char* to, char c) {
    for (const char* p = to; p > from; --p)
      if (p[-1] == c) return p;
    return nullptr;
  }

  const char* end_;
  size_t maxLine_;
  bool stopped_ = false;
  const char* overlong_ = nullptr;
};

// A unique vertex: indices into the file's arrays. vn < -1 means "normal generated", with
// -2 - vn the smoothing key (faces share generated normals only within one key).
struct Corner {
  int32_t v, vt, vn;
};

struct ShapeBuild {
  std::string name;
  int material = -1;
  LargeVector<Corner> corners;
  LargeVector<uint32_t> indices;
  LargeVector<glm::vec3> normalSum;  // parallel to corners once any normal is generated
};

// A position's list of the vertices made from it (short: a corner of a voxel world has a few).
struct VertexLink {
  uint32_t shape, local;
  int32_t next;
};

constexpr uint32_t kDefaultSmoothing = 0;           // no `s` line yet: smooth
constexpr uint32_t kFacetBase = 0x40000000u;        // `s off`: a key per face

struct ObjParse {
  std::string path, folder;
  const char* begin = nullptr;
  size_t size = 0;
  MemoryStreambuf* buf = nullptr;
  ProgressThrottle* progress = nullptr;
  std::string error, warnings;

  LargeVector<glm::vec3> positions;
  LargeVector<glm::vec2> texcoords;
  LargeVector<glm::vec3> normals;
  LargeVector<uint8_t> normalUsable;  // per vn: finite and not zero length
  LargeVector<int32_t> head;          // per position: first VertexLink, -1 none
  LargeVector<VertexLink> links;

  std::vector<ShapeBuild> shapes;
  std::map<std::pair<uint32_t, int>, uint32_t> shapeIndex;  // (object serial, material)
  std::string objectName;
  uint32_t objectSerial = 0;
  size_t objectFirstShape = 0;  // the first shape of the current object
  const MappedFile* mapping = nullptr;  // to give parsed pages back (null: bytes in memory)
  struct SizeHint {
    size_t corners = 0, indices = 0;
  };
  std::map<int, SizeHint> sizeHint;  // per material: the biggest finished shape
  size_t released = 0;
  int material = -1;
  int32_t current = -1;  // index into shapes, -1: pick on next face

  std::vector<tinyobj::material_t> materials;
  std::vector<std::string> materialFolder;  // per material: the folder of its MTL file
  std::optional<PathConfinement> confinement;  // the OBJ's folder
  std::set<std::string> librariesRead;         // real paths of the MTL files read
  // Per texture path, what resolving it found: many materials naming one file resolve it once.
  struct TextureCheck {
    std::string outside;  // why it is refused; empty: inside
    bool exists = false;
  };
  std::map<std::string, TextureCheck> textureChecks;
  size_t maxLineBytes = 0;

  // One warning line (without its '\n'). Whatever it quotes from the file is quotedText():
  // at most kQuotedChars of it.
  void warn(const std::string& line) {
    warnings += line;
    warnings += '\n';
  }

  const char* scanned = nullptr;  // lines before this were looked at for `s`
  uint32_t smoothing = kDefaultSmoothing;
  uint32_t faceCounter = 0;
  ObjLoadReport report;

  // Line numbers for messages, counted on from the last one asked for: the parser only goes
  // forward, and counting from the start each time made a file with a warning on every line
  // (an unknown `usemtl` per line) quadratic: 80000 such lines took minutes.
  const char* countedTo = nullptr;
  size_t countedLines = 1;
  size_t lineOf(const char* at) {
    at = std::max(begin, std::min(at, begin + size));
    if (!countedTo || at < countedTo) {
      countedTo = begin;
      countedLines = 1;
    }
    countedLines += size_t(std::count(countedTo, at, '\n'));
    countedTo = at;
    return countedLines;
  }
  // The start of the line the parser just finished.
  const char* lastLineStart() const {
    const char* p = buf->position();
    if (p > begin) --p;  // the '\n' (or last byte)
    while (p > begin && p[-1] != '\n') --p;
    return p;
  }
  void fail(const std::string& message) {
    if (!error.empty()) return;
    error = withErrorId(ErrorId::ObjInvalid,
                        path + ":" + std::to_string(lineOf(lastLineStart())) + ": " + message);
    buf->stop();
  }

  // Applies the `s` lines between the previous face and this one (the callback API has no
  // callback for them).
  void scanSmoothing() {
    const char* end = buf->position();
    const char* p = scanned ? scanned : begin;
    while (p < end) {
      while (p < end && (*p == ' ' || *p == '\t')) ++p;
      const char* nl = static_cast<const char*>(std::memchr(p, '\n', size_t(end - p)));
      const char* lineEnd = nl ? nl : end;
      if (p + 1 < lineEnd && p[0] == 's' && (p[1] == ' ' || p[1] == '\t')) {
        const char* q = p + 2;
        while (q < lineEnd && (*q == ' ' || *q == '\t')) ++q;
        if (lineEnd - q >= 3 && std::strncmp(q, "off", 3) == 0) {
          smoothing = kFacetBase;
        } else {
          const long id = std::strtol(q, nullptr, 10);
          smoothing = id > 0 && id < long(kFacetBase) ? uint32_t(id) : kFacetBase;
        }
      }
      p = lineEnd + 1;
    }
    scanned = end;
  }

  uint32_t shapeFor() {
    if (current >= 0) return uint32_t(current);
    const auto key = std::make_pair(objectSerial, material);
    auto [it, inserted] = shapeIndex.try_emplace(key, uint32_t(shapes.size()));
    if (inserted) {
      ShapeBuild s;
      s.name = objectName;
      s.material = material;
      // Tiled models repeat their objects' sizes: reserving what the biggest earlier shape
      // of this material needed spares the growth copies (and their fresh pages).
      if (const auto h = sizeHint.find(material); h != sizeHint.end()) {
        s.corners.reserve(h->second.corners + h->second.corners / 8);
        s.indices.reserve(h->second.indices + h->second.indices / 8);
      }
      shapes.push_back(std::move(s));
    }
    current = int32_t(it->second);
    return it->second;
  }

  // A new `o`/`g` starts: the finished object's vertices can never be shared again (its shapes
  // are keyed by its serial), so their links go; the dedup table stays as small as one object.
  void startObject(std::string name) {
    for (size_t si = objectFirstShape; si < shapes.size(); ++si) {
      for (const Corner& c : shapes[si].corners) head[size_t(c.v)] = -1;
      SizeHint& h = sizeHint[shapes[si].material];
      h.corners = std::max(h.corners, shapes[si].corners.size());
      h.indices = std::max(h.indices, shapes[si].indices.size());
    }
    links.clear();
    objectFirstShape = shapes.size();
    ++objectSerial;
    objectName = std::move(name);
    current = -1;
  }

  uint32_t vertexFor(uint32_t shapeId, const Corner& c) {
    ShapeBuild& s = shapes[shapeId];
    for (int32_t l = head[size_t(c.v)]; l >= 0; l = links[size_t(l)].next) {
      const VertexLink& link = links[size_t(l)];
      if (link.shape != shapeId) continue;
      const Corner& o = s.corners[link.local];
      if (o.vt == c.vt && o.vn == c.vn) return link.local;
    }
    const uint32_t local = uint32_t(s.corners.size());
    s.corners.push_back(c);
    if (!s.normalSum.empty() || c.vn < -1) s.normalSum.resize(s.corners.size(), glm::vec3(0.0f));
    links.push_back({shapeId, local, head[size_t(c.v)]});
    head[size_t(c.v)] = int32_t(links.size() - 1);
    return local;
  }

  // Resolves a raw OBJ index (1-based, negative = relative; 0 = absent) against `count`.
  static bool resolve(int raw, size_t count, int32_t& out) {
    if (raw > 0) {
      out = raw - 1;
      return size_t(raw) <= count;
    }
    if (raw < 0) {
      out = int32_t(int64_t(count) + raw);
      return out >= 0;
    }
    out = -1;
    return true;
  }

  void face(const tinyobj::index_t* idx, int n) {
    if (!error.empty()) return;
    scanSmoothing();
    ++report.faces;
    ++faceCounter;
    if ((faceCounter & 0xFFF) == 0) {
      const size_t at = size_t(buf->position() - begin);
      if (progress) progress->report("parse", at, size);
      // The parser never looks back: parsed pages of a mapped file go back to the page cache.
      if (mapping && at > released + (size_t(32) << 20)) {
        released = at - (size_t(1) << 20);
        mapping->releaseBefore(released);
      }
    }
    if (n < 3) {
      ++report.droppedFaces;
      return;
    }
    if (hasOverlongNumber()) return fail("face index too large (more than 9 digits)");
    corners_.resize(size_t(n));
    for (int i = 0; i < n; ++i) {
      Corner& c = corners_[size_t(i)];
      if (idx[i].vertex_index == 0) return fail(cornerWithoutIndex(i));
      if (!resolve(idx[i].vertex_index, positions.size(), c.v))
        return fail("face vertex index " + std::to_string(idx[i].vertex_index) +
                    " is out of range (the file has " + std::to_string(positions.size()) +
                    " vertices so far)");
      // A missing uv or normal can be made up; a missing position cannot. So out-of-range
      // vt/vn indices are repaired (uv 0, generated normal), counted and warned about once.
      if (!resolve(idx[i].texcoord_index, texcoords.size(), c.vt)) {
        badIndex("texcoord", idx[i].texcoord_index, texcoords.size());
        c.vt = -1;
      }
      if (!resolve(idx[i].normal_index, normals.size(), c.vn)) {
        badIndex("normal", idx[i].normal_index, normals.size());
        c.vn = -1;
      }
      if (c.vn >= 0 && !normalUsable[size_t(c.vn)]) {
        ++brokenNormalCorners_;
        c.vn = -1;
      }
      if (c.vn < 0) {
        const uint32_t key = smoothing == kFacetBase ? kFacetBase + (faceCounter & 0x3FFFFFFF)
                                                     : smoothing;
        c.vn = -2 - int32_t(key & 0x7FFFFFFF);
      }
    }
    const uint32_t shapeId = shapeFor();
    ids_.assign(size_t(n), UINT32_MAX);
    for (int c = 1; c + 1 < n; ++c) {
      const int tri[3] = {0, c, c + 1};
      const glm::vec3& a = positions[size_t(corners_[0].v)];
      const glm::vec3& b = positions[size_t(corners_[size_t(c)].v)];
      const glm::vec3& d = positions[size_t(corners_[size_t(c + 1)].v)];
      const glm::vec3 normal = glm::cross(b - a, d - a);  // |normal| = twice the area
      const float area2 = glm::length(normal);
      if (!(area2 > 0.0f) || !std::isfinite(area2)) {
        ++report.degenerateTriangles;
        continue;
      }
      ShapeBuild& s = shapes[shapeId];
      for (int k : tri) {
        uint32_t& id = ids_[size_t(k)];
        if (id == UINT32_MAX) id = vertexFor(shapeId, corners_[size_t(k)]);
        s.indices.push_back(id);
        if (corners_[size_t(k)].vn < -1) s.normalSum[id] += normal;  // area weighted
      }
    }
  }

  // tinyobjloader reads indices with atoi, which gives 0 for a word: "f a b c" reaches here as
  // three zeros. The message names the corner as the file wrote it.
  std::string cornerWithoutIndex(int corner) const {
    const char* p = lastLineStart();
    const char* end = buf->position();
    const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
    while (p < end && space(*p)) ++p;
    if (p < end && *p == 'f') ++p;  // the statement
    std::string_view token;
    for (int i = 0; i <= corner && p < end; ++i) {
      while (p < end && space(*p)) ++p;
      const char* start = p;
      while (p < end && !space(*p)) ++p;
      token = std::string_view(start, size_t(p - start));
    }
    const std::string_view v = token.substr(0, token.find('/'));
    const bool zero = !v.empty() && v.find_first_not_of("-+0") == std::string_view::npos;
    if (zero) return "face vertex index 0 (OBJ indices start at 1)";
    return "face corner " + std::to_string(corner + 1) + " is " + quotedText(token) +
           ", not a vertex index (expected v, v/vt, v//vn or v/vt/vn with integers)";
  }

  // tinyobjloader reads indices with atoi, which wraps silently past int's range (so
  // 99999999999 could become a valid -1); a run of 10+ digits on the face line is refused.
  bool hasOverlongNumber() const {
    int run = 0;
    for (const char* q = lastLineStart(); q < buf->position(); ++q) {
      run = (*q >= '0' && *q <= '9') ? run + 1 : 0;
      if (run >= 10) return true;
    }
    return false;
  }

  void badIndex(const char* what, int raw, size_t count) {
    ++report.badAttributeIndices;
    if (report.badAttributeIndices > 1) return;
    warn(path + ":" + std::to_string(lineOf(lastLineStart())) + ": face " + what + " index " +
         std::to_string(raw) + " is out of range (the file has " + std::to_string(count) +
         " so far); treated as absent (this and any later ones)");
  }

  std::vector<Corner> corners_;
  std::vector<uint32_t> ids_;
  size_t brokenNormalCorners_ = 0;
};

// Reads the MTL files an OBJ names, through the engine's one checked way to open a file
// (MappedFile: regular files only, never blocking, size bounded by file.mtl-bytes), each at
// most once, inside the OBJ's folder (PathConfinement), with lines bounded as the OBJ's are;
// and records which file each material came from, so textures resolve against its folder.
class RecordingMaterialReader : public tinyobj::MaterialReader {
 public:
  explicit RecordingMaterialReader(ObjParse& p) : p_(p) {}
  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* map, std::string* warn,
                  std::string* err) override {
    if (err) err->clear();
    // An absolute name is that file (then refused as outside, unless outside paths are allowed).
    const std::string file = !name.empty() && name[0] == '/' ? name : p_.folder + name;
    std::string why;
    if (!p_.confinement->allows(file, why)) {
      p_.warn(p_.path + ": mtllib " + why + "; its materials use the default");
      return false;
    }
    std::error_code ec;
    const std::string real = std::filesystem::weakly_canonical(file, ec).string();
    // Named again (or by another spelling of the same path): read already. True, so
    // tinyobjloader counts the library as found; nothing new is added.
    if (p_.librariesRead.count(real)) return true;
    if (int64_t(p_.librariesRead.size()) >= inputLimits().materialLibraries) {
      p_.warn(p_.path + ": mtllib " + quotedText(file) + ": not read, the model has read " +
              std::to_string(p_.librariesRead.size()) + " material libraries, " +
              overLimit(&InputLimits::materialLibraries) + " [" +
              std::string(errorIdName(ErrorId::InputLimit)) + "]");
      return false;
    }
    std::string cause;
    const std::shared_ptr<const MappedFile> mapped =
        MappedFile::open(file, cause, false, &InputLimits::mtlFileBytes);
    if (!mapped) {
      if (cause.rfind(file + ": ", 0) == 0) cause.erase(0, file.size() + 2);
      p_.warn(file + ": cannot read the material library (" + cause +
              "); its materials use the default");
      return false;
    }
    p_.librariesRead.insert(real);
    const size_t before = materials->size();
    MemoryStreambuf text(reinterpret_cast<const char*>(mapped->data()), mapped->size(), p_.maxLineBytes);
    std::istream in(&text);
    std::string w, e;
    tinyobj::LoadMtl(map, materials, &in, &w, &e);
    if (text.overlongLine())
      p_.warn(file + ": a line longer than " + std::to_string(p_.maxLineBytes) +
              " bytes (obj.line-bytes); the materials after it are not read [" +
              std::string(errorIdName(ErrorId::ObjLineTooLong)) + "]");
    if (!w.empty()) p_.warn(file + ": " + trim(w));
    if (!e.empty() && warn) *warn += e;
    for (size_t i = before; i < materials->size(); ++i) p_.materialFolder.push_back(folderOf(file));
    return true;
  }

 private:
  // tinyobjloader's notes quote the file's words: each cut to kQuotedChars, one line.
  static std::string trim(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    std::string out;
    size_t from = 0;
    while (from <= s.size()) {
      size_t nl = s.find('\n', from);
      if (nl == std::string::npos) nl = s.size();
      const std::string_view part(s.data() + from, nl - from);
      if (!part.empty()) {
        if (!out.empty()) out += ' ';
        out += part.size() > kQuotedChars ? quotedText(part) : std::string(part);
      }
      from = nl + 1;
    }
    return out;
  }
  ObjParse& p_;
};

// Carves the GPU-ready bytes of all pieces out of a few big blobs: blocks this size get huge
// pages, so writing the output costs one page fault per 2 MiB instead of one per 4 KiB (first
// touch of fresh memory is what a load spends most of its system time on). The untouched
// tail of the last blob is never made resident.
class BlobArena {
 public:
  BlobArena(PackedMesh& mesh, size_t expected) : mesh_(mesh), next_(std::max<size_t>(expected, 1)) {}
  uint8_t* take(size_t bytes, size_t align) {
    used_ = (used_ + align - 1) / align * align;
    if (blob_ == kNone || used_ + bytes > mesh_.blobs[blob_].size()) {
      // By index, not pointer: the other arena appends to the same list. A moved blob keeps
      // its bytes where they are, so pieces already pointing into it stay valid.
      blob_ = mesh_.blobs.size();
      mesh_.blobs.emplace_back();
      mesh_.blobs.back().resize(std::max(next_, bytes));  // default-initialised: untouched
      next_ = std::max(next_ / 4, size_t(1) << 20);  // a rare overflow: smaller blobs
      used_ = 0;
    }
    uint8_t* p = mesh_.blobs[blob_].data() + used_;
    used_ += bytes;
    return p;
  }

 private:
  static constexpr size_t kNone = size_t(-1);
  PackedMesh& mesh_;
  size_t blob_ = kNone;
  size_t used_ = 0, next_;
};

ObjMaterial toObjMaterial(const tinyobj::material_t& t, const std::string& folder, ObjParse& p) {
  ObjMaterial om;
  om.name = t.name;
  om.ambient = {t.ambient[0], t.ambient[1], t.ambient[2]};
  om.diffuse = {t.diffuse[0], t.diffuse[1], t.diffuse[2]};
  om.specular = {t.specular[0], t.specular[1], t.specular[2]};
  om.shininess = t.shininess;
  om.opacity = t.dissolve;
  // A texture outside the OBJ's folder keeps its path, for the warning and the cache, and is
  // marked refused: the scene shows the placeholder without reading it.
  auto resolveTexture = [&](const std::string& name, bool& refused) {
    if (name.empty()) return std::string();
    const std::string path = name[0] == '/' ? name : folder + name;
    auto [it, fresh] = p.textureChecks.try_emplace(path);
    ObjParse::TextureCheck& check = it->second;
    if (fresh && p.confinement->allows(path, check.outside)) {
      check.outside.clear();
      check.exists = fileExists(path);
    }
    if (!check.outside.empty()) {
      refused = true;
      p.warn(p.path + ": material " + quotedText(t.name) + ": texture " + check.outside +
             " (the placeholder is used)");
    } else if (!check.exists) {
      p.warn(p.path + ": material " + quotedText(t.name) + ": texture " + quotedText(path) +
             " not found (the placeholder is used)");
    }
    return path;
  };
  om.diffuseMap = resolveTexture(t.diffuse_texname, om.diffuseMapRefused);
  om.bumpMap = resolveTexture(t.bump_texname.empty() ? t.normal_texname : t.bump_texname,
                              om.bumpMapRefused);
  return om;
}

}  // namespace

bool loadObjBytes(const char* data, size_t size, const std::string& path,
                  const ObjLoadOptions& options, PackedMesh& out, std::string& error,
                  ObjLoadReport* reportOut, const std::string* materialText,
                  const MappedFile* mapping);

bool loadObjPacked(const std::string& path, const ObjLoadOptions& options, PackedMesh& out,
                   std::string& error, ObjLoadReport* reportOut) {
  const int64_t start = monotonicNs();
  // Not prefaulted: the parse reads it once, front to back, and gives pages back as it goes.
  std::shared_ptr<const MappedFile> file =
      MappedFile::open(path, error, false, &InputLimits::objFileBytes);
  if (!file) return false;
  const double readMs = msSince(start);
  ObjLoadReport report;
  if (!loadObjBytes(reinterpret_cast<const char*>(file->data()), file->size(), path, options,
                    out, error, &report, nullptr, file.get()))
    return false;
  report.readMs = readMs;
  report.milliseconds = msSince(start);
  if (reportOut) *reportOut = report;
  return true;
}

bool loadObjFromMemory(const char* data, size_t size, const std::string& path,
                       const ObjLoadOptions& options, PackedMesh& out, std::string& error,
                       ObjLoadReport* reportOut, const std::string* materialText) {
  return loadObjBytes(data, size, path, options, out, error, reportOut, materialText, nullptr);
}

bool loadObjBytes(const char* data, size_t size, const std::string& path,
                  const ObjLoadOptions& options, PackedMesh& out, std::string& error,
                  ObjLoadReport* reportOut, const std::string* materialText,
                  const MappedFile* mapping) {
  const int64_t start = monotonicNs();
  ObjParse p;
  p.mapping = mapping;
  p.path = path;
  p.folder = folderOf(path);
  p.report.file = path;
  p.report.bytes = size;
  p.confinement.emplace(p.folder, options.allowOutsidePaths);
  p.maxLineBytes = options.maxLineBytes;
  p.begin = data;
  p.size = size;
  if (std::memchr(p.begin, '\0', std::min<size_t>(p.size, 4096))) {
    error = withErrorId(ErrorId::ObjInvalid, path + ": not a text OBJ file (it has NUL bytes)");
    return false;
  }
  ProgressThrottle progress(options.progress);
  p.progress = &progress;
  // Rough reservations (a voxel-world OBJ spends ~60 bytes per position) keep reallocation
  // copies out of the hot path without over-committing for small files.
  p.positions.reserve(p.size / 48);
  p.head.reserve(p.size / 48);

  MemoryStreambuf buf(p.begin, p.size, options.maxLineBytes);
  p.buf = &buf;
  std::istream in(&buf);
  tinyobj::callback_t cb;
  cb.vertex_cb = [](void* u, tinyobj::real_t x, tinyobj::real_t y, tinyobj::real_t z,
                    tinyobj::real_t) {
    auto& q = *static_cast<ObjParse*>(u);
    if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))) ++q.report.nonFinitePositions;
    q.positions.emplace_back(x, y, z);
    q.head.push_back(-1);
  };
  cb.texcoord_cb = [](void* u, tinyobj::real_t x, tinyobj::real_t y, tinyobj::real_t) {
    auto& q = *static_cast<ObjParse*>(u);
    q.texcoords.emplace_back(std::isfinite(x) ? x : 0.0f, std::isfinite(y) ? y : 0.0f);
  };
  cb.normal_cb = [](void* u, tinyobj::real_t x, tinyobj::real_t y, tinyobj::real_t z) {
    auto& q = *static_cast<ObjParse*>(u);
    const glm::vec3 n(x, y, z);
    const float len = glm::length(n);
    const bool usable = std::isfinite(len) && len > 1e-20f;
    q.normals.push_back(usable ? n / len : glm::vec3(0.0f));
    q.normalUsable.push_back(usable ? 1 : 0);
  };
  cb.index_cb = [](void* u, tinyobj::index_t* idx, int n) {
    static_cast<ObjParse*>(u)->face(idx, n);
  };
  cb.usemtl_cb = [](void* u, const char* name, int id) {
    auto& q = *static_cast<ObjParse*>(u);
    if (id < 0 && q.error.empty())
      q.warn(q.path + ":" + std::to_string(q.lineOf(q.lastLineStart())) + ": usemtl " +
             quotedText(name) + ": no such material in the MTL files; the default is used");
    q.material = id;
    q.current = -1;
  };
  cb.mtllib_cb = [](void* u, const tinyobj::material_t* m, int n) {
    auto& q = *static_cast<ObjParse*>(u);
    // tinyobjloader passes every material read so far, on every `mtllib` line, even one naming
    // a library it read before: only the new ones are copied, or a million such lines would
    // copy the whole list a million times.
    if (size_t(n) > q.materials.size()) q.materials.insert(q.materials.end(), m + q.materials.size(), m + n);
  };
  cb.group_cb = [](void* u, const char** names, int n) {
    auto& q = *static_cast<ObjParse*>(u);
    q.startObject(n > 0 && names && names[0] ? names[0] : q.objectName);
  };
  cb.object_cb = [](void* u, const char* name) {
    static_cast<ObjParse*>(u)->startObject(name ? name : "");
  };
  RecordingMaterialReader fileReader(p);
  std::istringstream materialStream(materialText ? *materialText : std::string());
  tinyobj::MaterialStreamReader streamReader(materialStream);
  tinyobj::MaterialReader* mtlReader = &fileReader;
  if (materialText) mtlReader = &streamReader;
  std::string warn, err;
  const int64_t parseStart = monotonicNs();
  tinyobj::LoadObjWithCallback(in, cb, &p, mtlReader, &warn, &err);
  p.report.parseMs = msSince(parseStart);
  if (mapping) mapping->releaseBefore(size);  // the text is parsed: its pages can go
  if (const char* line = buf.overlongLine()) {
    error = withErrorId(ErrorId::ObjLineTooLong,
                        path + ":" + std::to_string(p.lineOf(line)) + ": a line longer than " +
                            std::to_string(options.maxLineBytes) +
                            " bytes (ObjLoadOptions::maxLineBytes): not an OBJ file, or a corrupt one");
    return false;
  }
  if (!p.error.empty()) {
    error = p.error;
    return false;
  }
  progress.report("parse", p.size, p.size);
  if (!err.empty()) p.warn(path + ": " + quotedText(err, kQuotedChars * 4));
  releaseMemory(p.head);
  releaseMemory(p.links);

  ObjLoadReport& rep = p.report;
  rep.positions = p.positions.size();
  rep.texcoords = p.texcoords.size();
  rep.normals = p.normals.size();
  size_t triangles = 0;
  for (const ShapeBuild& s : p.shapes) triangles += s.indices.size() / 3;
  if (triangles == 0) {
    error = withErrorId(ErrorId::ObjInvalid, path + ": no triangles (the file has " +
                                                 std::to_string(rep.positions) + " vertices, " +
                                                 std::to_string(rep.faces) + " faces and none usable)");
    return false;
  }

  // Materials (with textures resolved against their MTL's folder).
  PackedMesh mesh;
  mesh.encoding = options.encoding;
  for (size_t i = 0; i < p.materials.size(); ++i) {
    const std::string folder = i < p.materialFolder.size() ? p.materialFolder[i] : p.folder;
    mesh.materials.push_back(toObjMaterial(p.materials[i], folder, p));
  }

  // Per shape: bounds, generated normals, chunks.
  const int64_t buildStart = monotonicNs();
  std::vector<Bounds> shapeBounds(p.shapes.size());
  Bounds all;
  for (size_t si = 0; si < p.shapes.size(); ++si) {
    ShapeBuild& s = p.shapes[si];
    for (const Corner& c : s.corners) shapeBounds[si].expand(p.positions[size_t(c.v)]);
    all.expand(shapeBounds[si]);
    for (size_t i = 0; i < s.normalSum.size(); ++i) {
      if (s.corners[i].vn >= -1) continue;
      ++rep.generatedNormals;
      const float len = glm::length(s.normalSum[i]);
      s.normalSum[i] = len > 0.0f && std::isfinite(len) ? s.normalSum[i] / len : glm::vec3(0, 1, 0);
    }
  }
  rep.repairedNormals = p.brokenNormalCorners_;
  rep.buildMs = msSince(buildStart);
  if (options.encoding == VertexEncoding::Compact) mesh.grid = positionGridFor(all);

  const int64_t packStart = monotonicNs();
  double chunkMs = 0;
  // Blob sizes: every vertex at the widest stride the mesh can use, plus 2% for vertices
  // duplicated where pieces meet; 16-bit indices.
  size_t expectVertices = 0, expectIndices = 0, maxCorners = 0;
  for (const ShapeBuild& s : p.shapes) {
    expectVertices += s.corners.size();
    expectIndices += s.indices.size();
    maxCorners = std::max(maxCorners, s.corners.size());
  }
  BlobArena vertexArena(mesh, (expectVertices + expectVertices / 50 + 4096) *
                                  VertexFormat::make(options.encoding, true, true).stride);
  BlobArena indexArena(mesh, expectIndices * 2 + 4096);
  TriangleSortScratch sortScratch;
  LargeVector<uint32_t> stamp(maxCorners, UINT32_MAX), local(maxCorners);
  uint32_t stampBase = 0;  // stamps of earlier shapes are below it: no reset between shapes
  for (size_t si = 0; si < p.shapes.size(); ++si) {
    ShapeBuild& s = p.shapes[si];
    if (s.indices.empty()) continue;
    const int materialIndex =
        s.material >= 0 && size_t(s.material) < mesh.materials.size() ? s.material : -1;
    const bool tangents =
        options.tangentsForAll ||
        (materialIndex >= 0 && !mesh.materials[size_t(materialIndex)].bumpMap.empty());
    bool uvInUnit = true;
    for (const Corner& c : s.corners) {
      if (c.vt < 0) continue;
      const glm::vec2 t = p.texcoords[size_t(c.vt)];
      uvInUnit = uvInUnit && t.x >= 0.0f && t.x <= 1.0f && t.y >= 0.0f && t.y <= 1.0f;
    }
    const VertexFormat format = VertexFormat::make(options.encoding, tangents, !uvInUnit);
    auto normalOf = [&](size_t i) {
      const Corner& c = s.corners[i];
      return c.vn >= 0 ? p.normals[size_t(c.vn)] : s.normalSum[i];
    };
    auto uvOf = [&](const Corner& c) {
      return c.vt >= 0 ? p.texcoords[size_t(c.vt)] : glm::vec2(0.0f);
    };
    auto positionOf = [&](uint32_t v) -> const glm::vec3& { return p.positions[size_t(s.corners[v].v)]; };
    // Tangents need the whole shape's triangles; computed once, before the split.
    MeshShape withTangents;
    if (tangents) {
      withTangents.vertices.resize(s.corners.size());
      for (size_t i = 0; i < s.corners.size(); ++i) {
        withTangents.vertices[i].position = positionOf(uint32_t(i));
        withTangents.vertices[i].normal = normalOf(i);
        withTangents.vertices[i].uv = uvOf(s.corners[i]);
      }
      withTangents.indices.assign(s.indices.begin(), s.indices.end());
      generateTangents(withTangents);
    }
    auto writeShapeVertex = [&](uint8_t* dst, uint32_t v) {
      if (tangents) {
        const Vertex& x = withTangents.vertices[v];
        writeVertex(dst, format, mesh.grid, x.position, x.normal, x.uv, x.tangent);
      } else {
        writeVertex(dst, format, mesh.grid, positionOf(v), normalOf(v), uvOf(s.corners[v]),
                    glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
      }
    };

    // GPU pieces: at most 65535 vertices (so 16-bit indices, which WebGL2 draws without an
    // extension and which halve the index memory) and at most chunkTriangles triangles, cut
    // from the triangles in spatial order so each piece is compact and can be culled.
    const int64_t chunkStart = monotonicNs();
    const size_t triangles = s.indices.size() / 3;
    const bool split = s.corners.size() > 65535 || triangles > options.chunkTriangles;
    const uint32_t cullTriangles = std::max<uint32_t>(options.cullTriangles, 1);
    if (split || triangles > cullTriangles) {
      sortScratch.centroids.resize(triangles);
      for (size_t t = 0; t < triangles; ++t)
        sortScratch.centroids[t] = (positionOf(s.indices[3 * t]) + positionOf(s.indices[3 * t + 1]) +
                                    positionOf(s.indices[3 * t + 2])) / 3.0f;
      sortTrianglesSpatially(s.indices, sortScratch);
    }
    chunkMs += msSince(chunkStart);
    const uint32_t maxTriangles = std::max<uint32_t>(options.chunkTriangles, 1);
    std::vector<uint32_t> pieceVertices;
    std::vector<uint16_t> pieceIndices;
    size_t t = 0;
    for (uint32_t pieceNumber = 0; t < triangles; ++pieceNumber) {
      const uint32_t piece = stampBase++;
      pieceVertices.clear();
      pieceIndices.clear();
      if (!split) {
        pieceVertices.resize(s.corners.size());
        for (size_t i = 0; i < pieceVertices.size(); ++i) pieceVertices[i] = uint32_t(i);
        pieceIndices.assign(s.indices.begin(), s.indices.end());
        t = triangles;
      } else {
        for (const size_t first = t; t < triangles && t - first < maxTriangles; ++t) {
          int fresh = 0;
          for (int k = 0; k < 3; ++k) {
            const uint32_t v = s.indices[3 * t + size_t(k)];
            if (stamp[v] != piece) {
              // Count each new vertex once even when a triangle repeats it.
              bool seen = false;
              for (int j = 0; j < k; ++j) seen = seen || s.indices[3 * t + size_t(j)] == v;
              fresh += seen ? 0 : 1;
            }
          }
          if (pieceVertices.size() + size_t(fresh) > 65535) break;
          for (int k = 0; k < 3; ++k) {
            const uint32_t v = s.indices[3 * t + size_t(k)];
            if (stamp[v] != piece) {
              stamp[v] = piece;
              local[v] = uint32_t(pieceVertices.size());
              pieceVertices.push_back(v);
            }
            pieceIndices.push_back(uint16_t(local[v]));
          }
        }
      }
      PackedShape ps;
      ps.name = split && pieceNumber > 0 ? s.name + "#" + std::to_string(pieceNumber) : s.name;
      ps.materialIndex = materialIndex;
      ps.format = format;
      ps.vertexCount = uint32_t(pieceVertices.size());
      uint8_t* vbytes = vertexArena.take(size_t(ps.vertexCount) * format.stride, 16);
      for (size_t i = 0; i < pieceVertices.size(); ++i) {
        writeShapeVertex(vbytes + i * format.stride, pieceVertices[i]);
        ps.bounds.expand(positionOf(pieceVertices[i]));
      }
      ps.indexSize = 2;
      ps.indexCount = uint32_t(pieceIndices.size());
      uint8_t* ibytes = indexArena.take(pieceIndices.size() * 2, 4);
      std::memcpy(ibytes, pieceIndices.data(), pieceIndices.size() * 2);
      // Culling chunks: runs of the piece's triangles, in spatial order, so each is compact.
      const size_t pieceTriangles = pieceIndices.size() / 3;
      if (pieceTriangles <= cullTriangles) {
        ps.chunks.push_back({0, ps.indexCount, ps.bounds});
      } else {
        for (size_t first = 0; first < pieceTriangles; first += cullTriangles) {
          const size_t n = std::min<size_t>(cullTriangles, pieceTriangles - first);
          MeshChunk c{uint32_t(3 * first), uint32_t(3 * n), {}};
          for (size_t i = 3 * first; i < 3 * (first + n); ++i)
            c.bounds.expand(positionOf(pieceVertices[pieceIndices[i]]));
          ps.chunks.push_back(c);
        }
      }
      ps.vertices = vbytes;
      ps.indices = ibytes;
      rep.vertices += ps.vertexCount;
      rep.triangles += ps.triangleCount();
      rep.chunks += ps.chunks.size();
      mesh.shapes.push_back(std::move(ps));
    }
    // This shape's build data is no longer needed: free it now to keep the peak low.
    releaseMemory(s.corners);
    releaseMemory(s.indices);
    releaseMemory(s.normalSum);
    progress.report("build", si + 1, p.shapes.size(), "shapes");
  }
  rep.chunkMs = chunkMs;
  rep.packMs = msSince(packStart) - chunkMs;
  rep.shapes = mesh.shapes.size();
  rep.materials = mesh.materials.size();
  rep.gpuBytes = mesh.gpuBytes();
  rep.encoding = encodingName(options.encoding);
  rep.warnings = p.warnings;
  if (!warn.empty()) {
    // tinyobjloader's own notes (unknown statements and the like), once, under the file.
    std::string w = warn;
    while (!w.empty() && w.back() == '\n') w.pop_back();
    if (!w.empty()) rep.warnings += path + ": " + w + "\n";
  }
  rep.milliseconds = msSince(start);
  out = std::move(mesh);
  if (reportOut) *reportOut = rep;
  return true;
}

bool loadObj(const std::string& path, MeshData& out, std::string& error, ObjLoadReport* report,
             std::vector<ObjMaterial>* materials) {
  ObjLoadOptions options;
  options.tangentsForAll = true;
  options.chunkTriangles = UINT32_MAX;
  options.cullTriangles = UINT32_MAX;  // unpacked: the file's triangle order, one chunk per shape
  PackedMesh packed;
  if (!loadObjPacked(path, options, packed, error, report)) return false;
  out = unpackMesh(packed);
  if (materials) *materials = packed.materials;
  return true;
}

}  // namespace td
