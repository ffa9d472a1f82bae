#include "PackedMesh.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace td {

const char* encodingName(VertexEncoding e) { return e == VertexEncoding::Compact ? "compact" : "exact"; }

VertexFormat VertexFormat::make(VertexEncoding encoding, bool tangents, bool floatUv) {
  VertexFormat f;
  f.encoding = encoding;
  f.tangents = tangents;
  uint16_t at = 0;
  auto add = [&](VertexAttribute& a, AttributeType type, uint8_t n, bool norm, uint16_t bytes) {
    a = {type, n, uint8_t(norm), at};
    at = uint16_t(at + bytes);
  };
  if (encoding == VertexEncoding::Exact) {
    f.floatUv = true;
    add(f.position, AttributeType::Float32, 3, false, 12);
    add(f.normal, AttributeType::Float32, 3, false, 12);
    add(f.uv, AttributeType::Float32, 2, false, 8);
    if (tangents) add(f.tangent, AttributeType::Float32, 4, false, 16);
  } else {
    f.floatUv = floatUv;
    // Offsets keep every attribute aligned to its component size (WebGL requires it).
    if (floatUv) {
      add(f.position, AttributeType::Uint16, 3, false, 8);  // three uint16 + padding
      add(f.uv, AttributeType::Float32, 2, false, 8);
      add(f.normal, AttributeType::Int8, 3, true, 4);  // three snorm8 + padding
    } else {
      // uint16 steps read as float (not normalised: stored * step is exact).
      add(f.position, AttributeType::Uint16, 3, false, 6);
      add(f.normal, AttributeType::Int8, 3, true, 4);
      add(f.uv, AttributeType::Uint16, 2, true, 4);
    }
    if (tangents) add(f.tangent, AttributeType::Int8, 4, true, 4);
  }
  f.stride = at;
  return f;
}

uint32_t PackedShape::index(size_t i) const {
  if (indexSize == 2) {
    uint16_t v;
    std::memcpy(&v, indices + 2 * i, 2);
    return v;
  }
  uint32_t v;
  std::memcpy(&v, indices + 4 * i, 4);
  return v;
}

Bounds PackedMesh::bounds() const {
  Bounds b;
  for (const auto& s : shapes) b.expand(s.bounds);
  return b;
}
size_t PackedMesh::vertexCount() const {
  size_t n = 0;
  for (const auto& s : shapes) n += s.vertexCount;
  return n;
}
size_t PackedMesh::triangleCount() const {
  size_t n = 0;
  for (const auto& s : shapes) n += s.triangleCount();
  return n;
}
size_t PackedMesh::chunkCount() const {
  size_t n = 0;
  for (const auto& s : shapes) n += s.chunks.size();
  return n;
}
size_t PackedMesh::gpuBytes() const {
  size_t n = 0;
  for (const auto& s : shapes) n += size_t(s.vertexCount) * s.format.stride + s.indexCount * s.indexSize;
  return n;
}

PositionGrid positionGridFor(const Bounds& bounds) {
  PositionGrid g;
  if (bounds.empty()) return g;
  const glm::vec3 extent = bounds.max - bounds.min;
  const float e = std::max({extent.x, extent.y, extent.z, 1e-30f});
  // step = 2^k, the smallest with ceil(extent / step) + 1 <= 65535 (one spare step absorbs
  // the offset being rounded down to the grid).
  int k = int(std::ceil(std::log2(double(e) / 65533.0)));
  g.step = std::ldexp(1.0f, k);
  while (std::floor(double(bounds.min.x) / g.step) * g.step + 65535.0 * g.step < bounds.max.x ||
         std::floor(double(bounds.min.y) / g.step) * g.step + 65535.0 * g.step < bounds.max.y ||
         std::floor(double(bounds.min.z) / g.step) * g.step + 65535.0 * g.step < bounds.max.z)
    g.step *= 2.0f;
  g.offset = glm::floor(bounds.min / g.step) * g.step;
  return g;
}

