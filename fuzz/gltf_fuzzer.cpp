// Fuzzes the glTF loader: the input is a .gltf (JSON) or a .glb, told apart by its magic as
// the loader does. External buffers and images resolve in a folder that does not exist, so
// every byte the loader reads comes from the input (a GLB's BIN chunk, data: URIs). Any
// result is fine as long as it is a clean success with a consistent model, or a clean error
// naming the file: sanitizers catch the rest.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "assets/GltfLoader.h"

namespace {

void require(bool ok) {
  if (!ok) std::abort();
}

bool inRange(int index, size_t size) { return index >= -1 && index < int(size); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string name = "/nonexistent/fuzz.gltf";
  td::GltfLoadOptions options;
  options.tangentsForAll = size % 2 == 1;  // the tangent generator on half the inputs
  td::GltfModel model;
  std::string error;
  if (!td::loadGltfFromMemory(data, size, name, model, error, options)) {
    require(error.rfind(name + ": ", 0) == 0);  // every error names the file
    return 0;
  }
  for (size_t i = 0; i < model.nodes.size(); ++i) {
    const td::GltfNode& n = model.nodes[i];
    require(inRange(n.parent, model.nodes.size()) && inRange(n.mesh, model.meshes.size()) &&
            inRange(n.camera, model.cameras.size()));
    // The hierarchy is a forest: walking up ends within the node count.
    size_t steps = 0;
    for (int p = n.parent; p >= 0; p = model.nodes[size_t(p)].parent) require(++steps <= model.nodes.size());
    (void)model.worldMatrix(int(i));
  }
  for (int root : model.sceneRoots) require(root >= 0 && model.nodes[size_t(root)].parent < 0);
  for (const td::GltfMesh& mesh : model.meshes)
    for (const td::GltfPrimitive& p : mesh.primitives) {
      const td::MeshShape& s = p.shape;
      require(s.indices.size() % 3 == 0 && !s.indices.empty());
      for (uint32_t index : s.indices) require(index < s.vertices.size());
      require(inRange(s.materialIndex, model.materials.size()));
      require(p.uv1.empty() || p.uv1.size() == s.vertices.size());
      require(p.colors.empty() || p.colors.size() == s.vertices.size());
    }
  for (const td::GltfMaterial& m : model.materials)
    for (const td::GltfTextureRef* t : {&m.baseColorTexture, &m.metallicRoughnessTexture,
                                        &m.normalTexture, &m.occlusionTexture, &m.emissiveTexture})
      require(inRange(t->texture, model.textures.size()));
  for (const td::GltfTexture& t : model.textures)
    require(inRange(t.image, model.images.size()) && inRange(t.sampler, model.samplers.size()));
  for (const std::string& w : model.warnings) require(w.rfind(name + ": ", 0) == 0);
  return 0;
}
