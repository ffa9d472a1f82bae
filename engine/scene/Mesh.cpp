#include "Mesh.h"

#include "assets/ObjLoader.h"
#include "render/GpuMesh.h"

namespace td {

Mesh::Mesh(GameObject& owner) : Component(owner) {}
Mesh::~Mesh() = default;

bool Mesh::loadOBJ(const std::string& path, std::string& error) {
  MeshData data;
  if (!loadObj(path, data, error)) return false;
  setData(std::move(data));
  return true;
}

void Mesh::setData(std::shared_ptr<const MeshData> data) {
  data_ = std::move(data);
  gpu_.reset();
}

const GpuMesh& Mesh::gpu(GpuMemory& memory) {
  if (!gpu_) gpu_ = std::make_unique<GpuMesh>(data_ ? *data_ : MeshData{}, memory);
  return *gpu_;
}

void Mesh::releaseGpu() { gpu_.reset(); }

}  // namespace td
