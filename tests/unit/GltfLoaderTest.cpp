// The glTF loader (assets/GltfLoader.h): every file is written here, at test time, from JSON
// and binary buffers built in the test, as .gltf with an external .bin, with a data: URI, or
// as .glb. Values are exact where the arithmetic is (integer decoding, axis-aligned cross
// products); otherwise the tolerance says why.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>

#include "ErrorAssertions.h"
#include "GltfTestFiles.h"
#include "assets/GltfLoader.h"
#include "core/InputLimits.h"

namespace td {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace test;

const std::vector<float> kQuad = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};  // z = 0, counter-clockwise

// A quad's positions and a triangle-list index accessor.
json quadPrimitive(Builder& b, int mode = 4) {
  return {{"attributes", {{"POSITION", b.floats(kQuad, "VEC3", 3)}}},
          {"indices", b.indices(std::vector<uint16_t>{0, 1, 2, 0, 2, 3}, kUShort)},
          {"mode", mode}};
}

std::vector<uint32_t> indicesOf(const GltfModel& m) {
  return m.meshes.at(0).primitives.at(0).shape.indices;
}

// The trigonometry of a 90 degree quaternion and float rounding: products of cos 45 deg.
constexpr float kTrig = 1e-6f;

TEST(GltfLoader, HierarchyWithTrsAndMatrixGivesExactWorldMatrices) {
  Builder b;
  b.mesh(json::array({quadPrimitive(b)}));
  const float h = std::sqrt(0.5f);
  b.doc["nodes"][0]["translation"] = {1, 2, 3};
  b.doc["nodes"][0]["rotation"] = {0, 0, h, h};  // 90 degrees about +Z
  b.doc["nodes"][0]["scale"] = {2, 2, 2};
  b.doc["nodes"][0]["children"] = {1};
  b.doc["nodes"].push_back({{"name", "child"},
                            {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1}}});
  const GltfModel m = load(b.gltf(tempDir("hierarchy")));
  ASSERT_EQ(m.nodes.size(), 2u);
  EXPECT_EQ(m.sceneRoots, std::vector<int>{0});
  EXPECT_EQ(m.nodes[0].parent, -1);
  EXPECT_EQ(m.nodes[0].children, std::vector<int>{1});
  EXPECT_EQ(m.nodes[1].parent, 0);
  EXPECT_EQ(m.nodes[1].name, "child");
  EXPECT_EQ(m.nodes[0].mesh, 0);
  // Columns: R*S*x = (0,2,0), R*S*y = (-2,0,0), R*S*z = (0,0,2), t + R*S*(0,0,5) = (1,2,13).
  const glm::mat4 expected(0, 2, 0, 0, -2, 0, 0, 0, 0, 0, 2, 0, 1, 2, 13, 1);
  const glm::mat4 world = m.worldMatrix(1);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(world[c][r], expected[c][r], kTrig) << c << "," << r;
  EXPECT_EQ(m.worldMatrix(0)[3], glm::vec4(1, 2, 3, 1));
}

TEST(GltfLoader, ListsStripsAndFansBecomeTheSpecificationsTriangles) {
  const std::vector<float> five = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 2, 0};
  const auto run = [&](int mode, std::vector<uint16_t> idx) {
    Builder b;
    b.mesh(json::array({{{"attributes", {{"POSITION", b.floats(five, "VEC3", 3)}}},
                         {"indices", b.indices(idx, kUShort)},
                         {"mode", mode}}}));
    return indicesOf(load(b.gltf(tempDir("modes"))));
  };
  EXPECT_EQ(run(4, {0, 1, 2, 2, 1, 3}), (std::vector<uint32_t>{0, 1, 2, 2, 1, 3}));
  // Strip: odd triangles {v_i, v_i+2, v_i+1} keep the first one's winding.
  EXPECT_EQ(run(5, {0, 1, 2, 3, 4}), (std::vector<uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));
  // Fan: {v_i+1, v_i+2, v_0}.
  EXPECT_EQ(run(6, {0, 1, 2, 3, 4}), (std::vector<uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0}));
  // A strip's repeated index (a restart) makes degenerate triangles, which are dropped.
  EXPECT_EQ(run(5, {0, 1, 1, 2, 3}), (std::vector<uint32_t>{1, 2, 3}));
  // A non-indexed strip: the vertices in order.
  Builder b;
  b.mesh(json::array({{{"attributes", {{"POSITION", b.floats(five, "VEC3", 3)}}}, {"mode", 5}}}));
  EXPECT_EQ(indicesOf(load(b.gltf(tempDir("modes")))),
            (std::vector<uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));
}

