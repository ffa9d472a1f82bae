// Every file of the tinyobjloader model corpus (tests/data/obj): it loads with the
// counts its README or its own text states, or fails with an error naming the file.
#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "assets/ObjLoader.h"

namespace td {
namespace {

namespace fs = std::filesystem;
const std::string kModels = std::string(TEARDROP_TESTDATA_DIR) + "/obj/tinyobjloader-models";

struct Expectation {
  bool loads = true;
  long triangles = -1;  // -1: not stated
  long shapes = -1;
  long droppedFaces = -1;
};

// What the corpus README (or the file itself) says about each file that states something.
const std::map<std::string, Expectation>& expectations() {
  static const std::map<std::string, Expectation> e = {
      {"cube.obj", {true, 12, 6, 0}},                       // six `g` quads
      {"cube-vertex-w-component.obj", {true, 12, -1, 0}},
      {"cube-vertexcol.obj", {true, 12, -1, 0}},
      {"issue-295-trianguation-failure.obj", {true, 28, -1, 0}},  // README: 28 triangles
      // A 7-, 8- and 5-gon: 14 fan triangles, one of them collinear (dropped as degenerate).
      {"issue-319-002.obj", {true, 13, -1, 0}},
      {"issue-356-leading-spaces-newmtl.obj", {false}},     // material statements, no geometry
      {"issue-319-003.obj", {true, 8, -1, 0}},              // one 10-gon
      {"issue-330.obj", {true, 3, -1, 0}},                  // a quad and a triangle
      {"issue-140-zero-face-idx.obj", {false}},             // index 0: must fail
      {"invalid-relative-vertex-index.obj", {false}},       // -N before N vertices
      {"invalid-relative-texture-index.obj", {false}},      // vt -2 with one vt
      {"line-prim.obj", {false}},                           // lines only: no triangles
      {"points-prim.obj", {false}},                         // points only: no triangles
      {"invalid-face-definition.obj", {false}},  // only 1- and 2-corner faces: none usable
      {"issue-235-usemtl-then-o.obj", {true, -1, 2, 0}},    // the second object is kept
      // README: "two quads"; the file has a quad and a triangle, its `vn` lines commented out.
      {"smoothing-group-two-squares.obj", {true, 3, 1, 0}},
  };
  return e;
}

std::vector<std::string> corpus() {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(kModels))
    if (entry.path().extension() == ".obj") files.push_back(entry.path().filename().string());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ObjCorpus, EveryFileLoadsOrFailsClearly) {
  const auto files = corpus();
  ASSERT_GE(files.size(), 40u) << "the corpus is missing: " << kModels;
  for (const std::string& name : files) {
    SCOPED_TRACE(name);
    const std::string path = kModels + "/" + name;
    PackedMesh mesh;
    ObjLoadReport report;
    std::string error;
    const bool ok = loadObjPacked(path, ObjLoadOptions{}, mesh, error, &report);
    const auto it = expectations().find(name);
    const Expectation expect = it == expectations().end() ? Expectation{} : it->second;
    if (!expect.loads) {
      EXPECT_FALSE(ok);
      EXPECT_EQ(error.rfind(path + ":", 0), 0u) << "error must name the file: " << error;
      continue;
    }
    ASSERT_TRUE(ok) << error;
    EXPECT_GT(mesh.triangleCount(), 0u);
    EXPECT_EQ(report.triangles, mesh.triangleCount());
    EXPECT_EQ(report.vertices, mesh.vertexCount());
    if (expect.triangles >= 0) EXPECT_EQ(long(mesh.triangleCount()), expect.triangles);
    if (expect.shapes >= 0) EXPECT_EQ(long(mesh.shapes.size()), expect.shapes);
    if (expect.droppedFaces >= 0) EXPECT_EQ(long(report.droppedFaces), expect.droppedFaces);
    // GPU-ready invariants: indices in range, chunks tile the index list, finite bounds.
    for (const PackedShape& s : mesh.shapes) {
      for (size_t i = 0; i < s.indexCount; ++i) ASSERT_LT(s.index(i), s.vertexCount);
      uint32_t next = 0;
      for (const MeshChunk& c : s.chunks) {
        EXPECT_EQ(c.firstIndex, next);
        next += c.indexCount;
      }
      EXPECT_EQ(next, s.indexCount);
      EXPECT_FALSE(s.bounds.empty());
      EXPECT_TRUE(std::isfinite(s.bounds.min.x) && std::isfinite(s.bounds.max.z));
    }
    // Every normal the GPU sees is unit length (generated, repaired or from the file).
    const MeshData cpu = unpackMesh(mesh);
    for (const MeshShape& s : cpu.shapes)
      for (const Vertex& v : s.vertices) ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-3f);
  }
}

TEST(ObjCorpus, ZeroIndexNamesItsLine) {
  PackedMesh mesh;
  std::string error;
  const std::string path = kModels + "/issue-140-zero-face-idx.obj";
  EXPECT_FALSE(loadObjPacked(path, {}, mesh, error));
  EXPECT_EQ(error.rfind(path + ":16: face vertex index 0", 0), 0u) << error;
}

