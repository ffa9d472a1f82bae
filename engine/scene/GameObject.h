#pragma once
#include <memory>
#include <string>
#include <type_traits>
#include <typeindex>
#include <vector>

#include "Component.h"
#include "Transform.h"

namespace td {

class Scene;
class Script;

// A named container of components. The Transform exists from construction and cannot be
// removed. Every other component type appears at most once, except Scripts (any number).
class GameObject {
 public:
  explicit GameObject(std::string name = "GameObject", Scene* scene = nullptr);
  ~GameObject();
  GameObject(const GameObject&) = delete;
  GameObject& operator=(const GameObject&) = delete;

  const std::string& name() const { return name_; }
  Scene* scene() const { return scene_; }
  Transform& transform() { return *transform_; }
  const Transform& transform() const { return *transform_; }
  bool active() const { return active_; }
  void setActive(bool on) { active_ = on; }

  // Adds a component and returns it. For a non-Script type already present, returns the
  // existing one (a second Camera on one object would be ambiguous).
  template <typename T, typename... Args>
  T* addComponent(Args&&... args) {
    static_assert(std::is_base_of_v<Component, T>, "T must derive from td::Component");
    if constexpr (std::is_same_v<T, Transform>) {
      return transform_;
    } else {
      if constexpr (!std::is_base_of_v<Script, T>) {
        if (T* existing = getComponent<T>()) return existing;
      }
      auto owned = std::make_unique<T>(*this, std::forward<Args>(args)...);
      T* raw = owned.get();
      components_.push_back({std::type_index(typeid(T)), std::move(owned)});
      onComponentAdded(raw);
      return raw;
    }
  }

  // The component of exactly type T or derived from it; null when absent.
  template <typename T>
  T* getComponent() const {
    for (const auto& entry : components_)
      if (T* c = dynamic_cast<T*>(entry.component.get())) return c;
    return nullptr;
  }

  template <typename T>
  std::vector<T*> getComponents() const {
    std::vector<T*> out;
    for (const auto& entry : components_)
      if (T* c = dynamic_cast<T*>(entry.component.get())) out.push_back(c);
    return out;
  }

  const std::vector<Script*>& scripts() const { return scripts_; }

 private:
  void onComponentAdded(Component* c);
  struct Entry {
    std::type_index type;
    std::unique_ptr<Component> component;
  };
  std::string name_;
  Scene* scene_;
  bool active_ = true;
  Transform* transform_;
  std::vector<Entry> components_;
  std::vector<Script*> scripts_;  // in the order added: the order they run in
};

}  // namespace td
