// aa: post anti-aliasing (FXAA, passes/FxaaPass) against a supersampled picture, per knob.
// Reference: the same view rendered at 4 x 4 the size without AA and box-filtered in linear
// light (16 samples a pixel, the picture MSAA and SSAA converge to). Error: the mean absolute
// difference of the 8-bit channels, and the share of channels off by more than 8 steps (the
// stair-steps a person sees). Cost: the forward frame, every setting interleaved.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ReportRender.h"
#include "ReportWorkloads.h"
#include "builders/BuiltinScenes.h"
#include "render/OutputTransform.h"

namespace td::report {
namespace {

constexpr double kCityScale = 0.1;
constexpr int kSuper = 4;  // reference samples per side of a pixel

struct Setting {
  bool on = false;
  float threshold = OutputSettings{}.fxaaThreshold;
  float subpixel = OutputSettings{}.fxaaSubpixel;
};

std::string labelOf(const Setting& t) {
  if (!t.on) return "off";
  char buf[48];
  std::snprintf(buf, sizeof buf, "t%.4g s%.4g", double(t.threshold), double(t.subpixel));
  return buf;
}

double decode(uint8_t v) {
  const double c = v / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// The supersampled picture down to `width` x `height`: the mean of each pixel's samples in
// linear light, encoded again.
std::vector<double> downsample(const Image& big, int width, int height) {
  std::vector<double> out(size_t(width) * height * 3, 0.0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) {
        double sum = 0;
        for (int j = 0; j < kSuper; ++j)
          for (int i = 0; i < kSuper; ++i)
            sum += decode(big.pixels[(size_t(y * kSuper + j) * big.width + size_t(x * kSuper + i)) * 4 + size_t(c)]);
        out[(size_t(y) * width + x) * 3 + size_t(c)] = 255.0 * double(encodeSrgb(float(sum / (kSuper * kSuper))));
      }
  return out;
}

bool measureAa(const RunSettings& run, Section& s, std::string& error) {
  CityFiles city;
  if (!cityAtScale(run, kCityScale, city, error)) return false;
  s.title = "Post anti-aliasing (FXAA)";
  s.question = "How much of the aliasing a supersampled picture removes does FXAA remove, per threshold and "
               "sub-pixel blend, and what does it cost?";
  s.workload = "the generated city at scale 0.1 from outside the town (the report's 'far' view, where its "
               "edges alias worst), forward, " + std::to_string(run.width) + "x" + std::to_string(run.height) +
               "; the reference is the same frame at " + std::to_string(kSuper) + " x " + std::to_string(kSuper) +
               " the size without AA, averaged in linear light";
  s.cost = "median frame time (forward, FXAA's pass and its picture target included; glFinish each frame) over "
           "interleaved runs, ms";
  s.metric = "mean";
  s.metricText = "mean |picture - supersampled reference| over the 8-bit colour channels, in 8-bit steps";
  s.knee.kind = "relative";
  s.knee.tolerance = 0.1;
  s.defaultLabel = "off";
  s.defaultReason = "FXAA is there for whoever asks (--aa on): its frame costs more than the frame without it "
                    "(the reading gives this run's ratio; at 1280x720 on llvmpipe, 2.3 times), for a small share "
                    "of the supersampled picture's gain, and it blurs texture detail the reference keeps (its "
                    "share of channels off by more than 8 steps grows)";

  std::vector<Setting> settings{Setting{}};
  auto add = [&](float t, float sp) {
    Setting x{true, t, sp};
    for (const Setting& o : settings)
      if (labelOf(o) == labelOf(x)) return;
    settings.push_back(x);
  };
  const OutputSettings d;
  add(d.fxaaThreshold, d.fxaaSubpixel);
  if (run.quick) {
    add(0.25f, d.fxaaSubpixel);
    add(d.fxaaThreshold, 0.0f);
  } else {
    for (float t : {0.0625f, 0.166f, 0.25f, 0.333f}) add(t, d.fxaaSubpixel);
    for (float sp : {0.0f, 0.25f, 0.5f, 1.0f}) add(d.fxaaThreshold, sp);
  }

  auto job = [&](const Setting& t, int width, int height) {
    RenderJob j;
    j.options.renderPath = RenderPath::Forward;
    j.options.output.aa = t.on ? EffectMode::On : EffectMode::Off;
    j.options.output.fxaaThreshold = t.threshold;
    j.options.output.fxaaSubpixel = t.subpixel;
    j.width = width, j.height = height;
    j.build = [&city](Engine& e, std::string& err) {
      if (!buildModelScene(city.obj, e.scene(), err)) return false;
      if (!placeCityView(city, e.scene(), "far")) return err = "no 'far' view of the city", false;
      return true;
    };
    return j;
  };
  RenderResult big;
  if (!renderJob(run, job(Setting{}, run.width * kSuper, run.height * kSuper), 1, big, error)) return false;
  if (big.picture.pixels.empty()) return error = "the reference frame has no 8-bit picture", false;
  const std::vector<double> reference = downsample(big.picture, run.width, run.height);

  std::vector<std::vector<RenderResult>> runs(settings.size());
  if (!interleave(run.runs, settings.size(), [&](size_t i, int) {
        RenderResult res;
        if (!renderJob(run, job(settings[i], 0, 0), run.frames, res, error)) return false;
        runs[i].push_back(std::move(res));
        return true;
      }))
    return false;
  for (size_t i = 0; i < settings.size(); ++i) {
    const Image& picture = runs[i].back().picture;
    if (picture.pixels.size() != size_t(run.width) * run.height * 4)
      return error = "the " + labelOf(settings[i]) + " frame has no 8-bit picture of the run's size", false;
    double sum = 0, wrong = 0;
    for (size_t k = 0; k < reference.size(); ++k) {
      const double v = picture.pixels[(k / 3) * 4 + k % 3];
      const double e = std::abs(v - reference[k]);
      sum += e;
      wrong += e > 8.0;
    }
    Point p;
    p.label = labelOf(settings[i]);
    if (settings[i].on) p.params = {{"threshold", settings[i].threshold}, {"subpixel", settings[i].subpixel}};
    p.textParams = {{"aa", settings[i].on ? "fxaa" : "off"}};
    p.error = {{"mean", sum / double(reference.size())}, {"wrong", wrong / double(reference.size())}};
    p.ms = frameMs(runs[i]);
    s.points.push_back(p);
  }
  const double fxaaPass = passMs(runs[1], "fxaa");
  char note[240];
  std::snprintf(note, sizeof note,
                "FXAA's own pass took %.1f ms of the default knobs' %.1f ms frame; the frame without AA took %.1f ms "
                "(the rest of the difference is drawing the scene into the picture target).",
                fxaaPass, s.points[1].ms, s.points[0].ms);
  s.notes.push_back(note);
  s.notes.push_back("`off` is the frame without AA: its error is the aliasing FXAA can remove. The reference keeps "
                    "what a supersampled picture keeps (texture detail, thin lines at their coverage), which FXAA "
                    "cannot restore, so no setting reaches 0.");
  return true;
}

const bool registered = registerSection("aa", measureAa);

}  // namespace
}  // namespace td::report
