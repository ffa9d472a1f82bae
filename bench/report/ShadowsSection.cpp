// shadows: the sun shadow's knobs (cascades, texels per cascade, PCF taps) against sun
// visibility ray-traced with Embree (bench/reference/SunVisibility), on the city at scale 0.1
// seen from above the roofs, the camera stepping sideways frame by frame.
// The engine's visibility is read from three float renders of the same frame (forward, linear
// output): with the shadow (on), without it (off) and without the sun's direct light
// (ambient): visibility = (on - ambient) / (off - ambient) in luminance, exact for a shadow
// that scales the sun's direct term, on the pixels the sun lights at all (off - ambient above
// 0.01). Error keys, over those pixels and all frames:
//   mean: |visibility - reference|;  wrong: share of pixels off by more than one half;
//   temporal: |mean frame-to-frame change of visibility - the reference's change| along the
//             sideways walk (shimmer and crawling edges).
// Cost: the median frame time of the forward frame with the shadow (its caster pass
// included), glFinish each frame, interleaved runs.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ReportRender.h"
#include "ReportWorkloads.h"
#include "scene/Camera.h"
#include "scene/Light.h"
#include "builders/BuiltinScenes.h"

#ifdef TEARDROP_HAVE_AO_REFERENCE
#include "reference/EmbreeScene.h"
#include "reference/SunVisibility.h"
#endif