TEST(GltfLoader, MissingNormalsAreGeneratedExactlyOnAFlatQuad) {
  Builder b;
  b.mesh(json::array({quadPrimitive(b)}));
  const GltfModel m = load(b.gltf(tempDir("normals")));
  const GltfPrimitive& p = m.meshes.at(0).primitives.at(0);
  EXPECT_TRUE(p.generatedNormals);
  EXPECT_FALSE(p.generatedTangents);  // no normal texture
  ASSERT_EQ(p.shape.vertices.size(), 4u);
  for (const Vertex& v : p.shape.vertices) EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
  EXPECT_EQ(p.shape.bounds.min, glm::vec3(0, 0, 0));
  EXPECT_EQ(p.shape.bounds.max, glm::vec3(1, 1, 0));
  EXPECT_EQ(p.shape.materialIndex, -1);
}

TEST(GltfLoader, NormalizedIntegersDecodeByTheSpecificationsFormulas) {
  Builder b;
  b.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
  b.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
  const int uv0 = b.accessor(b.view(std::vector<uint8_t>{0, 255, 51, 102, 255, 0, 1, 2}), kUByte, 4,
                             "VEC2", true);
  const int uv1 = b.accessor(b.view(std::vector<uint16_t>{0, 65535, 13107, 26214, 65535, 0, 1, 2}),
                             kUShort, 4, "VEC2", true);
  // RGB u8: alpha becomes 1. Stride 4 (vertex attributes align to 4 bytes).
  const int color = b.accessor(
      b.view(std::vector<uint8_t>{255, 0, 51, 0, 0, 255, 102, 0, 0, 0, 0, 0, 255, 255, 255, 0}, 4),
      kUByte, 4, "VEC3", true);
  // i8 normals: 127 is 1, -128 clamps to -1.
  const int normal = b.accessor(
      b.view(std::vector<int8_t>{0, 0, 127, 0, 0, 0, -128, 0, 0, 0, 127, 0, 0, 0, 127, 0}, 4), kByte,
      4, "VEC3", true);
  b.mesh(json::array({{{"attributes",
                        {{"POSITION", b.floats(kQuad, "VEC3", 3)},
                         {"NORMAL", normal},
                         {"TEXCOORD_0", uv0},
                         {"TEXCOORD_1", uv1},
                         {"COLOR_0", color}}},
                       {"indices", b.indices(std::vector<uint16_t>{0, 1, 2, 0, 2, 3}, kUShort)}}}));
  const GltfModel m = load(b.gltf(tempDir("normalized")));
  const GltfPrimitive& p = m.meshes.at(0).primitives.at(0);
  ASSERT_EQ(p.shape.vertices.size(), 4u);
  // c / 255 and c / 65535 in float: exact to the float nearest the quotient.
  EXPECT_EQ(p.shape.vertices[0].uv, glm::vec2(0.0f, 1.0f));
  EXPECT_EQ(p.shape.vertices[1].uv, glm::vec2(51.0f / 255.0f, 102.0f / 255.0f));
  EXPECT_EQ(p.shape.vertices[3].uv, glm::vec2(1.0f / 255.0f, 2.0f / 255.0f));
  ASSERT_EQ(p.uv1.size(), 4u);
  EXPECT_EQ(p.uv1[1], glm::vec2(13107.0f / 65535.0f, 26214.0f / 65535.0f));  // 0.2, 0.4
  EXPECT_EQ(p.uv1[2], glm::vec2(1.0f, 0.0f));
  ASSERT_EQ(p.colors.size(), 4u);
  EXPECT_EQ(p.colors[0], glm::vec4(1.0f, 0.0f, 51.0f / 255.0f, 1.0f));
  EXPECT_EQ(p.colors[1], glm::vec4(0.0f, 1.0f, 102.0f / 255.0f, 1.0f));
  EXPECT_EQ(p.colors[3], glm::vec4(1.0f, 1.0f, 1.0f, 1.0f));
  EXPECT_FALSE(p.generatedNormals);
  EXPECT_EQ(p.shape.vertices[0].normal, glm::vec3(0, 0, 1));
  EXPECT_EQ(p.shape.vertices[1].normal, glm::vec3(0, 0, -1));
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
}

