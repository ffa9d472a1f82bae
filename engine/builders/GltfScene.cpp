#include "GltfScene.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include <glm/gtc/quaternion.hpp>

#include "BuiltinScenes.h"
#include "ModelTextures.h"
#include "assets/MeshChunking.h"
#include "assets/PackedMesh.h"
#include "core/Json.h"
#include "core/Log.h"
#include "core/Clock.h"
#include "render/Material.h"
#include "scene/Camera.h"
#include "scene/Light.h"
#include "scene/Mesh.h"
#include "scene/MeshRenderer.h"
#include "scene/NodeAnimation.h"

namespace td {

namespace {

bool endsWithNoCase(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  for (size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i]) return false;
  return true;
}

TextureWrap wrapFrom(int glEnum) {
  if (glEnum == 33071) return TextureWrap::ClampToEdge;     // CLAMP_TO_EDGE
  if (glEnum == 33648) return TextureWrap::MirroredRepeat;  // MIRRORED_REPEAT
  return TextureWrap::Repeat;
}

// glTF's sampler as the engine's: NEAREST (9728) magnification; NEAREST, NEAREST_MIPMAP_* (9728,
// 9984, 9986) minification nearest; NEAREST and LINEAR (9728, 9729) without mipmaps.
TextureSampling samplingFrom(const GltfSampler& s) {
  TextureSampling out;
  out.wrapS = wrapFrom(s.wrapS);
  out.wrapT = wrapFrom(s.wrapT);
  out.nearestMagnification = s.magFilter == 9728;
  out.nearestMinification = s.minFilter == 9728 || s.minFilter == 9984 || s.minFilter == 9986;
  out.mipmaps = s.minFilter != 9728 && s.minFilter != 9729;
  return out;
}

std::shared_ptr<Texture> textureFor(const GltfModel& model, const GltfTextureRef& ref, ColorSpace space,
                                    ModelTextures& textures, std::vector<std::string>& warnings) {
  if (!ref.valid() || size_t(ref.texture) >= model.textures.size()) return nullptr;
  const GltfTexture& t = model.textures[size_t(ref.texture)];
  if (t.image < 0 || size_t(t.image) >= model.images.size()) return Texture::placeholder();
  const GltfImage& image = model.images[size_t(t.image)];
  const TextureSampling sampling =
      t.sampler >= 0 && size_t(t.sampler) < model.samplers.size() ? samplingFrom(model.samplers[size_t(t.sampler)])
                                                                  : TextureSampling{};
  std::string warning;
  std::shared_ptr<Texture> texture;
  if (!image.bytes.empty())
    texture = textures.loadEncoded(image.name.empty() ? "image " + std::to_string(t.image) : image.name, image.bytes,
                                   space, sampling, warning);
  else if (!image.found)
    return Texture::placeholder();  // the loader warned, naming the file
  else
    texture = textures.load(image.path, space, sampling, warning);
  if (!warning.empty()) warnings.push_back(warning);
  return texture;
}

// glTF's uv origin is the image's top-left, the engine's (OBJ's, GL's) its bottom-left.
glm::vec2 engineUv(const glm::vec2& uv) { return {uv.x, 1.0f - uv.y}; }

// KHR_texture_transform: uv' = T(offset) * R(rotation) * S(scale) * uv, in glTF's uv space.
glm::vec2 transformed(const GltfTextureTransform& t, const glm::vec2& uv) {
  const glm::vec2 s = uv * t.scale;
  const float c = std::cos(t.rotation), n = std::sin(t.rotation);
  // The extension's rotation matrix, counter-clockwise in uv space (v pointing down).
  return glm::vec2(c * s.x + n * s.y, -n * s.x + c * s.y) + t.offset;
}

// The uv set and transform a primitive's shape carries: the base colour texture's (the one
// set the vertex format has room for). Other textures of the material that want another set
// or transform get this one, with a warning.
struct UvChoice {
  int set = 0;
  GltfTextureTransform transform;
};

UvChoice uvChoice(const GltfMaterial* m, const std::string& where, std::vector<std::string>& warnings) {
  UvChoice c;
  if (!m) return c;
  const GltfTextureRef* refs[] = {&m->baseColorTexture, &m->metallicRoughnessTexture, &m->normalTexture,
                                  &m->occlusionTexture, &m->emissiveTexture};
  const GltfTextureRef* first = nullptr;
  for (const GltfTextureRef* r : refs) {
    if (!r->valid()) continue;
    if (!first) {
      first = r;
      c.set = r->texCoord;
      c.transform = r->transform;
      continue;
    }
    const GltfTextureTransform& a = first->transform, &b = r->transform;
    if (r->texCoord != first->texCoord || a.present != b.present || a.offset != b.offset || a.scale != b.scale ||
        a.rotation != b.rotation) {
      warnings.push_back(where + ": its textures use different uv sets or transforms; all follow the first one's "
                                 "(one uv set per vertex)");
      break;
    }
  }
  return c;
}

// Sorts a shape's triangles along a Morton curve and cuts them into runs of `cullTriangles`,
// each a chunk with its bounds, as the OBJ loader does, so culling skips what is out of view.
std::vector<MeshChunk> chunkShape(MeshShape& shape, uint32_t cullTriangles, TriangleSortScratch& scratch) {
  const size_t triangles = shape.indices.size() / 3;
  cullTriangles = std::max<uint32_t>(cullTriangles, 1);
  if (triangles <= cullTriangles) return {{0, uint32_t(shape.indices.size()), shape.bounds}};
  LargeVector<uint32_t> indices;
  indices.resize(shape.indices.size());
  std::copy(shape.indices.begin(), shape.indices.end(), indices.begin());
  scratch.centroids.resize(triangles);
  for (size_t t = 0; t < triangles; ++t)
    scratch.centroids[t] = (shape.vertices[indices[3 * t]].position + shape.vertices[indices[3 * t + 1]].position +
                            shape.vertices[indices[3 * t + 2]].position) / 3.0f;
  sortTrianglesSpatially(indices, scratch);
  std::copy(indices.begin(), indices.end(), shape.indices.begin());
  std::vector<MeshChunk> chunks;
  for (size_t first = 0; first < triangles; first += cullTriangles) {
    const size_t n = std::min<size_t>(cullTriangles, triangles - first);
    MeshChunk c{uint32_t(3 * first), uint32_t(3 * n), {}};
    for (size_t i = 3 * first; i < 3 * (first + n); ++i) c.bounds.expand(shape.vertices[shape.indices[i]].position);
    chunks.push_back(c);
  }
  return chunks;
}

// One glTF mesh as a packed engine mesh (a shape per triangle primitive) and its materials.
struct BuiltMesh {
  std::shared_ptr<const PackedMesh> packed;
  std::vector<std::shared_ptr<Material>> materials;  // one per shape
};

BuiltMesh buildMesh(const GltfModel& model, size_t meshIndex, const std::vector<std::shared_ptr<Material>>& materials,
                    const std::shared_ptr<Material>& fallback, const GltfSceneOptions& options,
                    GltfSceneReport& report) {
  const GltfMesh& mesh = model.meshes[meshIndex];
  MeshData data;
  std::vector<bool> tangents;
  std::vector<std::vector<MeshChunk>> chunkLists;  // per shape
  TriangleSortScratch scratch;
  BuiltMesh out;
  for (size_t p = 0; p < mesh.primitives.size(); ++p) {
    const GltfPrimitive& prim = mesh.primitives[p];
    const std::string where = "/meshes/" + std::to_string(meshIndex) + "/primitives/" + std::to_string(p);
    const int mi = prim.shape.materialIndex;
    const GltfMaterial* gm = mi >= 0 && size_t(mi) < model.materials.size() ? &model.materials[size_t(mi)] : nullptr;
    MeshShape shape = prim.shape;
    shape.name = (mesh.name.empty() ? "mesh " + std::to_string(meshIndex) : mesh.name) +
                 (mesh.primitives.size() > 1 ? "#" + std::to_string(p) : "");
    const UvChoice uv = uvChoice(gm, where, report.warnings);
    const bool secondSet = uv.set == 1 && prim.uv1.size() == shape.vertices.size();
    if (uv.set == 1 && !secondSet)
      report.warnings.push_back(where + ": its textures want TEXCOORD_1, which it lacks; TEXCOORD_0 is used");
    for (size_t v = 0; v < shape.vertices.size(); ++v) {
      glm::vec2 t = secondSet ? prim.uv1[v] : shape.vertices[v].uv;
      if (uv.transform.present) t = transformed(uv.transform, t);
      shape.vertices[v].uv = engineUv(t);
      // The v flip mirrors the tangent frame: the bitangent's sign follows.
      shape.vertices[v].tangent.w = -shape.vertices[v].tangent.w;
    }
    if (!prim.colors.empty())
      report.warnings.push_back(where + ": COLOR_0 is not drawn (the vertex format has no colour)");
    std::vector<MeshChunk> chunks = chunkShape(shape, options.cullTriangles, scratch);
    report.chunks += chunks.size();
    report.vertices += shape.vertices.size();
    report.triangles += shape.triangleCount();
    shape.materialIndex = int(data.shapes.size());
    out.materials.push_back(gm ? materials[size_t(mi)] : fallback);
    tangents.push_back(gm && gm->normalTexture.valid());
    data.shapes.push_back(std::move(shape));
    chunkLists.push_back(std::move(chunks));
  }
  auto packed = std::make_shared<PackedMesh>(packMesh(data, VertexEncoding::Exact, tangents));
  // packMesh makes one chunk per shape: the culling chunks replace it.
  for (size_t s = 0; s < packed->shapes.size() && s < chunkLists.size(); ++s)
    packed->shapes[s].chunks = std::move(chunkLists[s]);
  report.primitives += packed->shapes.size();
  out.packed = std::move(packed);
  return out;
}

// A node's local matrix as position, rotation and scale (the Transform's model). A matrix with
// shear has no such form: it is placed by its nearest rotation, with a warning.
void setLocal(Transform& t, const glm::mat4& m, const std::string& where, std::vector<std::string>& warnings) {
  glm::vec3 axes[3] = {glm::vec3(m[0]), glm::vec3(m[1]), glm::vec3(m[2])};
  glm::vec3 scale(glm::length(axes[0]), glm::length(axes[1]), glm::length(axes[2]));
  if (glm::dot(glm::cross(axes[0], axes[1]), axes[2]) < 0.0f) scale.x = -scale.x;  // a mirror
  glm::mat3 r(1.0f);
  for (int i = 0; i < 3; ++i)
    if (scale[i] != 0.0f) r[i] = axes[i] / scale[i];
  const float shear = std::max({std::fabs(glm::dot(r[0], r[1])), std::fabs(glm::dot(r[1], r[2])),
                                std::fabs(glm::dot(r[0], r[2]))});
  if (shear > 1e-3f) warnings.push_back(where + ": its matrix has shear, which a Transform cannot hold; drawn without it");
  t.setPosition(glm::vec3(m[3]));
  t.setRotation(glm::quat_cast(r));
  t.setScale(scale);
}

}  // namespace

