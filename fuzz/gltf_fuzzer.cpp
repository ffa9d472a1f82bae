// Fuzzes the glTF loader: the input is a .gltf (JSON) or a .glb, told apart by its magic as
// the loader does. External buffers and images resolve in a folder that does not exist, so
// every byte the loader reads comes from the input (a GLB's BIN chunk, data: URIs). Any
// result is fine as long as it is a clean success with a consistent model, or a clean error
// naming the file: sanitizers catch the rest.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "assets/GltfLoader.h"
#include "scene/NodeAnimation.h"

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
  // Animations: every channel names a node and a read sampler whose keys agree (finite times,
  // strictly increasing from 0 up, one value per key or three for CUBICSPLINE); the player's
  // sampling of each is finite at, between and beyond its keys.
  for (const td::GltfAnimation& a : model.animations) {
    for (const td::GltfAnimationChannel& c : a.channels) {
      require(c.node >= 0 && size_t(c.node) < model.nodes.size());
      require(c.sampler >= 0 && size_t(c.sampler) < a.samplers.size());
      const td::GltfAnimationSampler& s = a.samplers[size_t(c.sampler)];
      require(s.read && !s.times.empty() && s.times[0] >= 0.0f);
      for (size_t k = 1; k < s.times.size(); ++k) require(s.times[k] > s.times[k - 1]);
      const bool cubic = s.interpolation == td::GltfInterpolation::CubicSpline;
      require(s.values.size() == (cubic ? 3 : 1) * s.times.size());
      td::AnimationTrack t;
      t.property = c.path == td::GltfAnimationPath::Rotation ? td::AnimatedProperty::Rotation
                                                             : td::AnimatedProperty::Position;
      t.interpolation = cubic ? td::AnimationInterpolation::CubicSpline
                        : s.interpolation == td::GltfInterpolation::Step ? td::AnimationInterpolation::Step
                                                                         : td::AnimationInterpolation::Linear;
      t.times = s.times;
      t.values = s.values;
      require(t.valid());
      for (double time : {-1.0, 0.0, double(s.times.back()) * 0.37, double(s.times.back()), 1e30}) {
        const glm::vec4 v = td::sampleTrack(t, time);
        // Finite keys can still overflow in a spline (tangents near FLT_MAX): only NaN is wrong.
        require(!std::isnan(v.x) && !std::isnan(v.y) && !std::isnan(v.z) && !std::isnan(v.w));
      }
    }
    require(std::isfinite(a.duration()) && a.duration() >= 0.0f);
  }
  for (const std::string& w : model.warnings) require(w.rfind(name + ": ", 0) == 0);
  return 0;
}