namespace {

int8_t snorm8(float x) {
  const float c = std::isfinite(x) ? std::clamp(x, -1.0f, 1.0f) : 0.0f;
  return int8_t(std::lround(c * 127.0f));
}
float fromSnorm8(int8_t v) { return std::max(float(v) / 127.0f, -1.0f); }  // the GLES rule

uint16_t quantizeGrid(float x, float offset, float step) {
  const double q = std::nearbyint((double(x) - offset) / step);
  return uint16_t(std::clamp(q, 0.0, 65535.0));
}

}  // namespace

void writeVertex(uint8_t* out, const VertexFormat& f, const PositionGrid& grid,
                 const glm::vec3& position, const glm::vec3& normal, const glm::vec2& uv,
                 const glm::vec4& tangent) {
  if (f.encoding == VertexEncoding::Exact) {
    std::memcpy(out + f.position.offset, &position, 12);
    std::memcpy(out + f.normal.offset, &normal, 12);
    std::memcpy(out + f.uv.offset, &uv, 8);
    if (f.tangents) std::memcpy(out + f.tangent.offset, &tangent, 16);
    return;
  }
  const uint16_t p[4] = {quantizeGrid(position.x, grid.offset.x, grid.step),
                         quantizeGrid(position.y, grid.offset.y, grid.step),
                         quantizeGrid(position.z, grid.offset.z, grid.step), 0};
  std::memcpy(out + f.position.offset, p, f.floatUv ? 8 : 6);
  const int8_t n[4] = {snorm8(normal.x), snorm8(normal.y), snorm8(normal.z), 0};
  std::memcpy(out + f.normal.offset, n, 4);
  if (f.floatUv) {
    std::memcpy(out + f.uv.offset, &uv, 8);
  } else {
    const uint16_t t[2] = {uint16_t(std::lround(std::clamp(uv.x, 0.0f, 1.0f) * 65535.0f)),
                           uint16_t(std::lround(std::clamp(uv.y, 0.0f, 1.0f) * 65535.0f))};
    std::memcpy(out + f.uv.offset, t, 4);
  }
  if (f.tangents) {
    const int8_t t[4] = {snorm8(tangent.x), snorm8(tangent.y), snorm8(tangent.z),
                         int8_t(tangent.w < 0.0f ? -127 : 127)};
    std::memcpy(out + f.tangent.offset, t, 4);
  }
}

void readVertex(const uint8_t* in, const VertexFormat& f, const PositionGrid& grid, Vertex& v) {
  v = Vertex{};
  if (f.encoding == VertexEncoding::Exact) {
    std::memcpy(&v.position, in + f.position.offset, 12);
    std::memcpy(&v.normal, in + f.normal.offset, 12);
    std::memcpy(&v.uv, in + f.uv.offset, 8);
    if (f.tangents) std::memcpy(&v.tangent, in + f.tangent.offset, 16);
    return;
  }
  uint16_t p[3];
  std::memcpy(p, in + f.position.offset, 6);
  v.position = grid.offset + grid.step * glm::vec3(p[0], p[1], p[2]);
  int8_t n[4];
  std::memcpy(n, in + f.normal.offset, 4);
  v.normal = glm::vec3(fromSnorm8(n[0]), fromSnorm8(n[1]), fromSnorm8(n[2]));
  if (f.floatUv) {
    std::memcpy(&v.uv, in + f.uv.offset, 8);
  } else {
    uint16_t t[2];
    std::memcpy(t, in + f.uv.offset, 4);
    v.uv = glm::vec2(t[0], t[1]) / 65535.0f;
  }
  if (f.tangents) {
    int8_t t[4];
    std::memcpy(t, in + f.tangent.offset, 4);
    v.tangent = glm::vec4(fromSnorm8(t[0]), fromSnorm8(t[1]), fromSnorm8(t[2]), fromSnorm8(t[3]));
  }
}

