// The browser entry point: the same engine core as native, on the page's canvas (WebGL2).
// Built as an ES module factory (teardrop-core.js); web/teardrop.js wraps one instance per
// viewer. Program arguments (teardrop.js passes them from its options):
//   --size WxH      canvas size in pixels (default 960x540)
//   --scene NAME    built-in scene (default primitives; viewers start "empty")
//   --capture N     test mode: fixed 1/60 s steps; after frame N time stops and frame N's
//                   pixels are kept for teardrop_capture_*()
//   --overlay 0|1   the frame-time GuiText overlay (default on, off in test mode)
//   --dt SECONDS    every frame advances this much (tests simulating a frame rate)
//   --path forward|deferred|ssao, --vis lit|normals|positions|albedo|material|ao,
//   --gbuffer wide|compact, --ao-samples N, --ao-radius R, --srgb fast|exact   as for
//   `teardrop render`
//   --ao-blur 1|0, --ao-target r8|r16f   the AO blur and the AO targets' format (C++
//                   SsaoSettings::blur, halfFloatTarget), for the report's browser measurements
// Everything else is a call from JavaScript between frames (the exports below).
#include <emscripten.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "Engine.h"
#include "RenderOptionTable.h"
#include "WebState.h"
#include "assets/MeshCache.h"
#include "assets/ObjLoader.h"
#include "core/Json.h"
#include "core/Log.h"
#include "scene/Camera.h"
#include "scene/FPSController.h"
#include "scene/Light.h"
#include "builders/BuiltinScenes.h"
#include "builders/GltfScene.h"
#include "core/Clock.h"
#include "builders/SceneFile.h"

namespace {

using td::web::state;

// Loading progress to the page: Module.teardropOnProgress(stage, unit, done, total), which
// teardrop.js turns into the viewer's "progress" events.
EM_JS(void, reportProgress, (const char* stage, const char* unit, double done, double total), {
  if (Module.teardropOnProgress)
    Module.teardropOnProgress(UTF8ToString(stage), UTF8ToString(unit), done, total);
});

class WebApp final : public td::Engine {
 public:
  WebApp(td::EngineOptions o, std::string sceneName, int captureAt, bool overlay)
      : Engine(std::move(o)), sceneName_(std::move(sceneName)), captureAt_(captureAt),
        overlay_(overlay) {
    if (captureAt_ > 0 && options().fixedDeltaTime <= 0) options().fixedDeltaTime = 1.0 / 60.0;
  }
  ~WebApp() override { td::web::app = nullptr; }

  bool overlay() const { return overlay_; }
  void advance(int frames) {
    advanceLeft_ = std::max(frames, 0);
    setTimeScale(advanceLeft_ > 0 ? 1.0 : 0.0);
  }
  // Capture mode counts frames from the last load, so frame N shows the new model.
  void restartCapture() {
    captureBase_ = state.frames;
    state.captureWidth = state.captureHeight = 0;  // what was held showed the old scene
    if (captureAt_ > 0) setTimeScale(1.0);
  }

 protected:
  void setup() override {
    std::string error;
    if (!td::buildBuiltinScene(sceneName_, scene(), error)) {
      state.error = error;
      fail(error);
      return;
    }
    if (overlay_) td::addFrameTimeOverlay(scene());
  }
  void clean() override {
    if (failed() && state.error.empty()) state.error = lastError();  // shown by the page
  }
  void frameRendered() override {
    state.frames = frameCount() + 1;
    if (advanceLeft_ > 0 && --advanceLeft_ == 0) setTimeScale(0.0);
    state.statsJson = td::web::statsWithCamera(*this);
    const bool scheduled = captureAt_ > 0 && state.frames == captureBase_ + uint64_t(captureAt_);
    if (scheduled || state.captureRequested) {
      state.captureRequested = false;
      context()->readOutput(state.capture);
      state.captureWidth = context()->width();
      state.captureHeight = context()->height();
      if (scheduled) setTimeScale(0.0);  // later frames repeat this one, as a screenshot sees
    }
  }

