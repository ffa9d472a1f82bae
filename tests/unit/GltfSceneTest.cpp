// A glTF model as scene objects (builders/GltfScene.h), from models built in memory: the nodes'
// hierarchy and transforms, meshes shared between nodes, shapes cut into culling chunks, the
// file's cameras, uv conventions and materials. Exact where the arithmetic is; the tolerance
// of a transform says why.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "assets/PackedMesh.h"
#include "builders/GltfScene.h"
#include "builders/ModelTextures.h"
#include "builders/SceneFile.h"
#include "render/Material.h"
#include "scene/Camera.h"
#include "scene/Mesh.h"
#include "scene/MeshRenderer.h"

namespace td {
namespace {

// A quad (two triangles) in z = 0 with uvs at its corners, glTF's way (v down).
GltfPrimitive quad(int material = -1) {
  GltfPrimitive p;
  const glm::vec3 corners[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const glm::vec2 uvs[4] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  for (int i = 0; i < 4; ++i) {
    Vertex v;
    v.position = corners[i];
    v.normal = {0, 0, 1};
    v.uv = uvs[i];
    p.shape.vertices.push_back(v);
    p.shape.bounds.expand(v.position);
  }
  p.shape.indices = {0, 1, 2, 0, 2, 3};
  p.shape.materialIndex = material;
  return p;
}

// A grid of n x n quads over [0, n] x [0, n] (2 n^2 triangles).
GltfPrimitive grid(int n) {
  GltfPrimitive p;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      Vertex v;
      v.position = {float(x), float(y), 0.0f};
      v.normal = {0, 0, 1};
      p.shape.vertices.push_back(v);
      p.shape.bounds.expand(v.position);
    }
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const uint32_t a = uint32_t(y * (n + 1) + x), b = a + 1, c = a + uint32_t(n) + 2, d = a + uint32_t(n) + 1;
      for (uint32_t i : {a, b, c, a, c, d}) p.shape.indices.push_back(i);
    }
  return p;
}

GltfNode node(const std::string& name, int parent, glm::mat4 local, int mesh = -1) {
  GltfNode n;
  n.name = name;
  n.parent = parent;
  n.local = local;
  n.mesh = mesh;
  return n;
}

// The world matrix drawn for a node agrees with the file's (translation, a 90 degree turn and
// a scale through two levels; 1e-5: the rotation goes through a quaternion).
TEST(GltfScene, NodesBecomeObjectsWithTheFilesHierarchyAndWorldMatrices) {
  GltfModel m;
  m.meshes.push_back({"quad", {quad()}});
  const glm::mat4 parentLocal = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3));
  const glm::mat4 childLocal = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -4)) *
                               glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 1, 0)) *
                               glm::scale(glm::mat4(1.0f), glm::vec3(2, 3, 0.5f));
  m.nodes = {node("parent", -1, parentLocal), node("child", 0, childLocal, 0)};
  m.nodes[0].children = {1};
  m.sceneRoots = {0};
  Scene scene;
  ModelTextures textures;
  GltfSceneReport report;
  GameObject& root = addGltfModel(m, "model", scene, textures, &report);
  GameObject* child = scene.find("child");
  ASSERT_NE(child, nullptr);
  ASSERT_NE(scene.find("parent"), nullptr);
  EXPECT_EQ(child->transform().parent(), &scene.find("parent")->transform());
  EXPECT_EQ(scene.find("parent")->transform().parent(), &root.transform());
  const glm::mat4 drawn = child->transform().worldMatrix(), expected = m.worldMatrix(1);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(drawn[c][r], expected[c][r], 1e-5f) << c << "," << r;
  ASSERT_NE(child->getComponent<Mesh>(), nullptr);
  EXPECT_EQ(report.nodes, 2u);
  EXPECT_EQ(report.triangles, 2u);
}

