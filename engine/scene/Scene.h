#pragma once
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "GameObject.h"

namespace td {

class Camera;
class Input;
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

  // The input of the engine running this scene (null for a scene on its own): for scripts
  // made from data, such as a scene file's fps_controller.
  Input* input() const { return input_; }
  void setInput(Input* input) { input_ = input; }

  // Removes every object (scripts that were set up get clean() first): for replacing the
  // whole scene at run time, e.g. when a page loads another model.
  void clear();

  // Script lifecycle, driven by the engine.
  void updateScripts(double deltaTime);  // setup() on first sight, then update()
  void cleanScripts();                   // clean() on every script that was set up
  double deltaTime() const { return deltaTime_; }

 private:
  std::vector<std::unique_ptr<GameObject>> objects_;
  double deltaTime_ = 0.0;
  Input* input_ = nullptr;
};

}  // namespace td
