#pragma once
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "GameObject.h"

namespace td {

class Camera;
class Light;

// Owns the GameObjects of one world, in creation order (addresses stay stable), and runs
// their scripts. Needs no GL context: everything here is testable on the CPU.
class Scene {
 public:
  Scene() = default;
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  GameObject& createObject(const std::string& name = "GameObject");
  const std::vector<std::unique_ptr<GameObject>>& objects() const { return objects_; }
  GameObject* find(const std::string& name) const;

  // The first enabled Camera on an active object, in creation order; null when none.
  Camera* currentCamera() const;
  std::vector<Light*> lights() const;  // enabled lights on active objects

  glm::vec3 background{0.0f};  // clear colour, linear RGB

  // Script lifecycle, driven by the engine.
  void updateScripts(double deltaTime);  // setup() on first sight, then update()
  void cleanScripts();                   // clean() on every script that was set up
  double deltaTime() const { return deltaTime_; }

 private:
  std::vector<std::unique_ptr<GameObject>> objects_;
  double deltaTime_ = 0.0;
};

}  // namespace td
