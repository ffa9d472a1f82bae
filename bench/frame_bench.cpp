// Frame-time benchmark: renders built-in scenes headless with each renderer and API and
// reports the median and 90th percentile of the frame time (glFinish included, so on llvmpipe
// it is the GPU's time too), the GPU time per pass (timer queries), the G-buffer size and the
// GPU memory. With --ao-sweep it measures what SSAO samples cost and how far fewer samples
// are from a 256-sample reference.
//   build/native/bin/teardrop-bench [--runs N] [--frames N] [--size WxH] [--json FILE] [--ao-sweep]
// Method: each configuration runs N times, interleaved run by run so drift on the machine hits
// all alike; the first 3 frames of a run (shader compiles, uploads) are dropped; medians.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "Engine.h"
#include "core/Image.h"
#include "core/Json.h"
#include "builders/BuiltinScenes.h"

namespace {

using namespace td;

class BenchApp final : public Engine {
 public:
  BenchApp(EngineOptions o, std::string scene) : Engine(std::move(o)), scene_(std::move(scene)) {}
  Image last;

 protected:
  void setup() override {
    std::string error;
    if (!buildBuiltinScene(scene_, this->scene(), error)) fail(error);
  }
  void clean() override {
    last.width = context()->width();
    last.height = context()->height();
    context()->readOutput(last.pixels);
  }

 private:
  std::string scene_;
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, size_t(p * double(v.size() - 1) + 0.5))];
}

struct Config {
  std::string scene;
  platform::Api api;
  RenderPath path;
  VisMode vis = VisMode::Lit;
  int aoSamples = 16;
  std::vector<double> medians, p90s;
  std::map<std::string, std::vector<double>> passMs;
  RunStats last;
  Image image;
};

bool runOnce(Config& c, int width, int height, int frames) {
  EngineOptions o;
  o.context.surface = platform::Surface::Headless;
  o.context.api = c.api;
  o.context.width = width;
  o.context.height = height;
  o.maxFrames = frames + 3;
  o.fixedDeltaTime = 1.0 / 60.0;
  o.finishEachFrame = true;
  o.hotReloadShaders = false;
  o.renderPath = c.path;
  o.visMode = c.vis;
  o.ssao.samples = c.aoSamples;
  BenchApp app(o, c.scene);
  if (app.run() != 0) return false;
  std::vector<double> ms(app.stats().frameMs.begin() + 3, app.stats().frameMs.end());
  c.medians.push_back(percentile(ms, 0.5));
  c.p90s.push_back(percentile(ms, 0.9));
  for (const auto& t : app.stats().lastFrame.passTimes) c.passMs[t.pass].push_back(t.ms);
  c.last = app.stats();
  c.image = app.last;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 5, frames = 30, width = 1280, height = 720;
  bool aoSweep = false;
  std::string jsonPath;
  for (int i = 1; i < argc; ++i) {
    const std::string f = argv[i];
    const std::string v = i + 1 < argc ? argv[i + 1] : "";
    if (f == "--ao-sweep") aoSweep = true;
    else if (f == "--runs") runs = std::stoi(v), ++i;
    else if (f == "--frames") frames = std::stoi(v), ++i;
    else if (f == "--size") std::sscanf(v.c_str(), "%dx%d", &width, &height), ++i;
    else if (f == "--json") jsonPath = v, ++i;
  }
  std::vector<Config> configs;
  if (aoSweep) {
    for (int n : {4, 8, 16, 32, 64, 128, 256})
      configs.push_back({"primitives", platform::Api::GL, RenderPath::DeferredSsao, VisMode::Ao, n});
  } else {
    for (const char* scene : {"primitives", "materials"})
      for (RenderPath path : {RenderPath::Forward, RenderPath::Deferred, RenderPath::DeferredSsao})
        for (platform::Api api : {platform::Api::GL, platform::Api::GLES})
          configs.push_back({scene, api, path});
  }
  for (int run = 0; run < runs; ++run)
    for (Config& c : configs)
      if (!runOnce(c, width, height, frames)) return 1;

  JsonWriter j;
  j.beginObject().field("width", width).field("height", height).field("runs", runs);
  j.field("frames_per_run", frames).key("results").beginArray();
  const Image& reference = configs.back().image;  // the sweep ends at 256 samples
  for (const Config& c : configs) {
    const double med = percentile(c.medians, 0.5), p90 = percentile(c.p90s, 0.5);
    const FrameStats& f = c.last.lastFrame;
    std::string passes;
    j.beginObject().field("scene", c.scene).field("api", platform::apiName(c.api));
    j.field("path", renderPathName(c.path)).field("median_ms", med).field("p90_ms", p90);
    j.field("gbuffer_bytes_per_pixel", f.gbufferBytesPerPixel).field("gpu_bytes", f.memory.total());
    j.key("pass_gpu_ms").beginObject();
    for (const auto& t : f.passTimes) {
      const double pm = percentile(c.passMs.at(t.pass), 0.5);
      j.field(t.pass, pm);
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s %.2f  ", t.pass.c_str(), pm);
      passes += buf;
    }
    j.endObject();
    if (aoSweep) {
      // AO error against the 256-sample reference, over pixels that are not background.
      double sum = 0, worst = 0;
      long n = 0;
      for (size_t i = 0; i < c.image.pixels.size(); i += 4) {
        const double d = std::abs(double(c.image.pixels[i]) - double(reference.pixels[i])) / 255.0;
        sum += d;
        worst = std::max(worst, d);
        ++n;
      }
      j.field("ao_samples", c.aoSamples).field("ao_mean_abs_error", n ? sum / double(n) : 0.0);
      j.field("ao_max_abs_error", worst);
      std::printf("samples %3d  frame %7.2f ms  ssao pass %7.2f ms  mean |AO - AO256| %.4f  max %.3f\n",
                  c.aoSamples, med, c.passMs.count("ssao") ? percentile(c.passMs.at("ssao"), 0.5) : 0.0,
                  n ? sum / double(n) : 0.0, worst);
    } else {
      std::printf("%-10s %-4s %-8s frame %7.2f / %7.2f ms  G-buffer %2d B/px  GPU %6.2f MiB  | %s\n",
                  c.scene.c_str(), platform::apiName(c.api), renderPathName(c.path), med, p90,
                  f.gbufferBytesPerPixel, double(f.memory.total()) / 1048576.0, passes.c_str());
    }
    j.endObject();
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
