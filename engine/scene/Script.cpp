#include "Script.h"

#include "GameObject.h"
#include "Scene.h"

namespace td {

double Script::deltaTime() const {
  const Scene* s = owner().scene();
  return s ? s->deltaTime() : 0.0;
}

}  // namespace td