std::string GltfSceneReport::summary() const {
  char line[512];
  std::snprintf(line, sizeof line,
                "%s (glTF): %zu nodes, %zu meshes, %zu primitives, %zu vertices, %zu triangles, %zu chunks, "
                "%zu materials, %zu textures, %zu cameras, %zu animations in %.0f ms; %zu warnings",
                file.c_str(), nodes, meshes, primitives, vertices, triangles, chunks, materials, textures, cameras,
                animations, milliseconds, warnings.size());
  return line;
}

std::string GltfSceneReport::toJson() const {
  const auto n = [](size_t v) { return uint64_t(v); };  // size_t is 32 bits in WebAssembly
  JsonWriter j;
  j.beginObject().field("file", file).field("source", "gltf").field("milliseconds", milliseconds);
  j.field("nodes", n(nodes)).field("meshes", n(meshes)).field("primitives", n(primitives));
  j.field("vertices", n(vertices)).field("triangles", n(triangles)).field("chunks", n(chunks));
  j.field("materials", n(materials)).field("textures", n(textures)).field("cameras", n(cameras));
  j.field("animations", n(animations));
  j.key("warnings").beginArray();
  for (const std::string& w : warnings) j.value(w);
  j.endArray().endObject();
  return j.str();
}

bool isGltfPath(const std::string& path) { return endsWithNoCase(path, ".gltf") || endsWithNoCase(path, ".glb"); }