TEST(GltfLoader, SparseAccessorsSubstituteTheirValues) {
  Builder b;
  const int positions = b.floats(kQuad, "VEC3", 3);
  b.doc["accessors"][positions]["sparse"] = {
      {"count", 2},
      {"indices", {{"bufferView", b.view(std::vector<uint8_t>{1, 3, 0, 0})}, {"componentType", kUByte}}},
      {"values", {{"bufferView", b.view(std::vector<float>{5, 6, 7, 8, 9, 10})}}}};
  // A sparse accessor with no bufferView: zeros, then its values.
  const int uv = b.accessor(-1, kFloat, 4, "VEC2");
  b.doc["accessors"][uv]["sparse"] = {
      {"count", 1},
      {"indices", {{"bufferView", b.view(std::vector<uint16_t>{2, 0})}, {"componentType", kUShort}}},
      {"values", {{"bufferView", b.view(std::vector<float>{0.25f, 0.75f})}}}};
  b.mesh(json::array({{{"attributes", {{"POSITION", positions}, {"TEXCOORD_0", uv}}},
                       {"indices", b.indices(std::vector<uint8_t>{0, 1, 2, 0, 2, 3}, kUByte)}}}));
  const GltfModel m = load(b.gltf(tempDir("sparse")));
  const std::vector<Vertex>& v = m.meshes.at(0).primitives.at(0).shape.vertices;
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0].position, glm::vec3(0, 0, 0));
  EXPECT_EQ(v[1].position, glm::vec3(5, 6, 7));
  EXPECT_EQ(v[2].position, glm::vec3(1, 1, 0));
  EXPECT_EQ(v[3].position, glm::vec3(8, 9, 10));
  EXPECT_EQ(v[0].uv, glm::vec2(0, 0));
  EXPECT_EQ(v[2].uv, glm::vec2(0.25f, 0.75f));
}

TEST(GltfLoader, EveryIndexTypeReadsTheSameTriangles) {
  const std::vector<uint32_t> expected = {0, 1, 2, 0, 2, 3};
  for (int type : {kUByte, kUShort, kUInt}) {
    Builder b;
    int idx = -1;
    if (type == kUByte) idx = b.indices(std::vector<uint8_t>{0, 1, 2, 0, 2, 3}, type);
    if (type == kUShort) idx = b.indices(std::vector<uint16_t>{0, 1, 2, 0, 2, 3}, type);
    if (type == kUInt) idx = b.indices(std::vector<uint32_t>{0, 1, 2, 0, 2, 3}, type);
    b.mesh(json::array({{{"attributes", {{"POSITION", b.floats(kQuad, "VEC3", 3)}}}, {"indices", idx}}}));
    EXPECT_EQ(indicesOf(load(b.gltf(tempDir("indices")))), expected) << type;
  }
}