PackedMesh packMesh(const MeshData& data, VertexEncoding encoding,
                    const std::vector<bool>& tangents, bool allTangents) {
  PackedMesh out;
  out.encoding = encoding;
  if (encoding == VertexEncoding::Compact) out.grid = positionGridFor(data.bounds());
  for (size_t si = 0; si < data.shapes.size(); ++si) {
    const MeshShape& s = data.shapes[si];
    bool uvInUnit = true;
    for (const Vertex& v : s.vertices)
      uvInUnit = uvInUnit && v.uv.x >= 0.0f && v.uv.x <= 1.0f && v.uv.y >= 0.0f && v.uv.y <= 1.0f;
    const bool withTangents = allTangents || (si < tangents.size() && tangents[si]);
    PackedShape p;
    p.name = s.name;
    p.materialIndex = s.materialIndex;
    p.bounds = s.bounds;
    p.format = VertexFormat::make(encoding, withTangents, !uvInUnit);
    p.vertexCount = uint32_t(s.vertices.size());
    ByteBlob vbytes(size_t(p.vertexCount) * p.format.stride);
    for (size_t i = 0; i < s.vertices.size(); ++i) {
      const Vertex& v = s.vertices[i];
      writeVertex(vbytes.data() + i * p.format.stride, p.format, out.grid, v.position, v.normal,
                  v.uv, v.tangent);
    }
    p.indexCount = uint32_t(s.indices.size());
    p.indexSize = p.vertexCount <= 65535 ? 2 : 4;
    ByteBlob ibytes(size_t(p.indexCount) * p.indexSize);
    for (size_t i = 0; i < s.indices.size(); ++i) {
      if (p.indexSize == 2) {
        const uint16_t v = uint16_t(s.indices[i]);
        std::memcpy(ibytes.data() + 2 * i, &v, 2);
      } else {
        std::memcpy(ibytes.data() + 4 * i, &s.indices[i], 4);
      }
    }
    p.chunks.push_back({0, p.indexCount, s.bounds});
    p.vertices = vbytes.data();
    p.indices = ibytes.data();
    out.blobs.push_back(std::move(vbytes));
    out.blobs.push_back(std::move(ibytes));
    out.shapes.push_back(std::move(p));
  }
  return out;
}

MeshData unpackMesh(const PackedMesh& mesh) {
  MeshData out;
  for (const PackedShape& p : mesh.shapes) {
    MeshShape s;
    s.name = p.name;
    s.materialIndex = p.materialIndex;
    s.bounds = p.bounds;
    s.vertices.resize(p.vertexCount);
    for (uint32_t i = 0; i < p.vertexCount; ++i)
      readVertex(p.vertices + size_t(i) * p.format.stride, p.format, mesh.grid, s.vertices[i]);
    s.indices.resize(p.indexCount);
    for (uint32_t i = 0; i < p.indexCount; ++i) s.indices[i] = p.index(i);
    out.shapes.push_back(std::move(s));
  }
  return out;
}

EncodingError encodingError(const PackedMesh& reference, const PackedMesh& other) {
  EncodingError e;
  const size_t shapes = std::min(reference.shapes.size(), other.shapes.size());
  for (size_t s = 0; s < shapes; ++s) {
    const PackedShape &a = reference.shapes[s], &b = other.shapes[s];
    const uint32_t n = std::min(a.vertexCount, b.vertexCount);
    for (uint32_t i = 0; i < n; ++i) {
      Vertex va, vb;
      readVertex(a.vertices + size_t(i) * a.format.stride, a.format, reference.grid, va);
      readVertex(b.vertices + size_t(i) * b.format.stride, b.format, other.grid, vb);
      e.position = std::max(e.position, double(glm::length(va.position - vb.position)));
      const float la = glm::length(va.normal), lb = glm::length(vb.normal);
      if (la > 0.0f && lb > 0.0f) {
        const double c = std::clamp(double(glm::dot(va.normal, vb.normal)) / (la * lb), -1.0, 1.0);
        e.normalDegrees = std::max(e.normalDegrees, std::acos(c) * 180.0 / M_PI);
      }
      e.uv = std::max(e.uv, double(glm::length(va.uv - vb.uv)));
    }
  }
  return e;
}

}  // namespace td
