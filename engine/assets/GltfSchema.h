#pragma once
// The JSON types of the glTF fields the loader reads (internal to the glTF loader). tinygltf
// 2.7 skips an optional field of the wrong type without a word ("children": 3 reads as no
// children), so the types are checked first, each refusal naming its JSON pointer.
#include <string>

#include <nlohmann/json.hpp>

namespace td::gltf {

// False with `why` as "/nodes/2/children: 3 where an array of integers from 0 to 2147483647
// is expected".
bool checkJsonTypes(const nlohmann::json& doc, std::string& why);

}  // namespace td::gltf
