#pragma once
// Reading glTF accessors (internal to the glTF loader). Every byte range an accessor or
// bufferView claims is checked against the buffer's real bytes before anything is allocated
// or read; errors are "/json/pointer: cause", the loader puts the file name in front.
#include <cstdint>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace td::gltf {

// The byte range of bufferView `index` inside its buffer, checked. False with `why`.
bool bufferViewBytes(const tinygltf::Model& model, int index, const uint8_t*& data,
                     size_t& size, std::string& why);

// Accessor `index` decoded to floats, `components` per element (its type must be one of
// `allowed`: SCALAR 1, VEC2 2, VEC3 3, VEC4 4), `count` elements. Any component type is read
// (KHR_mesh_quantization stores positions and normals as integers); normalized integers are
// decoded by the glTF formulas (u8 c/255, i8 max(c/127, -1), u16 c/65535, i16
// max(c/32767, -1), u32 c/(2^32-1)), other integers become their value. Sparse substitution
// applied.
bool readFloatAccessor(const tinygltf::Model& model, int index, const std::vector<int>& allowed,
                       std::vector<float>& out, size_t& count, int& components, std::string& why);

// Accessor `index` as vertex indices: SCALAR of u8, u16 or u32, sparse substitution applied.
bool readIndexAccessor(const tinygltf::Model& model, int index, std::vector<uint32_t>& out,
                       std::string& why);

// "/accessors/3"
std::string accessorPointer(int index);

}  // namespace td::gltf
