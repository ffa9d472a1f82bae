#pragma once
// glTF animations to GltfAnimation (internal to the glTF loader). The animations' structure is
// read from the JSON itself (its types and required fields checked by GltfSchema.h), because
// tinygltf 2.7 drops a channel it cannot parse and renumbers the rest; their keyframes go
// through the checked accessor reading (GltfAccessors.h).
#include <string>

#include <nlohmann/json.hpp>

#include "GltfLoader.h"

namespace tinygltf {
class Model;
}

namespace td::gltf {

// Fills out.animations (out.nodes must be read already). Errors are "FILE: /json/pointer:
// cause [id]", as the loader's; warnings go to out.warnings, each starting with `file`.
bool convertAnimations(const tinygltf::Model& model, const nlohmann::json& doc,
                       const std::string& file, GltfModel& out, std::string& error);

}  // namespace td::gltf
