#include "Scene.h"

#include "Camera.h"
#include "Light.h"
#include "Script.h"

namespace td {

Scene::~Scene() {
  // Children before parents would be fine too; reverse creation order mirrors construction.
  while (!objects_.empty()) objects_.pop_back();
}

void Scene::clear() {
  cleanScripts();
  while (!objects_.empty()) objects_.pop_back();
  background = glm::vec3(0.0f);
}

GameObject& Scene::createObject(const std::string& name) {
  objects_.push_back(std::make_unique<GameObject>(name, this));
  return *objects_.back();
}

GameObject* Scene::find(const std::string& name) const {
  for (const auto& o : objects_)
    if (o->name() == name) return o.get();
  return nullptr;
}

Camera* Scene::currentCamera() const {
  for (const auto& o : objects_) {
    if (!o->active()) continue;
    if (Camera* c = o->getComponent<Camera>(); c && c->enabled()) return c;
  }
  return nullptr;
}

std::vector<Light*> Scene::lights() const {
  std::vector<Light*> out;
  for (const auto& o : objects_) {
    if (!o->active()) continue;
    if (Light* l = o->getComponent<Light>(); l && l->enabled()) out.push_back(l);
  }
  return out;
}

void Scene::updateScripts(double dt) {
  deltaTime_ = dt;
  // Index loops: a script may create objects or add scripts while it runs; those are picked
  // up in the same pass (set up, then updated), never through an invalidated iterator.
  for (size_t i = 0; i < objects_.size(); ++i) {
    GameObject& o = *objects_[i];
    if (!o.active()) continue;
    for (size_t j = 0; j < o.scripts().size(); ++j) {
      Script* s = o.scripts()[j];
      if (!s->enabled()) continue;
      if (!s->started_) {
        s->started_ = true;
        s->setup();
      }
      s->update();
    }
  }
}

void Scene::cleanScripts() {
  for (const auto& o : objects_)
    for (Script* s : o->scripts())
      if (s->started_ && !s->cleaned_) {
        s->cleaned_ = true;
        s->clean();
      }
}

}  // namespace td
