// Frame-time benchmark: renders built-in scenes headless through each API and reports the
// median and 90th percentile of the CPU frame time (glFinish included, so it is the GPU's
// time too on llvmpipe), per run and as the median over runs.
//   build/native/bin/teardrop-bench [--runs N] [--frames N] [--size WxH] [--json FILE]
// Method: every (scene, api) is run N times, interleaved run by run so drift on this
// machine hits all of them alike; the first 3 frames of each run (shader compiles, uploads)
// are excluded.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "Engine.h"
#include "core/Image.h"
#include "core/Json.h"
#include "scenes/BuiltinScenes.h"

namespace {

using namespace td;

class BenchApp final : public Engine {
 public:
  BenchApp(EngineOptions o, std::string scene) : Engine(std::move(o)), scene_(std::move(scene)) {}

 protected:
  void setup() override {
    std::string error;
    if (!buildBuiltinScene(scene_, this->scene(), error)) fail(error);
  }

 private:
  std::string scene_;
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, size_t(p * double(v.size() - 1) + 0.5));
  return v[i];
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 5, frames = 30, width = 1280, height = 720;
  std::string jsonPath;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string f = argv[i], v = argv[i + 1];
    if (f == "--runs") runs = std::stoi(v);
    else if (f == "--frames") frames = std::stoi(v);
    else if (f == "--size") std::sscanf(v.c_str(), "%dx%d", &width, &height);
    else if (f == "--json") jsonPath = v;
  }
  struct Case {
    std::string scene;
    platform::Api api;
    std::vector<double> medians, p90s;
    RunStats last;
  };
  std::vector<Case> cases;
  for (const char* scene : {"primitives", "materials"})
    for (platform::Api api : {platform::Api::GL, platform::Api::GLES}) cases.push_back({scene, api, {}, {}, {}});

  for (int run = 0; run < runs; ++run) {
    for (Case& c : cases) {
      EngineOptions o;
      o.context.surface = platform::Surface::Headless;
      o.context.api = c.api;
      o.context.width = width;
      o.context.height = height;
      o.maxFrames = frames + 3;
      o.fixedDeltaTime = 1.0 / 60.0;
      o.finishEachFrame = true;
      o.hotReloadShaders = false;
      BenchApp app(o, c.scene);
      if (app.run() != 0) return 1;
      std::vector<double> ms(app.stats().frameMs.begin() + 3, app.stats().frameMs.end());
      c.medians.push_back(percentile(ms, 0.5));
      c.p90s.push_back(percentile(ms, 0.9));
      c.last = app.stats();
    }
  }
  JsonWriter j;
  j.beginObject().field("width", width).field("height", height).field("runs", runs);
  j.field("frames_per_run", frames).key("results").beginArray();
  std::printf("%-11s %-5s %12s %12s %10s %12s\n", "scene", "api", "median ms", "p90 ms", "draws",
              "gpu MiB");
  for (const Case& c : cases) {
    const double med = percentile(c.medians, 0.5), p90 = percentile(c.p90s, 0.5);
    std::printf("%-11s %-5s %12.2f %12.2f %10d %12.2f\n", c.scene.c_str(), platform::apiName(c.api),
                med, p90, c.last.lastFrame.drawCalls,
                double(c.last.lastFrame.memory.total()) / (1024.0 * 1024.0));
    j.beginObject().field("scene", c.scene).field("api", platform::apiName(c.api));
    j.field("median_ms", med).field("p90_ms", p90).field("draw_calls", c.last.lastFrame.drawCalls);
    j.field("triangles", c.last.lastFrame.triangles).field("gpu_bytes", c.last.lastFrame.memory.total());
    j.key("run_medians_ms").beginArray();
    for (double m : c.medians) j.value(m);
    j.endArray().endObject();
  }
  j.endArray().endObject();
  if (!jsonPath.empty()) {
    std::string error;
    if (!writeFileAtomic(jsonPath, j.str() + "\n", error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
  }
  return 0;
}
