#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/ErrorId.h"
#include "core/InputLimits.h"
#include "ErrorAssertions.h"
#include "assets/ObjLoader.h"

namespace td {
namespace {

namespace fs = std::filesystem;
const std::string kModels = std::string(TEARDROP_TESTDATA_DIR) + "/obj/tinyobjloader-models";

std::string writeTemp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "teardrop-obj-tests";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

TEST(ObjLoader, LoadsTheTinyobjCube) {
  MeshData mesh;
  std::string error;
  ObjLoadReport report;
  ASSERT_TRUE(loadObj(kModels + "/cube.obj", mesh, error, &report)) << error;
  EXPECT_EQ(report.positions, 8u);
  EXPECT_EQ(mesh.triangleCount(), 12u);  // six quads
  EXPECT_EQ(report.droppedFaces, 0u);
  const Bounds b = mesh.bounds();
  EXPECT_FALSE(b.empty());
  EXPECT_GT(b.radius(), 0.0f);
}

TEST(ObjLoader, FanTriangulatesPolygons) {
  MeshData mesh;
  std::string error;
  ASSERT_TRUE(loadObj(kModels + "/issue-319-003.obj", mesh, error)) << error;
  EXPECT_EQ(mesh.triangleCount(), 8u);  // one 10-gon
}

TEST(ObjLoader, MissingFileNamesTheFile) {
  MeshData mesh;
  std::string error;
  EXPECT_FALSE(loadObj("/nonexistent/dir/missing.obj", mesh, error));
  EXPECT_NE(error.find("/nonexistent/dir/missing.obj"), std::string::npos) << error;
  EXPECT_EQ(errorIdOf(error), ErrorId::FileNotFound) << error;
}

TEST(ObjLoader, ZeroFaceIndexIsAnErrorWithFileAndLine) {
  MeshData mesh;
  std::string error;
  const std::string path = kModels + "/issue-140-zero-face-idx.obj";
  EXPECT_FALSE(loadObj(path, mesh, error));
  EXPECT_EQ(error.rfind(path + ":", 0), 0u) << error;
  EXPECT_NE(error.find(":16:"), std::string::npos) << error;  // the first `f 0/0/0 ...` line
  EXPECT_EQ(errorIdOf(error), ErrorId::ObjInvalid) << error;
}

TEST(ObjLoader, IndexOutOfRangeNamesTheLine) {
  const std::string path = writeTemp("out-of-range.obj",
                                     "# three vertices\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                     "f 1 2 3\nf 1 2 7\n");
  MeshData mesh;
  std::string error;
  EXPECT_FALSE(loadObj(path, mesh, error));
  EXPECT_EQ(error.rfind(path + ":6: face vertex index 7 is out of range", 0), 0u) << error;
}

TEST(ObjLoader, NegativeIndexBeforeItsVertexNamesTheLine) {
  MeshData mesh;
  std::string error;
  const std::string path = kModels + "/invalid-relative-vertex-index.obj";
  EXPECT_FALSE(loadObj(path, mesh, error));
  EXPECT_EQ(error.rfind(path + ":", 0), 0u) << error;
}

TEST(ObjLoader, NoFacesIsAnError) {
  const std::string path = writeTemp("points-only.obj", "v 0 0 0\nv 1 0 0\n");
  MeshData mesh;
  std::string error;
  EXPECT_FALSE(loadObj(path, mesh, error));
  EXPECT_EQ(errorIdOf(error), ErrorId::ObjInvalid) << error;
}

TEST(ObjLoader, DegenerateFacesAreDroppedAndCounted) {
  const std::string path = writeTemp("degenerate.obj",
                                     "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\n"
                                     "f 1 2 3\nf 1 2 4\nf 1 1 1\n");
  MeshData mesh;
  std::string error;
  ObjLoadReport report;
  ASSERT_TRUE(loadObj(path, mesh, error, &report)) << error;
  EXPECT_EQ(mesh.triangleCount(), 1u);
  EXPECT_EQ(report.dropped(), 2u);  // collinear and repeated corners
  EXPECT_EQ(report.degenerateTriangles, 2u);
}

TEST(ObjLoader, MissingNormalsAreGeneratedAreaWeighted) {
  const std::string path = writeTemp("quad.obj",
                                     "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0\nf 1 2 3 4\n");
  MeshData mesh;
  std::string error;
  ObjLoadReport report;
  ASSERT_TRUE(loadObj(path, mesh, error, &report)) << error;
  EXPECT_EQ(report.generatedNormals, 4u);
  for (const Vertex& v : mesh.shapes[0].vertices) {
    EXPECT_NEAR(v.normal.z, 1.0f, 1e-6f);
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
  }
}

TEST(ObjLoader, ZeroAndNaNNormalsAreReplaced) {
  const std::string path = writeTemp("bad-normals.obj",
                                     "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nvn nan 0 0\n"
                                     "f 1//1 2//2 3//1\n");
  MeshData mesh;
  std::string error;
  ASSERT_TRUE(loadObj(path, mesh, error)) << error;
  for (const Vertex& v : mesh.shapes[0].vertices) {
    ASSERT_TRUE(std::isfinite(v.normal.x) && std::isfinite(v.normal.y) &&
                std::isfinite(v.normal.z));
    EXPECT_NEAR(v.normal.z, 1.0f, 1e-6f);
  }
}

// Every file of the shared test set either loads or fails with an error that starts with its
// path; none crashes, and a loaded mesh has only in-range indices and finite normals.
TEST(ObjLoader, EveryTestModelLoadsOrFailsCleanly) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kModels)) {
    if (entry.path().extension() != ".obj") continue;
    ++files;
    const std::string path = entry.path().string();
    MeshData mesh;
    std::string error;
    if (loadObj(path, mesh, error)) {
      for (const auto& s : mesh.shapes) {
        for (uint32_t i : s.indices) ASSERT_LT(i, s.vertices.size()) << path;
        for (const auto& v : s.vertices)
          ASSERT_TRUE(std::isfinite(v.normal.x) && std::isfinite(v.normal.y) &&
                      std::isfinite(v.normal.z))
              << path;
      }
    } else {
      EXPECT_EQ(error.rfind(path, 0), 0u) << error;
    }
  }
  EXPECT_GT(files, 40);
}

}  // namespace
}  // namespace td

