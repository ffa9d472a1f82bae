#pragma once
// glTF meshes to MeshShapes (internal to the glTF loader).
#include <string>

#include "GltfLoader.h"

namespace tinygltf {
class Model;
}

namespace td::gltf {

// Fills out.meshes from the model (out.materials must be read already: a normal texture asks
// for tangents). Errors are "/json/pointer: cause"; warnings go to out.warnings, each
// starting with `file`.
bool convertMeshes(const tinygltf::Model& model, const std::string& file,
                   const GltfLoadOptions& options, GltfModel& out, std::string& error);

}  // namespace td::gltf
