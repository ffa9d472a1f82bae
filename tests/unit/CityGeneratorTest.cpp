#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <tiny_obj_loader.h>

#include "citygen/CityGenerator.h"
#include "core/Image.h"
#include "core/JsonReader.h"

namespace td {
namespace {

namespace fs = std::filesystem;

// Test processes run in parallel: the pid keeps their folders apart.
fs::path tempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("teardrop-city-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  return dir;
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CityStats generateOrFail(double scale, uint32_t seed, const fs::path& dir) {
  CityStats stats;
  std::string error;
  EXPECT_TRUE(generateCity({scale, seed}, dir.string(), &stats, error)) << error;
  return stats;
}

// What a plain line-by-line reading of the OBJ finds.
struct ObjSummary {
  std::vector<std::array<double, 3>> positions, normals;
  size_t texcoords = 0, faces = 0, objects = 0;
  std::set<std::string> mtllibs, materials;
  int badFaces = 0;       // wrong corner count, index out of range, or not v/vt/vn
  int mirroredFaces = 0;  // the winding's normal disagrees with the face's vn
  bool texcoordsInside = true;
};

ObjSummary readObj(const fs::path& path) {
  ObjSummary s;
  std::ifstream in(path);
  std::string line;
  struct Corner {
    long v, t, n;
  };
  std::vector<std::vector<Corner>> faces;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "v" || tag == "vn") {
      std::array<double, 3> p{};
      words >> p[0] >> p[1] >> p[2];
      (tag == "v" ? s.positions : s.normals).push_back(p);
    } else if (tag == "vt") {
      double u = -1, v = -1;
      words >> u >> v;
      s.texcoordsInside = s.texcoordsInside && u > 0 && u < 1 && v > 0 && v < 1;
      ++s.texcoords;
    } else if (tag == "o") {
      ++s.objects;
    } else if (tag == "mtllib" || tag == "usemtl") {
      std::string name;
      words >> name;
      (tag == "mtllib" ? s.mtllibs : s.materials).insert(name);
    } else if (tag == "f") {
      std::vector<Corner> corners;
      std::string c;
      while (words >> c) {
        Corner k{0, 0, 0};
        if (std::sscanf(c.c_str(), "%ld/%ld/%ld", &k.v, &k.t, &k.n) != 3) k = {0, 0, 0};
        corners.push_back(k);
      }
      faces.push_back(corners);
    }
  }
  s.faces = faces.size();
  for (const auto& f : faces) {
    bool ok = f.size() == 4;
    for (const Corner& k : f)
      ok = ok && k.v >= 1 && size_t(k.v) <= s.positions.size() && k.t >= 1 &&
           size_t(k.t) <= s.texcoords && k.n >= 1 && size_t(k.n) <= s.normals.size();
    if (!ok) {
      ++s.badFaces;
      continue;
    }
    // Counter-clockwise seen from outside: (p1 - p0) x (p2 - p1) points along the normal.
    const auto& p0 = s.positions[f[0].v - 1];
    const auto& p1 = s.positions[f[1].v - 1];
    const auto& p2 = s.positions[f[2].v - 1];
    const auto& n = s.normals[f[0].n - 1];
    const double a[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
    const double b[3] = {p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]};
    const double c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                         a[0] * b[1] - a[1] * b[0]};
    const double length = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    if (length == 0 || (c[0] * n[0] + c[1] * n[1] + c[2] * n[2]) / length < 0.999)
      ++s.mirroredFaces;
  }
  return s;
}

TEST(CityGenerator, SameOptionsGiveIdenticalFiles) {
  const fs::path a = tempDir("same-a"), b = tempDir("same-b"), c = tempDir("same-c");
  generateOrFail(0.004, 3, a);
  generateOrFail(0.004, 3, b);
  generateOrFail(0.004, 4, c);
  for (const char* file : {"city.obj", "city.mtl", "city_atlas.png"}) {
    const std::string first = readFile(a / file);
    EXPECT_FALSE(first.empty()) << file;
    EXPECT_EQ(first, readFile(b / file)) << file << " differs between two identical runs";
  }
  EXPECT_NE(readFile(a / "city.obj"), readFile(c / "city.obj")) << "the seed changed nothing";
  for (const auto& d : {a, b, c}) fs::remove_all(d);
}