TEST(GltfLoader, ExternalDataUriAndGlbBuffersLoadTheSameModel) {
  const fs::path dir = tempDir("buffers");
  const auto build = [] {
    Builder b;
    b.mesh(json::array({quadPrimitive(b)}));
    return b;
  };
  const GltfModel external = load(build().gltf(dir));
  const GltfModel embedded = load(build().embedded(dir));
  const GltfModel binary = load(build().binary(dir));
  for (const GltfModel* m : {&external, &embedded, &binary}) {
    ASSERT_EQ(m->meshes.size(), 1u);
    const MeshShape& s = m->meshes[0].primitives.at(0).shape;
    ASSERT_EQ(s.vertices.size(), 4u);
    for (size_t i = 0; i < 4; ++i)
      EXPECT_EQ(s.vertices[i].position, glm::vec3(kQuad[3 * i], kQuad[3 * i + 1], kQuad[3 * i + 2]));
    EXPECT_EQ(s.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    EXPECT_EQ(s.name, "m#0");
  }
  // Told apart by content: a GLB named .gltf still loads.
  fs::copy_file(dir / "model.glb", dir / "disguised.gltf");
  EXPECT_EQ(load((dir / "disguised.gltf").string()).meshes.size(), 1u);
}

TEST(GltfLoader, MaterialsTexturesSamplersAndTheirExtensionsAreRead) {
  const fs::path dir = tempDir("materials");
  Builder b;
  b.doc["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_emissive_strength",
                             "KHR_materials_unlit"};
  const std::string encoded = "\x89PNG not decoded here";
  writeBytes(dir / "base color.png", encoded);
  b.doc["images"] = {{{"uri", "base%20color.png"}},
                     {{"bufferView", b.view(std::vector<char>(encoded.begin(), encoded.end()))},
                      {"mimeType", "image/png"}},
                     {{"uri", "data:image/png;base64," + base64(encoded)}}};
  b.doc["samplers"] = {{{"magFilter", 9728}, {"minFilter", 9987}, {"wrapS", 33071}, {"wrapT", 33648}}};
  b.doc["textures"] = {{{"source", 0}, {"sampler", 0}}, {{"source", 1}}, {{"source", 2}}};
  b.doc["materials"] = {
      {{"name", "painted"},
       {"pbrMetallicRoughness",
        {{"baseColorFactor", {0.5, 0.25, 1, 0.75}},
         {"baseColorTexture",
          {{"index", 0},
           {"extensions",
            {{"KHR_texture_transform",
              {{"offset", {0.5, 0.25}}, {"scale", {2, 3}}, {"rotation", 0.5}, {"texCoord", 1}}}}}}},
         {"metallicFactor", 0.25},
         {"roughnessFactor", 0.5},
         {"metallicRoughnessTexture", {{"index", 1}}}}},
       {"normalTexture", {{"index", 1}, {"scale", 0.5}}},
       {"occlusionTexture", {{"index", 2}, {"strength", 0.25}, {"texCoord", 1}}},
       {"emissiveTexture", {{"index", 2}}},
       {"emissiveFactor", {1, 0.5, 0}},
       {"alphaMode", "MASK"},
       {"alphaCutoff", 0.25},
       {"doubleSided", true},
       {"extensions",
        {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4}}},
         {"KHR_materials_unlit", json::object()}}}}};
  json prim = quadPrimitive(b);
  prim["attributes"]["TEXCOORD_0"] = b.floats({0, 0, 1, 0, 1, 1, 0, 1}, "VEC2", 2);
  prim["material"] = 0;
  b.mesh(json::array({prim}));
  const GltfModel m = load(b.gltf(dir));
  ASSERT_EQ(m.materials.size(), 1u);
  const GltfMaterial& mat = m.materials[0];
  EXPECT_EQ(mat.name, "painted");
  EXPECT_EQ(mat.baseColorFactor, glm::vec4(0.5f, 0.25f, 1.0f, 0.75f));
  EXPECT_EQ(mat.baseColorTexture.texture, 0);
  EXPECT_EQ(mat.baseColorTexture.texCoord, 1);  // the transform's texCoord overrides
  EXPECT_TRUE(mat.baseColorTexture.transform.present);
  EXPECT_EQ(mat.baseColorTexture.transform.offset, glm::vec2(0.5f, 0.25f));
  EXPECT_EQ(mat.baseColorTexture.transform.scale, glm::vec2(2.0f, 3.0f));
  EXPECT_EQ(mat.baseColorTexture.transform.rotation, 0.5f);
  EXPECT_EQ(mat.metallicFactor, 0.25f);
  EXPECT_EQ(mat.roughnessFactor, 0.5f);
  EXPECT_EQ(mat.metallicRoughnessTexture.texture, 1);
  EXPECT_FALSE(mat.metallicRoughnessTexture.transform.present);
  EXPECT_EQ(mat.normalTexture.texture, 1);
  EXPECT_EQ(mat.normalScale, 0.5f);
  EXPECT_EQ(mat.occlusionTexture.texture, 2);
  EXPECT_EQ(mat.occlusionTexture.texCoord, 1);
  EXPECT_EQ(mat.occlusionStrength, 0.25f);
  EXPECT_EQ(mat.emissiveTexture.texture, 2);
  EXPECT_EQ(mat.emissiveFactor, glm::vec3(1.0f, 0.5f, 0.0f));
  EXPECT_EQ(mat.emissiveStrength, 4.0f);
  EXPECT_EQ(mat.alphaMode, GltfAlphaMode::Mask);
  EXPECT_EQ(mat.alphaCutoff, 0.25f);
  EXPECT_TRUE(mat.doubleSided);
  EXPECT_TRUE(mat.unlit);
  ASSERT_EQ(m.textures.size(), 3u);
  EXPECT_EQ(m.textures[0].image, 0);
  EXPECT_EQ(m.textures[0].sampler, 0);
  EXPECT_EQ(m.textures[1].sampler, -1);
  ASSERT_EQ(m.samplers.size(), 1u);
  EXPECT_EQ(m.samplers[0].magFilter, 9728);
  EXPECT_EQ(m.samplers[0].minFilter, 9987);
  EXPECT_EQ(m.samplers[0].wrapS, 33071);
  EXPECT_EQ(m.samplers[0].wrapT, 33648);
  ASSERT_EQ(m.images.size(), 3u);
  EXPECT_EQ(m.images[0].path, (dir / "base color.png").string());  // percent-decoded
  EXPECT_TRUE(m.images[0].found);
  EXPECT_TRUE(m.images[0].bytes.empty());
  const std::vector<uint8_t> bytes(encoded.begin(), encoded.end());
  EXPECT_EQ(m.images[1].bytes, bytes);
  EXPECT_EQ(m.images[1].mimeType, "image/png");
  EXPECT_EQ(m.images[2].bytes, bytes);
  EXPECT_EQ(m.images[2].mimeType, "image/png");
  // The normal texture asks for tangents: the quad's u runs along +x.
  const GltfPrimitive& p = m.meshes.at(0).primitives.at(0);
  EXPECT_TRUE(p.generatedTangents);
  EXPECT_EQ(p.shape.materialIndex, 0);
  for (const Vertex& v : p.shape.vertices) EXPECT_EQ(v.tangent, glm::vec4(1, 0, 0, 1));
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
}