namespace td {
namespace {

TEST(ObjMaterials, EachShapeGetsItsMtlMaterial) {
  MeshData mesh;
  std::vector<ObjMaterial> materials;
  std::string error;
  ASSERT_TRUE(loadObj(kModels + "/cornell_box.obj", mesh, error, nullptr, &materials)) << error;
  ASSERT_EQ(materials.size(), 5u);
  bool sawRed = false;
  for (const MeshShape& s : mesh.shapes) {
    ASSERT_GE(s.materialIndex, 0) << s.name;
    ASSERT_LT(size_t(s.materialIndex), materials.size());
    if (s.name == "red_wall") {
      EXPECT_EQ(materials[size_t(s.materialIndex)].name, "red");
      EXPECT_EQ(materials[size_t(s.materialIndex)].diffuse, glm::vec3(1, 0, 0));
      sawRed = true;
    }
  }
  EXPECT_TRUE(sawRed);
}

TEST(ObjMaterials, UsemtlInsideAnObjectSplitsItsShapes) {
  MeshData single, multi;
  std::vector<ObjMaterial> materials;
  std::string error;
  ASSERT_TRUE(loadObj(kModels + "/cornell_box.obj", single, error)) << error;
  ASSERT_TRUE(loadObj(kModels + "/cornell_box_multimaterial.obj", multi, error, nullptr, &materials))
      << error;
  EXPECT_GT(multi.shapes.size(), single.shapes.size());
  EXPECT_EQ(multi.triangleCount(), single.triangleCount());  // same geometry, split differently
  for (const MeshShape& s : multi.shapes) EXPECT_GE(s.materialIndex, 0) << s.name;
}

TEST(ObjMaterials, TexturePathsResolveAgainstTheMtlFolder) {
  const fs::path dir = fs::temp_directory_path() / "teardrop-mtl-test";
  fs::create_directories(dir / "textures");
  std::ofstream(dir / "m.mtl") << "newmtl brick\nKd 0.5 0.5 0.5\nNs 12\nmap_Kd textures/brick.png\n";
  std::ofstream(dir / "m.obj") << "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl brick\nf 1 2 3\n";
  MeshData mesh;
  std::vector<ObjMaterial> materials;
  std::string error;
  ASSERT_TRUE(loadObj((dir / "m.obj").string(), mesh, error, nullptr, &materials)) << error;
  ASSERT_EQ(materials.size(), 1u);
  EXPECT_EQ(materials[0].diffuseMap, (dir / "textures/brick.png").string());
  EXPECT_FLOAT_EQ(materials[0].shininess, 12.0f);
  EXPECT_EQ(mesh.shapes[0].materialIndex, 0);
}

}  // namespace
}  // namespace td

