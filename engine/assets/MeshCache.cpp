#include "MeshCache.h"
#include "core/ErrorId.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <map>
#include <type_traits>

#include "core/AtomicFile.h"
#include "core/Checksum.h"
#include "core/Clock.h"
#include "core/MappedFile.h"
#include "core/PathConfinement.h"

namespace td {

namespace {

// On-disk records: fixed-size, little-endian, trivially copyable (read with memcpy, never by
// casting pointers into the file, so alignment and strict aliasing are not an issue).
constexpr char kMagic[8] = {'T', 'D', 'M', 'E', 'S', 'H', '\r', '\n'};  // \r\n: catches text-mode mangling
constexpr uint32_t kEndianTag = 0x01020304u;
constexpr size_t kAlign = 64;

struct Header {
  char magic[8];
  uint32_t version, endianTag, headerSize, sectionCount;
  uint64_t fileSize, tableOffset, payloadChecksum, headerChecksum, reserved;
};
static_assert(sizeof(Header) == 64);

enum SectionKind : uint32_t {
  kInfo = 1, kMaterials = 2, kShapes = 3, kChunks = 4, kVertices = 5, kIndices = 6, kStrings = 7
};
struct Section {
  uint32_t kind, reserved;
  uint64_t offset, size, count;
};
static_assert(sizeof(Section) == 32);

struct StringRef {
  uint32_t offset, length;
};

// The mesh as a whole and the counts of the parse that made it.
struct InfoRecord {
  uint32_t encoding, shapeCount;
  float gridOffset[3], gridStep;
  uint64_t sourceBytes;
  uint64_t positions, texcoords, normals, faces, droppedFaces, degenerateTriangles,
      generatedNormals, repairedNormals, nonFinitePositions, badAttributeIndices;
  StringRef sourceFile, warnings;
};

struct MaterialRecord {
  StringRef name, diffuseMap, bumpMap;
  float ambient[3], diffuse[3], specular[3], shininess, opacity;
};

struct ShapeRecord {
  StringRef name;
  int32_t materialIndex;
  uint32_t encoding, flags, stride;
  uint32_t vertexCount, indexSize, indexCount, firstChunk, chunkCount, reserved;
  uint64_t vertexOffset, indexOffset;  // bytes into their sections
  float bounds[6];
};
constexpr uint32_t kFlagTangents = 1, kFlagFloatUv = 2;

struct ChunkRecord {
  uint32_t firstIndex, indexCount;
  float bounds[6];
};
static_assert(std::is_trivially_copyable_v<ShapeRecord> && sizeof(ChunkRecord) == 32);

size_t alignUp(size_t n) { return (n + kAlign - 1) / kAlign * kAlign; }

void putBounds(float out[6], const Bounds& b) {
  std::memcpy(out, &b.min, 12);
  std::memcpy(out + 3, &b.max, 12);
}
Bounds getBounds(const float in[6]) {
  Bounds b;
  std::memcpy(&b.min, in, 12);
  std::memcpy(&b.max, in + 3, 12);
  return b;
}

class Strings {
 public:
  // `maxBytes`: a name or path is cut to what the reader accepts (cache.string-bytes), so a
  // cache made from an OBJ with a 1 MiB group name is still read back.
  StringRef add(const std::string& s, size_t maxBytes = SIZE_MAX) {
    size_t n = std::min(s.size(), maxBytes);
    while (n < s.size() && n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;
    StringRef r{uint32_t(bytes.size()), uint32_t(n)};
    bytes.append(s, 0, n);
    return r;
  }
  std::string bytes;
};

template <typename T>
void appendRecord(std::string& out, const T& r) {
  out.append(reinterpret_cast<const char*>(&r), sizeof(T));
}

std::string folderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

// Texture paths are stored relative to the cache's folder when they lie under it, so the
// cache keeps working when the folder moves or the program runs from elsewhere.
std::string relativeTo(const std::string& folder, const std::string& p) {
  if (!folder.empty() && p.rfind(folder, 0) == 0) return p.substr(folder.size());
  return p;
}
std::string resolveFrom(const std::string& folder, const std::string& p) {
  if (p.empty() || p[0] == '/') return p;
  return folder + p;
}

}  // namespace

bool writeMeshCache(const std::string& path, const PackedMesh& mesh, const ObjLoadReport& source,
                    std::string& error) {
  const std::string folder = folderOf(path);
  const size_t maxName = size_t(inputLimits().cacheStringBytes);
  Strings strings;
  std::string info, materials, shapes, chunks;

  InfoRecord ir{};
  ir.encoding = uint32_t(mesh.encoding);
  ir.shapeCount = uint32_t(mesh.shapes.size());
  std::memcpy(ir.gridOffset, &mesh.grid.offset, 12);
  ir.gridStep = mesh.grid.step;
  ir.sourceBytes = source.bytes;
  ir.positions = source.positions;
  ir.texcoords = source.texcoords;
  ir.normals = source.normals;
  ir.faces = source.faces;
  ir.droppedFaces = source.droppedFaces;
  ir.degenerateTriangles = source.degenerateTriangles;
  ir.generatedNormals = source.generatedNormals;
  ir.repairedNormals = source.repairedNormals;
  ir.nonFinitePositions = source.nonFinitePositions;
  ir.badAttributeIndices = source.badAttributeIndices;
  ir.sourceFile = strings.add(source.file);
  ir.warnings = strings.add(source.warnings);
  appendRecord(info, ir);

  for (const ObjMaterial& m : mesh.materials) {
    MaterialRecord r{};
    r.name = strings.add(m.name, maxName);
    r.diffuseMap = strings.add(relativeTo(folder, m.diffuseMap), maxName);
    r.bumpMap = strings.add(relativeTo(folder, m.bumpMap), maxName);
    std::memcpy(r.ambient, &m.ambient, 12);
    std::memcpy(r.diffuse, &m.diffuse, 12);
    std::memcpy(r.specular, &m.specular, 12);
    r.shininess = m.shininess;
    r.opacity = m.opacity;
    appendRecord(materials, r);
  }

  uint64_t vertexBytes = 0, indexBytes = 0;
  uint32_t chunkCount = 0;
  for (const PackedShape& s : mesh.shapes) {
    ShapeRecord r{};
    r.name = strings.add(s.name, maxName);
    r.materialIndex = s.materialIndex;
    r.encoding = uint32_t(s.format.encoding);
    r.flags = (s.format.tangents ? kFlagTangents : 0) | (s.format.floatUv ? kFlagFloatUv : 0);
    r.stride = s.format.stride;
    r.vertexCount = s.vertexCount;
    r.indexSize = s.indexSize;
    r.indexCount = s.indexCount;
    r.firstChunk = chunkCount;
    r.chunkCount = uint32_t(s.chunks.size());
    r.vertexOffset = vertexBytes;
    r.indexOffset = indexBytes;
    putBounds(r.bounds, s.bounds);
    appendRecord(shapes, r);
    for (const MeshChunk& c : s.chunks) {
      ChunkRecord cr{};
      cr.firstIndex = c.firstIndex;
      cr.indexCount = c.indexCount;
      putBounds(cr.bounds, c.bounds);
      appendRecord(chunks, cr);
    }
    chunkCount += uint32_t(s.chunks.size());
    vertexBytes += alignUp(size_t(s.vertexCount) * s.format.stride);
    indexBytes += alignUp(size_t(s.indexCount) * s.indexSize);
  }

  // Layout: header, section table, then each section at a 64-byte boundary.
  const std::string* small[] = {&info, &materials, &shapes, &chunks};
  const uint32_t smallKinds[] = {kInfo, kMaterials, kShapes, kChunks};
  std::vector<Section> table;
  uint64_t at = alignUp(sizeof(Header) + 7 * sizeof(Section));
  for (int i = 0; i < 4; ++i) {
    table.push_back({smallKinds[i], 0, at, small[i]->size(), 0});
    at = alignUp(at + small[i]->size());
  }
  table[1].count = mesh.materials.size();
  table[2].count = mesh.shapes.size();
  table[3].count = chunkCount;
  table.push_back({kStrings, 0, at, strings.bytes.size(), 0});
  at = alignUp(at + strings.bytes.size());
  table.push_back({kVertices, 0, at, vertexBytes, 0});
  at += vertexBytes;
  table.push_back({kIndices, 0, at, indexBytes, 0});
  at += indexBytes;

  // The payload checksum runs over everything after the header, in file order, as written.
  std::string head(size_t(table[0].offset), '\0');
  std::memcpy(head.data() + sizeof(Header), table.data(), table.size() * sizeof(Section));
  const std::string zeros(kAlign, '\0');
  std::vector<std::pair<const void*, size_t>> pieces;  // the payload, in order
  pieces.push_back({head.data() + sizeof(Header), head.size() - sizeof(Header)});
  for (int i = 0; i < 4; ++i) {
    pieces.push_back({small[i]->data(), small[i]->size()});
    pieces.push_back({zeros.data(), alignUp(small[i]->size()) - small[i]->size()});
  }
  pieces.push_back({strings.bytes.data(), strings.bytes.size()});
  pieces.push_back({zeros.data(), alignUp(strings.bytes.size()) - strings.bytes.size()});
  for (const PackedShape& s : mesh.shapes) {
    const size_t n = size_t(s.vertexCount) * s.format.stride;
    pieces.push_back({s.vertices, n});
    pieces.push_back({zeros.data(), alignUp(n) - n});
  }
  for (const PackedShape& s : mesh.shapes) {
    const size_t n = size_t(s.indexCount) * s.indexSize;
    pieces.push_back({s.indices, n});
    pieces.push_back({zeros.data(), alignUp(n) - n});
  }
  Checksum64 sum;
  for (const auto& [p, n] : pieces) sum.update(p, n);

  Header h{};
  std::memcpy(h.magic, kMagic, 8);
  h.version = kMeshCacheVersion;
  h.endianTag = kEndianTag;
  h.headerSize = sizeof(Header);
  h.sectionCount = uint32_t(table.size());
  h.fileSize = at;
  h.tableOffset = sizeof(Header);
  h.payloadChecksum = sum.finish();
  h.headerChecksum = checksum64(&h, offsetof(Header, headerChecksum));
  std::memcpy(head.data(), &h, sizeof(Header));

  AtomicFileWriter out(path);
  out.write(head.data(), sizeof(Header));
  for (const auto& [p, n] : pieces) out.write(p, n);
  return out.commit(error);
}

bool parseMeshCache(const uint8_t* data, size_t size, const std::string& name, PackedMesh& out,
                    std::string& error, ObjLoadReport* report, const MeshCacheReadOptions& options) {
  auto bad = [&](const std::string& why) {
    error = withErrorId(ErrorId::CacheInvalid, name + ": " + why);
    return false;
  };
  if (size < sizeof(Header)) return bad("not a Teardrop mesh cache (shorter than its header)");
  Header h;
  std::memcpy(&h, data, sizeof h);
  if (std::memcmp(h.magic, kMagic, 8) != 0) return bad("not a Teardrop mesh cache (wrong magic)");
  if (h.endianTag != kEndianTag)
    return bad("written on a machine of the other byte order (convert the OBJ again here)");
  if (h.version != kMeshCacheVersion)
    return bad("cache format version " + std::to_string(h.version) + ", this build reads " +
               std::to_string(kMeshCacheVersion) + " (convert the OBJ again)");
  if (checksum64(&h, offsetof(Header, headerChecksum)) != h.headerChecksum)
    return bad("header checksum mismatch (the file is damaged)");
  if (h.fileSize != size)
    return bad("truncated or extended: the header says " + std::to_string(h.fileSize) +
               " bytes, the file has " + std::to_string(size));
  if (h.headerSize != sizeof(Header) || h.sectionCount > 64 || h.tableOffset != sizeof(Header) ||
      h.tableOffset + uint64_t(h.sectionCount) * sizeof(Section) > size)
    return bad("bad section table");
  if (options.verifyChecksum &&
      checksum64(data + sizeof(Header), size - sizeof(Header)) != h.payloadChecksum)
    return bad("checksum mismatch (the file is damaged or was partly overwritten)");
  std::vector<Section> table(h.sectionCount);
  std::memcpy(table.data(), data + h.tableOffset, table.size() * sizeof(Section));
  const Section* sec[8] = {};
  for (const Section& s : table) {
    if (s.offset > size || s.size > size - s.offset) return bad("a section lies outside the file");
    if (s.kind >= 1 && s.kind <= 7) sec[s.kind] = &s;
  }
  for (uint32_t k = kInfo; k <= kStrings; ++k)
    if (!sec[k]) return bad("missing section " + std::to_string(k));
  const uint8_t* strings = data + sec[kStrings]->offset;
  const uint64_t stringsSize = sec[kStrings]->size;
  // Every record's strings are copied out (names and paths outlive the mapping), and records
  // may all point at one string: the copies, not the section, are what is bounded. Each
  // reference counts, before it is copied; the first string over a limit stops the reading.
  const InputLimits& limits = inputLimits();
  uint64_t stringBytesRead = 0;
  std::string stringsOver;  // the limit a string broke, for the error
  bool stringsOk = true;
  auto str = [&](const StringRef& r, bool nameOrPath = true) {
    if (!stringsOk) return std::string();
    if (uint64_t(r.offset) + r.length > stringsSize) {
      stringsOk = false;
      return std::string();
    }
    if (nameOrPath && int64_t(r.length) > limits.cacheStringBytes) {
      stringsOver = "a name or path of " + std::to_string(r.length) + " bytes is " +
                    overLimit(&InputLimits::cacheStringBytes);
    } else if (int64_t(r.length) > limits.cacheStringTotalBytes - int64_t(stringBytesRead)) {
      stringsOver = "the records' names and paths reach " +
                    std::to_string(stringBytesRead + r.length) + " bytes (each reference counted), " +
                    overLimit(&InputLimits::cacheStringTotalBytes);
    }
    if (!stringsOver.empty()) {
      stringsOk = false;
      return std::string();
    }
    stringBytesRead += r.length;
    return std::string(reinterpret_cast<const char*>(strings) + r.offset, r.length);
  };
  auto stringsFailed = [&]() {
    if (stringsOver.empty()) return bad("a name lies outside the string section");
    error = withErrorId(ErrorId::InputLimit, name + ": " + stringsOver);
    return false;
  };
  if (sec[kInfo]->size < sizeof(InfoRecord)) return bad("info section too small");
  InfoRecord ir;
  std::memcpy(&ir, data + sec[kInfo]->offset, sizeof ir);
  if (ir.encoding > 1) return bad("unknown vertex encoding " + std::to_string(ir.encoding));

  PackedMesh mesh;
  mesh.encoding = VertexEncoding(ir.encoding);
  std::memcpy(&mesh.grid.offset, ir.gridOffset, 12);
  mesh.grid.step = ir.gridStep;
  if (!(mesh.grid.step > 0.0f) || !std::isfinite(mesh.grid.step)) return bad("bad position grid");
  const std::string folder = folderOf(name);

  const uint64_t materialCount = sec[kMaterials]->count;
  if (materialCount > sec[kMaterials]->size / sizeof(MaterialRecord))
    return bad("material count larger than its section");
  // Each count is at most the file's size over its record's, so the sum cannot wrap.
  const uint64_t records = materialCount + std::min(sec[kShapes]->count, uint64_t(size)) +
                           std::min(sec[kChunks]->count, uint64_t(size));
  if (records > uint64_t(limits.cacheRecords)) {
    error = withErrorId(ErrorId::InputLimit, name + ": " + std::to_string(records) +
                                                 " materials, shapes and chunks is " +
                                                 overLimit(&InputLimits::cacheRecords));
    return false;
  }
  const PathConfinement confinement(folder, options.allowOutsidePaths, "the cache's folder");
  std::string refusedMaps;  // warnings, one per line
  std::map<std::string, bool> inside;  // each path resolved once, however many records name it
  auto confined = [&](const std::string& path, bool& refused) {
    if (path.empty()) return path;
    auto [it, fresh] = inside.try_emplace(path, true);
    std::string why;
    if (fresh && !confinement.allows(path, why)) {
      it->second = false;
      refusedMaps += name + ": texture " + why + " (the placeholder is used)\n";
    }
    refused = !it->second;
    return path;
  };
  for (uint64_t i = 0; i < materialCount; ++i) {
    MaterialRecord r;
    std::memcpy(&r, data + sec[kMaterials]->offset + i * sizeof r, sizeof r);
    ObjMaterial m;
    m.name = str(r.name);
    m.diffuseMap = confined(resolveFrom(folder, str(r.diffuseMap)), m.diffuseMapRefused);
    m.bumpMap = confined(resolveFrom(folder, str(r.bumpMap)), m.bumpMapRefused);
    if (!stringsOk) return stringsFailed();
    std::memcpy(&m.ambient, r.ambient, 12);
    std::memcpy(&m.diffuse, r.diffuse, 12);
    std::memcpy(&m.specular, r.specular, 12);
    m.shininess = r.shininess;
    m.opacity = r.opacity;
    mesh.materials.push_back(std::move(m));
  }

  const uint64_t shapeCount = sec[kShapes]->count, chunkCount = sec[kChunks]->count;
  if (shapeCount != ir.shapeCount || shapeCount > sec[kShapes]->size / sizeof(ShapeRecord))
    return bad("shape count does not match its section");
  if (chunkCount > sec[kChunks]->size / sizeof(ChunkRecord))
    return bad("chunk count larger than its section");
  const uint8_t* vertices = data + sec[kVertices]->offset;
  const uint8_t* indices = data + sec[kIndices]->offset;
  for (uint64_t i = 0; i < shapeCount; ++i) {
    ShapeRecord r;
    std::memcpy(&r, data + sec[kShapes]->offset + i * sizeof r, sizeof r);
    const std::string where = "shape " + std::to_string(i);
    if (r.encoding != ir.encoding) return bad(where + ": encoding differs from the mesh's");
    PackedShape s;
    s.name = str(r.name);
    if (!stringsOk) return stringsFailed();
    s.format = VertexFormat::make(VertexEncoding(r.encoding), r.flags & kFlagTangents,
                                  r.flags & kFlagFloatUv);
    if (s.format.stride != r.stride) return bad(where + ": vertex stride does not match its format");
    s.materialIndex = r.materialIndex;
    if (s.materialIndex < -1 || s.materialIndex >= int64_t(materialCount))
      return bad(where + ": material index " + std::to_string(r.materialIndex) + " out of range");
    if (r.indexSize != 2 && r.indexSize != 4) return bad(where + ": bad index size");
    if (r.indexCount % 3 != 0) return bad(where + ": index count is not a multiple of 3");
    const uint64_t vbytes = uint64_t(r.vertexCount) * r.stride;
    const uint64_t ibytes = uint64_t(r.indexCount) * r.indexSize;
    if (r.vertexOffset > sec[kVertices]->size || vbytes > sec[kVertices]->size - r.vertexOffset)
      return bad(where + ": vertices lie outside their section");
    if (r.indexOffset > sec[kIndices]->size || ibytes > sec[kIndices]->size - r.indexOffset)
      return bad(where + ": indices lie outside their section");
    if (uint64_t(r.firstChunk) + r.chunkCount > chunkCount)
      return bad(where + ": chunks out of range");
    s.vertexCount = r.vertexCount;
    s.vertices = vertices + r.vertexOffset;
    s.indexSize = r.indexSize;
    s.indexCount = r.indexCount;
    s.indices = indices + r.indexOffset;
    s.bounds = getBounds(r.bounds);
    // Every index must name a vertex: the GPU would otherwise read past the buffer.
    uint32_t maxIndex = 0;
    if (s.indexSize == 2) {
      for (uint32_t k = 0; k < s.indexCount; ++k) {
        uint16_t v;
        std::memcpy(&v, s.indices + 2 * size_t(k), 2);
        maxIndex = std::max<uint32_t>(maxIndex, v);
      }
    } else {
      for (uint32_t k = 0; k < s.indexCount; ++k) {
        uint32_t v;
        std::memcpy(&v, s.indices + 4 * size_t(k), 4);
        maxIndex = std::max(maxIndex, v);
      }
    }
    if (s.indexCount > 0 && maxIndex >= s.vertexCount)
      return bad(where + ": index " + std::to_string(maxIndex) + " beyond its " +
                 std::to_string(s.vertexCount) + " vertices");
    uint32_t expect = 0;
    for (uint32_t c = 0; c < r.chunkCount; ++c) {
      ChunkRecord cr;
      std::memcpy(&cr, data + sec[kChunks]->offset + (uint64_t(r.firstChunk) + c) * sizeof cr,
                  sizeof cr);
      if (cr.firstIndex != expect || cr.indexCount % 3 != 0 ||
          uint64_t(cr.firstIndex) + cr.indexCount > s.indexCount)
        return bad(where + ": chunk " + std::to_string(c) + " does not tile its indices");
      expect += cr.indexCount;
      s.chunks.push_back({cr.firstIndex, cr.indexCount, getBounds(cr.bounds)});
    }
    if (expect != s.indexCount) return bad(where + ": chunks do not cover its indices");
    mesh.shapes.push_back(std::move(s));
  }
  const std::string sourceWarnings = report ? str(ir.warnings, false) : std::string();
  if (!stringsOk) return stringsFailed();
  if (report) {
    ObjLoadReport& rep = *report;
    rep.file = name;
    rep.source = "cache";
    rep.bytes = size;
    rep.sourceBytes = ir.sourceBytes;
    rep.positions = ir.positions;
    rep.texcoords = ir.texcoords;
    rep.normals = ir.normals;
    rep.faces = ir.faces;
    rep.droppedFaces = ir.droppedFaces;
    rep.degenerateTriangles = ir.degenerateTriangles;
    rep.generatedNormals = ir.generatedNormals;
    rep.repairedNormals = ir.repairedNormals;
    rep.nonFinitePositions = ir.nonFinitePositions;
    rep.badAttributeIndices = ir.badAttributeIndices;
    rep.warnings = sourceWarnings + refusedMaps;
    rep.vertices = mesh.vertexCount();
    rep.triangles = mesh.triangleCount();
    rep.shapes = mesh.shapes.size();
    rep.chunks = mesh.chunkCount();
    rep.materials = mesh.materials.size();
    rep.gpuBytes = mesh.gpuBytes();
    rep.encoding = encodingName(mesh.encoding);
  }
  out = std::move(mesh);
  return true;
}

bool readMeshCache(const std::string& path, PackedMesh& out, std::string& error,
                   ObjLoadReport* report, const MeshCacheReadOptions& options) {
  const int64_t start = monotonicNs();
  std::shared_ptr<const MappedFile> file =
      MappedFile::open(path, error, options.prefault, &InputLimits::cacheFileBytes);
  if (!file) return false;
  const double readMs = double(monotonicNs() - start) / 1e6;
  const int64_t parseStart = monotonicNs();
  if (!parseMeshCache(file->data(), file->size(), path, out, error, report, options)) return false;
  out.keepAlive = file;
  if (report) {
    report->readMs = readMs;
    report->cacheMs = double(monotonicNs() - parseStart) / 1e6;
    report->milliseconds = double(monotonicNs() - start) / 1e6;
  }
  return true;
}

}  // namespace td