TEST(GltfLoader, CamerasAreRead) {
  Builder b;
  b.mesh(json::array({quadPrimitive(b)}));
  b.doc["cameras"] = {
      {{"name", "eye"}, {"type", "perspective"},
       {"perspective", {{"yfov", 0.75}, {"aspectRatio", 1.5}, {"znear", 0.125}, {"zfar", 100}}}},
      {{"type", "perspective"}, {"perspective", {{"yfov", 1}, {"znear", 0.5}}}},
      {{"type", "orthographic"},
       {"orthographic", {{"xmag", 2}, {"ymag", 3}, {"znear", 0.5}, {"zfar", 10}}}}};
  b.doc["nodes"][0]["camera"] = 0;
  const GltfModel m = load(b.gltf(tempDir("cameras")));
  ASSERT_EQ(m.cameras.size(), 3u);
  EXPECT_EQ(m.nodes[0].camera, 0);
  EXPECT_EQ(m.cameras[0].name, "eye");
  EXPECT_FALSE(m.cameras[0].orthographic);
  EXPECT_EQ(m.cameras[0].yfov, 0.75f);
  EXPECT_EQ(m.cameras[0].aspectRatio, 1.5f);
  EXPECT_EQ(m.cameras[0].znear, 0.125f);
  EXPECT_EQ(m.cameras[0].zfar, 100.0f);
  EXPECT_EQ(m.cameras[1].zfar, 0.0f);  // infinite
  EXPECT_EQ(m.cameras[1].aspectRatio, 0.0f);  // the viewport's
  EXPECT_TRUE(m.cameras[2].orthographic);
  EXPECT_EQ(m.cameras[2].xmag, 2.0f);
  EXPECT_EQ(m.cameras[2].ymag, 3.0f);
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
}

