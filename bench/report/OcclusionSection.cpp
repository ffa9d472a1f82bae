// occlusion: occlusion culling of mesh chunks (OcclusionCuller, docs/occlusion.md) against the
// same frames drawn without it. Its error is lateness: while the camera moves, a chunk that
// comes into view from behind a corner is drawn one frame late. Measured as the walk of
// bench/occlusion_walk.cpp measures it (bench/CityWalk.h: the same walk, the same per-frame
// share of pixels that differ in any channel from culling off), on the generated city at scale
// 0.1 from its street camera, and from above the roofs where culling hides less.
// Points: off (the reference), on, and auto with its chunk threshold swept
// (EngineOptions::occlusionAutoChunks: auto culls the frames with at least that many chunks in
// the frustum).
#include <algorithm>
#include <cstdio>
#include <memory>

#include "../CityWalk.h"
#include "ReportRender.h"
#include "ReportWorkloads.h"
#include "assets/ModelLoader.h"
#include "builders/BuiltinScenes.h"

namespace td::report {
namespace {

constexpr double kCityScale = 0.1;

// A walk that starts at a named view of the town (ReportWorkloads) and keeps its gaze: the
// same heading, the same distance ahead and drop to the target, turning as the street's does.
bench::CityWalk walkFrom(const NamedView& v) {
  bench::CityWalk w;
  w.eye = v.eye;
  const glm::vec3 ahead(v.target.x - v.eye.x, 0.0f, v.target.z - v.eye.z);
  w.forward = glm::normalize(ahead);
  w.lookAhead = glm::length(ahead);
  w.lookDown = v.eye.y - v.target.y;
  return w;
}

// What one walk gave: frame times (warm-up dropped), and for the run that keeps them, every
// frame's picture and statistics.
struct Walked {
  std::vector<double> frameMs;
  std::vector<Image> frames;
  std::vector<FrameStats> stats;
};

struct Config {
  std::string label, view;
  OcclusionMode mode;
  int threshold = 0;  // auto only
  const bench::CityWalk* walk = nullptr;
  std::vector<RenderResult> timings;
  Walked kept;  // of the first run
};

bool walk(const RunSettings& run, const std::shared_ptr<const PackedMesh>& city, const Config& c, int frames,
          bool keep, Walked& out, std::string& error) {
  RenderJob job;
  job.options.renderPath = RenderPath::Forward;
  job.options.occlusion = c.mode;
  if (c.threshold > 0) job.options.occlusionAutoChunks = c.threshold;
  const bench::CityWalk& w = *c.walk;
  auto place = [&w](Scene& s, int k) {
    placeCamera(s, w.at(k), w.target(k));
    fitClipPlanes(s, sceneBounds(s));
  };
  job.build = [&](Engine& e, std::string&) {
    buildMeshScene(city, e.scene());
    place(e.scene(), 0);
    return true;
  };
  job.beforeFrame = [&](Engine& e, int k) { place(e.scene(), k); };
  out = Walked{};
  job.afterFrame = [&](Engine& e, int) {
    if (!keep) return;
    Image img;
    img.width = e.context()->width();
    img.height = e.context()->height();
    e.context()->readOutput(img.pixels);
    out.frames.push_back(std::move(img));
    out.stats.push_back(e.stats().lastFrame);
  };
  RenderResult r;
  if (!renderJob(run, job, frames, r, error)) return false;
  out.frameMs = r.frameMs;
  return true;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / double(v.size());
}

bool measureOcclusion(const RunSettings& run, Section& s, std::string& error) {
  s.title = "Occlusion culling";
  s.question = "How many pixels does occlusion culling draw late while walking through the city, "
               "and what does it save, for each auto threshold?";
  CityFiles files;
  if (!cityAtScale(run, kCityScale, files, error)) return false;
  auto city = std::make_shared<PackedMesh>();
  if (!loadModel(files.obj, ModelLoadOptions{}, *city, error)) return false;  // once, shared by every run

  // Two frames walked per timed frame of the run: 43 frames (6.5 units, 0.7 s) in the full run,
  // the walk docs/occlusion.md measures (40 frames after 3), as the turn brings side streets in.
  const int timedFrames = 2 * run.frames;
  const int walkFrames = timedFrames + kWarmupFrames;
  // The walks start at the report's named views: standing in the street, and above the roofs
  // looking down across the town, where most of it is in view and little is behind anything.
  std::vector<NamedView> views;
  {
    Scene probe;
    buildMeshScene(city, probe);
    views = cityViews(files, probe);
  }
  const auto view = [&](const std::string& name) {
    return walkFrom(*std::find_if(views.begin(), views.end(), [&](const NamedView& v) { return v.name == name; }));
  };
  const bench::CityWalk street = view("street"), above = view("above");

  // The engine's default, read from its options: auto at its threshold.
  const EngineOptions defaults;
  const int shipped = defaults.occlusionAutoChunks;
  // Below the 105-117 chunks the street walk has in view at scale 0.1 (the chunk curve), inside
  // that range (auto culls some of the frames, switching on and off along the walk), and above.
  std::vector<int> thresholds = run.quick ? std::vector<int>{32, 128} : std::vector<int>{32, 112, 256};
  thresholds.push_back(shipped);
  std::sort(thresholds.begin(), thresholds.end());
  thresholds.erase(std::unique(thresholds.begin(), thresholds.end()), thresholds.end());

  std::vector<Config> configs;
  for (const auto& [name, w] : {std::pair<std::string, const bench::CityWalk*>{"street", &street}, {"above", &above}}) {
    const std::string prefix = name == "street" ? "" : name + "-";
    configs.push_back({prefix + "off", name, OcclusionMode::Off, 0, w, {}, {}});
    configs.push_back({prefix + "on", name, OcclusionMode::On, 0, w, {}, {}});
    // The sweep is the street's: above the roofs some 270-290 chunks are in view, so every
    // threshold swept but the largest is simply on there.
    if (name == "street")
      for (int t : thresholds)
        configs.push_back({prefix + "auto-" + std::to_string(t), name, OcclusionMode::Auto, t, w, {}, {}});
  }
  if (!interleave(run.runs, configs.size(), [&](size_t i, int r) {
        Config& c = configs[i];
        Walked w;
        if (!walk(run, city, c, timedFrames, r == 0, w, error)) return false;
        RenderResult timing;
        timing.frameMs = std::move(w.frameMs);
        c.timings.push_back(std::move(timing));
        if (r == 0) c.kept = std::move(w);
        return true;
      }))
    return false;

  char step[16];
  std::snprintf(step, sizeof step, "%.2f", double(street.step));
  s.workload = "the generated city (gen-city --scale 0.1, seed 1), forward, " + std::to_string(run.width) + "x" +
               std::to_string(run.height) + "; a walk of " + std::to_string(walkFrames) + " frames, " + step +
               " units a frame, turning ±25° on a 240-frame sine (bench/CityWalk.h), from the report's street "
               "view (gen-city's street camera) and from its above view (over the roofs, looking down across "
               "the town)";
  s.cost = "median frame time along the walk (glFinish each frame; the first " + std::to_string(kWarmupFrames) +
           " frames untimed), median over interleaved runs, ms";
  s.metric = "late_mean";
  s.metricText = "mean over the walk's frames of the share of pixels that differ from culling off";
  // A chunk drawn late is missing for one frame (17 ms at 60 fps) where it comes out from
  // behind a corner. Acceptable while that averages under 1 pixel in 10,000 a frame (23 pixels
  // at 640x360). The full-scale city's walk measures 0.28 of that, its worst frame 0.023%
  // (docs/occlusion.md): a scale that hides far more than this one does.
  s.knee.kind = "absolute";
  s.knee.bound = 1e-4;
  s.defaultLabel = defaults.occlusion == OcclusionMode::Auto ? "auto-" + std::to_string(shipped)
                   : defaults.occlusion == OcclusionMode::On ? "on" : "off";

  Curve late{"Late pixels along the walk, occlusion culling on", "frame", "share of pixels differing from culling off",
             false, false, {}};
  Curve chunks{"Chunks in the frustum along the walk (auto culls frames at or above its threshold)", "frame",
               "chunks in the frustum", false, false, {}};
  Curve triangles{"Triangles drawn along the walk", "frame", "triangles", false, false, {}};
  for (const Config& c : configs) {
    const Config& ref = *std::find_if(configs.begin(), configs.end(), [&](const Config& o) {
      return o.view == c.view && o.mode == OcclusionMode::Off;
    });
    std::vector<double> share;
    double framesLate = 0, culledFrames = 0, meanTriangles = 0, meanHidden = 0;
    Curve::Series lateSeries{c.view, {}, {}}, triSeries{c.label, {}, {}}, chunkSeries{c.view, {}, {}};
    const size_t n = std::min(c.kept.frames.size(), ref.kept.frames.size());
    for (size_t k = 0; k < n; ++k) {
      share.push_back(bench::differingPixelShare(c.kept.frames[k], ref.kept.frames[k]));
      framesLate += share.back() > 0;
      const FrameStats& f = c.kept.stats[k];
      culledFrames += f.occlusion.active;
      meanTriangles += double(f.triangles) / double(n);
      meanHidden += double(f.occlusion.chunksHidden) / double(n);
      lateSeries.x.push_back(double(k)), lateSeries.y.push_back(share.back());
      triSeries.x.push_back(double(k)), triSeries.y.push_back(double(f.triangles));
      // With culling off every chunk in the frustum is drawn: the count auto compares.
      chunkSeries.x.push_back(double(k)), chunkSeries.y.push_back(double(f.chunksDrawn));
    }
    Point p;
    p.label = c.label;
    if (c.mode == OcclusionMode::Auto) p.params.push_back({"threshold", double(c.threshold)});
    p.textParams = {{"mode", occlusionModeName(c.mode)}, {"view", c.view}};
    const double worst = share.empty() ? 0.0 : *std::max_element(share.begin(), share.end());
    p.error = {{"late_mean", mean(share)},
               {"late_worst", worst},
               {"late_frames", n ? framesLate / double(n) : 0.0}};
    p.ms = frameMs(c.timings);
    s.points.push_back(p);
    if (c.mode == OcclusionMode::On) late.series.push_back(lateSeries);
    if (c.mode == OcclusionMode::Off) chunks.series.push_back(chunkSeries);
    if (c.mode != OcclusionMode::Auto) triangles.series.push_back(triSeries);
    char note[320];
    std::snprintf(note, sizeof note,
                  "%s: %.0f triangles drawn a frame on average, %.1f chunks hidden, culling ran in %.0f of %zu "
                  "frames, %.0f frames with late pixels.",
                  c.label.c_str(), meanTriangles, meanHidden, culledFrames, n, framesLate);
    if (c.mode != OcclusionMode::Off || c.label == "off") s.notes.push_back(note);
  }
  // Settings that drew exactly the same frames (auto below every frame's chunk count is on,
  // above it is off): only timing noise tells their ms apart, and the page should say so.
  std::vector<bool> grouped(configs.size(), false);
  for (size_t i = 0; i < configs.size(); ++i) {
    if (grouped[i]) continue;
    std::string same = configs[i].label;
    int members = 1;
    const auto drawn = [](const Config& c) {
      std::vector<int64_t> t;
      for (const FrameStats& f : c.kept.stats) t.push_back(f.triangles);
      return t;
    };
    for (size_t j = i + 1; j < configs.size(); ++j)
      if (!grouped[j] && configs[j].view == configs[i].view && drawn(configs[j]) == drawn(configs[i]))
        grouped[j] = true, same += ", " + configs[j].label, ++members;
    if (members > 1)
      s.notes.push_back(same + " drew the same number of triangles in every frame of the walk: their frame times "
                        "differ only by timing noise.");
  }
  for (int t : {thresholds.front(), shipped, thresholds.back()})
    chunks.series.push_back({"threshold " + std::to_string(t), {0.0, double(walkFrames - 1)}, {double(t), double(t)}});
  s.curves = {late, chunks, triangles};
  // A higher threshold culls fewer frames, so it should not make more pixels late; a culler
  // that trusted stale answers after auto switched it off and on again would show here.
  s.checks.push_back({"threshold", "late_mean", 1e-6});
  s.notes.insert(s.notes.begin(),
                 "The error is lateness only: a still camera converges to exactly the picture without culling "
                 "(tests/gl/OcclusionTest.cpp), so every late pixel here is a chunk that came into view while "
                 "the camera moved and was drawn one frame later. The above view is context: from above little is "
                 "hidden, so culling saves less there; the threshold sweep is the street's.");
  return true;
}

const bool registered = registerSection("occlusion", measureOcclusion);

}  // namespace
}  // namespace td::report
