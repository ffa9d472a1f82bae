#pragma once
#include "scene/MeshRenderer.h"
#include "scene/Mesh.h"
#include "scene/Scene.h"

namespace td {

// The objects a frame draws: active, with an enabled Mesh that has data and an enabled
// MeshRenderer. One definition for every walk over them (the main passes, the shadow casters and
// receivers, the ray-traced reference), so that they never disagree on what is in the scene.
// The object's mesh and renderer when it is drawn; false otherwise.
inline bool drawable(GameObject& object, Mesh*& mesh, MeshRenderer*& renderer) {
  if (!object.active()) return false;
  mesh = object.getComponent<Mesh>();
  renderer = object.getComponent<MeshRenderer>();
  return mesh && renderer && renderer->enabled() && mesh->enabled() && mesh->data();
}

template <typename F>  // f(GameObject&, Mesh&, MeshRenderer&)
void forEachDrawable(Scene& scene, F&& f) {
  Mesh* mesh = nullptr;
  MeshRenderer* renderer = nullptr;
  for (const auto& object : scene.objects())
    if (drawable(*object, mesh, renderer)) f(*object, *mesh, *renderer);
}

// Whether the scene draws anything: stops at the first drawable object.
inline bool anyDrawable(Scene& scene) {
  Mesh* mesh = nullptr;
  MeshRenderer* renderer = nullptr;
  for (const auto& object : scene.objects())
    if (drawable(*object, mesh, renderer)) return true;
  return false;
}

}  // namespace td