// Two nodes showing one mesh share its packed data (one upload), and each gets its materials.
TEST(GltfScene, NodesSharingAMeshShareItsData) {
  GltfModel m;
  m.meshes.push_back({"quad", {quad()}});
  m.nodes = {node("a", -1, glm::mat4(1.0f), 0), node("b", -1, glm::translate(glm::mat4(1.0f), {2, 0, 0}), 0)};
  m.sceneRoots = {0, 1};
  Scene scene;
  ModelTextures textures;
  GltfSceneReport report;
  addGltfModel(m, "model", scene, textures, &report);
  const Mesh* a = scene.find("a")->getComponent<Mesh>();
  const Mesh* b = scene.find("b")->getComponent<Mesh>();
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->data(), b->data());
  EXPECT_EQ(report.meshes, 1u);
  EXPECT_EQ(scene.find("b")->getComponent<MeshRenderer>()->materials().size(), 1u);
}

// A primitive of 8192 triangles is sorted along a Morton curve and cut into 4 chunks of 2048,
// which cover every index once, each within its bounds; a small one stays one chunk.
TEST(GltfScene, LargePrimitivesAreCutIntoCullingChunks) {
  GltfModel m;
  m.meshes.push_back({"grid", {grid(64), quad()}});
  m.nodes = {node("grid", -1, glm::mat4(1.0f), 0)};
  m.sceneRoots = {0};
  Scene scene;
  ModelTextures textures;
  GltfSceneReport report;
  addGltfModel(m, "model", scene, textures, &report);
  const PackedMesh& packed = *scene.find("grid")->getComponent<Mesh>()->data();
  ASSERT_EQ(packed.shapes.size(), 2u);
  const PackedShape& s = packed.shapes[0];
  ASSERT_EQ(s.chunks.size(), 4u);
  uint32_t next = 0;
  MeshData unpacked = unpackMesh(packed);
  for (const MeshChunk& c : s.chunks) {
    EXPECT_EQ(c.firstIndex, next);
    EXPECT_EQ(c.indexCount, 3u * 2048u);
    next += c.indexCount;
    for (uint32_t i = c.firstIndex; i < c.firstIndex + c.indexCount; ++i) {
      const glm::vec3 p = unpacked.shapes[0].vertices[s.index(i)].position;
      EXPECT_TRUE(p.x >= c.bounds.min.x && p.x <= c.bounds.max.x && p.y >= c.bounds.min.y && p.y <= c.bounds.max.y);
    }
    // Spatial order: a chunk is a quarter of the grid, not a strip across it.
    EXPECT_LE(c.bounds.max.x - c.bounds.min.x, 33.0f);
    EXPECT_LE(c.bounds.max.y - c.bounds.min.y, 33.0f);
  }
  EXPECT_EQ(next, s.indexCount);
  EXPECT_EQ(packed.shapes[1].chunks.size(), 1u);
  EXPECT_EQ(report.chunks, 5u);
}