TEST(GltfLoader, PointsAndLinesAreSkippedWithAWarningNamingMeshAndPrimitive) {
  Builder b;
  const int positions = b.floats(kQuad, "VEC3", 3);
  b.mesh(json::array({{{"attributes", {{"POSITION", positions}}}, {"mode", 0}},
                      {{"attributes", {{"POSITION", positions}}}, {"mode", 4}},
                      {{"attributes", {{"POSITION", positions}}}, {"mode", 3}}}),
         "cloud");
  const std::string path = b.gltf(tempDir("points"));
  const GltfModel m = load(path);
  ASSERT_EQ(m.meshes.at(0).primitives.size(), 1u);  // the triangles
  ASSERT_EQ(m.warnings.size(), 3u);
  EXPECT_EQ(m.warnings[0], path + ": mesh 'cloud' primitive 0 (/meshes/0/primitives/0): mode POINTS "
                                  "skipped (only triangles are drawn)");
  // Four vertices as a list: one triangle, the fourth index left over.
  EXPECT_NE(m.warnings[1].find("primitive 1 (/meshes/0/primitives/1): 4 indices is not a multiple"),
            std::string::npos) << m.warnings[1];
  EXPECT_NE(m.warnings[2].find("primitive 2 (/meshes/0/primitives/2): mode LINE_STRIP skipped"),
            std::string::npos) << m.warnings[2];
}

TEST(GltfLoader, MissingImageIsAWarningNamingTheFile) {
  const fs::path dir = tempDir("missing-image");
  Builder b;
  b.mesh(json::array({quadPrimitive(b)}));
  b.doc["images"] = {{{"uri", "gone.png"}}};
  b.doc["textures"] = {{{"source", 0}}};
  const GltfModel m = load(b.gltf(dir));
  ASSERT_EQ(m.images.size(), 1u);
  EXPECT_FALSE(m.images[0].found);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("/images/0: image '" + (dir / "gone.png").string() + "' not found"),
            std::string::npos) << m.warnings[0];
}

// ---- Bad files: each fails naming the file, the JSON pointer and the cause.

TEST(GltfLoaderBadFiles, IndexOutOfRangeOfTheVertexCount) {
  Builder b;
  b.mesh(json::array({{{"attributes", {{"POSITION", b.floats(kQuad, "VEC3", 3)}}},
                       {"indices", b.indices(std::vector<uint16_t>{0, 1, 7}, kUShort)}}}));
  const std::string path = b.gltf(tempDir("bad-index"));
  EXPECT_EQ(failure(path), path + ": /meshes/0/primitives/0: index 7 (element 2 of /accessors/1) "
                                  "is out of range of the vertex count 4");
}

TEST(GltfLoaderBadFiles, AccessorPastItsBufferView) {
  Builder b;
  b.mesh(json::array({quadPrimitive(b)}));
  b.doc["accessors"][0]["count"] = 9000;
  const std::string path = b.gltf(tempDir("bad-accessor"));
  EXPECT_EQ(failure(path).rfind(path + ": /meshes/0/primitives/0/attributes/POSITION: /accessors/0: "
                                       "count 9000 exceeds its bufferView (byteLength 48",
                                0),
            0u)
      << failure(path);
}

TEST(GltfLoaderBadFiles, BufferViewPastItsBuffer) {
  Builder b;
  b.mesh(json::array({quadPrimitive(b)}));
  const std::string dir = tempDir("bad-view").string();
  b.doc["bufferViews"][0]["byteLength"] = 4000;
  const std::string path = b.gltf(dir);
  EXPECT_NE(failure(path).find(path + ": /meshes/0/primitives/0/attributes/POSITION: /accessors/0: "
                                      "bufferView 0: /bufferViews/0: byteOffset 0 + byteLength 4000 "
                                      "exceeds its buffer (byteLength 60)"),
            std::string::npos)
      << failure(path);
}

TEST(GltfLoaderBadFiles, MissingBinIsNamed) {
  const fs::path dir = tempDir("missing-bin");
  Builder b;
  b.mesh(json::array({quadPrimitive(b)}));
  const std::string path = b.gltf(dir);
  fs::remove(dir / "model.bin");
  EXPECT_EQ(failure(path, ErrorId::FileNotFound),
            path + ": /buffers/0: buffer file '" + (dir / "model.bin").string() + "' not found");
}