 private:
  std::string sceneName_;
  int captureAt_;
  uint64_t captureBase_ = 0;
  int advanceLeft_ = 0;
  bool overlay_;
};

WebApp* web() { return static_cast<WebApp*>(td::web::app); }

// Adds "bounds": [[min], [max]] to a load report (the page frames its views with it).
void addBounds(std::string& reportJson, const td::Bounds& b) {
  if (b.empty() || reportJson.size() < 2) return;
  td::JsonWriter j;
  j.beginArray();
  for (const glm::vec3& v : {b.min, b.max})
    j.beginArray().value(double(v.x)).value(double(v.y)).value(double(v.z)).endArray();
  j.endArray();
  reportJson.insert(reportJson.size() - 1, ",\"bounds\":" + j.str());
}

bool endsWith(const std::string& s, const char* suffix) {
  const size_t n = std::strlen(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

// Walk through the model: the FPS camera, its speed scaled to the model (a town is crossed in
// about a minute at walking pace, in seconds running).
void addWalker(td::Scene& scene, const td::Bounds& bounds) {
  if (td::Camera* cam = scene.currentCamera()) {
    auto* walk = cam->owner().addComponent<td::FPSController>(web()->input());
    walk->maxSpeed = std::clamp(bounds.radius() / 40.0f, 2.0f, 50.0f);
    walk->acceleration = 4.0f * walk->maxSpeed;
  }
}

// A .gltf or .glb in memory (its external buffers and images fetched beside it, in `path`'s
// folder) as the scene. Returns 1, or 0 with teardrop_error() set.
int loadGltfBuffer(const uint8_t* data, uint32_t size, const std::string& path) {
  const int64_t start = td::monotonicNs();
  td::GltfModel model;
  std::string error;
  if (!td::loadGltfFromMemory(data, size, path, model, error)) {
    state.error = error;
    return 0;
  }
  state.error.clear();
  td::Scene& scene = web()->scene();
  scene.clear();
  td::GltfSceneReport report;
  td::buildGltfModelScene(model, path, scene, &report);
  report.milliseconds = double(td::monotonicNs() - start) / 1e6;
  const td::Bounds bounds = td::sceneBounds(scene);
  state.loadJson = report.toJson();
  addBounds(state.loadJson, bounds);
  td::log::info() << "loaded " << report.summary();
  if (web()->overlay()) td::addFrameTimeOverlay(scene);
  addWalker(scene, bounds);
  web()->restartCapture();
  return 1;
}

}  // namespace

extern "C" {
EMSCRIPTEN_KEEPALIVE uint32_t teardrop_frames() { return uint32_t(state.frames); }
EMSCRIPTEN_KEEPALIVE const char* teardrop_stats_json() { return state.statsJson.c_str(); }
EMSCRIPTEN_KEEPALIVE const char* teardrop_error() { return state.error.c_str(); }
EMSCRIPTEN_KEEPALIVE const char* teardrop_load_json() { return state.loadJson.c_str(); }
EMSCRIPTEN_KEEPALIVE const uint8_t* teardrop_capture_pixels() { return state.capture.data(); }
EMSCRIPTEN_KEEPALIVE int teardrop_capture_width() { return state.captureWidth; }
EMSCRIPTEN_KEEPALIVE int teardrop_capture_height() { return state.captureHeight; }
// Captures the next rendered frame (teardrop_frames() tells when it was drawn).
EMSCRIPTEN_KEEPALIVE void teardrop_capture_next() { state.captureRequested = true; }

// Rebuilds every shader from /shaders_es; returns how many programs were replaced.
EMSCRIPTEN_KEEPALIVE int teardrop_reload_shaders() {
  if (!web()) return 0;
  const int replaced = web()->reloadShaders();
  td::JsonWriter j;
  j.beginArray();
  for (const auto& e : web()->shaderErrors()) j.value(e);
  j.endArray();
  state.shaderErrorsJson = j.str();
  return replaced;
}
EMSCRIPTEN_KEEPALIVE const char* teardrop_shader_errors() { return state.shaderErrorsJson.c_str(); }

// Takes ownership of `data` (malloc'd by the page, `size` bytes: an OBJ or a .tdmesh named
// `name`) and replaces the scene with it. A cache is read in place: its shapes point into
// `data`, which lives as long as the mesh. Returns 1, or 0 with teardrop_error() set.
EMSCRIPTEN_KEEPALIVE int teardrop_load_buffer(uint8_t* data, uint32_t size, const char* name) {
  std::shared_ptr<uint8_t> owned(data, [](uint8_t* p) { std::free(p); });
  if (!web()) return 0;
  const std::string path = name;
  if (td::isGltfPath(path)) return loadGltfBuffer(data, size, path);
  auto mesh = std::make_shared<td::PackedMesh>();
  td::ObjLoadReport report;
  std::string error;
  bool ok;
  if (endsWith(path, ".tdmesh")) {
    ok = td::parseMeshCache(data, size, path, *mesh, error, &report);
    if (ok) mesh->keepAlive = owned;
  } else {
    td::ObjLoadOptions options;
    // Exact, as natively: big models are better converted once (teardrop convert --compact).
    options.progress = [](const td::ProgressEvent& e) {
      reportProgress(e.stage, e.unit, double(e.done), double(e.total));
    };
    ok = td::loadObjFromMemory(reinterpret_cast<const char*>(data), size, path, options, *mesh,
                               error, &report);
  }
  if (!ok) {
    state.error = error;
    return 0;
  }
  state.error.clear();
  state.loadJson = report.toJson();
  addBounds(state.loadJson, mesh->bounds());
  td::log::info() << "loaded " << report.summary();
  td::Scene& scene = web()->scene();
  scene.clear();
  const td::Bounds bounds = mesh->bounds();
  td::buildMeshScene(std::move(mesh), scene);
  if (web()->overlay()) td::addFrameTimeOverlay(scene);
  addWalker(scene, bounds);
  web()->restartCapture();
  return 1;
}

// Replaces the scene with a scene file's (`text`, named `name` in errors); its model and
// texture paths are relative to `base`, where the page fetched them. The file's renderer
// settings apply at once. Returns 1, or 0 with teardrop_error() set (the scene is then empty).
EMSCRIPTEN_KEEPALIVE int teardrop_load_scene(const char* text, const char* name, const char* base) {
  if (!web()) return 0;
  td::Scene& scene = web()->scene();
  scene.clear();
  td::SceneFileSettings settings;
  std::string error;
  td::ModelLoadOptions load;
  load.cache = td::CachePolicy::Read;  // nothing is written into the page's file system
  if (!td::loadSceneText(text, name, base, scene, settings, error, load)) {
    state.error = error;
    return 0;
  }
  state.error.clear();
  for (const auto& w : settings.warnings) td::log::warning() << w;
  if (web()->renderer()) td::applySceneFileSettings(settings, web()->options(), *web()->renderer());
  state.loadJson = settings.models.empty() ? "null" : settings.models[0].toJson();
  if (state.loadJson != "null") addBounds(state.loadJson, td::sceneBounds(scene));
  if (web()->overlay()) td::addFrameTimeOverlay(scene);
  web()->restartCapture();
  return 1;
}

EMSCRIPTEN_KEEPALIVE int teardrop_set_path(const char* name) {
  td::RenderPath path;
  if (!web() || !td::parseRenderPath(name, path)) return 0;
  td::web::setRenderPath(*web(), path);
  return 1;
}
EMSCRIPTEN_KEEPALIVE int teardrop_set_vis(const char* name) {
  td::VisMode vis;
  if (!web() || !td::parseVisMode(name, vis)) return 0;
  td::web::setVisMode(*web(), vis);
  return 1;
}
EMSCRIPTEN_KEEPALIVE int teardrop_set_shadows(const char* mode) {
  td::ShadowSettings s = web() ? web()->options().shadows : td::ShadowSettings{};
  if (!web() || !td::parseShadowMode(mode, s.mode)) return 0;
  td::web::setShadows(*web(), s);
  return 1;
}
EMSCRIPTEN_KEEPALIVE void teardrop_set_ssao(int samples, float radius) {
  if (!web()) return;
  td::SsaoSettings s = web()->options().ssao;
  s.samples = std::clamp(samples, 1, td::kMaxSsaoSamples);
  s.radius = std::max(radius, 1e-3f);
  td::web::setSsao(*web(), s);
}
// Light `index` in scene order: colour (sRGB 0..1; negative = keep) and intensity (< 0 keep).
EMSCRIPTEN_KEEPALIVE int teardrop_set_light(int index, float r, float g, float b, float intensity) {
  if (!web()) return 0;
  const auto lights = web()->scene().lights();
  if (index < 0 || size_t(index) >= lights.size()) return 0;
  td::Light* l = lights[size_t(index)];
  if (r >= 0 && g >= 0 && b >= 0) l->diffuse = l->specular = td::srgb(r, g, b);
  if (intensity >= 0) l->intensity = intensity;
  return 1;
}
EMSCRIPTEN_KEEPALIVE void teardrop_set_camera(float ex, float ey, float ez, float tx, float ty,
                                              float tz) {
  if (!web()) return;
  td::placeCamera(web()->scene(), {ex, ey, ez}, {tx, ty, tz});
  td::fitClipPlanes(web()->scene(), td::sceneBounds(web()->scene()));
  // The user walks and turns from here: the planes follow (Camera::clipPlanesFollowView).
  if (td::Camera* cam = web()->scene().currentCamera()) cam->clipPlanesFollowView = true;
}
EMSCRIPTEN_KEEPALIVE void teardrop_street_view() {
  if (!web()) return;
  td::placeStreetCamera(web()->scene(), td::sceneBounds(web()->scene()));
  if (td::Camera* cam = web()->scene().currentCamera()) cam->clipPlanesFollowView = true;
}
// Test mode: runs exactly `frames` more frames (fixed steps), then holds time again.
EMSCRIPTEN_KEEPALIVE void teardrop_advance(int frames) {
  if (web()) web()->advance(frames);
}
EMSCRIPTEN_KEEPALIVE void teardrop_set_time_scale(double scale) {
  if (web()) web()->setTimeScale(scale);
}
EMSCRIPTEN_KEEPALIVE void teardrop_set_input_enabled(int on) { td::web::setInputEnabled(on != 0); }
EMSCRIPTEN_KEEPALIVE void teardrop_context_lost() {
  if (web()) td::web::contextLost(*web());
}
EMSCRIPTEN_KEEPALIVE void teardrop_context_restored() {
  if (web()) td::web::contextRestored(*web());
}
// Ends the run: the loop stops at its next frame and the engine (GPU resources, context,
// GLFW listeners) is deleted.
EMSCRIPTEN_KEEPALIVE void teardrop_destroy() {
  if (web()) web()->quit();
}
}

int main(int argc, char** argv) {
  td::EngineOptions o;
  o.context.surface = td::platform::Surface::Window;
  o.context.width = 960;
  o.context.height = 540;
  std::string scene = "primitives";
  int captureAt = 0;
  int overlay = -1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    std::string bad;
    if (flag.rfind("--", 0) == 0 && td::findRenderOption(flag.substr(2))) {
      // The render settings every front end shares (engine/RenderOptionTable.h); create()'s
      // camelCase options arrive as these flags. The first bad value is the start's error.
      if (!td::applyRenderOption(flag.substr(2), value, o, bad) && state.error.empty()) state.error = bad;
    } else if (flag == "--size") {
      std::sscanf(value.c_str(), "%dx%d", &o.context.width, &o.context.height);
    } else if (flag == "--scene") {
      scene = value;
    } else if (flag == "--dt") {
      o.fixedDeltaTime = std::max(std::atof(value.c_str()), 0.0);  // fixed steps (tests)
    } else if (flag == "--capture") {
      captureAt = std::atoi(value.c_str());
    } else if (flag == "--overlay") {
      overlay = std::atoi(value.c_str());
    } else if (state.error.empty()) {
      state.error = "unknown option " + flag + " (a create() option the engine does not have?)";
    }
  }
  if (!state.error.empty()) {
    td::log::error() << state.error;
    return 2;
  }
  // The engine outlives main(): frames are requestAnimationFrame callbacks.
  auto* app = new WebApp(o, scene, captureAt, overlay < 0 ? captureAt == 0 : overlay != 0);
  app->deleteWhenFinished();
  td::web::app = app;
  const int code = app->run();
  if (code != 0) state.error = state.error.empty() ? "the engine failed to start" : state.error;
  return code;
}