// glTF's uv origin is the image's top-left, the engine's its bottom-left: v becomes 1 - v,
// after KHR_texture_transform (offset, then rotation, then scale, applied to the file's uv).
TEST(GltfScene, UvsFollowTheEnginesOriginAfterTheTextureTransform) {
  GltfModel m;
  m.images.push_back({});
  m.images[0].found = false;  // no pixels needed: the placeholder stands in
  m.textures.push_back({0, -1});
  GltfMaterial plain, moved;
  plain.baseColorTexture.texture = 0;
  moved.baseColorTexture.texture = 0;
  moved.baseColorTexture.transform.present = true;
  moved.baseColorTexture.transform.offset = {0.5f, 0.0f};
  moved.baseColorTexture.transform.scale = {0.5f, 0.5f};
  m.materials = {plain, moved};
  m.meshes.push_back({"plain", {quad(0)}});
  m.meshes.push_back({"moved", {quad(1)}});
  m.nodes = {node("plain", -1, glm::mat4(1.0f), 0), node("moved", -1, glm::mat4(1.0f), 1)};
  m.sceneRoots = {0, 1};
  Scene scene;
  ModelTextures textures;
  addGltfModel(m, "model", scene, textures);
  const MeshData plainData = unpackMesh(*scene.find("plain")->getComponent<Mesh>()->data());
  const MeshData movedData = unpackMesh(*scene.find("moved")->getComponent<Mesh>()->data());
  // Corner 0: glTF uv (0, 1), the image's bottom-left.
  EXPECT_EQ(plainData.shapes[0].vertices[0].uv, glm::vec2(0.0f, 0.0f));
  EXPECT_EQ(plainData.shapes[0].vertices[2].uv, glm::vec2(1.0f, 1.0f));
  // Moved: (0, 1) * 0.5 + (0.5, 0) = (0.5, 0.5), so engine (0.5, 0.5); (1, 0) -> (1, 0) -> (1, 1).
  EXPECT_EQ(movedData.shapes[0].vertices[0].uv, glm::vec2(0.5f, 0.5f));
  EXPECT_EQ(movedData.shapes[0].vertices[2].uv, glm::vec2(1.0f, 1.0f));
  EXPECT_EQ(movedData.shapes[0].vertices[1].uv, glm::vec2(1.0f, 0.5f));
}

// The file's cameras are Camera components on their nodes, disabled: the viewer's framed
// camera stays current until one is chosen.
TEST(GltfScene, TheFilesCamerasAreThereDisabled) {
  GltfModel m;
  GltfCamera c;
  c.yfov = 0.5f;
  c.znear = 0.1f;
  c.zfar = 50.0f;
  m.cameras.push_back(c);
  m.nodes = {node("cam", -1, glm::translate(glm::mat4(1.0f), {0, 1, 5}))};
  m.nodes[0].camera = 0;
  m.sceneRoots = {0};
  Scene scene;
  Camera* viewer = scene.createObject("viewer").addComponent<Camera>();
  ModelTextures textures;
  GltfSceneReport report;
  addGltfModel(m, "model", scene, textures, &report);
  const Camera* fromFile = scene.find("cam")->getComponent<Camera>();
  ASSERT_NE(fromFile, nullptr);
  EXPECT_FALSE(fromFile->enabled());
  EXPECT_FLOAT_EQ(fromFile->fieldOfView(), glm::degrees(0.5f));
  EXPECT_FLOAT_EQ(fromFile->nearPlane(), 0.1f);
  EXPECT_FLOAT_EQ(fromFile->farPlane(), 50.0f);
  EXPECT_EQ(scene.currentCamera(), viewer);
  EXPECT_EQ(report.cameras, 1u);
}

// KHR_materials_unlit draws the base colour as it is; a primitive without a material gets
// glTF's default one.
TEST(GltfScene, UnlitMaterialsAndTheDefaultMaterial) {
  GltfModel m;
  GltfMaterial unlit;
  unlit.unlit = true;
  unlit.baseColorFactor = {0.2f, 0.4f, 0.6f, 1.0f};
  m.materials = {unlit};
  m.meshes.push_back({"two", {quad(0), quad(-1)}});
  m.nodes = {node("two", -1, glm::mat4(1.0f), 0)};
  m.sceneRoots = {0};
  Scene scene;
  ModelTextures textures;
  addGltfModel(m, "model", scene, textures);
  const auto& materials = scene.find("two")->getComponent<MeshRenderer>()->materials();
  ASSERT_EQ(materials.size(), 2u);
  EXPECT_EQ(materials[0]->shader(), "basic");
  const MaterialValue* color = materials[0]->get("color");
  ASSERT_NE(color, nullptr);
  EXPECT_EQ(std::get<glm::vec3>(*color), glm::vec3(0.2f, 0.4f, 0.6f));
  EXPECT_EQ(materials[1]->shader(), "pbr");
}

