#pragma once
#include <memory>
#include <string>

#include "Component.h"
#include "assets/MeshData.h"

namespace td {

class GpuMesh;
struct GpuMemory;

// The geometry of a GameObject. Holds the CPU data (shareable between objects) and, once the
// renderer first draws it, the GPU buffers per shape.
class Mesh final : public Component {
 public:
  explicit Mesh(GameObject& owner);
  ~Mesh() override;

  // Loads an OBJ (thesis loadOBJ). False with `error` naming the file and line.
  bool loadOBJ(const std::string& path, std::string& error);
  void setData(std::shared_ptr<const MeshData> data);
  void setData(MeshData data) { setData(std::make_shared<const MeshData>(std::move(data))); }
  const MeshData* data() const { return data_.get(); }

  // GPU buffers, created on first call (needs the current GL context).
  const GpuMesh& gpu(GpuMemory& memory);
  void releaseGpu();

 private:
  std::shared_ptr<const MeshData> data_;
  std::unique_ptr<GpuMesh> gpu_;
};

}  // namespace td