std::shared_ptr<AnimationClip> clipFromGltf(const GltfAnimation& animation, size_t index,
                                            const std::vector<int>& nodeTargets, std::vector<std::string>& warnings) {
  auto clip = std::make_shared<AnimationClip>();
  clip->name = animation.name;
  for (size_t c = 0; c < animation.channels.size(); ++c) {
    const GltfAnimationChannel& ch = animation.channels[c];
    const std::string where = "/animations/" + std::to_string(index) + "/channels/" + std::to_string(c);
    if (ch.node < 0 || size_t(ch.node) >= nodeTargets.size() || nodeTargets[size_t(ch.node)] < 0) {
      warnings.push_back(where + ": node " + std::to_string(ch.node) +
                         " is not in the scene shown; the channel is not played");
      continue;
    }
    if (ch.sampler < 0 || size_t(ch.sampler) >= animation.samplers.size() ||
        !animation.samplers[size_t(ch.sampler)].read)
      continue;  // the loader gives every channel a read sampler; a model built by hand may not
    const GltfAnimationSampler& s = animation.samplers[size_t(ch.sampler)];
    AnimationTrack t;
    t.target = size_t(nodeTargets[size_t(ch.node)]);
    t.property = ch.path == GltfAnimationPath::Translation ? AnimatedProperty::Position
                 : ch.path == GltfAnimationPath::Rotation  ? AnimatedProperty::Rotation
                                                           : AnimatedProperty::Scale;
    t.interpolation = s.interpolation == GltfInterpolation::Step          ? AnimationInterpolation::Step
                      : s.interpolation == GltfInterpolation::CubicSpline ? AnimationInterpolation::CubicSpline
                                                                          : AnimationInterpolation::Linear;
    t.times = s.times;
    t.values = s.values;
    clip->tracks.push_back(std::move(t));
  }
  return clip;
}