// A metallic-roughness material's factors, emissive strength, alpha mode and sidedness.
TEST(GltfScene, MaterialsCarryTheirFactorsAlphaModeAndSides) {
  GltfModel m;
  GltfMaterial g;
  g.baseColorFactor = {0.5f, 0.25f, 1.0f, 0.5f};
  g.metallicFactor = 0.25f;
  g.roughnessFactor = 0.75f;
  g.emissiveFactor = {1.0f, 0.5f, 0.0f};
  g.emissiveStrength = 4.0f;
  g.alphaMode = GltfAlphaMode::Mask;
  g.alphaCutoff = 0.3f;
  g.doubleSided = true;
  m.materials = {g};
  ModelTextures textures;
  std::vector<std::string> warnings;
  const auto material = fromGltfMaterial(m, m.materials[0], textures, warnings);
  EXPECT_EQ(material->shader(), "pbr");
  EXPECT_EQ(std::get<glm::vec4>(*material->get("baseColorFactor")), g.baseColorFactor);
  EXPECT_EQ(std::get<float>(*material->get("metallicFactor")), 0.25f);
  EXPECT_EQ(std::get<float>(*material->get("roughnessFactor")), 0.75f);
  EXPECT_EQ(std::get<glm::vec3>(*material->get("emissiveFactor")), glm::vec3(4.0f, 2.0f, 0.0f));
  EXPECT_EQ(std::get<float>(*material->get("alphaCutoff")), 0.3f);
  EXPECT_EQ(material->alphaMode(), Material::AlphaMode::Mask);
  EXPECT_TRUE(material->doubleSided());
  EXPECT_TRUE(warnings.empty());
}

TEST(GltfScene, GltfPathsAreToldByExtension) {
  EXPECT_TRUE(isGltfPath("a/b.gltf"));
  EXPECT_TRUE(isGltfPath("B.GLB"));
  EXPECT_FALSE(isGltfPath("model.obj"));
  EXPECT_FALSE(isGltfPath("gltf"));
}

}  // namespace
}  // namespace td

namespace td {
namespace {

// A scene file's mesh.model may name a .gltf: its nodes go under the object, which keeps its
// own transform; a material given beside it is ignored with a warning.
TEST(GltfScene, SceneFilesPlaceAGltfModelUnderTheirObject) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("teardrop-gltf-scene-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::ofstream(dir / "tri.bin", std::ios::binary).write(reinterpret_cast<const char*>(positions), sizeof positions);
  std::ofstream(dir / "tri.gltf") << R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"name": "tri", "mesh": 0, "translation": [0, 0, -1]}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                   "min": [0, 0, 0], "max": [1, 1, 0]}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "buffers": [{"uri": "tri.bin", "byteLength": 36}]})";
  std::ofstream(dir / "scene.json") << R"({"objects": [
    {"name": "holder", "transform": {"position": [5, 0, 0]},
     "mesh": {"model": "tri.gltf"}, "material": {"basic": {"color": [1, 0, 0]}}},
    {"name": "cam", "camera": {}}]})";
  Scene scene;
  SceneFileSettings settings;
  std::string error;
  ASSERT_TRUE(loadSceneFile((dir / "scene.json").string(), scene, settings, error)) << error;
  GameObject* tri = scene.find("tri");
  ASSERT_NE(tri, nullptr);
  ASSERT_NE(tri->getComponent<Mesh>(), nullptr);
  const glm::vec3 p = glm::vec3(tri->transform().worldMatrix()[3]);
  EXPECT_EQ(p, glm::vec3(5, 0, -1));
  ASSERT_NE(scene.find("holder (glTF)"), nullptr);
  EXPECT_EQ(scene.find("holder (glTF)")->transform().parent(), &scene.find("holder")->transform());
  EXPECT_TRUE(std::any_of(settings.warnings.begin(), settings.warnings.end(), [](const std::string& w) {
    return w.find("brings its own materials") != std::string::npos;
  })) << settings.warnings.size();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace td
