// lights: many point lights with a finite range, forward against deferred, and the range
// culling both paths do against evaluating every light for every pixel.
//
// What culls what (SceneRenderer.cpp, shaders_es/lighting.glsl): forward gives each object the
// lights whose range reaches its world box (per-object light lists; FrameStats
// lightObjectPairsCulled, lightsSkipped); deferred's lighting pass skips, per pixel, the point
// lights the pixel is out of range of (TD_PER_PIXEL_RANGE). The approximation: a light's
// diffuse and specular terms are windowed to exactly 0 at its range (td_attenuation), so
// culling them is exact; its ambient term is not attenuated, so culling drops the ambient of
// every light out of range (per object forward, per pixel deferred: the paths drop different
// amounts). The reference is the same path with EngineOptions::lightRangeCulling off.
//
// Light count is scene content, not a knob: the knobs are the path and the culling. So the
// points, the knee and the default are those four settings on one scene (kKneeLights point
// lights authored as the engine's own scenes author them, ambient 0), and the light-count
// sweep is drawn as curves: frame time per path and culling, and the culling's error with
// Light's default ambient (0.05), where it is not exact.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/gtc/constants.hpp>

#include "ReportRender.h"
#include "assets/Primitives.h"
#include "scene/MeshRenderer.h"
#include "scene/Camera.h"
#include "scene/Light.h"
#include "scene/Mesh.h"
#include "builders/BuiltinScenes.h"

