#pragma once
// glTF files written at test time: a JSON document and its one binary buffer (Builder), saved
// as .gltf with an external .bin, with a data: URI, or as .glb. Shared by the loader's tests
// and the animation tests.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "ErrorAssertions.h"
#include "assets/GltfLoader.h"

namespace td::test {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kByte = 5120, kUByte = 5121, kUShort = 5123, kUInt = 5125, kFloat = 5126;

inline fs::path tempDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("teardrop-gltf-" + std::to_string(getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline void writeBytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

inline std::string base64(const std::string& in) {
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < in.size(); i += 3) {
    const uint32_t b0 = uint8_t(in[i]), b1 = i + 1 < in.size() ? uint8_t(in[i + 1]) : 0,
                   b2 = i + 2 < in.size() ? uint8_t(in[i + 2]) : 0;
    const uint32_t v = b0 << 16 | b1 << 8 | b2;
    out += abc[v >> 18 & 63];
    out += abc[v >> 12 & 63];
    out += i + 1 < in.size() ? abc[v >> 6 & 63] : '=';
    out += i + 2 < in.size() ? abc[v & 63] : '=';
  }
  return out;
}

inline void put32(std::string& s, uint32_t v) {
  for (int i = 0; i < 4; ++i) s += char(v >> (8 * i));
}

// A GLB: header, JSON chunk (space padded), BIN chunk (zero padded) where there are bytes.
inline std::string glb(const std::string& jsonText, std::string bin) {
  std::string text = jsonText;
  while (text.size() % 4) text += ' ';
  while (bin.size() % 4) bin += '\0';
  std::string out = "glTF";
  put32(out, 2);
  put32(out, uint32_t(12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size())));
  put32(out, uint32_t(text.size()));
  put32(out, 0x4E4F534A);
  out += text;
  if (!bin.empty()) {
    put32(out, uint32_t(bin.size()));
    put32(out, 0x004E4942);
    out += bin;
  }
  return out;
}

// Builds a glTF document and its one binary buffer.
struct Builder {
  json doc = {{"asset", {{"version", "2.0"}}}};
  std::string bin;

  template <typename T>
  int view(const std::vector<T>& values, int stride = 0) {
    while (bin.size() % 4) bin += '\0';
    json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", values.size() * sizeof(T)}};
    if (stride) v["byteStride"] = stride;
    bin.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
    doc["bufferViews"].push_back(v);
    return int(doc["bufferViews"].size()) - 1;
  }
  int accessor(int bufferView, int componentType, size_t count, const char* type,
               bool normalized = false) {
    json a = {{"componentType", componentType}, {"count", count}, {"type", type}};
    if (bufferView >= 0) a["bufferView"] = bufferView;
    if (normalized) a["normalized"] = true;
    doc["accessors"].push_back(a);
    return int(doc["accessors"].size()) - 1;
  }
  int floats(const std::vector<float>& v, const char* type, size_t perElement) {
    return accessor(view(v), kFloat, v.size() / perElement, type);
  }
  template <typename T>
  int indices(const std::vector<T>& v, int componentType) {
    return accessor(view(v), componentType, v.size(), "SCALAR");
  }
  // One mesh with these primitives, one node showing it, the scene.
  void mesh(const json& primitives, const std::string& name = "m") {
    doc["meshes"].push_back({{"name", name}, {"primitives", primitives}});
    doc["nodes"].push_back({{"mesh", int(doc["meshes"].size()) - 1}});
    doc["scenes"] = json::array({{{"nodes", json::array({0})}}});
  }
  void buffer(const json& uri) {
    doc["buffers"] = json::array({{{"byteLength", bin.size()}}});
    if (!uri.is_null()) doc["buffers"][0]["uri"] = uri;
  }
  // model.gltf + model.bin in `dir`.
  std::string gltf(const fs::path& dir, const std::string& name = "model") {
    if (!bin.empty()) buffer(name + ".bin");
    writeBytes(dir / (name + ".bin"), bin);
    writeBytes(dir / (name + ".gltf"), doc.dump());
    return (dir / (name + ".gltf")).string();
  }
  std::string embedded(const fs::path& dir) {
    buffer("data:application/octet-stream;base64," + base64(bin));
    writeBytes(dir / "embedded.gltf", doc.dump());
    return (dir / "embedded.gltf").string();
  }
  std::string binary(const fs::path& dir) {
    buffer(nullptr);
    writeBytes(dir / "model.glb", glb(doc.dump(), bin));
    return (dir / "model.glb").string();
  }
};

// A file that must load.
inline GltfModel load(const std::string& path) {
  GltfModel model;
  std::string error;
  EXPECT_TRUE(loadGltf(path, model, error)) << error;
  return model;
}

// The error of a file that must fail, without its id (checked to be `id`); a failed load
// leaves nothing behind.
inline std::string failure(const std::string& path, ErrorId id = ErrorId::GltfInvalid) {
  GltfModel model;
  std::string error;
  EXPECT_FALSE(loadGltf(path, model, error)) << path;
  EXPECT_TRUE(model.meshes.empty() && model.animations.empty() && model.nodes.empty());
  return withoutId(error, id);
}

}  // namespace td::test
