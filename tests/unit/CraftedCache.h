#pragma once
// Mesh caches crafted as an attacker would: valid in every structure check, checksums
// recomputed, but with many records naming one string, so that reading them copies that
// string once per record (the amplification of the untrusted-files issue). Used by the unit
// tests and by fuzz/make_seeds.cpp. Written with the engine's writeMeshCache, then patched:
// the record layouts are those of docs/mesh-cache.md (a record's strings come first).
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "assets/MeshCache.h"
#include "core/Checksum.h"
#include "core/InputLimits.h"

namespace td::test {

struct CraftedCache {
  size_t shapes = 1;        // shape records, each naming the string
  size_t materials = 0;     // material records, name and both texture paths naming it
  size_t stringBytes = 16;  // the one string
  char fill = 'n';
};

inline std::vector<uint8_t> craftCache(const CraftedCache& c) {
  // The writer cuts names to cache.string-bytes; the crafted string is longer on purpose.
  InputLimits generous = inputLimits();
  generous.cacheStringBytes = int64_t(c.stringBytes) + 1;
  ScopedInputLimits scope(generous);
  PackedMesh mesh;
  const VertexFormat format = VertexFormat::make(VertexEncoding::Exact, false, false);
  static const uint16_t kIndices[3] = {0, 1, 2};
  static std::vector<uint8_t> vertices;
  vertices.assign(size_t(format.stride) * 3, 0);
  const std::string big(c.stringBytes, c.fill);
  for (size_t i = 0; i < c.shapes; ++i) {
    PackedShape s;
    s.name = i == 0 && c.materials == 0 ? big : std::string();
    s.format = format;
    s.vertexCount = 3;
    s.vertices = vertices.data();
    s.indexSize = 2;
    s.indexCount = 3;
    s.indices = reinterpret_cast<const uint8_t*>(kIndices);
    s.chunks.push_back({0, 3, {}});
    mesh.shapes.push_back(std::move(s));
  }
  for (size_t i = 0; i < c.materials; ++i) {
    ObjMaterial m;
    if (i == 0) m.name = big;
    mesh.materials.push_back(m);
  }
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("teardrop-crafted-" + std::to_string(getpid()) + ".tdmesh");
  std::string error;
  if (!writeMeshCache(path.string(), mesh, ObjLoadReport{}, error)) return {};
  std::ifstream in(path, std::ios::binary);
  std::vector<uint8_t> b{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  std::filesystem::remove(path);

  const auto u32 = [&](size_t at) {
    uint32_t v;
    std::memcpy(&v, &b[at], 4);
    return v;
  };
  const auto u64 = [&](size_t at) {
    uint64_t v;
    std::memcpy(&v, &b[at], 8);
    return v;
  };
  // Header: sectionCount at 20, tableOffset at 32; sections {kind, reserved, offset, size, count}.
  const uint32_t sections = u32(20);
  const size_t table = size_t(u64(32));
  size_t shapeAt = 0, shapeSize = 0, materialAt = 0, materialSize = 0;
  for (uint32_t i = 0; i < sections; ++i) {
    const size_t s = table + 32 * size_t(i);
    const uint32_t kind = u32(s);
    const uint64_t count = u64(s + 24);
    if (kind == 3 && count) shapeAt = size_t(u64(s + 8)), shapeSize = size_t(u64(s + 16) / count);
    if (kind == 2 && count) materialAt = size_t(u64(s + 8)), materialSize = size_t(u64(s + 16) / count);
  }
  // The big string's reference: the first record that carries it.
  uint8_t ref[8];
  std::memcpy(ref, &b[c.materials ? materialAt : shapeAt], 8);
  for (size_t i = 0; i < c.shapes; ++i) std::memcpy(&b[shapeAt + i * shapeSize], ref, 8);
  for (size_t i = 0; i < c.materials; ++i)
    for (int k = 0; k < 3; ++k) std::memcpy(&b[materialAt + i * materialSize + 8 * size_t(k)], ref, 8);
  // Payload checksum at 40 (everything after the 64-byte header), header checksum at 48 (over
  // the 48 bytes before it).
  const uint64_t payload = checksum64(b.data() + 64, b.size() - 64);
  std::memcpy(&b[40], &payload, 8);
  const uint64_t header = checksum64(b.data(), 48);
  std::memcpy(&b[48], &header, 8);
  return b;
}

}  // namespace td::test