namespace td {
namespace {

TEST(ObjLoaderMalformed, OverflowingCoordinatesAreCountedAndTheirFacesDropped) {
  // 1e39 overflows float to infinity: the face using it is dropped, the bounds stay finite.
  const std::string path = writeTemp("overflow.obj",
                                     "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1e39 0 0\n"
                                     "f 1 2 3\nf 1 4 3\n");
  PackedMesh mesh;
  ObjLoadReport report;
  std::string error;
  ASSERT_TRUE(loadObjPacked(path, {}, mesh, error, &report)) << error;
  EXPECT_EQ(report.nonFinitePositions, 1u);
  EXPECT_EQ(report.degenerateTriangles, 1u);
  EXPECT_EQ(mesh.triangleCount(), 1u);
  EXPECT_TRUE(std::isfinite(mesh.bounds().max.x));
}

TEST(ObjLoaderMalformed, TruncatedFileLoadsWhatIsComplete) {
  // Cut mid-face: the partial last line still parses as far as it goes, nothing crashes.
  const std::string path = writeTemp("truncated.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2");
  PackedMesh mesh;
  ObjLoadReport report;
  std::string error;
  ASSERT_TRUE(loadObjPacked(path, {}, mesh, error, &report)) << error;
  EXPECT_EQ(mesh.triangleCount(), 1u);
  EXPECT_EQ(report.droppedFaces, 1u);
}

TEST(ObjLoaderMalformed, AbsurdIndexNamesTheLine) {
  const std::string path =
      writeTemp("absurd.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n");
  PackedMesh mesh;
  std::string error;
  EXPECT_FALSE(loadObjPacked(path, {}, mesh, error));
  EXPECT_EQ(error.rfind(path + ":4: face index too large", 0), 0u) << error;
}

TEST(ObjLoaderMalformed, BinaryGarbageIsNotAnObj) {
  const std::string path = writeTemp("garbage.obj", std::string("\x89PNG\r\n\x1a\n\0\0\0", 11));
  PackedMesh mesh;
  std::string error;
  EXPECT_FALSE(loadObjPacked(path, {}, mesh, error));
  EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
}

TEST(ObjLoaderMalformed, HugePolygonTriangulates) {
  std::string text;
  const int n = 2000;
  for (int i = 0; i < n; ++i)
    text += "v " + std::to_string(std::cos(i * 6.2831853 / n)) + " " +
            std::to_string(std::sin(i * 6.2831853 / n)) + " 0\n";
  text += "f";
  for (int i = 1; i <= n; ++i) text += " " + std::to_string(i);
  text += "\n";
  PackedMesh mesh;
  std::string error;
  ASSERT_TRUE(loadObjPacked(writeTemp("ngon.obj", text), {}, mesh, error)) << error;
  EXPECT_EQ(mesh.triangleCount(), size_t(n - 2));
}

TEST(ObjLoaderMalformed, BigShapesSplitIntoSpatialPiecesThatCoverEveryTriangle) {
  // A 64x64 grid of quads with pieces of at most 512 triangles: the pieces hold every
  // triangle once, use 16-bit indices, and each one's bounds are a small part of the whole.
  std::string text = "o grid\n";
  const int n = 64;
  for (int z = 0; z <= n; ++z)
    for (int x = 0; x <= n; ++x) text += "v " + std::to_string(x) + " 0 " + std::to_string(z) + "\n";
  for (int z = 0; z < n; ++z)
    for (int x = 0; x < n; ++x) {
      const int a = z * (n + 1) + x + 1;
      text += "f " + std::to_string(a) + " " + std::to_string(a + n + 1) + " " +
              std::to_string(a + n + 2) + " " + std::to_string(a + 1) + "\n";
    }
  ObjLoadOptions options;
  options.chunkTriangles = 512;
  PackedMesh mesh;
  ObjLoadReport report;
  std::string error;
  ASSERT_TRUE(loadObjPacked(writeTemp("grid.obj", text), options, mesh, error, &report)) << error;
  EXPECT_EQ(mesh.triangleCount(), size_t(2 * n * n));
  EXPECT_EQ(mesh.shapes.size(), size_t(2 * n * n / 512));  // the Morton runs fill each piece
  double area = 0;
  for (const PackedShape& s : mesh.shapes) {
    EXPECT_EQ(s.name.rfind("grid", 0), 0u) << s.name;
    EXPECT_LE(s.triangleCount(), 512u);
    EXPECT_EQ(s.indexSize, 2u);
    ASSERT_EQ(s.chunks.size(), 1u);
    EXPECT_EQ(s.chunks[0].indexCount, s.indexCount);
    const glm::vec3 e = s.bounds.max - s.bounds.min;
    EXPECT_LE(e.x * e.z, 0.1f * n * n);  // each piece covers a small part of the grid
    area += double(e.x) * e.z;
  }
  EXPECT_NEAR(area, double(n) * n, 0.05 * n * n);  // compact pieces barely overlap
  EXPECT_EQ(report.chunks, mesh.shapes.size());
}

TEST(ObjLoaderMalformed, PiecesStayUnder65536Vertices) {
  // 40000 separate triangles (120000 unique vertices) in one shape: split so every piece's
  // indices fit 16 bits.
  std::string text;
  for (int i = 0; i < 40000; ++i) {
    const std::string x = std::to_string(i * 2);
    text += "v " + x + " 0 0\nv " + x + " 1 0\nv " + x + " 0 1\n";
  }
  for (int i = 0; i < 40000; ++i)
    text += "f " + std::to_string(3 * i + 1) + " " + std::to_string(3 * i + 2) + " " +
            std::to_string(3 * i + 3) + "\n";
  ObjLoadOptions options;
  options.chunkTriangles = 1u << 30;
  PackedMesh mesh;
  std::string error;
  ASSERT_TRUE(loadObjPacked(writeTemp("many.obj", text), options, mesh, error)) << error;
  EXPECT_EQ(mesh.triangleCount(), 40000u);
  EXPECT_EQ(mesh.vertexCount(), 120000u);
  EXPECT_GE(mesh.shapes.size(), 2u);
  for (const PackedShape& s : mesh.shapes) {
    EXPECT_LE(s.vertexCount, 65535u);
    EXPECT_EQ(s.indexSize, 2u);
  }
}

}  // namespace
}  // namespace td