namespace td::report {
namespace {

constexpr int kGrid = 16;          // objects per side
constexpr float kSpacing = 1.5f;   // between object centres
constexpr int kFloorTiles = 8;     // per side: a floor per-object culling can cull too
constexpr int kKneeLights = 16;    // the scene the points, knee and default are measured on
constexpr float kLightHeight = 1.3f;  // above the tallest object (0.9)
// Each point on the floor is within range of about this many lights at any count: the range
// shrinks as lights are added (more, smaller lights), as a lit town at night would have.
constexpr float kOverlap = 3.0f;

float gridSide() { return float(kGrid) * kSpacing; }

float lightRange(int lights) {
  const float area = gridSide() * gridSide();
  return std::sqrt(kOverlap * area / (glm::pi<float>() * float(lights)));
}

glm::vec3 hue(float h) {  // a saturated colour around the colour wheel, h in [0, 1)
  const glm::vec3 k = glm::abs(glm::fract(glm::vec3(h) + glm::vec3(0.0f, 2.0f / 3.0f, 1.0f / 3.0f)) * 6.0f - 3.0f);
  return glm::clamp(k - 1.0f, 0.0f, 1.0f) * 0.8f + 0.2f;
}

// kGrid x kGrid primitives (spheres, cubes, tori, cylinders) on a tiled floor, `lights` point
// lights spread evenly over it (a sunflower spiral), seen from above one side.
void buildLightGrid(Scene& s, int lights, bool defaultAmbient) {
  s.background = srgb(0.02f, 0.02f, 0.03f);
  const std::shared_ptr<Material> materials[] = {
      Material::phong(srgb(0.85f, 0.85f, 0.8f)), Material::phong(srgb(0.9f, 0.45f, 0.3f), glm::vec3(0.3f), 16.0f),
      Material::phong(srgb(0.35f, 0.6f, 0.9f), glm::vec3(0.8f), 64.0f), Material::phong(srgb(0.5f, 0.8f, 0.4f))};
  const std::shared_ptr<Material> floor = Material::phong(srgb(0.6f, 0.6f, 0.6f), glm::vec3(0.2f), 8.0f);
  auto add = [&](const std::string& name, MeshShape shape, std::shared_ptr<Material> m, const glm::vec3& at) {
    GameObject& o = s.createObject(name);
    o.addComponent<Mesh>()->setData(primitives::single(std::move(shape)));
    o.addComponent<MeshRenderer>()->setMaterial(std::move(m));
    o.transform().setPosition(at);
  };
  const float half = gridSide() * 0.5f, tile = gridSide() / float(kFloorTiles);
  for (int z = 0; z < kFloorTiles; ++z)
    for (int x = 0; x < kFloorTiles; ++x)
      add("floor", primitives::plane(tile, tile), floor,
          {-half + tile * (float(x) + 0.5f), 0.0f, -half + tile * (float(z) + 0.5f)});
  for (int z = 0; z < kGrid; ++z)
    for (int x = 0; x < kGrid; ++x) {
      const glm::vec3 at(-half + kSpacing * (float(x) + 0.5f), 0.0f, -half + kSpacing * (float(z) + 0.5f));
      const int kind = (x + 2 * z) % 4;
      const auto& m = materials[(x * 7 + z * 3) % 4];
      if (kind == 0) add("sphere", primitives::uvSphere(0.45f, 24, 12), m, at + glm::vec3(0, 0.45f, 0));
      if (kind == 1) add("cube", primitives::cube(0.8f), m, at + glm::vec3(0, 0.4f, 0));
      if (kind == 2) add("torus", primitives::torus(0.35f, 0.13f, 24, 12), m, at + glm::vec3(0, 0.13f, 0));
      if (kind == 3) add("cylinder", primitives::cylinder(0.35f, 0.9f, 20), m, at + glm::vec3(0, 0.45f, 0));
    }
  const float range = lightRange(lights);
  for (int i = 0; i < lights; ++i) {
    // Sunflower spiral: equal area per light over the disc inside the grid.
    const float r = half * std::sqrt((float(i) + 0.5f) / float(lights));
    const float a = float(i) * 2.39996323f;  // the golden angle
    GameObject& o = s.createObject("lamp");
    Light* l = o.addComponent<Light>();
    l->type = Light::Type::Point;
    l->diffuse = l->specular = hue(std::fmod(float(i) * 0.618034f, 1.0f));
    if (!defaultAmbient) l->ambient = glm::vec3(0.0f);  // as the engine's scenes author point lights
    l->intensity = 3.0f;
    l->range = range;
    o.transform().setPosition(r * std::cos(a), kLightHeight, r * std::sin(a));
  }
  s.createObject("camera").addComponent<Camera>()->setClipPlanes(0.1f, 100.0f);
  placeCamera(s, {0.0f, 0.42f * gridSide(), 0.8f * gridSide()}, {0.0f, 0.0f, -0.05f * gridSide()});
}

// Light's default ambient colour (what a point light has unless it is told otherwise).
std::string defaultAmbient() {
  Scene probe;
  const glm::vec3 a = probe.createObject("probe").addComponent<Light>()->ambient;
  char text[96];
  std::snprintf(text, sizeof text, "%g, %g, %g (linear)", a.r, a.g, a.b);
  return text;
}

struct Config {
  RenderPath path;
  int lights;
  bool culling;
  std::vector<RenderResult> runs;
};

RenderJob job(RenderPath path, int lights, bool culling, bool defaultAmbient) {
  RenderJob j;
  j.options.renderPath = path;
  j.options.lightRangeCulling = culling;
  j.build = [lights, defaultAmbient](Engine& e, std::string&) {
    buildLightGrid(e.scene(), lights, defaultAmbient);
    return true;
  };
  return j;
}

struct Difference {
  double max8 = 0, differing = 0, mean8 = 0;
};

Difference compare(const Image& a, const Image& b) {
  Difference d;
  const size_t n = std::min(a.pixels.size(), b.pixels.size()) / 4;
  size_t differing = 0;
  double sum = 0;
  for (size_t p = 0; p < n * 4; p += 4) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int diff = std::abs(int(a.pixels[p + c]) - int(b.pixels[p + c]));
      worst = std::max(worst, diff);
      sum += diff;
    }
    differing += worst > 0;
    d.max8 = std::max(d.max8, double(worst));
  }
  if (n) d.differing = double(differing) / double(n), d.mean8 = sum / double(3 * n);
  return d;
}

std::string label(RenderPath path, int lights, bool culling) {
  return std::string(renderPathName(path)) + "-" + std::to_string(lights) + (culling ? "" : "-all");
}

