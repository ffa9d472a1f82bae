#include "GameObject.h"

#include "Script.h"

namespace td {

GameObject::GameObject(std::string name, Scene* scene) : name_(std::move(name)), scene_(scene) {
  auto t = std::make_unique<Transform>(*this);
  transform_ = t.get();
  components_.push_back({std::type_index(typeid(Transform)), std::move(t)});
}

GameObject::~GameObject() {
  // Components go in reverse order of addition, so later ones may rely on earlier ones (and on
  // the Transform, which was first) while they are destroyed.
  while (!components_.empty()) components_.pop_back();
}

void GameObject::onComponentAdded(Component* c) {
  if (auto* s = dynamic_cast<Script*>(c)) scripts_.push_back(s);
}

}  // namespace td