// city.view.json stands in a street: the eye's column is the middle of a street along z (the
// town plan, Town.h), 1.7 above the street's surface (a block top: whole numbers), over the
// town's ground and under its tallest block, looking 40 along z. The same seed gives the same
// file.
TEST(CityGenerator, StreetViewStandsInAStreetLookingAlongIt) {
  const fs::path a = tempDir("view-a"), b = tempDir("view-b");
  const CityStats stats = generateOrFail(0.02, 1, a);
  generateOrFail(0.02, 1, b);
  JsonValue v;
  std::string error;
  ASSERT_TRUE(readJsonFile((a / "city.view.json").string(), v, error)) << error;
  EXPECT_EQ(readFile(a / "city.view.json"), readFile(b / "city.view.json"));
  const JsonValue &eye = v.get("eye"), &target = v.get("target");
  ASSERT_EQ(eye.size(), 3u);
  ASSERT_EQ(target.size(), 3u);
  const int column = int(std::floor(eye[0].asNumber())) + stats.widthBlocks / 2;
  EXPECT_EQ((column + 12) % 24, 1) << "x " << eye[0].asNumber() << " is not a street's middle";
  const double height = eye[1].asNumber() - 1.7;
  EXPECT_NEAR(height, std::round(height), 1e-6) << "the eye is not 1.7 above a block top";
  EXPECT_GT(height, 0.0);
  EXPECT_LT(height, 64.0);
  EXPECT_EQ(target[0].asNumber(), eye[0].asNumber());
  EXPECT_EQ(target[1].asNumber(), eye[1].asNumber());
  EXPECT_NEAR(std::abs(target[2].asNumber() - eye[2].asNumber()), 40.0, 1e-6);
  for (const auto& d : {a, b}) fs::remove_all(d);
}

TEST(CityGenerator, CountsGrowLinearlyWithScale) {
  const fs::path dir = tempDir("linear");
  const CityStats small = generateOrFail(0.004, 1, dir);
  const CityStats big = generateOrFail(0.016, 1, dir);
  ASSERT_GT(small.triangles, 0u);
  // Four times the area: about four times the faces. At these sizes whole 24-block town cells
  // fall in or out (39 vs 79 blocks a side: 4.6 for seed 1), and the map's edge, whose
  // perimeter only doubles, pulls the other way; larger scales come within a few percent of 4.
  const double ratio = double(big.triangles) / double(small.triangles);
  EXPECT_GT(ratio, 3.0);
  EXPECT_LT(ratio, 5.5);
  const double positionRatio = double(big.positions) / double(small.positions);
  EXPECT_GT(positionRatio, 3.0);
  EXPECT_LT(positionRatio, 5.0);
  // Rungholt has 0.57 positions per triangle; blocks plus sub-block models land near it.
  const double perTriangle = double(big.positions) / double(big.triangles);
  EXPECT_GT(perTriangle, 0.45);
  EXPECT_LT(perTriangle, 0.7);
  fs::remove_all(dir);
}

TEST(CityGenerator, StatsMatchTheFile) {
  const fs::path dir = tempDir("stats");
  const CityStats stats = generateOrFail(0.01, 1, dir);
  const ObjSummary obj = readObj(dir / "city.obj");
  EXPECT_EQ(obj.positions.size(), stats.positions);
  EXPECT_EQ(obj.texcoords, stats.texcoords);
  EXPECT_EQ(obj.normals.size(), stats.normals);
  EXPECT_EQ(obj.faces, stats.faces);
  EXPECT_EQ(stats.triangles, 2 * stats.faces);
  EXPECT_EQ(obj.objects, size_t(stats.objects));
  EXPECT_EQ(fs::file_size(dir / "city.obj"), stats.objBytes);
  EXPECT_EQ(stats.materials, 4);
  EXPECT_GT(stats.milliseconds, 0.0);
  fs::remove_all(dir);
}

TEST(CityGenerator, EveryFaceIsAQuadWithIndicesInRangeWoundOutward) {
  const fs::path dir = tempDir("faces");
  generateOrFail(0.01, 2, dir);
  const ObjSummary obj = readObj(dir / "city.obj");
  ASSERT_GT(obj.faces, 1000u);
  EXPECT_EQ(obj.badFaces, 0);
  EXPECT_EQ(obj.mirroredFaces, 0);
  EXPECT_TRUE(obj.texcoordsInside) << "texcoords are inset by half a texel";
  // One `v` per distinct point.
  std::set<std::array<double, 3>> distinct(obj.positions.begin(), obj.positions.end());
  EXPECT_EQ(distinct.size(), obj.positions.size());
  fs::remove_all(dir);
}

TEST(CityGenerator, MtlListsTheMaterialsWithTheAtlas) {
  const fs::path dir = tempDir("mtl");
  generateOrFail(0.01, 1, dir);
  const ObjSummary obj = readObj(dir / "city.obj");
  EXPECT_EQ(obj.mtllibs, std::set<std::string>{"city.mtl"});
  const std::string mtl = readFile(dir / "city.mtl");
  for (const char* name : {"blocks", "water", "glass", "leaves"}) {
    EXPECT_NE(mtl.find(std::string("newmtl ") + name + "\n"), std::string::npos) << name;
    EXPECT_TRUE(obj.materials.count(name)) << name << " has no faces";
  }
  size_t maps = 0;
  for (size_t at = mtl.find("map_Kd city_atlas.png"); at != std::string::npos;
       at = mtl.find("map_Kd city_atlas.png", at + 1))
    ++maps;
  EXPECT_EQ(maps, 4u);
  EXPECT_NE(mtl.find("d 0.8"), std::string::npos) << "water is partly transparent";
  fs::remove_all(dir);
}

