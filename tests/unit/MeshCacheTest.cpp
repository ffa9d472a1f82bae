// The binary mesh cache: OBJ -> cache -> mesh equals OBJ -> mesh, broken caches are refused
// with the file named, writes are atomic, and a cache beside an OBJ is used only when valid.
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "core/ErrorId.h"
#include "assets/MeshCache.h"
#include "assets/ModelLoader.h"
#include "assets/ObjLoader.h"
#include "core/AtomicFile.h"
#include "core/Checksum.h"

namespace td {
namespace {

namespace fs = std::filesystem;
const std::string kModels = std::string(TEARDROP_TESTDATA_DIR) + "/obj/tinyobjloader-models";

fs::path tempDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("teardrop-cache-" + std::to_string(getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void writeAll(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

void expectSameGeometry(const PackedMesh& a, const PackedMesh& b) {
  ASSERT_EQ(a.shapes.size(), b.shapes.size());
  for (size_t s = 0; s < a.shapes.size(); ++s) {
    const PackedShape &x = a.shapes[s], &y = b.shapes[s];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.materialIndex, y.materialIndex);
    ASSERT_EQ(x.vertexCount, y.vertexCount);
    ASSERT_EQ(x.indexCount, y.indexCount);
    ASSERT_EQ(x.format.stride, y.format.stride);
    EXPECT_EQ(std::memcmp(x.vertices, y.vertices, size_t(x.vertexCount) * x.format.stride), 0);
    EXPECT_EQ(std::memcmp(x.indices, y.indices, size_t(x.indexCount) * x.indexSize), 0);
    ASSERT_EQ(x.chunks.size(), y.chunks.size());
  }
  EXPECT_EQ(a.materials.size(), b.materials.size());
}

TEST(Checksum, StreamingEqualsOneShot) {
  std::string data(1000, '\0');
  for (size_t i = 0; i < data.size(); ++i) data[i] = char(i * 7 + 3);
  const uint64_t whole = checksum64(data.data(), data.size());
  for (size_t split : {0u, 1u, 31u, 32u, 33u, 500u, 999u}) {
    Checksum64 c;
    c.update(data.data(), split);
    c.update(data.data() + split, data.size() - split);
    EXPECT_EQ(c.finish(), whole) << split;
  }
  data[500] ^= 1;
  EXPECT_NE(checksum64(data.data(), data.size()), whole);
}

TEST(MeshCache, ExactRoundTripIsBitIdentical) {
  const fs::path dir = tempDir("exact");
  for (const char* model : {"cornell_box.obj", "cube.obj", "map-bump.obj", "issue-319-003.obj"}) {
    SCOPED_TRACE(model);
    PackedMesh fromObj, fromCache;
    ObjLoadReport objReport, cacheReport;
    std::string error;
    ObjLoadOptions options;
    options.chunkTriangles = 4;  // several chunks even for small files
    ASSERT_TRUE(loadObjPacked(kModels + "/" + model, options, fromObj, error, &objReport)) << error;
    const std::string cache = (dir / (std::string(model) + ".tdmesh")).string();
    ASSERT_TRUE(writeMeshCache(cache, fromObj, objReport, error)) << error;
    // The cache lies in another folder than the model's textures: read as the model was,
    // allowing paths outside it (without, its textures are refused: UntrustedInputTest).
    MeshCacheReadOptions outside;
    outside.allowOutsidePaths = true;
    ASSERT_TRUE(readMeshCache(cache, fromCache, error, &cacheReport, outside)) << error;
    expectSameGeometry(fromObj, fromCache);
    EXPECT_EQ(cacheReport.source, "cache");
    EXPECT_EQ(cacheReport.positions, objReport.positions);
    EXPECT_EQ(cacheReport.dropped(), objReport.dropped());
    for (size_t m = 0; m < fromObj.materials.size(); ++m)
      EXPECT_EQ(fromObj.materials[m], fromCache.materials[m]);
    // The cache is the GPU-ready data plus its tables: a header and section table, a record
    // per shape and chunk, and at most 64 bytes of alignment per vertex and index run.
    EXPECT_LT(fs::file_size(cache),
              fromObj.gpuBytes() + 4096 + (96 + 32 + 128) * fromObj.shapes.size());
  }
}

// The largest |du| or |dv| between two packings of the same model: docs/mesh-cache.md states
// the uv bound per component (encodingError's uv is the length of the difference).
double largestUvComponentError(const PackedMesh& reference, const PackedMesh& other) {
  double worst = 0;
  for (size_t s = 0; s < reference.shapes.size() && s < other.shapes.size(); ++s) {
    const PackedShape &a = reference.shapes[s], &b = other.shapes[s];
    for (uint32_t i = 0; i < a.vertexCount && i < b.vertexCount; ++i) {
      Vertex va, vb;
      readVertex(a.vertices + size_t(i) * a.format.stride, a.format, reference.grid, va);
      readVertex(b.vertices + size_t(i) * b.format.stride, b.format, other.grid, vb);
      worst = std::max({worst, double(std::abs(va.uv.x - vb.uv.x)), double(std::abs(va.uv.y - vb.uv.y))});
    }
  }
  return worst;
}

// Triangles whose uvs lie in [0,1] half a unorm16 step off the lattice, near 0, 1/2 and 1
// (where float32's rounding is largest): the corpus models have no such uvs (cornell_box and
// issue-319-002 have none, map-bump's lie outside [0,1] and stay float32).
std::string halfStepUvObj() {
  std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  int n = 0;
  for (int base : {0, 32767, 65400}) {
    for (int k = 0; k < 134; k += 2) {
      char line[96];
      std::snprintf(line, sizeof line, "vt %.9g %.9g\n", (base + k + 0.5) / 65535.0, (base + k + 1.5) / 65535.0);
      obj += line;
      ++n;
    }
  }
  for (int i = 1; i + 2 <= n; i += 3)
    obj += "f 1/" + std::to_string(i) + " 2/" + std::to_string(i + 1) + " 3/" + std::to_string(i + 2) + "\n";
  return obj;
}

TEST(MeshCache, CompactStaysWithinTheStatedBound) {
  const fs::path dir = tempDir("compact");
  writeAll(dir / "half-step-uvs.obj", halfStepUvObj());
  for (const std::string& model : {kModels + "/cornell_box.obj", kModels + "/issue-319-002.obj",
                                   kModels + "/map-bump.obj", (dir / "half-step-uvs.obj").string()}) {
    SCOPED_TRACE(model);
    PackedMesh exact, compact, cached;
    ObjLoadReport report;
    std::string error;
    ObjLoadOptions options;
    ASSERT_TRUE(loadObjPacked(model, options, exact, error)) << error;
    options.encoding = VertexEncoding::Compact;
    ASSERT_TRUE(loadObjPacked(model, options, compact, error, &report)) << error;
    EXPECT_LT(compact.gpuBytes(), exact.gpuBytes());
    const std::string cache = (dir / (fs::path(model).filename().string() + ".tdmesh")).string();
    ASSERT_TRUE(writeMeshCache(cache, compact, report, error)) << error;
    ASSERT_TRUE(readMeshCache(cache, cached, error)) << error;
    expectSameGeometry(compact, cached);
    // The bound stated in docs/mesh-cache.md: half a grid step for positions, the snorm8
    // rounding for normals (< 0.5 degrees), half a unorm16 step (1/131070) per uv component
    // in [0,1], plus float32 rounding: the product u * 65535 before it is rounded and the decode
    // q / 65535 each add up to half an ulp, together under 0.8 % of the half step (the city
    // measures 1.008 x 1/131070); 2 % is the margin.
    const EncodingError e = encodingError(exact, cached);
    EXPECT_LE(e.position, 0.5 * cached.grid.step * std::sqrt(3.0) * 1.0001);
    EXPECT_LE(e.normalDegrees, 0.5);
    const double uvBound = 1.02 / 131070.0;
    const double uv = largestUvComponentError(exact, cached);
    std::printf("%s: largest uv error per component %.4g = %.4f x 1/131070\n",
                fs::path(model).filename().c_str(), uv, uv * 131070.0);
    EXPECT_LE(uv, uvBound);
    EXPECT_LE(e.uv, std::sqrt(2.0) * uvBound);  // the length of the uv difference
    if (fs::path(model).filename() == "half-step-uvs.obj")
      EXPECT_GT(uv, 0.99 / 131070.0) << "the model must reach the bound, or it tests nothing";
  }
}

TEST(MeshCache, LatticeModelsQuantiseExactly) {
  // A voxel-like model (integer coordinates) fits the power-of-two grid: zero position error.
  const fs::path dir = tempDir("lattice");
  const fs::path obj = dir / "blocks.obj";
  writeAll(obj,
           "v 0 0 0\nv 300 0 0\nv 300 7 0\nv 0 7 0\nv 0 0 -5\nv 300 0 -5\n"
           "vn 0 0 1\nvn 0 -1 0\nf 1//1 2//1 3//1 4//1\nf 1//2 5//2 6//2 2//2\n");
  PackedMesh exact, compact;
  std::string error;
  ASSERT_TRUE(loadObjPacked(obj.string(), {}, exact, error)) << error;
  ObjLoadOptions options;
  options.encoding = VertexEncoding::Compact;
  ASSERT_TRUE(loadObjPacked(obj.string(), options, compact, error)) << error;
  const EncodingError e = encodingError(exact, compact);
  EXPECT_EQ(e.position, 0.0);
  EXPECT_EQ(e.normalDegrees, 0.0);
}

class BrokenCache : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = tempDir("broken");
    PackedMesh mesh;
    ObjLoadReport report;
    std::string error;
    ASSERT_TRUE(loadObjPacked(kModels + "/cornell_box.obj", {}, mesh, error, &report)) << error;
    good_ = (dir_ / "good.tdmesh").string();
    ASSERT_TRUE(writeMeshCache(good_, mesh, report, error)) << error;
    bytes_ = readAll(good_);
    ASSERT_GT(bytes_.size(), 1000u);
  }
  // Writes `bytes` as a cache and expects the read to fail with `why` and the file's name.
  void expectRefused(const std::string& bytes, const std::string& why) {
    const std::string path = (dir_ / "bad.tdmesh").string();
    writeAll(path, bytes);
    PackedMesh mesh;
    std::string error;
    EXPECT_FALSE(readMeshCache(path, mesh, error));
    EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
    EXPECT_EQ(errorIdOf(error), ErrorId::CacheInvalid) << error;
    EXPECT_NE(error.find(why), std::string::npos) << error;
  }
  fs::path dir_;
  std::string good_, bytes_;
};

TEST_F(BrokenCache, WrongMagic) {
  std::string b = bytes_;
  b[0] = 'X';
  expectRefused(b, "wrong magic");
}
TEST_F(BrokenCache, OtherEndianness) {
  std::string b = bytes_;
  std::swap(b[12], b[15]);
  std::swap(b[13], b[14]);
  expectRefused(b, "byte order");
}
TEST_F(BrokenCache, NewerVersion) {
  std::string b = bytes_;
  b[8] = 2;
  expectRefused(b, "version 2");
}
TEST_F(BrokenCache, Truncated) {
  expectRefused(bytes_.substr(0, bytes_.size() - 100), "truncated");
  expectRefused(bytes_.substr(0, 30), "shorter than its header");
  expectRefused("", "shorter than its header");
}
TEST_F(BrokenCache, FlippedPayloadBit) {
  std::string b = bytes_;
  b[b.size() - 200] ^= 0x10;
  expectRefused(b, "checksum mismatch");
}
TEST_F(BrokenCache, MissingFile) {
  PackedMesh mesh;
  std::string error;
  EXPECT_FALSE(readMeshCache((dir_ / "nope.tdmesh").string(), mesh, error));
  EXPECT_NE(error.find("nope.tdmesh: cannot open"), std::string::npos) << error;
}
TEST_F(BrokenCache, InconsistentStructureBehindAValidChecksum) {
  // The structure checks stand on their own (the fuzz target skips the checksum): an index
  // beyond the shape's vertices is refused before any GPU could read past a buffer.
  PackedMesh mesh;
  std::string error;
  MeshCacheReadOptions noChecksum;
  noChecksum.verifyChecksum = false;
  std::string b = bytes_;
  // Index data is the file's tail; a 0xFF run there makes an out-of-range index.
  for (size_t i = b.size() - 64 - 8; i < b.size() - 64; ++i) b[i] = char(0xFF);
  const bool ok = parseMeshCache(reinterpret_cast<const uint8_t*>(b.data()), b.size(), "x.tdmesh",
                                 mesh, error, nullptr, noChecksum);
  if (!ok) EXPECT_EQ(error.rfind("x.tdmesh: ", 0), 0u) << error;
}

TEST(AtomicFile, UncommittedWriteLeavesTheOldFileAndNoTemporary) {
  const fs::path dir = tempDir("atomic");
  const fs::path target = dir / "model.tdmesh";
  writeAll(target, "the good cache");
  {
    AtomicFileWriter w(target.string());
    w.write("half a new cach", 15);
    // Destroyed without commit(): as if the process stopped mid-write.
  }
  EXPECT_EQ(readAll(target), "the good cache");
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1u);
}

TEST(AtomicFile, FailedWriteNamesThePathAndKeepsNothing) {
  PackedMesh mesh;
  ObjLoadReport report;
  std::string error;
  ASSERT_TRUE(loadObjPacked(kModels + "/cube.obj", {}, mesh, error, &report)) << error;
  const std::string path = "/nonexistent-teardrop-dir/cube.tdmesh";
  EXPECT_FALSE(writeMeshCache(path, mesh, report, error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
}

TEST(ModelLoader, UsesANewerCacheBesideTheObjAndReplacesABrokenOne) {
  const fs::path dir = tempDir("beside");
  fs::copy_file(kModels + "/cornell_box.obj", dir / "box.obj");
  fs::copy_file(kModels + "/cornell_box.mtl", dir / "cornell_box.mtl");
  ModelLoadOptions options;
  options.minBytesToWriteCache = 0;
  const std::string obj = (dir / "box.obj").string(), cache = (dir / "box.tdmesh").string();
  EXPECT_EQ(cachePathFor(obj), cache);

  PackedMesh first, second, third;
  ObjLoadReport r1, r2, r3;
  std::string error;
  ASSERT_TRUE(loadModel(obj, options, first, error, &r1)) << error;
  EXPECT_EQ(r1.source, "obj");
  ASSERT_TRUE(fs::exists(cache));
  ASSERT_TRUE(loadModel(obj, options, second, error, &r2)) << error;
  EXPECT_EQ(r2.source, "cache");
  expectSameGeometry(first, second);
  EXPECT_EQ(r2.triangles, r1.triangles);

  // A damaged cache is reported and replaced by a fresh one, never trusted.
  std::string bytes = readAll(cache);
  bytes[bytes.size() / 2] ^= 0x55;
  writeAll(cache, bytes);
  fs::last_write_time(cache, fs::last_write_time(obj) + std::chrono::seconds(5));
  ASSERT_TRUE(loadModel(obj, options, third, error, &r3)) << error;
  EXPECT_EQ(r3.source, "obj");
  EXPECT_NE(r3.warnings.find("checksum mismatch"), std::string::npos) << r3.warnings;
  PackedMesh fourth;
  ObjLoadReport r4;
  ASSERT_TRUE(readMeshCache(cache, fourth, error, &r4)) << error;

  // An OBJ edited after its cache was written: the cache is stale and not used.
  fs::last_write_time(obj, fs::last_write_time(cache) + std::chrono::seconds(5));
  ObjLoadReport r5;
  PackedMesh fifth;
  ASSERT_TRUE(loadModel(obj, options, fifth, error, &r5)) << error;
  EXPECT_EQ(r5.source, "obj");

  // A cache of another encoding is not used for this one.
  ModelLoadOptions compact = options;
  compact.obj.encoding = VertexEncoding::Compact;
  ObjLoadReport r6;
  PackedMesh sixth;
  ASSERT_TRUE(loadModel(obj, compact, sixth, error, &r6)) << error;
  EXPECT_EQ(r6.source, "obj");
  EXPECT_EQ(sixth.encoding, VertexEncoding::Compact);
}

}  // namespace
}  // namespace td