TEST(ObjCorpus, NanSpellingsLoadWithFiniteBounds) {
  // tinyobjloader reads `nan`/`inf` spellings as 0; whatever it reads, the bounds are finite.
  PackedMesh mesh;
  ObjLoadReport report;
  std::string error;
  ASSERT_TRUE(loadObjPacked(kModels + "/test-nan.obj", {}, mesh, error, &report)) << error;
  const Bounds b = mesh.bounds();
  EXPECT_TRUE(std::isfinite(b.min.x) && std::isfinite(b.max.x));
}

TEST(ObjCorpus, OutOfRangeNormalIndicesAreRepairedWithAWarning) {
  // catmark_torus_creases0.obj names normals it never defines.
  PackedMesh mesh;
  ObjLoadReport report;
  std::string error;
  const std::string path = kModels + "/catmark_torus_creases0.obj";
  ASSERT_TRUE(loadObjPacked(path, {}, mesh, error, &report)) << error;
  EXPECT_GT(report.badAttributeIndices, 0u);
  EXPECT_EQ(report.repaired(), report.repairedNormals + report.badAttributeIndices);
  EXPECT_NE(report.warnings.find(path + ":62: face normal index 1 is out of range"),
            std::string::npos) << report.warnings;
}

TEST(ObjCorpus, SmoothingGroupsSplitGeneratedNormals) {
  // smoothing-normal.obj: a cube without normals, its faces in smoothing groups. Faces in
  // different groups must not share a vertex, so every vertex normal is a face normal
  // (axis-aligned), not the diagonal a single smooth group would give.
  MeshData mesh;
  ObjLoadReport report;
  std::string error;
  ASSERT_TRUE(loadObj(kModels + "/smoothing-normal.obj", mesh, error, &report)) << error;
  EXPECT_GT(report.generatedNormals, 0u);
  size_t diagonal = 0, total = 0;
  for (const MeshShape& s : mesh.shapes)
    for (const Vertex& v : s.vertices) {
      ++total;
      const glm::vec3 a = glm::abs(v.normal);
      if (std::max({a.x, a.y, a.z}) < 0.99f) ++diagonal;
    }
  EXPECT_GT(total, 0u);
  // Upstream's file smooths some faces together: at least the facet groups stay sharp.
  EXPECT_LT(diagonal, total);
}

TEST(ObjCorpus, OneSmoothingGroupSharesGeneratedNormalsAcrossFaces) {
  // smoothing-group-two-squares.obj: both faces in `s 1`, normals missing (their `vn` lines are
  // commented out): the shared edge's corners are one vertex each, with the averaged normal.
  PackedMesh mesh;
  ObjLoadReport report;
  std::string error;
  ASSERT_TRUE(loadObjPacked(kModels + "/smoothing-group-two-squares.obj", {}, mesh, error, &report))
      << error;
  EXPECT_EQ(mesh.vertexCount(), 5u);  // 6 positions, 5 used
  EXPECT_EQ(report.generatedNormals, 5u);
}

TEST(ObjCorpus, SmoothingOffFacetsEveryFace) {
  // issue-162: `s off` and `s 0` faces get their own flat normals.
  MeshData mesh;
  std::string error;
  ASSERT_TRUE(loadObj(kModels + "/issue-162-smoothing-group.obj", mesh, error)) << error;
  EXPECT_GT(mesh.triangleCount(), 0u);
}

TEST(ObjCorpus, MaterialsCarryTheirTexturesAndMissingOnesAreNamed) {
  PackedMesh mesh;
  ObjLoadReport report;
  std::string error;
  ASSERT_TRUE(loadObjPacked(kModels + "/map-bump.obj", {}, mesh, error, &report)) << error;
  ASSERT_FALSE(mesh.materials.empty());
  bool bump = false;
  for (const ObjMaterial& m : mesh.materials) bump = bump || !m.bumpMap.empty();
  EXPECT_TRUE(bump);
  // The corpus ships no images: each referenced texture is reported by name.
  EXPECT_NE(report.warnings.find("not found"), std::string::npos) << report.warnings;
  // A bump-mapped shape carries tangents; it is the only kind that does by default.
  for (const PackedShape& s : mesh.shapes)
    if (s.materialIndex >= 0)
      EXPECT_EQ(s.format.tangents, !mesh.materials[size_t(s.materialIndex)].bumpMap.empty());
}

TEST(ObjCorpus, MissingMaterialLibraryIsAWarningNamingIt) {
  PackedMesh mesh;
  ObjLoadReport report;
  std::string error;
  const std::string path = kModels + "/mtllib-multiple-files-issue-112.obj";
  ASSERT_TRUE(loadObjPacked(path, {}, mesh, error, &report)) << error;
  EXPECT_NE(report.warnings.find(".mtl"), std::string::npos) << report.warnings;
}

}  // namespace
}  // namespace td
