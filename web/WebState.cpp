#include "WebState.h"

#include "core/Json.h"
#include "scene/Camera.h"

namespace td::web {

State state;
Engine* app = nullptr;

std::string statsWithCamera(Engine& engine) {
  std::string json = engine.stats().toJson();
  Camera* cam = engine.scene().currentCamera();
  if (!cam || json.size() < 2) return json;
  const Transform& t = cam->owner().transform();
  const glm::vec3 p = t.worldPosition();
  const glm::vec3 f = glm::vec3(t.worldMatrix() * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f));
  JsonWriter j;
  j.beginObject();
  j.key("position").beginArray().value(double(p.x)).value(double(p.y)).value(double(p.z)).endArray();
  j.key("forward").beginArray().value(double(f.x)).value(double(f.y)).value(double(f.z)).endArray();
  j.endObject();
  json.insert(json.size() - 1, ",\"camera\":" + j.str());
  return json;
}

void setRenderPath(Engine& engine, RenderPath path) {
  engine.options().renderPath = path;
  if (engine.renderer()) engine.renderer()->setPath(path);
}

void setVisMode(Engine& engine, VisMode vis) {
  engine.options().visMode = vis;
  if (engine.renderer()) engine.renderer()->setVisMode(vis);
}

void setSsao(Engine& engine, const SsaoSettings& settings) {
  engine.options().ssao = settings;
  if (engine.renderer()) engine.renderer()->setSsao(settings);
}

void setShadows(Engine& engine, const ShadowSettings& settings) {
  engine.options().shadows = settings;
  if (engine.renderer()) engine.renderer()->setShadows(settings);
}

void setInputEnabled(bool on) {
  state.inputEnabled = on;
  if (app) app->input().setEnabled(on);
}

void contextLost(Engine& engine) {
  state.contextLost = true;
  engine.setRenderingPaused(true);  // drawing into a lost context would only fail
}

void contextRestored(Engine& engine) {
  state.contextLost = false;
  engine.recreateGpuResources();
  engine.setRenderingPaused(false);
}

}  // namespace td::web
