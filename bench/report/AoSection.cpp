// ao: screen-space ambient occlusion's knobs (estimator, samples or slices and steps, radius,
// bias, intensity, blur, full or half resolution, the AO target's precision) against ambient
// occlusion ray-traced with Embree (bench/reference), on the city at scale 0.1: a short walk
// down the street, the view from above the roofs and the far view; and on the tests' hard cases.
// AO is read as floats (the lighting pass's AO view into a float output; the AO targets R16F)
// so errors below an 8-bit step resolve; the default settings are also measured with the R8
// targets the engine ships, and the page says how much that quantisation adds.
// Error keys, over the pixels with a surface, averaged over the frames:
//   mean, p95: |AO - reference|;  fitted: mean error after the best affine fit ref ~ a + b AO;
//   ssim: 1 - structural similarity (lower is better, as for the others);
//   temporal: along the walk, |mean frame-to-frame change of AO - the reference's change|
//             (flicker and swimming of the noise);
//   noise: mean |AO - AO with the most samples measured| (what more samples remove).
//   crease, grazing: the hard cases (see renderHardCase).
// Cost: the GPU time of the AO passes (ssao, the two blur passes, the upsample at half
// resolution), timer queries.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "ReportRender.h"
#include "ReportWorkloads.h"
#include "scene/Camera.h"
#include "builders/BuiltinScenes.h"
#include "builders/HardCaseScenes.h"

#ifdef TEARDROP_HAVE_AO_REFERENCE
#include "reference/AoReference.h"
#endif