namespace td {
namespace {

TEST(ObjLoaderSmoothing, GroupsShareGeneratedNormalsAndOffFacets) {
  const std::string body = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
  auto load = [&](const std::string& name, const std::string& faces) {
    PackedMesh mesh;
    std::string error;
    EXPECT_TRUE(loadObjPacked(writeTemp(name, body + faces), {}, mesh, error)) << error;
    return mesh;
  };
  // Two triangles folded 90 degrees along the edge 1-2.
  EXPECT_EQ(load("smooth.obj", "s 1\nf 1 2 3\nf 2 1 4\n").vertexCount(), 4u);
  EXPECT_EQ(load("facets.obj", "s off\nf 1 2 3\nf 2 1 4\n").vertexCount(), 6u);
  EXPECT_EQ(load("groups.obj", "s 1\nf 1 2 3\ns 2\nf 2 1 4\n").vertexCount(), 6u);
  EXPECT_EQ(load("default.obj", "f 1 2 3\nf 2 1 4\n").vertexCount(), 4u);  // no `s`: smooth
  // The shared edge's normal in the smooth case is the average of the two faces' normals.
  const MeshData smooth = unpackMesh(load("smooth2.obj", "s 1\nf 1 2 3\nf 2 1 4\n"));
  const glm::vec3 n = smooth.shapes[0].vertices[0].normal;
  EXPECT_NEAR(n.y, n.z, 1e-5f);  // faces facing +z and +y
  EXPECT_NEAR(n.x, 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
}

// The line bound (ObjLoadOptions::maxLineBytes): a file that never breaks its line is refused
// after reading one limit's worth, not copied whole into the parser's line buffer.
TEST(ObjLoaderBounds, ALineWithoutABreakPastTheLimitIsRefusedNamingTheLine) {
  const std::string text = "v 0 0 0\nv 1 0 0\n# " + std::string((size_t(2) << 20), 'x');
  PackedMesh mesh;
  std::string error;
  EXPECT_FALSE(loadObjFromMemory(text.data(), text.size(), "long.obj", {}, mesh, error));
  EXPECT_EQ(errorIdOf(error), ErrorId::ObjLineTooLong) << error;
  EXPECT_EQ(error.rfind("long.obj:3: ", 0), 0u) << error;  // the file and the line that is too long
}

TEST(ObjLoaderBounds, LinesUpToTheLimitLoadWhateverTheirLineBreak) {
  ObjLoadOptions options;
  options.maxLineBytes = 16;
  PackedMesh mesh;
  std::string error;
  // Old Mac files break lines with '\r' alone; Windows ones with "\r\n".
  for (const std::string text : {"v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r",
                                 "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3",
                                 "v 0 0 0\nv 1 0 0\nv 0 1 0\nf  1  2   3   \n"}) {
    ASSERT_TRUE(loadObjFromMemory(text.data(), text.size(), "short.obj", options, mesh, error))
        << error;
    EXPECT_EQ(mesh.triangleCount(), 1u);
  }
  const std::string longer = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 # seventeen+\n";
  EXPECT_FALSE(loadObjFromMemory(longer.data(), longer.size(), "short.obj", options, mesh, error));
  EXPECT_EQ(error.rfind("short.obj:4: a line longer than 16 bytes", 0), 0u) << error;
}

TEST(ObjLoaderBounds, AWarningOnEveryLineNamesEachLineAndStaysLinear) {
  // Line numbers were counted from the file's start for every message: 80000 unknown
  // `usemtl` lines took minutes. They are counted on from the previous message now.
  std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const int n = 50000;
  for (int i = 0; i < n; ++i) text += "usemtl nothing\n";
  text += "f 1 2 3\n";
  PackedMesh mesh;
  ObjLoadReport report;
  std::string error;
  ASSERT_TRUE(loadObjFromMemory(text.data(), text.size(), "m.obj", {}, mesh, error, &report))
      << error;
  EXPECT_EQ(report.warnings.rfind("m.obj:4: usemtl 'nothing'", 0), 0u);
  EXPECT_NE(report.warnings.find("m.obj:" + std::to_string(3 + n) + ": usemtl 'nothing'"),
            std::string::npos);
}

TEST(ObjLoaderBounds, AMaterialLibraryThatIsADeviceIsNotRead) {
  // tinyobjloader read /dev/zero as one endless line; now it lies outside the model's folder,
  // and where outside paths are allowed it is refused as what it is, a device.
  const std::string path =
      writeTemp("devzero.obj", "mtllib ../../../../../../../../../dev/zero\nv 0 0 0\nv 1 0 0\n"
                               "v 0 1 0\nf 1 2 3\n");
  PackedMesh mesh;
  ObjLoadReport report;
  std::string error;
  ASSERT_TRUE(loadObjPacked(path, {}, mesh, error, &report)) << error;
  EXPECT_EQ(mesh.triangleCount(), 1u);
  EXPECT_EQ(errorIdOf(report.warnings), ErrorId::PathOutside) << report.warnings;
  ObjLoadOptions allow;
  allow.allowOutsidePaths = true;
  ASSERT_TRUE(loadObjPacked(path, allow, mesh, error, &report)) << error;
  EXPECT_NE(report.warnings.find("dev/zero: cannot read the material library (cannot read: it is "
                                 "a character device, not a regular file"),
            std::string::npos)
      << report.warnings;
}

TEST(ObjLoaderBounds, EachMaterialLibraryIsReadOnceAndTheirNumberIsBounded) {
  // tinyobjloader hands every `mtllib` line all the materials so far: a million lines naming
  // one library copied the whole list a million times. Now each library is read once (by its
  // real path, however it is spelt), and at most obj.material-libraries are read.
  const fs::path dir = fs::temp_directory_path() / "teardrop-obj-tests" / "libraries";
  fs::create_directories(dir);
  std::string mtl;
  for (int i = 0; i < 200; ++i) mtl += "newmtl m" + std::to_string(i) + "\nKd 1 0 0\n";
  std::ofstream(dir / "lib.mtl") << mtl;
  for (int i = 0; i < 4; ++i) std::ofstream(dir / ("l" + std::to_string(i) + ".mtl")) << "newmtl x" << i << "\n";
  std::string obj;
  for (int i = 0; i < 20000; ++i) obj += i % 2 ? "mtllib ./lib.mtl\n" : "mtllib lib.mtl\n";
  for (int i = 0; i < 4; ++i) obj += "mtllib l" + std::to_string(i) + ".mtl\n";
  obj += "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m199\nf 1 2 3\n";
  std::ofstream(dir / "many.obj") << obj;
  InputLimits three = inputLimits();
  three.materialLibraries = 3;
  ScopedInputLimits scope(three);
  PackedMesh mesh;
  ObjLoadReport report;
  std::string error;
  ASSERT_TRUE(loadObjPacked((dir / "many.obj").string(), {}, mesh, error, &report)) << error;
  EXPECT_EQ(mesh.materials.size(), 202u);  // lib.mtl once, l0 and l1; l2 and l3 refused
  EXPECT_EQ(mesh.shapes[0].materialIndex, 199);
  EXPECT_NE(report.warnings.find("l2.mtl': not read, the model has read 3 material libraries, "
                                 "over the limit of 3 (obj.material-libraries)"),
            std::string::npos)
      << report.warnings;
}

}  // namespace
}  // namespace td
