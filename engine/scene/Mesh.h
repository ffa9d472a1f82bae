#pragma once
#include <memory>
#include <string>

#include "Component.h"
#include "assets/MeshData.h"
#include "assets/PackedMesh.h"

namespace td {

class GpuMesh;
struct GpuMemory;

// The geometry of a GameObject. Holds the GPU-ready data (shareable between objects) and,
// once the renderer first draws it, the GPU buffers per shape.
class Mesh final : public Component {
 public:
  explicit Mesh(GameObject& owner);
  ~Mesh() override;

  // Loads an OBJ. False with `error` naming the file and line.
  bool loadOBJ(const std::string& path, std::string& error);
  // CPU data (primitives, procedural meshes): packed exactly, with tangents.
  void setData(const MeshData& data);
  void setData(std::shared_ptr<const PackedMesh> data);
  const PackedMesh* data() const { return data_.get(); }

  // GPU buffers, created on first call (needs the current GL context).
  const GpuMesh& gpu(GpuMemory& memory);
  void releaseGpu();

 private:
  std::shared_ptr<const PackedMesh> data_;
  std::unique_ptr<GpuMesh> gpu_;
};

}  // namespace td