std::shared_ptr<Material> fromGltfMaterial(const GltfModel& model, const GltfMaterial& m, ModelTextures& textures,
                                           std::vector<std::string>& warnings) {
  const glm::vec3 base(m.baseColorFactor);
  std::shared_ptr<Texture> baseMap = textureFor(model, m.baseColorTexture, ColorSpace::Srgb, textures, warnings);
  std::shared_ptr<Material> out;
  if (m.unlit) {
    out = Material::basic(base, baseMap);  // KHR_materials_unlit: the base colour as it is
  } else {
    out = Material::pbr(m.baseColorFactor, m.metallicFactor, m.roughnessFactor);
    out->set("emissiveFactor", m.emissiveFactor * m.emissiveStrength);
    out->set("normalScale", m.normalScale).set("occlusionStrength", m.occlusionStrength);
    out->set("alphaCutoff", m.alphaCutoff);
    // KHR_texture_transform is baked into the shape's one uv set (buildMesh), so the shader's
    // uvTransform stays the identity.
    if (baseMap) out->set("baseColorMap", baseMap);
    const struct {
      const GltfTextureRef& ref;
      ColorSpace space;
      const char* uniform;
    } maps[] = {{m.metallicRoughnessTexture, ColorSpace::Linear, "metallicRoughnessMap"},
                {m.normalTexture, ColorSpace::Linear, "normalMap"},
                {m.occlusionTexture, ColorSpace::Linear, "occlusionMap"},
                {m.emissiveTexture, ColorSpace::Srgb, "emissiveMap"}};
    for (const auto& map : maps)
      if (std::shared_ptr<Texture> t = textureFor(model, map.ref, map.space, textures, warnings)) out->set(map.uniform, t);
  }
  out->setAlphaMode(m.alphaMode == GltfAlphaMode::Mask    ? Material::AlphaMode::Mask
                    : m.alphaMode == GltfAlphaMode::Blend ? Material::AlphaMode::Blend
                                                          : Material::AlphaMode::Opaque);
  out->setDoubleSided(m.doubleSided);
  out->setName(m.name);
  return out;
}

