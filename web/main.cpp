// The browser entry point: the same engine core as native, on the page's canvas (WebGL2).
// Query options arrive as program arguments (see index.html):
//   --size WxH      canvas size in pixels (default 960x540)
//   --scene NAME    built-in scene (default primitives)
//   --capture N     test mode: fixed 1/60 s steps; after frame N time stops and frame N's
//                   pixels are kept for teardrop_capture_*() (the browser test reads them)
#include <emscripten.h>

#include <cstdio>
#include <string>
#include <vector>

#include "Engine.h"
#include "core/Log.h"
#include "scenes/BuiltinScenes.h"

namespace {

struct WebState {
  std::vector<uint8_t> capture;
  int captureWidth = 0, captureHeight = 0;
  std::string statsJson;
  uint64_t frames = 0;
  std::string error;
};
WebState state;

class WebApp final : public td::Engine {
 public:
  WebApp(td::EngineOptions o, std::string sceneName, int captureAt)
      : Engine(std::move(o)), sceneName_(std::move(sceneName)), captureAt_(captureAt) {
    if (captureAt_ > 0) options().fixedDeltaTime = 1.0 / 60.0;
  }

 protected:
  void setup() override {
    std::string error;
    if (!td::buildBuiltinScene(sceneName_, scene(), error)) {
      state.error = error;
      fail(error);
    }
  }
  void frameRendered() override {
    state.frames = frameCount() + 1;
    state.statsJson = stats().toJson();
    if (captureAt_ > 0 && state.frames == uint64_t(captureAt_)) {
      context()->readOutput(state.capture);
      state.captureWidth = context()->width();
      state.captureHeight = context()->height();
      setTimeScale(0.0);  // later frames repeat this one, so a screenshot sees it too
    }
  }

 private:
  std::string sceneName_;
  int captureAt_;
};

}  // namespace

extern "C" {
EMSCRIPTEN_KEEPALIVE uint32_t teardrop_frames() { return uint32_t(state.frames); }
EMSCRIPTEN_KEEPALIVE const char* teardrop_stats_json() { return state.statsJson.c_str(); }
EMSCRIPTEN_KEEPALIVE const char* teardrop_error() { return state.error.c_str(); }
EMSCRIPTEN_KEEPALIVE const uint8_t* teardrop_capture_pixels() { return state.capture.data(); }
EMSCRIPTEN_KEEPALIVE int teardrop_capture_width() { return state.captureWidth; }
EMSCRIPTEN_KEEPALIVE int teardrop_capture_height() { return state.captureHeight; }
}

int main(int argc, char** argv) {
  td::EngineOptions o;
  o.context.surface = td::platform::Surface::Window;
  o.context.width = 960;
  o.context.height = 540;
  std::string scene = "primitives";
  int captureAt = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--size") {
      std::sscanf(value.c_str(), "%dx%d", &o.context.width, &o.context.height);
    } else if (flag == "--scene") {
      scene = value;
    } else if (flag == "--capture") {
      captureAt = std::atoi(value.c_str());
    } else {
      td::log::warning() << "ignoring unknown option " << flag;
    }
  }
  // The engine outlives main(): frames are requestAnimationFrame callbacks.
  auto* app = new WebApp(o, scene, captureAt);
  app->deleteWhenFinished();
  const int code = app->run();
  if (code != 0) state.error = state.error.empty() ? "the engine failed to start" : state.error;
  return code;
}
