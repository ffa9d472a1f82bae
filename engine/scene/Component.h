#pragma once

namespace td {

class GameObject;

// Base of everything a GameObject can hold. A component knows its owner from birth: the owner
// constructs it (addComponent), so it is never without one.
class Component {
 public:
  explicit Component(GameObject& owner) : owner_(&owner) {}
  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  GameObject& owner() const { return *owner_; }
  bool enabled() const { return enabled_; }
  void setEnabled(bool on) { enabled_ = on; }

 private:
  GameObject* owner_;
  bool enabled_ = true;
};

}  // namespace td
