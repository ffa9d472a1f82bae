#pragma once
#include "Component.h"

namespace td {

// User behaviour attached to a GameObject; any number per object. The engine calls setup()
// once before the script's first update (also for scripts added while running), update() every
// frame while the script and its object are enabled, and clean() once at the end.
class Script : public Component {
 public:
  using Component::Component;
  virtual void setup() {}
  virtual void update() {}
  virtual void clean() {}

  // Seconds the last frame took (the engine's deltaTime); 0 outside a running engine.
  double deltaTime() const;

 private:
  friend class Scene;
  bool started_ = false;
  bool cleaned_ = false;
};

}  // namespace td
