#pragma once
// glTF 2.0 (.gltf with external or data: buffers, and .glb) read into plain CPU structures:
// no GL, no scene objects. tinygltf parses the JSON and loads the buffers; everything it hands
// over is checked here against the real bytes before it is read or allocated for, and turned
// into the engine's MeshShape per primitive. docs/gltf.md lists what is read, what is skipped
// with a warning and what is refused.
//
// Primitive modes: TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN become triangle lists (a strip's
// every other triangle flipped back to the first one's winding; degenerate triangles, two
// equal indices, dropped). POINTS, LINES, LINE_LOOP and LINE_STRIP are skipped with a warning
// naming the mesh and primitive: the renderer draws triangles only.
//
// Images are never decoded here: an image keeps its resolved file path, or the encoded bytes
// of its bufferView or data: URI, for the engine's own bounded decoder (core/Image.h). A
// missing image file is a warning naming it (as a missing OBJ texture is), not an error: the
// image is kept with `found = false` and its materials draw with the placeholder.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "MeshData.h"

namespace td {

struct GltfLoadOptions {
  // Buffers and images outside the model's folder (after `..` and symbolic links) are refused
  // unless this is set (--allow-outside-paths; core/PathConfinement.h).
  bool allowOutsidePaths = false;
  // Tangents for every primitive; by default only where the material has a normal texture
  // and the file gives none.
  bool tangentsForAll = false;
};

// KHR_texture_transform: uv' = T(offset) * R(rotation) * S(scale) * uv, as the extension says.
struct GltfTextureTransform {
  glm::vec2 offset{0.0f};
  glm::vec2 scale{1.0f};
  float rotation = 0.0f;  // radians, counter-clockwise in uv space
  bool present = false;
};

struct GltfTextureRef {
  int texture = -1;  // into GltfModel::textures; -1 = none
  int texCoord = 0;  // which TEXCOORD_n set (KHR_texture_transform's texCoord overrides it)
  GltfTextureTransform transform;
  bool valid() const { return texture >= 0; }
};

enum class GltfAlphaMode { Opaque, Mask, Blend };

struct GltfMaterial {
  std::string name;
  glm::vec4 baseColorFactor{1.0f};
  GltfTextureRef baseColorTexture;
  float metallicFactor = 1.0f, roughnessFactor = 1.0f;
  GltfTextureRef metallicRoughnessTexture;
  GltfTextureRef normalTexture;
  float normalScale = 1.0f;
  GltfTextureRef occlusionTexture;
  float occlusionStrength = 1.0f;
  GltfTextureRef emissiveTexture;
  glm::vec3 emissiveFactor{0.0f};
  float emissiveStrength = 1.0f;  // KHR_materials_emissive_strength
  GltfAlphaMode alphaMode = GltfAlphaMode::Opaque;
  float alphaCutoff = 0.5f;
  bool doubleSided = false;
  bool unlit = false;  // KHR_materials_unlit
};

struct GltfTexture {
  int image = -1;    // into GltfModel::images; -1 = none
  int sampler = -1;  // into GltfModel::samplers; -1 = repeat wrapping, filters the renderer's
};

// Filter and wrap values are the glTF (= GL) enums: 9728 NEAREST ... 10497 REPEAT; -1 where
// the file leaves a filter unset.
struct GltfSampler {
  int magFilter = -1, minFilter = -1;
  int wrapS = 10497, wrapT = 10497;
};

struct GltfImage {
  std::string name;
  std::string path;            // an external file, resolved against the model's folder
  std::vector<uint8_t> bytes;  // the encoded file, from a bufferView or a data: URI
  std::string mimeType;        // as the file states it ("image/png"); may be empty for a uri
  bool found = true;           // false: `path` does not exist (a warning said so)
};

struct GltfCamera {
  std::string name;
  bool orthographic = false;
  // Perspective: yfov in radians; aspectRatio 0 = the viewport's; zfar 0 = infinite.
  float yfov = 0.0f, aspectRatio = 0.0f, znear = 0.0f, zfar = 0.0f;
  // Orthographic: half extents.
  float xmag = 0.0f, ymag = 0.0f;
};

struct GltfNode {
  std::string name;
  int parent = -1;            // into GltfModel::nodes; -1 = a root
  std::vector<int> children;  // into GltfModel::nodes
  glm::mat4 local{1.0f};      // from `matrix`, or T * R * S
  bool fromMatrix = false;    // `local` is the file's `matrix`
  int mesh = -1, camera = -1;
};

// One triangle primitive. `shape` holds positions, normals, TEXCOORD_0 (Vertex::uv) and
// tangents; the attributes Vertex has no room for live beside it, one per vertex or empty.
struct GltfPrimitive {
  MeshShape shape;                // shape.materialIndex = the primitive's material, or -1
  std::vector<glm::vec2> uv1;     // TEXCOORD_1
  std::vector<glm::vec4> colors;  // COLOR_0 (linear; RGB files get alpha 1)
  bool generatedNormals = false, generatedTangents = false;
};

struct GltfMesh {
  std::string name;
  std::vector<GltfPrimitive> primitives;  // the triangle ones, in file order
};

// Animations (glTF 2.0, 3.11): keyframes of node translation, rotation and scale. `weights`
// channels (morph targets) are skipped with a warning naming the animation; the player is
// scene/NodeAnimation.h.
enum class GltfInterpolation { Linear, Step, CubicSpline };
enum class GltfAnimationPath { Translation, Rotation, Scale };

struct GltfAnimationSampler {
  GltfInterpolation interpolation = GltfInterpolation::Linear;
  std::vector<float> times;  // seconds: finite, times[0] >= 0, strictly increasing
  // One per key (CUBICSPLINE: three per key, in-tangent, value, out-tangent, as the file stores
  // them); translation and scale in xyz (w = 0), rotations as the file's (x, y, z, w), normalized
  // integers decoded. Finite.
  std::vector<glm::vec4> values;
  // False for a sampler no translation, rotation or scale channel uses: its accessors are not
  // read (weights samplers), and times and values stay empty.
  bool read = false;
};

struct GltfAnimationChannel {
  int sampler = -1;  // into GltfAnimation::samplers, always a read one
  int node = -1;     // into GltfModel::nodes
  GltfAnimationPath path = GltfAnimationPath::Translation;
};

struct GltfAnimation {
  std::string name;
  std::vector<GltfAnimationSampler> samplers;
  std::vector<GltfAnimationChannel> channels;  // translation, rotation and scale ones, in file order
  float duration() const;  // the last key time of its channels' samplers; 0 without channels
};

struct GltfModel {
  std::vector<GltfNode> nodes;
  std::vector<int> sceneRoots;  // the default scene's nodes (scene 0 where none is named)
  std::vector<GltfMesh> meshes;
  std::vector<GltfMaterial> materials;
  std::vector<GltfTexture> textures;
  std::vector<GltfImage> images;
  std::vector<GltfSampler> samplers;
  std::vector<GltfCamera> cameras;
  std::vector<GltfAnimation> animations;  // as the file numbers them (one may have no channel)
  std::vector<std::string> warnings;  // each names the file
  // The world matrix of a node: its ancestors' local matrices times its own.
  glm::mat4 worldMatrix(int node) const;
};

// Reads a .gltf or .glb (told apart by the GLB magic, not by the extension). On failure false
// with `error` as "FILE: /json/pointer: cause [id]" (or "FILE: cause [id]").
bool loadGltf(const std::string& path, GltfModel& out, std::string& error,
              const GltfLoadOptions& options = {});

// The same on bytes in memory; `path` names them in errors and is the folder external
// buffers and images resolve against (the fuzz target's way in).
bool loadGltfFromMemory(const uint8_t* data, size_t size, const std::string& path,
                        GltfModel& out, std::string& error, const GltfLoadOptions& options = {});

}  // namespace td
