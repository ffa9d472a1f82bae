// aoskip: when ambient occlusion is left out of the lit picture (SsaoSettings::mode auto,
// SceneRenderer::aoDecision). AO darkens only the ambient term, which a G-buffer surface
// reflects at most all of, so AO can move an output channel by at most the sRGB encode of the
// frame's ambient light A: the bound B = 255 encode(A), in 8-bit steps. Auto skips the AO passes
// when B is at most the threshold (SsaoSettings::skipSteps).
//
// The knob is that threshold; its error is what skipping costs the picture and its cost the
// frame time it leaves. Measured on a set of frames that differ only in their ambient light:
// the city's street view with its lights' ambient scaled so that B takes each of kBounds steps
// (and the scene's own ambient), each rendered with AO forced on (the reference) and forced off.
// A threshold T skips AO in the frames whose B <= T: its error is the largest and the mean
// picture change among those frames, its ms the mean frame time over the whole set.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "ReportRender.h"
#include "ReportWorkloads.h"
#include "assets/ModelLoader.h"
#include "scene/Light.h"
#include "builders/BuiltinScenes.h"

namespace td::report {
namespace {

constexpr double kCityScale = 0.1;

double encode(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055; }
double decode(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

// The scene's lights' ambient light, largest channel, as the renderer sums it (GpuLight).
double sceneAmbient(Scene& s) {
  glm::dvec3 sum(0.0);
  for (Light* l : s.lights()) sum += glm::dvec3(l->ambient) * double(std::max(l->intensity, 0.0f));
  return std::max({sum.r, sum.g, sum.b});
}

struct Frame {  // one ambient level, AO on and off
  double bound = 0, ambient = 0;
  std::vector<RenderResult> on, off;
  double maxChange = 0, meanChange = 0;  // AO off against on, 8-bit steps, over every channel
};

bool measureAoSkip(const RunSettings& run, Section& s, std::string& error) {
  s.title = "When AO is skipped";
  s.question = "How much does leaving AO out change the lit picture, against the bound the engine decides "
               "by, and what does each threshold save?";
  CityFiles files;
  if (!cityAtScale(run, kCityScale, files, error)) return false;
  auto city = std::make_shared<PackedMesh>();
  if (!loadModel(files.obj, ModelLoadOptions{}, *city, error)) return false;
  double own = 0;
  {
    Scene probe;
    buildMeshScene(city, probe);
    own = sceneAmbient(probe);
  }
  // B in steps: from well under one step to far above it, and the scene's own.
  std::vector<double> bounds = run.quick ? std::vector<double>{0.5, 2, 8} : std::vector<double>{0.25, 0.5, 1, 1.5, 2, 4, 8, 16, 32, 64};
  const double ownBound = 255.0 * encode(std::min(own, 1.0));
  bounds.push_back(ownBound);
  std::vector<Frame> frames;
  for (double b : bounds) {
    Frame f;
    f.bound = b;
    f.ambient = b == ownBound ? own : decode(b / 255.0);
    frames.push_back(f);
  }
  auto render = [&](Frame& f, EffectMode mode, RenderResult& out) {
    RenderJob job;
    job.options.renderPath = RenderPath::DeferredSsao;
    job.options.visMode = VisMode::Lit;
    job.options.ssao.mode = mode;
    job.build = [&](Engine& e, std::string& err) {
      buildMeshScene(city, e.scene());
      const double scale = own > 0 ? f.ambient / own : 0.0;
      for (Light* l : e.scene().lights()) l->ambient *= float(scale);
      if (!placeCityView(files, e.scene(), "street")) return err = "no street view", false;
      return true;
    };
    return renderJob(run, job, run.frames, out, error);
  };
  if (!interleave(run.runs, 2 * frames.size(), [&](size_t i, int) {
        Frame& f = frames[i / 2];
        const bool on = i % 2 == 0;
        RenderResult r;
        if (!render(f, on ? EffectMode::On : EffectMode::Off, r)) return false;
        (on ? f.on : f.off).push_back(std::move(r));
        return true;
      }))
    return false;
  for (Frame& f : frames) {
    const Image& a = f.on.front().picture;
    const Image& b = f.off.front().picture;
    double sum = 0, worst = 0;
    size_t n = 0;
    for (size_t i = 0; i + 3 < a.pixels.size() && i + 3 < b.pixels.size(); i += 4)
      for (int c = 0; c < 3; ++c) {
        const double d = std::abs(double(a.pixels[i + c]) - double(b.pixels[i + c]));
        sum += d, worst = std::max(worst, d), ++n;
      }
    f.maxChange = worst;
    f.meanChange = n ? sum / double(n) : 0.0;
  }

  char ambientText[32];
  std::snprintf(ambientText, sizeof ambientText, "%.3g", own);
  s.workload = "the generated city (gen-city --scale 0.1, seed 1) from its street view, deferred + SSAO, lit, " +
               std::to_string(run.width) + "x" + std::to_string(run.height) + " (the model scene's lights, which ask for no sun shadows); " +
               std::to_string(frames.size()) + " frames that differ only in their lights' ambient light, scaled so the "
               "bound B = 255 encode(A) takes each value swept and the scene's own (A = " + ambientText + ")";
  s.cost = "mean over the frames of the median frame time (AO on where the threshold keeps it, off where it "
           "skips it; glFinish each frame), median over interleaved runs, ms";
  s.metric = "max_change";
  s.metricText = "largest change of any output channel, in 8-bit steps, among the frames the threshold skips AO in";
  // Skipping may move an output value by at most one step, where rounding falls: the bound the
  // fast sRGB encode is held to as well.
  s.knee.kind = "absolute";
  s.knee.bound = 1.0;
  const SsaoSettings shipped;
  char label[48];
  std::vector<double> thresholds = bounds;
  thresholds.push_back(0.0);  // skips nothing (every bound is above 0)
  thresholds.push_back(double(shipped.skipSteps));
  thresholds.push_back(std::max(ownBound, 64.0));  // skips every frame of the set
  std::sort(thresholds.begin(), thresholds.end());
  thresholds.erase(std::unique(thresholds.begin(), thresholds.end()), thresholds.end());
  for (double t : thresholds) {
    Point p;
    std::snprintf(label, sizeof label, "T=%g", t);
    p.label = label;
    p.params = {{"threshold", t}};
    double worst = 0, meanChange = 0, ms = 0;
    int skipped = 0;
    for (const Frame& f : frames) {
      const bool skip = f.bound <= t;
      skipped += skip;
      if (skip) worst = std::max(worst, f.maxChange), meanChange += f.meanChange / double(frames.size());
      ms += frameMs(skip ? f.off : f.on) / double(frames.size());
    }
    p.error = {{"max_change", worst}, {"mean_change", meanChange}, {"frames_skipped", double(skipped)}};
    p.ms = ms;
    s.points.push_back(p);
  }
  std::snprintf(label, sizeof label, "T=%g", double(shipped.skipSteps));
  s.defaultLabel = label;
  s.defaultReason = "The shipped threshold is the bound's own guarantee: with B at most 1 step no scene's picture "
                    "can change by more than the one step where rounding falls. A larger threshold stays within a "
                    "step on this set only where its AO darkens the ambient light by less than all of it, which "
                    "another scene (a deep crease, a room) need not.";
  Curve change{"What leaving AO out changes, against the bound auto decides by", "bound B = 255 encode(A), 8-bit steps",
               "change of the picture, 8-bit steps", true, true, {}};
  Curve::Series worstS{"largest change", {}, {}}, meanS{"mean change", {}, {}}, boundS{"the bound", {}, {}};
  for (const Frame& f : frames) {
    worstS.x.push_back(f.bound), worstS.y.push_back(std::max(f.maxChange, 0.01));
    meanS.x.push_back(f.bound), meanS.y.push_back(std::max(f.meanChange, 0.01));
    boundS.x.push_back(f.bound), boundS.y.push_back(f.bound);
    char note[200];
    std::snprintf(note, sizeof note,
                  "B = %.3g steps (ambient %.3g): AO off changes at most %.0f steps, %.3f on average; frame %.1f ms "
                  "with AO, %.1f ms without.",
                  f.bound, f.ambient, f.maxChange, f.meanChange, frameMs(f.on), frameMs(f.off));
    s.notes.push_back(note);
  }
  change.series = {worstS, meanS, boundS};
  s.curves = {change};
  s.notes.insert(s.notes.begin(),
                 "The bound holds for any scene: AO multiplies only the ambient term, so no picture can change by "
                 "more than the encode of the frame's ambient light; the measured change stays at or under it. The "
                 "shipped threshold (1 step) is that guarantee itself, not this workload's measured change, so it "
                 "holds for scenes this set does not contain.");
  return true;
}

const bool registered = registerSection("aoskip", measureAoSkip);

}  // namespace
}  // namespace td::report
