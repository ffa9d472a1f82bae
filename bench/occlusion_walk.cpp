// What occlusion culling costs and what it gets wrong: a walk down the generated city's street
// (city.view.json), rendered with --occlusion off (the reference) and on, frame for frame.
//   build/native/bin/teardrop-occlusion-bench CITY_DIR [--runs N] [--frames N] [--size WxH]
//                                             [--step S] [--json FILE]
// CITY_DIR holds city.tdmesh and city.view.json (teardrop gen-city + convert). The camera starts
// at the view's eye and walks `step` units a frame along the street (default 0.15: 9 units a
// second at 60 fps, a run), turning ±25 degrees on a 4-second sine so side streets come and go.
// Per configuration: the median frame time (glFinish included: on llvmpipe the GPU's time) over
// the runs' medians, triangles and draws, and per frame the share of pixels that differ from
// the same frame without occlusion culling (any channel), whose mean and worst are reported.
// Runs are interleaved configuration by configuration; the first 3 frames are not timed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "CityWalk.h"
#include "Engine.h"
#include "core/Image.h"
#include "core/Json.h"
#include "builders/BuiltinScenes.h"

namespace {

using namespace td;
using Walk = bench::CityWalk;

class WalkApp final : public Engine {
 public:
  WalkApp(EngineOptions o, std::string model, const Walk& walk, bool keepFrames)
      : Engine(std::move(o)), model_(std::move(model)), walk_(walk), keep_(keepFrames) {}
  std::vector<Image> frames;
  std::vector<FrameStats> frameStats;

 protected:
  void setup() override {
    std::string error;
    if (!buildModelScene(model_, scene(), error)) return fail(error);
    place(0);
  }
  void frameRendered() override {
    if (keep_) {
      Image img;
      img.width = context()->width();
      img.height = context()->height();
      context()->readOutput(img.pixels);
      frames.push_back(std::move(img));
    }
    frameStats.push_back(stats().lastFrame);
    place(int(frameCount()) + 1);
  }

 private:
  void place(int k) {
    placeCamera(scene(), walk_.at(k), walk_.target(k));
    fitClipPlanes(scene(), sceneBounds(scene()));
  }
  std::string model_;
  Walk walk_;
  bool keep_;
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, size_t(p * double(v.size() - 1) + 0.5))];
}

struct Config {
  RenderPath path;
  OcclusionMode occlusion;
  std::vector<double> medians;
  std::vector<Image> frames;  // of the first run
  std::vector<FrameStats> stats;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') {
    std::fprintf(stderr, "usage: teardrop-occlusion-bench CITY_DIR [--runs N] [--frames N] [--size WxH] [--step S] [--json FILE]\n");
    return 2;
  }
  const std::string dir = argv[1];
  int runs = 3, frames = 60, width = 1280, height = 720;
  Walk walk;
  std::string jsonPath;
  for (int i = 2; i < argc; ++i) {
    const std::string f = argv[i];
    const std::string v = i + 1 < argc ? argv[i + 1] : "";
    if (f == "--runs") runs = std::stoi(v), ++i;
    else if (f == "--frames") frames = std::stoi(v), ++i;
    else if (f == "--size") std::sscanf(v.c_str(), "%dx%d", &width, &height), ++i;
    else if (f == "--step") walk.step = std::stof(v), ++i;
    else if (f == "--json") jsonPath = v, ++i;
  }
  std::string error;
  if (!bench::readCityWalk(dir + "/city.view.json", walk, error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  std::vector<Config> configs;
  for (RenderPath path : {RenderPath::Forward, RenderPath::DeferredSsao})
    for (OcclusionMode m : {OcclusionMode::Off, OcclusionMode::On}) configs.push_back({path, m, {}, {}, {}});
  for (int run = 0; run < runs; ++run)
    for (Config& c : configs) {
      EngineOptions o;
      o.context.surface = platform::Surface::Headless;
      o.context.width = width;
      o.context.height = height;
      o.maxFrames = frames + 3;
      o.fixedDeltaTime = 1.0 / 60.0;
      o.finishEachFrame = true;
      o.hotReloadShaders = false;
      o.renderPath = c.path;
      o.occlusion = c.occlusion;
      WalkApp app(o, dir + "/city.tdmesh", walk, run == 0);
      if (app.run() != 0) return 1;
      std::vector<double> ms(app.stats().frameMs.begin() + 3, app.stats().frameMs.end());
      c.medians.push_back(percentile(ms, 0.5));
      if (run == 0) {
        c.frames = std::move(app.frames);
        c.stats = std::move(app.frameStats);
      }
    }

  JsonWriter j;
  j.beginObject().field("city", dir).field("width", width).field("height", height);
  j.field("runs", runs).field("frames", frames).field("step", double(walk.step)).key("results").beginArray();
  for (size_t i = 0; i < configs.size(); ++i) {
    const Config& c = configs[i];
    const Config& reference = configs[i - (c.occlusion == OcclusionMode::On ? 1 : 0)];
    double meanWrong = 0, worstWrong = 0, triangles = 0, hidden = 0, draws = 0;
    int framesWrong = 0;
    const size_t n = std::min(c.frames.size(), reference.frames.size());
    for (size_t k = 0; k < n; ++k) {
      const double share = bench::differingPixelShare(c.frames[k], reference.frames[k]);
      meanWrong += share / double(n);
      worstWrong = std::max(worstWrong, share);
      framesWrong += share > 0;
      triangles += double(c.stats[k].triangles) / double(n);
      hidden += double(c.stats[k].occlusion.chunksHidden) / double(n);
      draws += double(c.stats[k].drawCalls) / double(n);
    }
    const double med = percentile(c.medians, 0.5);
    j.beginObject().field("path", renderPathName(c.path)).field("occlusion", occlusionModeName(c.occlusion));
    j.field("median_ms", med).field("mean_triangles", triangles).field("mean_draws", draws);
    j.field("mean_chunks_hidden", hidden).field("frames_differing", framesWrong);
    j.field("mean_pixels_differing", meanWrong).field("worst_pixels_differing", worstWrong).endObject();
    std::printf("%-8s occlusion %-3s  frame %8.2f ms  triangles %9.0f  draws %6.0f  hidden chunks %6.1f  "
                "frames differing %3d/%zu  pixels differing mean %.4f%% worst %.3f%%\n",
                renderPathName(c.path), occlusionModeName(c.occlusion), med, triangles, draws, hidden,
                framesWrong, n, 100.0 * meanWrong, 100.0 * worstWrong);
  }
  j.endArray().endObject();
  if (!jsonPath.empty() && !writeFileAtomic(jsonPath, j.str() + "\n", error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  return 0;
}