namespace td::report {
namespace {

#ifdef TEARDROP_HAVE_AO_REFERENCE

constexpr double kCityScale = 0.1;
constexpr float kStep = 0.05f;  // units a frame sideways: slow, so shimmer is not motion

struct Setting {
  bool on = true;
  ShadowSettings shadows;
};

std::string labelOf(const Setting& s) {
  if (!s.on) return "off";
  char buf[64];
  std::snprintf(buf, sizeof buf, "c%d r%d f%d", s.shadows.cascades, s.shadows.resolution, s.shadows.filter);
  return buf;
}

// The walk: the city's view from above the roofs, stepped sideways `kStep` a frame.
struct Walk {
  CityFiles city;
  int frames = 0;
  void place(Scene& scene, int k) const {
    for (const NamedView& v : cityViews(city, scene)) {
      if (v.name != "above") continue;
      const glm::vec3 side = glm::normalize(glm::cross(v.target - v.eye, glm::vec3(0, 1, 0)));
      placeCamera(scene, v.eye + side * (kStep * float(k)), v.target + side * (kStep * float(k)));
      fitClipPlanes(scene, sceneBounds(scene));
    }
  }
};

// The sun of buildModelScene's lights (the key light, "sun").
Light* sunOf(Scene& scene) {
  GameObject* o = scene.find("sun");
  return o ? o->getComponent<Light>() : nullptr;
}

glm::vec3 towardsSun(Scene& scene) {
  const glm::mat4 w = scene.find("sun")->transform().worldMatrix();
  return glm::normalize(-glm::vec3(w * glm::vec4(0, 0, -1, 0)));
}

enum class Kind { On, Off, Ambient };

struct Frames {
  std::vector<std::vector<float>> luminance;  // per timed frame, one value a pixel, row 0 = top
  std::vector<glm::mat4> viewProjection;
};

bool renderWalk(const RunSettings& run, const Walk& walk, Kind kind, const ShadowSettings& shadows, Frames* out,
                RenderResult& result, std::string& error) {
  RenderJob job;
  job.options.renderPath = RenderPath::Forward;
  job.options.context.floatOutput = true;
  job.options.shadows = shadows;
  job.options.shadows.mode = kind == Kind::On ? ShadowMode::On : ShadowMode::Off;
  job.build = [&, kind](Engine& e, std::string& err) {
    if (!buildModelScene(walk.city.obj, e.scene(), err)) return false;
    Light* sun = sunOf(e.scene());
    if (!sun) return err = "the model scene has no light named 'sun'", false;
    if (kind == Kind::Ambient) sun->diffuse = sun->specular = glm::vec3(0.0f);
    walk.place(e.scene(), 0);
    return true;
  };
  job.beforeFrame = [&](Engine& e, int frame) { walk.place(e.scene(), std::max(0, frame - kWarmupFrames)); };
  job.afterFrame = [&](Engine& e, int frame) {
    if (frame < kWarmupFrames || !out) return;
    std::vector<float> rgba;
    e.context()->readOutputFloat(rgba);
    std::vector<float> y(rgba.size() / 4);
    for (size_t k = 0; k < y.size(); ++k)
      y[k] = 0.2126f * rgba[4 * k] + 0.7152f * rgba[4 * k + 1] + 0.0722f * rgba[4 * k + 2];
    out->luminance.push_back(std::move(y));
    Camera* camera = e.scene().currentCamera();
    out->viewProjection.push_back(camera->projectionMatrix() * camera->viewMatrix());
  };
  return renderJob(run, job, walk.frames, result, error);
}

struct Errors {
  double mean = 0, wrong = 0, temporal = 0;
  size_t pixels = 0;
};

// The engine's visibility (on, off, ambient) against the reference, frame by frame.
Errors compare(const Frames& on, const Frames& off, const Frames& ambient, const std::vector<SunVisibilityImage>& ref) {
  Errors e;
  double sum = 0, wrong = 0, temporal = 0;
  size_t n = 0;
  std::vector<float> previous, previousRef;
  std::vector<uint8_t> previousValid;
  int pairs = 0;
  for (size_t f = 0; f < ref.size() && f < on.luminance.size(); ++f) {
    const size_t count = ref[f].visible.size();
    std::vector<float> v(count, 0.0f);
    std::vector<uint8_t> valid(count, 0);
    for (size_t k = 0; k < count; ++k) {
      const float lit = off.luminance[f][k] - ambient.luminance[f][k];
      if (!ref[f].hit[k] || !(lit > 0.01f)) continue;
      valid[k] = 1;
      v[k] = std::clamp((on.luminance[f][k] - ambient.luminance[f][k]) / lit, 0.0f, 1.0f);
      const double d = std::abs(double(v[k]) - ref[f].visible[k]);
      sum += d;
      wrong += d > 0.5;
      ++n;
    }
    if (f > 0) {
      double change = 0, changeRef = 0;
      size_t both = 0;
      for (size_t k = 0; k < count; ++k) {
        if (!valid[k] || !previousValid[k]) continue;
        change += std::abs(v[k] - previous[k]);
        changeRef += std::abs(ref[f].visible[k] - previousRef[k]);
        ++both;
      }
      if (both) temporal += std::abs(change - changeRef) / double(both), ++pairs;
    }
    previous = std::move(v);
    previousValid = std::move(valid);
    previousRef = ref[f].visible;
  }
  if (n) e.mean = sum / double(n), e.wrong = wrong / double(n);
  if (pairs) e.temporal = temporal / pairs;
  e.pixels = n;
  return e;
}

bool measureShadows(const RunSettings& run, Section& s, std::string& error) {
  s.title = "Sun shadows";
  s.question = "How close is each shadow setting to ray-traced sun visibility, how much does it shimmer, and "
               "what does it cost?";
  Walk walk;
  if (!cityAtScale(run, kCityScale, walk.city, error)) return false;
  walk.frames = run.quick ? 3 : 8;
  s.workload = "the generated city at scale 0.1 from above the roofs (the report's 'above' view), the camera "
               "stepping " + std::to_string(kStep).substr(0, 4) + " units sideways a frame for " +
               std::to_string(walk.frames) + " frames, forward, " + std::to_string(run.width) + "x" +
               std::to_string(run.height) + ", the key light as the sun (--shadows on)";
  s.cost = "median frame time (forward, the shadow's caster pass included; glFinish each frame) over "
           "interleaved runs, ms";
  s.metric = "mean";
  s.metricText = "mean |visibility - ray-traced visibility| over the pixels the sun lights, all frames";
  s.knee.kind = "relative";
  s.knee.tolerance = 0.1;
  s.defaultLabel = labelOf(Setting{});
  s.defaultReason = "the knee's texels are the default's doubled per side: an atlas four times larger (3 x "
                    "4096 x 4096 depth texels, 192 MiB at 24 bits, beyond what a browser tab should spend on "
                    "one light) and a caster pass that fills four times the texels (the reading gives the "
                    "frames' cost ratio)";
  s.checks.push_back({"resolution", "mean", 0.01});

  std::vector<Setting> settings;
  auto add = [&](int cascades, int resolution, int filter) {
    Setting t;
    t.shadows.cascades = cascades, t.shadows.resolution = resolution, t.shadows.filter = filter;
    for (const Setting& o : settings)
      if (labelOf(o) == labelOf(t)) return;
    settings.push_back(t);
  };
  const ShadowSettings d;
  add(d.cascades, d.resolution, d.filter);
  if (run.quick) {
    add(1, d.resolution, d.filter);
    add(d.cascades, 512, d.filter);
    add(d.cascades, d.resolution, 3);
  } else {
    // One knob at a time around the default, and the earlier default (3 x 1024, 3 x 3 taps).
    for (int c : {1, 2, 4}) add(c, d.resolution, d.filter);
    for (int r : {512, 1024, 4096}) add(d.cascades, r, d.filter);
    for (int f : {2, 3, 5}) add(d.cascades, d.resolution, f);
    add(3, 1024, 3);
  }
  settings.push_back(Setting{false, d});

  // What every setting is compared with: the frames without the shadow and without the sun.
  Frames off, ambient;
  RenderResult scratch;
  if (!renderWalk(run, walk, Kind::Off, d, &off, scratch, error) ||
      !renderWalk(run, walk, Kind::Ambient, d, &ambient, scratch, error))
    return false;
  // The reference, frame by frame, from the same cameras.
  std::vector<SunVisibilityImage> reference;
  double traceMs = 0;
  size_t triangles = 0;
  {
    Scene scene;
    if (!buildModelScene(walk.city.obj, scene, error)) return false;
    const TriangleSoup soup = soupFromScene(scene);
    triangles = soup.indices.size() / 3;
    EmbreeScene embree;
    if (!embree.build(soup, error)) return false;
    SunVisibilityOptions o;
    o.width = run.width, o.height = run.height;
    o.towardsSun = towardsSun(scene);
    for (const glm::mat4& vp : off.viewProjection) {
      o.viewProjection = vp;
      SunVisibilityImage img;
      if (!traceSunVisibility(embree, o, img, error)) return false;
      traceMs += img.milliseconds;
      reference.push_back(std::move(img));
    }
  }

  std::vector<std::vector<RenderResult>> runs(settings.size());
  std::vector<Frames> seen(settings.size());
  if (!interleave(run.runs, settings.size(), [&](size_t i, int) {
        RenderResult res;
        Frames* keep = seen[i].luminance.empty() ? &seen[i] : nullptr;
        if (!renderWalk(run, walk, settings[i].on ? Kind::On : Kind::Off, settings[i].shadows, keep, res, error))
          return false;
        runs[i].push_back(std::move(res));
        return true;
      }))
    return false;
  for (size_t i = 0; i < settings.size(); ++i) {
    const Setting& t = settings[i];
    const Errors e = compare(seen[i], off, ambient, reference);
    Point p;
    p.label = labelOf(t);
    if (t.on)
      p.params = {{"cascades", double(t.shadows.cascades)}, {"resolution", double(t.shadows.resolution)},
                  {"filter", double(t.shadows.filter)}};
    p.textParams = {{"shadows", t.on ? "on" : "off"}};
    p.error = {{"mean", e.mean}, {"wrong", e.wrong}, {"temporal", e.temporal}};
    p.ms = frameMs(runs[i]);
    s.points.push_back(p);
    if (i == 0) {
      char note[200];
      std::snprintf(note, sizeof note, "The default's caster pass took %.1f ms of its %.1f ms frame (%d draws).",
                    passMs(runs[i], "shadows"), p.ms, runs[i].back().last.shadows.draws);
      s.notes.push_back(note);
    }
  }
  char note[200];
  std::snprintf(note, sizeof note, "The reference took %.1f s for %zu frames (%zu triangles); %zu pixels were compared.",
                traceMs / 1000.0, reference.size(), triangles, compare(seen[0], off, ambient, reference).pixels);
  s.notes.push_back(note);
  s.notes.push_back("`off` is the frame without the shadow: its error is what the shadow removes. Past the "
                    "pixels the sun lights (surfaces turned away from it) nothing is compared: there the "
                    "shadow changes nothing.");
  return true;
}

#else

bool measureShadows(const RunSettings&, Section& s, std::string&) {
  s.title = "Sun shadows";
  s.question = "How close is each shadow setting to ray-traced sun visibility, and what does it cost?";
  s.metric = "mean";
  s.skipped = "Embree (libembree-dev) is missing: no ray-traced reference to measure shadows against";
  return true;
}

#endif

const bool registered = registerSection("shadows", measureShadows);

}  // namespace
}  // namespace td::report