GameObject& addGltfModel(const GltfModel& model, const std::string& name, Scene& scene, ModelTextures& textures,
                         GltfSceneReport* reportOut, const GltfSceneOptions& options) {
  GltfSceneReport local;
  GltfSceneReport& report = reportOut ? *reportOut : local;
  report.warnings.insert(report.warnings.end(), model.warnings.begin(), model.warnings.end());
  std::vector<std::shared_ptr<Material>> materials;
  for (const GltfMaterial& m : model.materials) materials.push_back(fromGltfMaterial(model, m, textures, report.warnings));
  report.materials = materials.size();
  // glTF's default material: white, metallic 1, roughness 1 (the specification's defaults).
  GltfMaterial defaults;
  const auto fallback = fromGltfMaterial(model, defaults, textures, report.warnings);
  std::vector<BuiltMesh> meshes(model.meshes.size());
  std::vector<bool> built(model.meshes.size(), false);

  GameObject& root = scene.createObject(name);
  std::vector<GameObject*> objects(model.nodes.size(), nullptr);
  // Depth first from the scene's roots; the loader refused cycles and nodes with two parents.
  std::vector<int> stack(model.sceneRoots.rbegin(), model.sceneRoots.rend());
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    if (n < 0 || size_t(n) >= model.nodes.size() || objects[size_t(n)]) continue;
    const GltfNode& node = model.nodes[size_t(n)];
    GameObject& o = scene.createObject(node.name.empty() ? "node " + std::to_string(n) : node.name);
    objects[size_t(n)] = &o;
    GameObject* parent = node.parent >= 0 && objects[size_t(node.parent)] ? objects[size_t(node.parent)] : &root;
    o.transform().setParent(&parent->transform());
    setLocal(o.transform(), node.local, "/nodes/" + std::to_string(n), report.warnings);
    ++report.nodes;
    if (node.mesh >= 0 && size_t(node.mesh) < model.meshes.size()) {
      const size_t mi = size_t(node.mesh);
      if (!built[mi]) {  // nodes sharing a mesh share its GPU data
        meshes[mi] = buildMesh(model, mi, materials, fallback, options, report);
        built[mi] = true;
        ++report.meshes;
      }
      if (!meshes[mi].packed->shapes.empty()) {
        o.addComponent<Mesh>()->setData(meshes[mi].packed);
        o.addComponent<MeshRenderer>()->setMaterials(meshes[mi].materials);
      }
    }
    if (node.camera >= 0 && size_t(node.camera) < model.cameras.size()) {
      const GltfCamera& gc = model.cameras[size_t(node.camera)];
      Camera* c = o.addComponent<Camera>();
      if (!gc.orthographic) {
        c->setFieldOfView(glm::degrees(gc.yfov));
        if (gc.znear > 0.0f) c->setClipPlanes(gc.znear, gc.zfar > gc.znear ? gc.zfar : gc.znear * 1e5f);
      } else {
        report.warnings.push_back("/cameras/" + std::to_string(node.camera) +
                                  ": orthographic, drawn as a perspective camera (the engine has no orthographic one)");
      }
      // The viewer's own framed camera stays current; the file's are there to switch to.
      c->setEnabled(false);
      ++report.cameras;
    }
    for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.push_back(*it);
  }
  // The players: each node's object as a target, indexed by node (the scene's nodes only).
  std::vector<Transform*> targets;
  std::vector<int> nodeTargets(model.nodes.size(), -1);
  for (size_t n = 0; n < objects.size(); ++n)
    if (objects[n]) {
      nodeTargets[n] = int(targets.size());
      targets.push_back(&objects[n]->transform());
    }
  for (size_t a = 0; a < model.animations.size(); ++a) {
    std::shared_ptr<AnimationClip> clip = clipFromGltf(model.animations[a], a, nodeTargets, report.warnings);
    if (clip->tracks.empty()) continue;
    NodeAnimation* player = root.addComponent<NodeAnimation>(std::move(clip), targets);
    if (report.animations++ > 0) player->pause();
  }
  report.textures = model.textures.size();
  return root;
}

void buildGltfModelScene(const GltfModel& model, const std::string& file, Scene& scene, GltfSceneReport* report,
                         const GltfSceneOptions& options) {
  scene.background = srgb(0.12f, 0.14f, 0.18f);
  // The viewer's camera first: the first enabled camera is the scene's current one.
  scene.createObject("camera").addComponent<Camera>();
  ModelTextures textures;
  GltfSceneReport local;
  GltfSceneReport& r = report ? *report : local;
  r.file = file;
  addGltfModel(model, "model", scene, textures, &r, options);
  for (const std::string& w : r.warnings) log::warning() << w;
  addKeyAndFill(scene);
  frameCamera(scene, sceneBounds(scene));
}

bool buildGltfScene(const std::string& path, Scene& scene, std::string& error, GltfSceneReport* report,
                    const GltfSceneOptions& options) {
  const int64_t start = monotonicNs();
  GltfModel model;
  if (!loadGltf(path, model, error, options.load)) return false;
  GltfSceneReport local;
  GltfSceneReport& r = report ? *report : local;
  buildGltfModelScene(model, path, scene, &r, options);
  r.milliseconds = double(monotonicNs() - start) / 1e6;
  return true;
}

}  // namespace td
