#include "HardCaseScenes.h"

#include "assets/Primitives.h"
#include "render/Material.h"
#include "scene/MeshRenderer.h"
#include "scene/Light.h"
#include "scene/Mesh.h"
#include "scene/Scene.h"

namespace td {

void addFloorAndWall(Scene& scene, bool wall) {
  GameObject& floor = scene.createObject("floor");
  floor.addComponent<Mesh>()->setData(primitives::single(primitives::plane(40.0f, 40.0f)));
  floor.addComponent<MeshRenderer>()->setMaterial(Material::phong(glm::vec3(0.7f)));
  if (!wall) return;
  GameObject& w = scene.createObject("wall");
  w.addComponent<Mesh>()->setData(primitives::single(primitives::cube(1.0f)));
  w.addComponent<MeshRenderer>()->setMaterial(Material::phong(glm::vec3(0.7f)));
  w.transform().setScale({4.0f, 1.0f, 20.0f});
  w.transform().setPosition(2.0f, 0.5f, 0.0f);
}

void addSunShadowCase(Scene& scene) {
  addFloorAndWall(scene, false);
  GameObject& box = scene.createObject("box");
  box.addComponent<Mesh>()->setData(primitives::single(primitives::cube(2.0f)));
  box.addComponent<MeshRenderer>()->setMaterial(Material::phong(glm::vec3(0.8f, 0.35f, 0.25f)));
  box.transform().setPosition(0.0f, 1.0f, 0.0f);
  GameObject& wall = scene.createObject("wall");
  wall.addComponent<Mesh>()->setData(primitives::single(primitives::cube(1.0f)));
  wall.addComponent<MeshRenderer>()->setMaterial(Material::phong(glm::vec3(0.35f, 0.55f, 0.8f)));
  wall.transform().setScale({0.4f, 3.0f, 8.0f});
  wall.transform().setPosition(6.0f, 1.5f, 0.0f);
  GameObject& sun = scene.createObject("sun");
  Light* light = sun.addComponent<Light>();
  light->type = Light::Type::Directional;
  light->ambient = glm::vec3(0.1f);
  light->castShadows = true;
  const glm::vec3 towards(kShadowCaseTowardsSun[0], kShadowCaseTowardsSun[1], kShadowCaseTowardsSun[2]);
  sun.transform().lookAt(-towards);
}

}  // namespace td
