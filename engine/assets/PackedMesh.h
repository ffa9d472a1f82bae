#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "MeshData.h"
#include "ObjMaterial.h"
#include "core/LargeAllocator.h"

namespace td {

// How vertices are stored, on the GPU and in the cache (docs/mesh-cache.md states the error):
// - Exact: float32 position, normal, uv (+ float32 tangent): 32 B (48 B), bit-exact.
// - Compact: position as uint16 on the mesh's power-of-two grid (exact for models on a
//   lattice coarser than the grid, like voxel worlds), normal (and tangent) as snorm8, uv as
//   unorm16 when it lies in [0,1] (else float32): 14 B (18 B). The renderer folds the grid's
//   offset and step into the model matrix, so shaders never know.
enum class VertexEncoding : uint8_t { Exact = 0, Compact = 1 };
const char* encodingName(VertexEncoding e);

// One attribute of an interleaved vertex, as glVertexAttribPointer wants it (GpuMesh maps
// the type to its GL enum).
enum class AttributeType : uint8_t { None = 0, Float32 = 1, Uint16 = 2, Int8 = 3 };
struct VertexAttribute {
  AttributeType type = AttributeType::None;
  uint8_t components = 0;
  uint8_t normalized = 0;
  uint16_t offset = 0;
};

struct VertexFormat {
  VertexEncoding encoding = VertexEncoding::Exact;
  bool tangents = false;  // only shapes whose material needs them (normal maps) carry them
  bool floatUv = true;    // Compact with uv outside [0,1] keeps float32 uv
  uint32_t stride = 0;
  VertexAttribute position, normal, uv, tangent;
  static VertexFormat make(VertexEncoding encoding, bool tangents, bool floatUv);
};

// A spatial piece of a shape: a contiguous index range and its bounds, so the renderer can
// skip what the camera cannot see.
struct MeshChunk {
  uint32_t firstIndex = 0, indexCount = 0;
  Bounds bounds;
};

// Positions decode as offset + step * stored (identity for Exact).
struct PositionGrid {
  glm::vec3 offset{0.0f};
  float step = 1.0f;
};

// A GPU-ready shape: vertex and index bytes exactly as they are uploaded.
struct PackedShape {
  std::string name;
  int materialIndex = -1;
  Bounds bounds;
  VertexFormat format;
  uint32_t vertexCount = 0;
  const uint8_t* vertices = nullptr;  // vertexCount * format.stride bytes
  uint32_t indexSize = 4;             // 2 (uint16) when every index fits, else 4
  uint32_t indexCount = 0;
  const uint8_t* indices = nullptr;  // indexCount * indexSize bytes
  std::vector<MeshChunk> chunks;     // cover [0, indexCount) in order
  size_t triangleCount() const { return indexCount / 3; }
  uint32_t index(size_t i) const;
};

// A whole model, GPU-ready. The bytes live in `blobs` (built in memory) or in a mapped cache
// file (`keepAlive`), so loading a cache copies nothing.
struct PackedMesh {
  std::vector<PackedShape> shapes;
  std::vector<ObjMaterial> materials;
  PositionGrid grid;
  VertexEncoding encoding = VertexEncoding::Exact;
  std::vector<ByteBlob> blobs;
  std::shared_ptr<const void> keepAlive;

  Bounds bounds() const;
  size_t vertexCount() const;
  size_t triangleCount() const;
  size_t chunkCount() const;
  size_t gpuBytes() const;  // vertex + index bytes
};

// Packs CPU mesh data. `tangents` per shape: a shape keeps tangents when its flag is set
// (missing entries: false). Chunks: each shape's existing order as one chunk.
PackedMesh packMesh(const MeshData& data, VertexEncoding encoding,
                    const std::vector<bool>& tangents = {}, bool allTangents = false);

// Decodes back to CPU vertices (tests, tools). Tangents absent in the packing come out as
// the default (1,0,0,1).
MeshData unpackMesh(const PackedMesh& mesh);

// The power-of-two grid for Compact positions within `bounds`: the smallest step 2^k with
// the extent in at most 65535 steps.
PositionGrid positionGridFor(const Bounds& bounds);

// Encoders shared by the OBJ loader and packMesh (one vertex at a time).
void writeVertex(uint8_t* out, const VertexFormat& f, const PositionGrid& grid,
                 const glm::vec3& position, const glm::vec3& normal, const glm::vec2& uv,
                 const glm::vec4& tangent);
void readVertex(const uint8_t* in, const VertexFormat& f, const PositionGrid& grid, Vertex& v);

// The largest difference between two packings of the same model (same vertex order).
struct EncodingError {
  double position = 0;     // object-space distance
  double normalDegrees = 0;
  double uv = 0;
};
EncodingError encodingError(const PackedMesh& reference, const PackedMesh& other);

}  // namespace td