namespace td::report {
namespace {

#ifdef TEARDROP_HAVE_AO_REFERENCE

constexpr double kCityScale = 0.1;
constexpr float kWalkStep = 0.15f;  // units a frame: 9 units a second at 60 fps, a run

struct Setting {
  SsaoSettings ao;
  bool shipped = false;  // the defaults with the R8 targets the engine ships: a note, not a point
};

std::string labelOf(const Setting& s) {
  const SsaoSettings d;
  char buf[160];
  if (s.ao.estimator == AoEstimator::Horizon) std::snprintf(buf, sizeof buf, "horizon %dx%d", s.ao.slices, s.ao.steps);
  else std::snprintf(buf, sizeof buf, "s%d", s.ao.samples);
  std::string label = buf;
  if (s.ao.radius != d.radius) std::snprintf(buf, sizeof buf, " radius %g", double(s.ao.radius)), label += buf;
  if (s.ao.bias != d.bias) std::snprintf(buf, sizeof buf, " bias %g", double(s.ao.bias)), label += buf;
  if (s.ao.intensity != d.intensity) std::snprintf(buf, sizeof buf, " intensity %g", double(s.ao.intensity)), label += buf;
  if (!s.ao.blur) label += " no blur";
  if (s.ao.halfResolution != d.halfResolution) label += s.ao.halfResolution ? " half" : " full";
  if (!s.ao.halfFloatTarget) label += " R8";
  return label;
}

struct Frames {
  std::vector<std::vector<float>> ao;  // one AO value a pixel, row 0 = top
  std::vector<glm::mat4> viewProjection;
  std::vector<double> passMs;          // AO passes' GPU time per timed frame
};

// The walk's camera for timed frame k (street view, stepping along it); then the view from
// above the roofs and the far view of the whole town, one frame each.
struct Walk {
  CityFiles city;
  int streetFrames = 0;
  static constexpr int kStillViews = 2;
  void place(Scene& scene, int k) const {
    if (k >= streetFrames) {
      placeCityView(city, scene, k == streetFrames ? "above" : "far");
      return;
    }
    const glm::vec3 forward = glm::normalize(glm::vec3(city.streetTarget.x - city.streetEye.x, 0.0f,
                                                       city.streetTarget.z - city.streetEye.z));
    const glm::vec3 eye = city.streetEye + forward * (kWalkStep * float(k));
    placeCamera(scene, eye, eye + (city.streetTarget - city.streetEye));
    fitClipPlanes(scene, sceneBounds(scene));
  }
};

bool renderFrames(const RunSettings& run, const Walk& walk, const SsaoSettings& ao, Frames& out,
                  std::string& error) {
  RenderJob job;
  job.options.renderPath = RenderPath::DeferredSsao;
  job.options.visMode = VisMode::Ao;
  job.options.ssao = ao;
  job.options.context.floatOutput = true;
  job.build = [&](Engine& e, std::string& err) {
    if (!buildModelScene(walk.city.obj, e.scene(), err)) return false;
    walk.place(e.scene(), 0);
    return true;
  };
  const int frames = walk.streetFrames + Walk::kStillViews;
  job.beforeFrame = [&](Engine& e, int frame) { walk.place(e.scene(), std::max(0, frame - kWarmupFrames)); };
  job.afterFrame = [&](Engine& e, int frame) {
    if (frame < kWarmupFrames) return;
    std::vector<float> rgba;
    e.context()->readOutputFloat(rgba);
    std::vector<float> values(rgba.size() / 4);
    for (size_t k = 0; k < values.size(); ++k) values[k] = rgba[4 * k];
    out.ao.push_back(std::move(values));
    Camera* camera = e.scene().currentCamera();
    out.viewProjection.push_back(camera->projectionMatrix() * camera->viewMatrix());
    double ms = 0;
    for (const PassTime& t : e.stats().lastFrame.passTimes)
      if (t.pass == "ssao" || t.pass == "ssao-blur-x" || t.pass == "ssao-blur-y" || t.pass == "ssao-upsample")
        ms += t.ms;
    out.passMs.push_back(ms);
  };
  RenderResult result;
  return renderJob(run, job, frames, result, error);
}

// The tests' hard cases (builders/HardCaseScenes), for every setting, at 160x90: the floor and
// wall's crease seen from above and to the side (as AoReferenceTest sees it), against its own
// reference; and an open floor seen 85 degrees off its normal, which must stay exactly open.
constexpr int kHardWidth = 160, kHardHeight = 90;
enum class HardCase { Crease, GrazingFloor };

void placeHardCase(Scene& s, HardCase c) {
  if (c == HardCase::Crease) return placeCamera(s, {-2.5f, 3.0f, 2.5f}, {0.0f, 0.0f, 0.0f});
  const float a = glm::radians(85.0f);
  placeCamera(s, glm::vec3(0.0f, std::cos(a), std::sin(a)) * 6.0f, {0.0f, 0.0f, 0.0f});
}

// The AO values (row 0 = top) of one hard case, and the camera it was seen from.
bool renderHardCase(const RunSettings& run, HardCase c, const SsaoSettings& ao, std::vector<float>& values,
                    glm::mat4& viewProjection, std::string& error) {
  RenderJob job;
  job.options.renderPath = RenderPath::DeferredSsao;
  job.options.visMode = VisMode::Ao;
  job.options.ssao = ao;
  job.options.context.floatOutput = true;
  job.width = kHardWidth, job.height = kHardHeight;
  job.build = [&](Engine& e, std::string&) {
    addFloorAndWall(e.scene(), c == HardCase::Crease);
    e.scene().createObject("camera").addComponent<Camera>();
    placeHardCase(e.scene(), c);
    return true;
  };
  job.afterFrame = [&](Engine& e, int) {
    std::vector<float> rgba;
    e.context()->readOutputFloat(rgba);
    values.resize(rgba.size() / 4);
    for (size_t k = 0; k < values.size(); ++k) values[k] = rgba[4 * k];
    Camera* camera = e.scene().currentCamera();
    viewProjection = camera->projectionMatrix() * camera->viewMatrix();
  };
  RenderResult result;
  return renderJob(run, job, 1, result, error);
}

double paramOf(const Point& p, const std::string& name) {
  for (const auto& [k, v] : p.params)
    if (k == name) return v;
  return 0.0;
}

double meanChange(const std::vector<float>& a, const std::vector<float>& b, const std::vector<uint8_t>& hitA,
                  const std::vector<uint8_t>& hitB) {
  double sum = 0;
  long n = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    if (!hitA[k] || !hitB[k]) continue;
    sum += std::abs(double(a[k]) - double(b[k]));
    ++n;
  }
  return n ? sum / double(n) : 0.0;
}

bool measureAo(const RunSettings& run, Section& s, std::string& error) {
  s.title = "Ambient occlusion";
  s.question = "How close is each SSAO setting to ray-traced ambient occlusion, and what do its passes cost?";
  Walk walk;
  walk.streetFrames = run.quick ? 2 : 6;
  if (!cityAtScale(run, kCityScale, walk.city, error)) return false;
  s.workload = "the generated city at scale 0.1 (seed 1), " + std::to_string(run.width) + "x" +
               std::to_string(run.height) + ": " + std::to_string(walk.streetFrames) +
               " frames walking down the street (city.view.json, " + std::to_string(kWalkStep) +
               " units a frame), the view from above the roofs and the far view of the whole town; reference: Embree, 256 cosine-weighted "
               "rays a pixel within the same radius (0.5); and the tests' hard cases, the floor and wall's crease and an "
               "open floor at 85 degrees (160x90)";
  s.cost = "GPU time of the AO passes (ssao + blur x + blur y, + upsample at half resolution; timer queries), median over frames and runs, ms";
  s.metric = "mean";
  s.metricText = "mean |AO - ray-traced AO| over surface pixels";
  // Within 10 % of the best mean error, among settings that flicker by at most half an 8-bit
  // step a frame more than the reference changes (0.002): the mean error alone cannot see grain
  // that crawls as the camera moves, and the cheapest settings have most of it.
  s.knee.kind = "relative";
  s.knee.tolerance = 0.10;
  s.knee.limits = {{"temporal", 0.002}};

  std::vector<Setting> settings;
  const std::vector<int> counts = run.quick ? std::vector<int>{1, 4, 16, 64}
                                            : std::vector<int>{1, 2, 4, 8, 16, 32, 64, 128, 256};
  for (int n : counts) {
    Setting st;
    st.ao.samples = n;
    st.ao.halfFloatTarget = true;
    settings.push_back(st);
  }
  auto variant = [&](auto change) {
    Setting st;
    st.ao.halfFloatTarget = true;
    change(st.ao);
    settings.push_back(st);
  };
  variant([](SsaoSettings& a) { a.blur = false; });
  // The horizon estimator: slices x steps per side.
  const std::vector<std::pair<int, int>> horizons =
      run.quick ? std::vector<std::pair<int, int>>{{1, 2}, {2, 4}}
                : std::vector<std::pair<int, int>>{{1, 2}, {1, 4}, {2, 2}, {2, 4}, {2, 8}, {3, 4}, {4, 4}, {4, 8}};
  for (const auto& [slices, steps] : horizons)
    variant([&, slices = slices, steps = steps](SsaoSettings& a) {
      a.estimator = AoEstimator::Horizon;
      a.slices = slices;
      a.steps = steps;
    });
  variant([](SsaoSettings& a) {
    a.estimator = AoEstimator::Horizon;
    a.blur = false;
  });
  // The other resolution than the default's (full: every AO pixel, no upsample), for both
  // estimators; the sweeps above run at the default's.
  const bool other = !SsaoSettings{}.halfResolution;
  const std::vector<int> otherCounts = run.quick ? std::vector<int>{4} : std::vector<int>{4, 8, 16, 32};
  for (int n : otherCounts)
    variant([n, other](SsaoSettings& a) {
      a.samples = n;
      a.halfResolution = other;
    });
  const std::vector<std::pair<int, int>> otherHorizons =
      run.quick ? std::vector<std::pair<int, int>>{{2, 4}} : std::vector<std::pair<int, int>>{{2, 4}, {4, 4}, {4, 8}};
  for (const auto& [slices, steps] : otherHorizons)
    variant([slices = slices, steps = steps, other](SsaoSettings& a) {
      a.estimator = AoEstimator::Horizon;
      a.slices = slices;
      a.steps = steps;
      a.halfResolution = other;
    });
  if (!run.quick) {
    // The horizon estimator under-occludes the city's recesses (its fitted strength is above
    // 1): its intensity, swept as the hemisphere's is.
    for (float intensity : {2.5f, 3.0f})
      variant([intensity](SsaoSettings& a) {
        a.estimator = AoEstimator::Horizon;
        a.slices = 4;
        a.steps = 4;
        a.intensity = intensity;
      });
    variant([](SsaoSettings& a) { a.radius = 0.35f; });
    variant([](SsaoSettings& a) { a.radius = 0.7f; });
    variant([](SsaoSettings& a) { a.intensity = 1.5f; });
    variant([](SsaoSettings& a) { a.intensity = 2.5f; });
    variant([](SsaoSettings& a) { a.bias = 0.005f; });
    variant([](SsaoSettings& a) { a.bias = 0.05f; });
  }
  Setting shipped;
  shipped.shipped = true;  // SsaoSettings{} as it is
  settings.push_back(shipped);
  Setting defaults;
  defaults.ao.halfFloatTarget = true;
  s.defaultLabel = labelOf(defaults);

  std::vector<std::vector<Frames>> measured(settings.size());
  const int runs = std::max(1, run.quick ? run.runs : std::min(run.runs, 3));
  if (!interleave(runs, settings.size(), [&](size_t c, int) {
        Frames f;
        if (!renderFrames(run, walk, settings[c].ao, f, error)) return false;
        measured[c].push_back(std::move(f));
        return true;
      }))
    return false;

  // The reference for every frame's camera (the same cameras in every run).
  Scene scene;
  if (!buildModelScene(walk.city.obj, scene, error)) return false;
  const TriangleSoup soup = soupFromScene(scene);
  const Frames& cameras = measured[0][0];
  std::vector<AoReferenceImage> reference(cameras.viewProjection.size());
  double traceMs = 0;
  for (size_t k = 0; k < reference.size(); ++k) {
    AoReferenceOptions o;
    o.width = run.width;
    o.height = run.height;
    o.viewProjection = cameras.viewProjection[k];
    o.radius = SsaoSettings{}.radius;
    if (!traceAmbientOcclusion(soup, o, reference[k], error)) return false;
    traceMs += reference[k].milliseconds;
  }
  // Per estimator and resolution, its most expensive blurred setting: the estimator's
  // noise-free limit there (not the reference), which `noise` measures against.
  auto reads = [](const SsaoSettings& a) {
    return a.estimator == AoEstimator::Horizon ? 2 * a.slices * a.steps : a.samples;
  };
  auto mostOf = [&](AoEstimator e, bool half) {
    size_t best = 0;
    bool found = false;
    for (size_t i = 0; i < settings.size(); ++i) {
      const SsaoSettings& a = settings[i].ao;
      if (a.estimator != e || !a.halfFloatTarget || !a.blur || a.halfResolution != half) continue;
      if (!found || reads(a) > reads(settings[best].ao)) best = i, found = true;
    }
    return best;
  };

  // The hard cases: each setting once, the crease's reference traced from its camera.
  std::vector<double> creaseError(settings.size()), grazingError(settings.size());
  AoReferenceImage creaseReference;
  for (size_t i = 0; i < settings.size(); ++i) {
    std::vector<float> crease, grazing;
    glm::mat4 creaseCamera, grazingCamera;
    if (!renderHardCase(run, HardCase::Crease, settings[i].ao, crease, creaseCamera, error) ||
        !renderHardCase(run, HardCase::GrazingFloor, settings[i].ao, grazing, grazingCamera, error))
      return false;
    if (i == 0) {
      Scene hard;
      addFloorAndWall(hard);
      AoReferenceOptions o;
      o.width = kHardWidth, o.height = kHardHeight;
      o.viewProjection = creaseCamera;
      o.radius = SsaoSettings{}.radius;
      if (!traceAmbientOcclusion(soupFromScene(hard), o, creaseReference, error)) return false;
    }
    creaseError[i] = compareAoValues(creaseReference, crease).meanAbs;
    float darkest = 1.0f;
    for (float v : grazing) darkest = std::min(darkest, v);
    grazingError[i] = 1.0 - double(darkest);
  }

  Point shippedPoint;
  for (size_t i = 0; i < settings.size(); ++i) {
    const Setting& st = settings[i];
    const Frames& f = measured[i][0];
    const size_t most = mostOf(st.ao.estimator, st.ao.halfResolution);
    double mean = 0, p95 = 0, fitted = 0, ssim = 0, noise = 0, temporal = 0, fitB = 0;
    const size_t n = f.ao.size();
    for (size_t k = 0; k < n; ++k) {
      const AoError e = compareAoValues(reference[k], f.ao[k]);
      mean += e.meanAbs / n, p95 += e.p95Abs / n, fitted += e.fittedMeanAbs / n, fitB += e.fitB / n;
      ssim += (1.0 - e.ssim) / n;
      noise += meanChange(f.ao[k], measured[most][0].ao[k], reference[k].hit, reference[k].hit) / n;
    }
    const int steps = walk.streetFrames - 1;
    for (int k = 1; k <= steps; ++k) {
      const double mine = meanChange(f.ao[k], f.ao[k - 1], reference[k].hit, reference[k - 1].hit);
      const double ref = meanChange(reference[k].ao, reference[k - 1].ao, reference[k].hit, reference[k - 1].hit);
      temporal += std::abs(mine - ref) / steps;
    }
    std::vector<double> ms;
    for (const Frames& fr : measured[i]) ms.insert(ms.end(), fr.passMs.begin(), fr.passMs.end());
    Point p;
    p.label = labelOf(st);
    const bool horizon = st.ao.estimator == AoEstimator::Horizon;
    if (horizon) p.params = {{"slices", st.ao.slices}, {"steps", st.ao.steps}};
    else p.params = {{"samples", st.ao.samples}, {"bias", st.ao.bias}};
    p.params.insert(p.params.end(), {{"radius", st.ao.radius}, {"intensity", st.ao.intensity},
                                     {"blur", st.ao.blur ? 1.0 : 0.0}, {"depth_reads", reads(st.ao)},
                                     {"resolution", st.ao.halfResolution ? 0.5 : 1.0}});
    p.textParams = {{"estimator", aoEstimatorName(st.ao.estimator)},
                    {"target", st.ao.halfFloatTarget ? "R16F" : "R8"}};
    p.error = {{"mean", mean}, {"p95", p95}, {"fitted", fitted}, {"ssim", ssim},
               {"temporal", temporal}, {"noise", noise}, {"fit_strength", fitB},
               {"crease", creaseError[i]}, {"grazing", grazingError[i]}};
    p.ms = median(ms);
    if (st.shipped) shippedPoint = p;
    else s.points.push_back(p);
  }
  // Noise must fall as samples grow (the estimator's bias does not, so `mean` is not checked).
  s.checks.push_back({"samples", "noise", 0.003});
  s.checks.push_back({"steps", "noise", 0.003});

  Curve curve{"error against samples (hemisphere, R16F, the other knobs at their defaults)", "samples",
              "error", true, false, {}};
  Curve::Series meanSeries{"mean |AO - ref|", {}, {}}, fittedSeries{"fitted", {}, {}}, noiseSeries{"noise", {}, {}};
  for (const Point& p : s.points) {
    const bool plain = p.label == "s" + std::to_string(int(p.params[0].second));
    if (!plain) continue;
    const double samples = p.params[0].second;  // "samples" comes first for the hemisphere
    meanSeries.x.push_back(samples), meanSeries.y.push_back(p.error[0].second);
    fittedSeries.x.push_back(samples), fittedSeries.y.push_back(p.error[2].second);
    noiseSeries.x.push_back(samples), noiseSeries.y.push_back(p.error[5].second);
  }
  curve.series = {meanSeries, fittedSeries, noiseSeries};
  s.curves.push_back(curve);
  char note[1024];
  for (const Point& p : s.points) {
    if (p.label != s.defaultLabel) continue;
    std::snprintf(note, sizeof note,
                  "With the R8 targets the engine ships, the default's mean error is %.4f and its fitted error "
                  "%.4f (%.4f and %.4f on R16F); its AO passes took %.1f ms (%.1f ms on R16F).",
                  shippedPoint.error[0].second, shippedPoint.error[2].second, p.error[0].second, p.error[2].second,
                  shippedPoint.ms, p.ms);
    s.notes.push_back(note);
  }
  // The estimator goal: a setting whose mean and fitted errors are below the default's at no
  // more than its cost (the page compares it with the browser peers' AO too). Below means by
  // kGoalMargin at least: a knob that moves an error by a few parts in a thousand (the bias) is
  // not a better estimator. Written from the numbers: the most accurate setting that
  // qualifies, else the most accurate horizon setting.
  constexpr double kGoalMargin = 0.05;
  const Point* shippedDefault = nullptr;
  for (const Point& p : s.points)
    if (p.label == s.defaultLabel) shippedDefault = &p;
  if (shippedDefault) {
    const Point* better = nullptr;
    const Point* bestHorizon = nullptr;
    for (const Point& p : s.points) {
      if (&p == shippedDefault) continue;
      if (p.error[0].second < (1.0 - kGoalMargin) * shippedDefault->error[0].second &&
          p.error[2].second < (1.0 - kGoalMargin) * shippedDefault->error[2].second &&
          p.ms <= shippedDefault->ms && (!better || p.error[0].second < better->error[0].second))
        better = &p;
      if (p.textParams[0].second == "horizon" && paramOf(p, "blur") == 1.0 &&
          (!bestHorizon || p.error[0].second < bestHorizon->error[0].second))
        bestHorizon = &p;
    }
    const Point* shown = better ? better : bestHorizon;
    if (shown) {
      std::snprintf(note, sizeof note,
                    "Estimator goal (mean and fitted error at least 5%% below the default's at no more than its cost): %s. "
                    "%s %s has mean %.4f and fitted %.4f at %.1f ms, against the default %s's %.4f and %.4f at "
                    "%.1f ms.",
                    better ? "met" : "not met", better ? "The most accurate setting that meets it," :
                    "No setting meets it; the most accurate horizon setting,", shown->label.c_str(),
                    shown->error[0].second, shown->error[2].second, shown->ms, shippedDefault->label.c_str(),
                    shippedDefault->error[0].second, shippedDefault->error[2].second, shippedDefault->ms);
      s.notes.push_back(note);
    }
    if (!better && bestHorizon) {
      const Point& h = *bestHorizon;
      const Point& d = *shippedDefault;
      std::snprintf(note, sizeof note,
                    "Why, from the same points: on the city the horizon estimator's fitted strength is %.2f "
                    "(the default's %.2f; above 1, it occludes less than the reference), after the fit its "
                    "error is still %.4f against %.4f (its picture follows the reference's shape less well), "
                    "and it flickers more: temporal %.4f against %.4f. On the tests' crease it is %s: %.4f "
                    "against %.4f.",
                    h.error[6].second, d.error[6].second, h.error[2].second, d.error[2].second, h.error[4].second,
                    d.error[4].second, h.error[7].second < d.error[7].second ? "closer" : "not closer",
                    h.error[7].second, d.error[7].second);
      s.notes.push_back(note);
    }
  }
  std::snprintf(note, sizeof note, "The reference took %.1f s for %zu frames (%zu triangles).", traceMs / 1000.0,
                reference.size(), soup.indices.size() / 3);
  s.notes.push_back(note);
  s.notes.push_back("Hard cases (the tests' scenes, 160x90): `crease` is the mean |AO - ray-traced AO| on the "
                    "floor and wall seen from above and to the side; `grazing` is 1 - the darkest AO of an "
                    "open floor seen 85 degrees off its normal, which is exactly open (0 is right).");
  s.notes.push_back("The distance from the most-samples point to the reference is the estimator's bias "
                    "(occluders only where the depth buffer has them, volume points instead of rays): "
                    "more samples do not remove it.");
  return true;
}

#else

bool measureAo(const RunSettings&, Section& s, std::string&) {
  s.title = "Ambient occlusion";
  s.question = "How close is each SSAO setting to ray-traced ambient occlusion, and what do its passes cost?";
  s.metric = "mean";
  s.skipped = "Embree (libembree-dev) is missing: no ray-traced reference to measure AO against";
  return true;
}

#endif

const bool registered = registerSection("ao", measureAo);

}  // namespace
}  // namespace td::report
