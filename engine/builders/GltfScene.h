#pragma once
// A loaded glTF model (assets/GltfLoader.h) as the engine's own objects: one GameObject per
// node, with the node's hierarchy and transform; one Mesh + MeshRenderer per node that has a
// mesh, each primitive a shape packed and cut into culling chunks as OBJ shapes are; the
// file's materials as engine materials; its cameras as (disabled) Camera components on their
// nodes; its animations as NodeAnimation players on the root (the first playing, looping).
// docs/gltf.md says what each glTF feature becomes.
#include <memory>
#include <string>
#include <vector>

#include "assets/GltfLoader.h"
#include "scene/Scene.h"

namespace td {

class Material;
class ModelTextures;

struct GltfSceneOptions {
  GltfLoadOptions load;
  // Shapes with more triangles are sorted along a Morton curve and cut into chunks of this
  // many (ObjLoadOptions::cullTriangles), so culling works on them as on OBJ shapes.
  uint32_t cullTriangles = 2048;
};

struct GltfSceneReport {
  std::string file;
  double milliseconds = 0;  // load and build
  size_t nodes = 0, meshes = 0, primitives = 0, materials = 0, textures = 0, cameras = 0;
  size_t animations = 0;  // players attached to the root (animations with a channel in the scene)
  size_t vertices = 0, triangles = 0, chunks = 0;
  std::vector<std::string> warnings;  // the loader's and the builder's, each naming the file
  std::string summary() const;  // one line for the log
  std::string toJson() const;   // the statistics' "load"
};

// True for a .gltf or .glb path (by extension, case-insensitive).
bool isGltfPath(const std::string& path);

// An engine material for a glTF one (metallic-roughness; KHR_materials_unlit as an unlit
// colour). Textures come from `textures` (decoded once, within model.texture-bytes); a texture
// that cannot be had is the placeholder, with a warning in `warnings`.
// A glTF animation as a clip for NodeAnimation: one track per channel, its target the index of
// the channel's node in `nodeTargets` (-1: the node is not in the scene; its channels are left
// out, with a warning naming the animation and the channel).
struct AnimationClip;
std::shared_ptr<AnimationClip> clipFromGltf(const GltfAnimation& animation, size_t index,
                                            const std::vector<int>& nodeTargets,
                                            std::vector<std::string>& warnings);

std::shared_ptr<Material> fromGltfMaterial(const GltfModel& model, const GltfMaterial& m,
                                           ModelTextures& textures, std::vector<std::string>& warnings);

// Adds the model's default scene to `scene` under one new root object named `name` (the
// nodes' trees keep their own transforms under it). Each animation with a channel on a node of
// that scene becomes a NodeAnimation on the root, in file order: the first one playing and
// looping from time 0, the others paused (play() one to switch). Returns the root.
GameObject& addGltfModel(const GltfModel& model, const std::string& name, Scene& scene,
                         ModelTextures& textures, GltfSceneReport* report = nullptr,
                         const GltfSceneOptions& options = {});

// A loaded model (from `file`, as the report names it) as buildGltfScene makes it.
void buildGltfModelScene(const GltfModel& model, const std::string& file, Scene& scene,
                         GltfSceneReport* report = nullptr, const GltfSceneOptions& options = {});

// The model at `path`, lit by a key and a fill light, with a camera framed on its bounds (as
// buildModelScene does for OBJ). False with `error` from the loader.
bool buildGltfScene(const std::string& path, Scene& scene, std::string& error,
                    GltfSceneReport* report = nullptr, const GltfSceneOptions& options = {});

}  // namespace td
