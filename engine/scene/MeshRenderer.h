#pragma once
#include <memory>
#include <vector>

#include "render/Material.h"
#include "scene/Component.h"

namespace td {

// Makes its GameObject visible: the scene renderer draws the object's Mesh with one material
// for all shapes, or one per shape (as many materials as shapes).
class MeshRenderer final : public Component {
 public:
  using Component::Component;
  void setMaterial(std::shared_ptr<Material> m) { materials_ = {std::move(m)}; }
  void setMaterials(std::vector<std::shared_ptr<Material>> ms) { materials_ = std::move(ms); }
  const std::vector<std::shared_ptr<Material>>& materials() const { return materials_; }
  // The material for `shape`: its own when there is one per shape, else the first; null when
  // none was set (the renderer then uses its default).
  // Sun shadows: whether this object's mesh casts them, and whether they fall on it.
  bool castShadows = true;
  bool receiveShadows = true;

  const Material* materialFor(size_t shape) const {
    if (materials_.empty()) return nullptr;
    return materials_[shape < materials_.size() ? shape : 0].get();
  }

 private:
  std::vector<std::shared_ptr<Material>> materials_;
};

}  // namespace td