TEST(CityGenerator, AtlasDecodesAtItsPowerOfTwoSize) {
  const fs::path dir = tempDir("atlas");
  generateOrFail(0.001, 1, dir);
  Image atlas;
  std::string error;
  ASSERT_TRUE(loadImage((dir / "city_atlas.png").string(), atlas, error)) << error;
  EXPECT_EQ(atlas.width, 256);
  EXPECT_EQ(atlas.height, 256);
  // The grass-top tile (top-left) is green, not a placeholder.
  const uint8_t* grass = atlas.at(8, 8);
  EXPECT_GT(grass[1], grass[0]);
  EXPECT_GT(grass[1], grass[2]);
  fs::remove_all(dir);
}

TEST(CityGenerator, TinyScaleStillMakesATown) {
  const fs::path dir = tempDir("tiny");
  const CityStats stats = generateOrFail(0.001, 1, dir);
  EXPECT_GE(stats.triangles, 500u);
  EXPECT_GT(stats.positions, 0u);
  fs::remove_all(dir);
}

TEST(CityGenerator, TinyobjloaderReadsTheQuads) {
  const fs::path dir = tempDir("tinyobj");
  const CityStats stats = generateOrFail(0.004, 1, dir);
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  const std::string obj = (dir / "city.obj").string(), base = dir.string() + "/";
  ASSERT_TRUE(tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, obj.c_str(), base.c_str(),
                               /*triangulate=*/false))
      << err;
  EXPECT_TRUE(warn.empty()) << warn;
  EXPECT_EQ(attrib.vertices.size() / 3, stats.positions);
  EXPECT_EQ(attrib.texcoords.size() / 2, stats.texcoords);
  EXPECT_EQ(shapes.size(), size_t(stats.objects));
  ASSERT_EQ(materials.size(), 4u);
  EXPECT_EQ(materials[0].diffuse_texname, "city_atlas.png");
  size_t faces = 0;
  for (const auto& s : shapes)
    for (unsigned char n : s.mesh.num_face_vertices) {
      EXPECT_EQ(n, 4);
      ++faces;
    }
  EXPECT_EQ(faces, stats.faces);
  fs::remove_all(dir);
}

TEST(CityGenerator, ReportsGenerateAndWriteProgress) {
  const fs::path dir = tempDir("progress");
  std::map<std::string, ProgressEvent> last;
  CityStats stats;
  std::string error;
  ASSERT_TRUE(generateCity({0.004, 1}, dir.string(), &stats, error, [&](const ProgressEvent& e) {
    last[e.stage] = e;
  })) << error;
  ASSERT_TRUE(last.count("generate"));
  EXPECT_STREQ(last["generate"].unit, "tiles");
  EXPECT_EQ(last["generate"].done, last["generate"].total);
  ASSERT_TRUE(last.count("write"));
  EXPECT_STREQ(last["write"].unit, "bytes");
  EXPECT_EQ(last["write"].done, stats.objBytes);
  EXPECT_EQ(last["write"].total, stats.objBytes);
  fs::remove_all(dir);
}

TEST(CityGenerator, UnwritableDirectoryFailsNamingItAndLeavesNothing) {
  const std::string dir = "/proc/teardrop-nope";
  CityStats stats;
  std::string error;
  EXPECT_FALSE(generateCity({0.001, 1}, dir, &stats, error));
  EXPECT_NE(error.find(dir), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(CityGenerator, FailedObjWriteLeavesNoTemporaryOrHalfFile) {
  // A non-empty directory where city.obj should go: the final rename fails after the whole
  // file was written to its temporary.
  const fs::path dir = tempDir("blocked");
  fs::create_directories(dir / "city.obj" / "keep");
  std::string error;
  EXPECT_FALSE(generateCity({0.001, 1}, dir.string(), nullptr, error));
  EXPECT_NE(error.find((dir / "city.obj").string()), std::string::npos) << error;
  EXPECT_TRUE(fs::is_directory(dir / "city.obj"));
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos)
        << "left behind: " << entry.path();
  fs::remove_all(dir);
}

TEST(CityGenerator, RejectsScalesOutsideTheRange) {
  const fs::path dir = tempDir("badscale");
  for (double scale :
       {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity(), kMaxCityScale * 2}) {
    std::string error;
    EXPECT_FALSE(generateCity({scale, 1}, dir.string(), nullptr, error)) << scale;
    EXPECT_NE(error.find("scale"), std::string::npos) << error;
  }
  EXPECT_FALSE(fs::exists(dir)) << "nothing is created for a bad request";
}

}  // namespace
}  // namespace td
