#pragma once
#include "Renderer.h"
#include "scene/Mesh.h"
#include "scene/Scene.h"

namespace td {

// The objects a frame draws: active, with an enabled Mesh that has data and an enabled
// Renderer. One definition for every walk over them (the main passes, the shadow casters and
// receivers, the ray-traced reference), so that they never disagree on what is in the scene.
template <typename F>  // f(GameObject&, Mesh&, Renderer&)
void forEachDrawable(Scene& scene, F&& f) {
  for (const auto& object : scene.objects()) {
    if (!object->active()) continue;
    Mesh* mesh = object->getComponent<Mesh>();
    Renderer* renderer = object->getComponent<Renderer>();
    if (mesh && renderer && renderer->enabled() && mesh->enabled() && mesh->data()) f(*object, *mesh, *renderer);
  }
}

}  // namespace td