TEST(GltfLoaderBadFiles, WrongJsonTypesNameTheFileAndPointer) {
  const auto broken = [](const std::function<void(json&)>& edit) {
    Builder b;
    b.mesh(json::array({quadPrimitive(b)}));
    edit(b.doc);
    return b.gltf(tempDir("bad-types"));
  };
  std::string path = broken([](json& d) { d["accessors"][0]["count"] = "four"; });
  EXPECT_EQ(failure(path), path + ": /accessors/0/count: \"four\" where an integer from 0 to "
                                  "2147483647 is expected");
  // tinygltf would read 1.0 as no mesh, and 2^32 + 1 as 1.
  path = broken([](json& d) { d["nodes"][0]["mesh"] = 1.0; });
  EXPECT_EQ(failure(path), path + ": /nodes/0/mesh: 1.0 where an integer from 0 to 2147483647 is "
                                  "expected");
  path = broken([](json& d) { d["accessors"][0]["bufferView"] = 4294967297u; });
  EXPECT_EQ(failure(path), path + ": /accessors/0/bufferView: 4294967297 where an integer from 0 to "
                                  "2147483647 is expected");
  // tinygltf alone would read these as absent.
  path = broken([](json& d) { d["nodes"][0]["children"] = 3; });
  EXPECT_EQ(failure(path), path + ": /nodes/0/children: 3 where an array of integers from 0 to "
                                  "2147483647 is expected");
  path = broken([](json& d) { d["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = -1; });
  EXPECT_EQ(failure(path), path + ": /meshes/0/primitives/0/attributes/NORMAL: -1 where an accessor "
                                  "index is expected");
  path = broken([](json& d) { d["meshes"] = json::object(); });
  EXPECT_EQ(failure(path), path + ": /meshes: not an array");
  // Not JSON at all: tinygltf's parser names the cause, after the file.
  writeBytes(path, "{\"asset\": {\"version\": \"2.0\"}, ");
  EXPECT_EQ(failure(path).rfind(path + ": ", 0), 0u) << failure(path);
}

TEST(GltfLoaderBadFiles, NodeThatIsItsOwnAncestorOrHasTwoParents) {
  const auto nodes = [](const json& list) {
    Builder b;
    b.mesh(json::array({quadPrimitive(b)}));
    b.doc["nodes"] = list;
    b.doc["scenes"] = json::array({{{"nodes", json::array()}}});
    return b.gltf(tempDir("cycle"));
  };
  std::string path = nodes({{{"children", {1}}}, {{"children", {0}}}});
  EXPECT_EQ(failure(path), path + ": /nodes/0: node 0 is its own ancestor (a cycle through its children)");
  path = nodes({{{"children", {0}}}});
  EXPECT_EQ(failure(path), path + ": /nodes/0/children/0: node 0 is its own child");
  path = nodes({{{"children", {2}}}, {{"children", {2}}}, json::object()});
  EXPECT_EQ(failure(path), path + ": /nodes/1/children/0: node 2 has two parents (nodes 0 and 1)");
}

TEST(GltfLoaderBadFiles, NonFinitePositionsAreRefusedNamingTheAccessor) {
  for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    Builder b;
    std::vector<float> quad = kQuad;
    quad[4] = bad;  // vertex 1's y
    b.mesh(json::array({{{"attributes", {{"POSITION", b.floats(quad, "VEC3", 3)}}}}}));
    const std::string path = b.gltf(tempDir("non-finite"));
    EXPECT_EQ(failure(path).rfind(path + ": /accessors/0: POSITION element 1 is not finite", 0), 0u)
        << failure(path);
  }
}

TEST(GltfLoaderBadFiles, UnsupportedRequiredExtensionsAreNamed) {
  for (const char* name : {"KHR_draco_mesh_compression", "EXT_meshopt_compression", "EXT_unknown"}) {
    Builder b;
    b.mesh(json::array({quadPrimitive(b)}));
    b.doc["extensionsUsed"] = {"KHR_materials_unlit", name};
    b.doc["extensionsRequired"] = {"KHR_materials_unlit", name};
    const std::string path = b.gltf(tempDir("required"));
    EXPECT_EQ(failure(path, ErrorId::GltfUnsupported),
              path + ": /extensionsRequired/1: requires extension " + name +
                  ", which this build does not support");
  }
  // Used but not required: a warning.
  Builder b;
  b.mesh(json::array({quadPrimitive(b)}));
  b.doc["extensionsUsed"] = {"EXT_unknown"};
  const std::string path = b.gltf(tempDir("required"));
  const GltfModel m = load(path);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_EQ(m.warnings[0], path + ": /extensionsUsed/0: extension EXT_unknown is not read (what it "
                                  "adds is ignored)");
}

TEST(GltfLoaderBadFiles, TruncatedGlb) {
  const fs::path dir = tempDir("truncated");
  Builder b;
  b.mesh(json::array({quadPrimitive(b)}));
  const std::string whole = [&] {
    const std::string path = b.binary(dir);
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }();
  const std::string path = (dir / "cut.glb").string();
  writeBytes(path, whole.substr(0, whole.size() - 10));
  EXPECT_EQ(failure(path), path + ": truncated GLB: its header says " + std::to_string(whole.size()) +
                               " bytes, the file has " + std::to_string(whole.size() - 10));
  writeBytes(path, whole.substr(0, 7));
  EXPECT_EQ(failure(path), path + ": truncated GLB: 7 bytes, its header is 12");
  // The BIN chunk claiming 4 bytes more than are there (inside the 8 bytes tinygltf 2.7's own
  // check forgets), and claiming far more.
  const uint32_t jsonLength = uint32_t(uint8_t(whole[12])) | uint32_t(uint8_t(whole[13])) << 8;
  const size_t binHeader = 20 + jsonLength;
  for (uint32_t extra : {4u, 1u << 30}) {
    std::string cut = whole;
    const uint32_t claimed = uint32_t(whole.size() - binHeader - 8) + extra;
    std::memcpy(&cut[binHeader], &claimed, 4);
    writeBytes(path, cut);
    EXPECT_EQ(failure(path), path + ": truncated GLB: chunk 1 (" + std::to_string(claimed) +
                                 " bytes at byte " + std::to_string(binHeader + 8) +
                                 ") runs past its length " + std::to_string(whole.size()));
  }
}

TEST(GltfLoaderBadFiles, FilesOverTheSizeLimitAreRefusedBeforeReading) {
  Builder b;
  b.mesh(json::array({quadPrimitive(b)}));
  const std::string path = b.gltf(tempDir("limit"));
  InputLimits limits;
  limits.gltfFileBytes = 64;  // the .gltf is a few hundred bytes, the .bin 60
  ScopedInputLimits scoped(limits);
  GltfModel m;
  std::string error;
  EXPECT_FALSE(loadGltf(path, m, error));
  EXPECT_EQ(errorIdOf(error), ErrorId::InputLimit) << error;
  EXPECT_NE(error.find("file.gltf-bytes"), std::string::npos) << error;
}

// Nothing crashes: every prefix of a GLB and of a .gltf, and every byte flipped, either loads
// or fails with a message naming the file (the fuzz target, fuzz/gltf_fuzzer.cpp, goes further).
TEST(GltfLoaderBadFiles, NoPrefixOrFlippedByteCrashes) {
  Builder b;
  json prim = quadPrimitive(b);
  prim["attributes"]["TEXCOORD_0"] = b.floats({0, 0, 1, 0, 1, 1, 0, 1}, "VEC2", 2);
  b.mesh(json::array({prim}));
  b.doc["nodes"][0]["children"] = {1};
  b.doc["nodes"].push_back({{"translation", {1, 2, 3}}});
  b.buffer(nullptr);
  const std::string whole = glb(b.doc.dump(), b.bin);
  const std::string name = "memory.glb";
  const auto run = [&](const std::string& bytes) {
    GltfModel m;
    std::string error;
    if (!loadGltfFromMemory(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), name, m,
                            error)) {
      EXPECT_EQ(error.rfind(name + ": ", 0), 0u) << error;
    }
  };
  for (size_t n = 0; n < whole.size(); ++n) run(whole.substr(0, n));
  for (size_t i = 0; i < whole.size(); ++i) {
    std::string flipped = whole;
    flipped[i] = char(flipped[i] ^ 0x5a);
    run(flipped);
  }
}

}  // namespace
}  // namespace td
