// The browser entry point: the same engine core as native, on the page's canvas (WebGL2).
// Query options arrive as program arguments (see index.html):
//   --size WxH      canvas size in pixels (default 960x540)
//   --scene NAME    built-in scene (default primitives)
//   --model PATH    an OBJ or .tdmesh in the in-memory file system (the page fetches it)
//   --capture N     test mode: fixed 1/60 s steps; after frame N time stops and frame N's
//                   pixels are kept for teardrop_capture_*() (the browser test reads them)
//   --overlay 0|1   the frame-time GuiText overlay (default on, off in test mode)
//   --renderer forward|deferred|ssao, --vis lit|normals|positions|albedo|material|ao,
//   --gbuffer thesis|compact, --ao-samples N, --ao-radius R   as for `teardrop render`
// Shader hot reload in the browser: write new sources into the module's file system under
// /shaders_es (Module.FS.writeFile), then call teardrop_reload_shaders(); failures keep the
// last good program and are listed by teardrop_shader_errors() (JSON).
#include <emscripten.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "Engine.h"
#include "core/Json.h"
#include "core/Log.h"
#include "scenes/BuiltinScenes.h"

namespace {

struct WebState {
  bool captureRequested = false;
  std::vector<uint8_t> capture;
  int captureWidth = 0, captureHeight = 0;
  std::string statsJson;
  uint64_t frames = 0;
  std::string error;
  std::string shaderErrorsJson = "[]";
  std::string loadJson = "null";  // the model's load report, when the page named one
};
WebState state;

// Loading progress to the page: window.teardropOnProgress(stage, unit, done, total), if the
// page set one (the default page shows a bar and dispatches a "teardrop-progress" event).
EM_JS(void, reportProgress, (const char* stage, const char* unit, double done, double total), {
  if (typeof window !== "undefined" && window.teardropOnProgress)
    window.teardropOnProgress(UTF8ToString(stage), UTF8ToString(unit), done, total);
});
td::Engine* app = nullptr;

class WebApp final : public td::Engine {
 public:
  WebApp(td::EngineOptions o, std::string sceneName, std::string model, int captureAt, bool overlay)
      : Engine(std::move(o)), sceneName_(std::move(sceneName)), model_(std::move(model)),
        captureAt_(captureAt), overlay_(overlay) {
    if (captureAt_ > 0) options().fixedDeltaTime = 1.0 / 60.0;
  }
  ~WebApp() override { app = nullptr; }

 protected:
  void setup() override {
    std::string error;
    if (!model_.empty()) {
      // The page fetched the file (one fetch) into the in-memory file system; a cache beside
      // it would only cost memory there, so none is written.
      td::ModelLoadOptions load;
      load.cache = td::CachePolicy::Read;
      load.obj.progress = [](const td::ProgressEvent& e) {
        reportProgress(e.stage, e.unit, double(e.done), double(e.total));
      };
      td::ObjLoadReport report;
      if (!td::buildModelScene(model_, scene(), error, &report, load)) {
        state.error = error;
        fail(error);
        return;
      }
      state.loadJson = report.toJson();
      td::log::info() << "loaded " << report.summary();
    } else if (!td::buildBuiltinScene(sceneName_, scene(), error)) {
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
    state.statsJson = stats().toJson();
    const bool scheduled = captureAt_ > 0 && state.frames == uint64_t(captureAt_);
    if (scheduled || state.captureRequested) {
      state.captureRequested = false;
      context()->readOutput(state.capture);
      state.captureWidth = context()->width();
      state.captureHeight = context()->height();
      if (scheduled) setTimeScale(0.0);  // later frames repeat this one, as a screenshot sees
    }
  }

 private:
  std::string sceneName_, model_;
  int captureAt_;
  bool overlay_;
};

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
  if (!app) return 0;
  const int replaced = app->reloadShaders();
  td::JsonWriter j;
  j.beginArray();
  for (const auto& e : app->shaderErrors()) j.value(e);
  j.endArray();
  state.shaderErrorsJson = j.str();
  return replaced;
}
EMSCRIPTEN_KEEPALIVE const char* teardrop_shader_errors() { return state.shaderErrorsJson.c_str(); }
}

int main(int argc, char** argv) {
  td::EngineOptions o;
  o.context.surface = td::platform::Surface::Window;
  o.context.width = 960;
  o.context.height = 540;
  std::string scene = "primitives", model;
  int captureAt = 0;
  int overlay = -1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--size") {
      std::sscanf(value.c_str(), "%dx%d", &o.context.width, &o.context.height);
    } else if (flag == "--scene") {
      scene = value;
    } else if (flag == "--model") {
      model = value;
    } else if (flag == "--capture") {
      captureAt = std::atoi(value.c_str());
    } else if (flag == "--overlay") {
      overlay = std::atoi(value.c_str());
    } else if (flag == "--renderer") {
      if (!td::parseRenderPath(value, o.renderPath)) state.error = "unknown renderer '" + value + "'";
    } else if (flag == "--vis") {
      if (!td::parseVisMode(value, o.visMode)) state.error = "unknown visualisation '" + value + "'";
    } else if (flag == "--gbuffer") {
      if (!td::parseGBufferLayout(value, o.gbufferLayout)) state.error = "unknown G-buffer layout '" + value + "'";
    } else if (flag == "--ao-samples") {
      o.ssao.samples = std::clamp(std::atoi(value.c_str()), 1, td::kMaxSsaoSamples);
    } else if (flag == "--ao-radius") {
      o.ssao.radius = std::max(float(std::atof(value.c_str())), 1e-3f);
    } else {
      td::log::warning() << "ignoring unknown option " << flag;
    }
  }
  if (!state.error.empty()) {
    td::log::error() << state.error;
    return 2;
  }
  // The engine outlives main(): frames are requestAnimationFrame callbacks.
  auto* web = new WebApp(o, scene, model, captureAt, overlay < 0 ? captureAt == 0 : overlay != 0);
  web->deleteWhenFinished();
  app = web;
  const int code = web->run();
  if (code != 0) state.error = state.error.empty() ? "the engine failed to start" : state.error;
  return code;
}