bool measureLights(const RunSettings& run, Section& s, std::string& error) {
  s.title = "Many point lights: forward, deferred and range culling";
  s.question = "Which path draws many short-range point lights cheapest, and is culling lights by range "
               "exact?";
  const std::vector<int> counts = run.quick ? std::vector<int>{1, 4, kKneeLights}
                                            : std::vector<int>{1, 2, 4, 8, kKneeLights, 32, 64};
  s.workload = std::to_string(kGrid * kGrid) + " primitives on a floor of " + std::to_string(kFloorTiles * kFloorTiles) +
               " tiles, N point lights spread evenly above them with ranges shrinking as 1/sqrt(N) (about " +
               std::to_string(int(kOverlap)) + " lights reach each point), forward and deferred, " +
               std::to_string(run.width) + "x" + std::to_string(run.height) + "; points at N = " +
               std::to_string(kKneeLights) + " with the lights' ambient 0 (as the engine's scenes author point "
               "lights), curves over N";
  s.cost = "median frame time (glFinish each frame) over interleaved runs, ms (the light-count curves: " +
           std::to_string(std::max(1, run.frames / 6)) + " frames in each of " + std::to_string(std::min(run.runs, 3)) +
           " runs)";
  s.metric = "max_8bit";
  s.metricText = "largest channel difference (8-bit steps) from the same path evaluating every light for every pixel";
  // Culling is meant to change nothing: one 8-bit step allows for the summation order of the
  // lights, nothing more. Among the settings that keep the picture, the cheapest is the knee.
  s.knee.kind = "absolute";
  s.knee.bound = 1.0;
  const EngineOptions defaults;
  s.defaultLabel = label(defaults.renderPath, kKneeLights, defaults.lightRangeCulling);

  // The points are timed as the run says; the other counts, drawn only as curves, with fewer
  // frames and runs (the scene is still: frame times vary little within a run). Every light
  // for every pixel at 64 lights takes about half a second a frame on llvmpipe, and the full
  // run must stay within minutes.
  const int sweepRuns = std::min(run.runs, 3), sweepFrames = std::max(1, run.frames / 6);
  std::vector<Config> configs;
  for (int n : counts)
    for (RenderPath path : {RenderPath::Forward, RenderPath::Deferred})
      for (bool culling : {true, false}) configs.push_back({path, n, culling, {}});
  if (!interleave(run.runs, configs.size(), [&](size_t i, int r) {
        Config& c = configs[i];
        const bool point = c.lights == kKneeLights;
        if (!point && r >= sweepRuns) return true;
        RenderResult res;
        if (!renderJob(run, job(c.path, c.lights, c.culling, false), point ? run.frames : sweepFrames, res, error))
          return false;
        c.runs.push_back(std::move(res));
        return true;
      }))
    return false;
  auto find = [&](RenderPath path, int n, bool culling) -> const Config& {
    return *std::find_if(configs.begin(), configs.end(),
                         [&](const Config& c) { return c.path == path && c.lights == n && c.culling == culling; });
  };

  // The points: the four settings at kKneeLights.
  for (RenderPath path : {RenderPath::Forward, RenderPath::Deferred})
    for (bool culling : {true, false}) {
      const Config& c = find(path, kKneeLights, culling);
      const Difference d = compare(c.runs.front().picture, find(path, kKneeLights, false).runs.front().picture);
      Point p;
      p.label = label(path, kKneeLights, culling);
      p.params = {{"lights", double(kKneeLights)}};
      p.textParams = {{"path", renderPathName(path)}, {"culling", culling ? "range" : "none"}};
      p.error = {{"max_8bit", d.max8}, {"differing", d.differing}, {"mean_8bit", d.mean8}};
      p.ms = frameMs(c.runs);
      s.points.push_back(p);
    }

  // The sweep: frame time per path and culling; the work culling saves (forward); the error
  // of culling, exact without ambient and not with Light's default ambient.
  Curve time{"Frame time against the number of point lights", "point lights", "frame ms", true, false, {}};
  Curve pairs{"Light evaluations per object (forward): what range culling saves", "point lights",
              "(light, object) pairs evaluated", true, true, {}};
  Curve culledError{"Range culling's error against every light for every pixel", "point lights",
                    "largest channel difference (8-bit steps)", true, false, {}};
  for (RenderPath path : {RenderPath::Forward, RenderPath::Deferred})
    for (bool culling : {true, false}) {
      Curve::Series t{std::string(renderPathName(path)) + (culling ? ", range culling" : ", every light"), {}, {}};
      for (int n : counts) t.x.push_back(n), t.y.push_back(frameMs(find(path, n, culling).runs));
      time.series.push_back(t);
    }
  for (bool culling : {true, false}) {
    Curve::Series p{culling ? "range culling" : "every light", {}, {}};
    for (int n : counts) {
      const FrameStats& f = find(RenderPath::Forward, n, culling).runs.front().last;
      p.x.push_back(n), p.y.push_back(double(f.objectsDrawn) * f.lights - f.lightObjectPairsCulled);
    }
    pairs.series.push_back(p);
  }
  std::vector<std::string> ambientNotes;
  for (RenderPath path : {RenderPath::Forward, RenderPath::Deferred}) {
    Curve::Series none{std::string(renderPathName(path)) + ", lights' ambient 0", {}, {}};
    Curve::Series withAmbient{std::string(renderPathName(path)) + ", Light's default ambient", {}, {}};
    for (int n : counts) {
      const Difference exact = compare(find(path, n, true).runs.front().picture, find(path, n, false).runs.front().picture);
      none.x.push_back(n), none.y.push_back(exact.max8);
      // Only a picture is needed: the warm-up frames, none timed.
      RenderResult culled, all;
      if (!renderJob(run, job(path, n, true, true), 0, culled, error)) return false;
      if (!renderJob(run, job(path, n, false, true), 0, all, error)) return false;
      const Difference d = compare(culled.picture, all.picture);
      withAmbient.x.push_back(n), withAmbient.y.push_back(d.max8);
      if (n == kKneeLights) {
        char note[240];
        std::snprintf(note, sizeof note, "%s, %d lights with Light's default ambient: range culling changes %.1f%% of "
                      "the pixels, by up to %.0f 8-bit steps (the mean channel difference over the picture is %.1f).",
                      renderPathName(path), n, 100.0 * d.differing, d.max8, d.mean8);
        ambientNotes.push_back(note);
      }
    }
    culledError.series.push_back(none);
    culledError.series.push_back(withAmbient);
  }
  s.curves = {time, pairs, culledError};

  const FrameStats& f = find(RenderPath::Forward, kKneeLights, true).runs.front().last;
  char work[240];
  std::snprintf(work, sizeof work,
                "At %d lights forward evaluates %d (light, object) pairs of %d (%d culled by range) over %d "
                "objects; deferred evaluates up to %d lights per pixel and skips those out of range.",
                kKneeLights, f.objectsDrawn * f.lights - f.lightObjectPairsCulled, f.objectsDrawn * f.lights,
                f.lightObjectPairsCulled, f.objectsDrawn, f.lights);
  s.notes.push_back(work);
  s.notes.push_back(
      "Range culling is exact for a light's diffuse and specular terms (they are windowed to 0 at its range) "
      "but drops its ambient term, which the range does not attenuate: forward drops it for the objects the "
      "range misses, deferred for the pixels it misses, so with ambient point lights the paths disagree "
      "with each other and with the reference. Light's default ambient is " + defaultAmbient() +
      "; the engine's own scenes set 0 for point lights.");
  for (const std::string& n : ambientNotes) s.notes.push_back(n);
  s.notes.push_back("The light count is the scene's, not a setting: the page reads the knee as the cheapest path "
                    "and culling at " + std::to_string(kKneeLights) +
                    " lights, and the frame-time curve for where the paths cross as lights are added.");
  return true;
}

const bool registered = registerSection("lights", measureLights);

}  // namespace
}  // namespace td::report
