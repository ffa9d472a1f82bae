#include "HardCaseScenes.h"

#include "assets/Primitives.h"
#include "render/Material.h"
#include "render/Renderer.h"
#include "scene/Mesh.h"
#include "scene/Scene.h"

namespace td {

void addFloorAndWall(Scene& scene, bool wall) {
  GameObject& floor = scene.createObject("floor");
  floor.addComponent<Mesh>()->setData(primitives::single(primitives::plane(40.0f, 40.0f)));
  floor.addComponent<Renderer>()->setMaterial(Material::phong(glm::vec3(0.7f)));
  if (!wall) return;
  GameObject& w = scene.createObject("wall");
  w.addComponent<Mesh>()->setData(primitives::single(primitives::cube(1.0f)));
  w.addComponent<Renderer>()->setMaterial(Material::phong(glm::vec3(0.7f)));
  w.transform().setScale({4.0f, 1.0f, 20.0f});
  w.transform().setPosition(2.0f, 0.5f, 0.0f);
}

}  // namespace td
