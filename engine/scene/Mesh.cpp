#include "Mesh.h"

#include "assets/ObjLoader.h"
#include "render/GpuMesh.h"

namespace td {

Mesh::Mesh(GameObject& owner) : Component(owner) {}
Mesh::~Mesh() = default;

bool Mesh::loadOBJ(const std::string& path, std::string& error) {
  auto packed = std::make_shared<PackedMesh>();
  if (!loadObjPacked(path, ObjLoadOptions{}, *packed, error)) return false;
  setData(std::move(packed));
  return true;
}

void Mesh::setData(const MeshData& data) {
  setData(std::make_shared<const PackedMesh>(packMesh(data, VertexEncoding::Exact, {}, true)));
}

void Mesh::setData(std::shared_ptr<const PackedMesh> data) {
  data_ = std::move(data);
  gpu_.reset();
}

const GpuMesh& Mesh::gpu(GpuMemory& memory) {
  if (!gpu_) gpu_ = std::make_unique<GpuMesh>(data_ ? *data_ : PackedMesh{}, memory);
  return *gpu_;
}

void Mesh::releaseGpu() { gpu_.reset(); }

}  // namespace td
