// depth: how well the depth buffer places and separates surfaces, for each depth mode the
// engine has and for the near plane's placement (the far/near ratio, far fixed).
// Error, on the GPU, through both APIs: (1) world positions rebuilt from the depth buffer (the
// compact G-buffer's reconstruction, gbuffer_read.glsl) against the true surface under each
// pixel, for planes from 10 to 2000 units away; (2) the share of a front plane's pixels that do
// not show it, with a second plane a small gap behind it: the back one shows through
// (z-fighting) or the near plane cut the front one away.
// Cost: the stacked-planes frame (forward), which the ratio hardly changes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>

#include "ReportRender.h"
#include "scene/MeshRenderer.h"
#include "scene/Camera.h"
#include "scene/Mesh.h"
#include "builders/BuiltinScenes.h"

namespace td::report {
namespace {

// The engine's depth modes (render/DepthMode.h): how clip space reaches the depth buffer. Both
// write the headless output's 32-bit float depth (the frame's statistics name the format). The
// default is the mode EngineOptions{}'s auto picks: reversed where the context has clip control.
// The infinite far plane (--far-plane infinite) is measured at the shipped near placement only:
// with far gone, the sweep's far/near ratio would only move near.
struct DepthMode {
  const char* name;
  const char* ran;  // the statistics' depth.mode
  bool infiniteFar;
  const char* text;
  void (*apply)(EngineOptions&);
};
const DepthMode kDepthModes[] = {
    {"standard", "standard", false, "GL [-1, 1] clip depth, GL_LESS (glm::perspective)",
     [](EngineOptions& o) { o.depth = td::DepthMode::Standard; }},
    {"reversed", "reversed", false, "[0, 1] clip depth through clip control, near at 1 and far at 0, GL_GREATER",
     [](EngineOptions& o) { o.depth = td::DepthMode::Reversed; }},
    {"reversed-infinite", "reversed", true,
     "reversed with no far plane (--far-plane infinite): depth = near / distance, at the shipped placement",
     [](EngineOptions& o) {
       o.depth = td::DepthMode::Reversed;
       o.infiniteFar = true;
     }},
};

constexpr double kFar = 2500;  // the farthest strip (2000, tilted) lies within it
// far/near = 10^k: the sweep around the engine's far/10^4 (fitClipPlanes).
constexpr int kRatioExponents[] = {2, 3, 4, 5, 6};
// The planes are turned about the vertical like a wall seen at 45 degrees, so each strip spans
// a range of depths (a plane facing the camera has one depth value, so one rounding).
constexpr double kTiltDegrees = 45;
constexpr double kFixedGap = 1.0 / 16;  // the city's details stand 1/16 unit off their walls
constexpr double kRelativeGap = 1e-3;   // ... and a gap that grows with distance (0.1%)
constexpr double kFovDegrees = 45;
// The depth-error scene is read through the positions view, fract(position / 4) (deferred.frag),
// which tells errors apart only within half a band (2 units) and only down to the float steps
// of a value near 1. So it is built at a power-of-two scale chosen per placement, which puts its
// largest error well inside half a band: a power of two changes only exponents in the
// projection, the rasterised depth and the reconstruction (n and f scale together, z_ndc is
// unchanged), so the errors are the unscaled ones times the scale (checked: the same to six
// four digits or more at 1/16 and 1/256 where neither limit bites).
constexpr double kBandUse = 0.25;  // the largest error allowed, as a share of a band

std::vector<double> stripDistances(bool quick) {
  if (quick) return {10, 30, 100, 300, 1000, 2000};
  return {10, 15, 20, 30, 50, 70, 100, 150, 200, 300, 500, 700, 1000, 1500, 2000};
}

struct Rect {  // normalised device coordinates
  double x0, x1, y0, y1;
};
struct PlaneEq {  // dot(n, p) = offset
  glm::dvec3 n;
  double offset;
};
struct View {  // the projection's 1 / P[0][0] and 1 / P[1][1]: a pixel's ray
  double tanX = 1, tanY = 1;
};

// Strip `i` of `count` side by side across the view: the upper band holds the fixed-gap pairs,
// the lower band the relative-gap pairs.
Rect stripRect(int i, int count, bool lower) {
  const double w = 2.0 / count;
  const double x0 = -1.0 + w * (i + 0.06), x1 = -1.0 + w * (i + 0.94);
  return lower ? Rect{x0, x1, -0.92, -0.08} : Rect{x0, x1, 0.08, 0.92};
}

glm::dvec3 rayThrough(const View& v, double x, double y) { return {x * v.tanX, y * v.tanY, -1.0}; }
glm::dvec3 hit(const PlaneEq& p, const glm::dvec3& ray) {
  return ray * (p.offset / glm::dot(p.n, ray));
}

// The front plane of a strip: through its centre's ray at view depth d, facing back along
// that ray turned by the tilt about the vertical (the same angle to its own rays in every strip).
PlaneEq stripPlane(const View& v, const Rect& r, double d) {
  const glm::dvec3 centre = rayThrough(v, 0.5 * (r.x0 + r.x1), 0.5 * (r.y0 + r.y1));
  const glm::dvec3 facing = -glm::normalize(centre);
  const double t = glm::radians(kTiltDegrees), c = std::cos(t), s = std::sin(t);
  const glm::dvec3 n(c * facing.x + s * facing.z, facing.y, -s * facing.x + c * facing.z);
  return {n, glm::dot(n, centre * d)};
}

// Each plane is a grid of quads, as a wall is made of many: the float rounding of a vertex's
// depth (as large as the buffer's step at high ratios) decides a whole quad's ties, so one quad
// per strip would make each strip all-or-nothing, and the shares are averages over many.
constexpr int kGridColumns = 8, kGridRows = 16;

// A grid of quads on plane `p` that covers exactly `r` on the screen, scaled by `scale`.
void addPlaneGrid(MeshShape& s, const View& v, const Rect& r, const PlaneEq& p, double scale,
                  glm::vec2 uv) {
  const uint32_t base = uint32_t(s.vertices.size());
  for (int j = 0; j <= kGridRows; ++j) {
    for (int i = 0; i <= kGridColumns; ++i) {
      const double x = r.x0 + (r.x1 - r.x0) * i / kGridColumns,
                   y = r.y0 + (r.y1 - r.y0) * j / kGridRows;
      Vertex vertex;
      vertex.position = glm::vec3(hit(p, rayThrough(v, x, y)) * scale);
      vertex.normal = glm::vec3(p.n);
      vertex.uv = uv;
      s.vertices.push_back(vertex);
      s.bounds.expand(vertex.position);
    }
  }
  for (int j = 0; j < kGridRows; ++j) {
    for (int i = 0; i < kGridColumns; ++i) {
      const uint32_t a = base + uint32_t(j * (kGridColumns + 1) + i), b = a + 1,
                     c = a + kGridColumns + 2, d = a + kGridColumns + 1;
      for (uint32_t k : {a, b, c, a, c, d}) s.indices.push_back(k);
    }
  }
}

// The plane through three of a shape's vertices as the GPU got them (floats): the truth.
PlaneEq planeOf(const MeshShape& s, uint32_t a, uint32_t b, uint32_t c) {
  const glm::dvec3 p(s.vertices[a].position), q(s.vertices[b].position), r(s.vertices[c].position);
  const glm::dvec3 n = glm::normalize(glm::cross(q - p, r - p));
  return {n, glm::dot(n, p)};
}

struct Strip {
  int index;
  bool lower;
  Rect rect;
  std::vector<PlaneEq> front;  // per grid cell, its two triangles (lower right, upper left)
  // The true plane under a pixel centre (x, y) inside the strip.
  const PlaneEq& planeAt(double x, double y) const {
    const double u = (x - rect.x0) / (rect.x1 - rect.x0) * kGridColumns;
    const double w = (y - rect.y0) / (rect.y1 - rect.y0) * kGridRows;
    const int i = std::clamp(int(u), 0, kGridColumns - 1), j = std::clamp(int(w), 0, kGridRows - 1);
    const bool lowerRight = w - j <= u - i;
    return front[size_t(j * kGridColumns + i) * 2 + (lowerRight ? 0 : 1)];
  }
};

struct Setup {
  std::vector<double> distances;
  double nearPlane = 0;
  bool pairs = true;  // front and back planes (z-fighting); false: front planes only
  double scale = 1;   // of the whole scene, a power of two
};

// Two colours in a 2 x 1 texture, chosen by constant UVs: one shape draws both planes of a
// pair in index order (the engine sorts shapes by distance, which would decide ties for it).
std::shared_ptr<Texture> pairColours() {
  Image img;
  img.width = 2, img.height = 1;
  img.pixels = {255, 0, 0, 255, 0, 255, 0, 255};  // front red, back green
  return std::make_shared<Texture>(std::move(img), "depth-pair-colours");
}
constexpr glm::vec2 kFrontUv{0.25f, 0.5f}, kBackUv{0.75f, 0.5f};

// Builds the strips into the scene and returns them (with the true planes of the front quads);
// `view` receives the camera's rays.
std::vector<Strip> buildStrips(Engine& e, const Setup& setup, View& view) {
  Scene& scene = e.scene();
  scene.background = glm::vec3(0.0f, 0.0f, 1.0f);
  Camera* cam = scene.createObject("camera").addComponent<Camera>();
  cam->setFieldOfView(float(kFovDegrees));
  const double scale = setup.scale;
  cam->setClipPlanes(float(setup.nearPlane * scale), float(kFar * scale));
  cam->setAspectFromSize(e.context()->width(), e.context()->height());  // as the renderer will
  const glm::mat4 proj = cam->projectionMatrix();
  const View v{1.0 / double(proj[0][0]), 1.0 / double(proj[1][1])};
  view = v;
  auto colours = pairColours();
  auto white = Material::basic(glm::vec3(1.0f));
  auto paired = Material::basic(glm::vec3(1.0f), colours);
  std::vector<Strip> strips;
  const int n = int(setup.distances.size());
  for (int i = 0; i < n; ++i) {
    for (bool lower : {false, true}) {
      const double d = setup.distances[size_t(i)];
      const Rect r = stripRect(i, n, lower);
      const PlaneEq front = stripPlane(v, r, d);
      MeshShape s;
      s.name = "strip";
      if (setup.pairs) {
        // The back plane first: a tie in the depth test keeps it, so every pixel the depth
        // buffer cannot order counts (which one a real mesh draws first is arbitrary).
        const double gap = lower ? kRelativeGap * d : kFixedGap;
        addPlaneGrid(s, v, r, {front.n, front.offset - gap}, scale, kBackUv);
      }
      const size_t firstIndex = s.indices.size();
      addPlaneGrid(s, v, r, front, scale, kFrontUv);
      Strip strip{i, lower, r, {}};
      for (size_t k = firstIndex; k < s.indices.size(); k += 3)
        strip.front.push_back(planeOf(s, s.indices[k], s.indices[k + 1], s.indices[k + 2]));
      strips.push_back(std::move(strip));
      GameObject& o = scene.createObject("strip");
      MeshData data;
      data.shapes.push_back(std::move(s));
      o.addComponent<Mesh>()->setData(data);
      o.addComponent<MeshRenderer>()->setMaterial(setup.pairs ? paired : white);
    }
  }
  return strips;
}

// Which strip a pixel centre is well inside of (1.5 pixels from every edge), or null.
const Strip* stripAt(const std::vector<Strip>& strips, int count, double x, double y, double mx,
                     double my) {
  const int i = int(std::floor((x + 1.0) * 0.5 * count));
  if (i < 0 || i >= count) return nullptr;
  const Strip& s = strips[size_t(i) * 2 + (y < 0 ? 1 : 0)];
  const Rect& r = s.rect;
  if (x < r.x0 + mx || x > r.x1 - mx || y < r.y0 + my || y > r.y1 - my) return nullptr;
  return &s;
}

struct Counts {
  long front = 0, back = 0, none = 0;
  long total() const { return front + back + none; }
};

struct RatioResult {
  double nearPlane = 0;
  std::vector<RenderResult> timed;
  std::vector<Counts> fixedGap, relativeGap;  // per distance
  std::vector<double> errorMean, errorMax;    // per distance: world units; -1 clipped
  std::string depthFormat;
};

bool measurePairs(const RunSettings& run, const DepthMode& mode, const Setup& setup, int frames,
                  RenderResult& res, std::vector<Counts>& fixedGap,
                  std::vector<Counts>& relativeGap, std::string& depthFormat, std::string& error) {
  RenderJob job;
  job.options.renderPath = RenderPath::Forward;
  job.options.occlusion = OcclusionMode::Off;
  mode.apply(job.options);
  std::vector<Strip> strips;
  View view;
  job.build = [&](Engine& e, std::string&) {
    strips = buildStrips(e, setup, view);
    return true;
  };
  if (!renderJob(run, job, frames, res, error)) return false;
  depthFormat = res.last.depth.format;
  if (std::string(mode.ran) != res.last.depth.mode || res.last.depth.far != (mode.infiniteFar ? "infinite" : "finite"))
    return error = std::string("depth mode ") + mode.name + " ran as " + res.last.depth.mode + " with a " +
                   res.last.depth.far + " far plane: " + res.last.depth.reason,
           false;
  const Image& img = res.picture;
  const int n = int(setup.distances.size());
  fixedGap.assign(size_t(n), {});
  relativeGap.assign(size_t(n), {});
  for (int py = 0; py < img.height; ++py) {
    for (int px = 0; px < img.width; ++px) {
      const double x = (px + 0.5) / img.width * 2 - 1, y = 1 - (py + 0.5) / img.height * 2;
      const Strip* s = stripAt(strips, n, x, y, 3.0 / img.width, 3.0 / img.height);
      if (!s) continue;
      const uint8_t* c = &img.pixels[(size_t(py) * img.width + px) * 4];
      Counts& k = (s->lower ? relativeGap : fixedGap)[size_t(s->index)];
      if (c[0] > 128 && c[1] < 128)
        ++k.front;
      else if (c[1] > 128 && c[0] < 128)
        ++k.back;
      else
        ++k.none;
    }
  }
  return true;
}

// `bandUse`: the largest error seen, as a share of a band (errors past half a band would wrap).
bool measureDepthError(const RunSettings& run, const DepthMode& mode, const Setup& setup,
                       std::vector<double>& mean, std::vector<double>& worst, double& bandUse,
                       std::string& error) {
  RenderJob job;
  job.options.renderPath = RenderPath::Deferred;
  job.options.gbufferLayout = GBufferLayout::Compact;  // positions rebuilt from depth
  job.options.visMode = VisMode::Positions;
  job.options.occlusion = OcclusionMode::Off;
  job.options.context.floatOutput = true;
  mode.apply(job.options);
  std::vector<Strip> strips;
  View v;
  job.build = [&](Engine& e, std::string& err) {
    if (!e.context()->hasFloatOutput()) {
      err = "no float output here (the positions view is read as floats)";
      return false;
    }
    strips = buildStrips(e, setup, v);
    return true;
  };
  RenderResult res;
  if (!renderJob(run, job, 1, res, error)) return false;
  const int w = run.width, h = run.height, n = int(setup.distances.size());
  if (res.floats.size() != size_t(w) * h * 4) {
    error = "the positions view came back with the wrong size";
    return false;
  }
  std::vector<double> sum(size_t(n), 0.0);
  std::vector<long> count(size_t(n), 0);
  worst.assign(size_t(n), 0.0);
  bandUse = 0;
  for (int py = 0; py < h; ++py) {
    for (int px = 0; px < w; ++px) {
      const double x = (px + 0.5) / w * 2 - 1, y = 1 - (py + 0.5) / h * 2;
      const Strip* s = stripAt(strips, n, x, y, 3.0 / w, 3.0 / h);
      if (!s) continue;
      const glm::dvec3 truth = hit(s->planeAt(x, y), rayThrough(v, x, y));
      const double depth = -truth.z / setup.scale;
      if (depth < setup.nearPlane * 1.01 || depth > kFar * 0.99) continue;  // clipped
      const float* m = &res.floats[(size_t(py) * w + px) * 4];
      glm::dvec3 e;
      for (int c = 0; c < 3; ++c) {
        const double ref = truth[c] * 0.25 - std::floor(truth[c] * 0.25);
        double d = double(m[c]) - ref;
        d -= std::round(d);  // the band's wrap
        bandUse = std::max(bandUse, std::abs(d));
        e[c] = d * 4.0 / setup.scale;
      }
      const double len = glm::length(e);
      sum[size_t(s->index)] += len;
      ++count[size_t(s->index)];
      worst[size_t(s->index)] = std::max(worst[size_t(s->index)], len);
    }
  }
  mean.assign(size_t(n), -1.0);
  for (int i = 0; i < n; ++i)
    if (count[size_t(i)] > 0) mean[size_t(i)] = sum[size_t(i)] / double(count[size_t(i)]);
  return true;
}

// The far/near ratio the engine ships: what fitClipPlanes chooses for any scene.
double engineFarOverNear() {
  Scene scene;
  scene.createObject("camera").addComponent<Camera>();
  Bounds b;
  b.expand(glm::vec3(-100.0f, -10.0f, -100.0f));
  b.expand(glm::vec3(100.0f, 10.0f, 100.0f));
  fitClipPlanes(scene, b);
  const Camera* c = scene.currentCamera();
  return double(c->farPlane()) / double(c->nearPlane());
}

double share(long part, long total) { return total > 0 ? double(part) / double(total) : 0.0; }
// Over every distance: the share of pixels showing the back plane.
double backShare(const std::vector<Counts>& perDistance) {
  Counts all;
  for (const Counts& c : perDistance) all.front += c.front, all.back += c.back, all.none += c.none;
  return share(all.back, all.total());
}

// 24-bit rounding alone: the view-depth step of one unit in the last place, d^2 (f-n) / (f n)
// / (2^24 - 1), and its mean absolute rounding error, a quarter of it.
double roundingModel(double d, double n, double f) {
  return d * d * (f - n) / (f * n) / double((1 << 24) - 1) / 4.0;
}

std::string ratioText(int exponent) { return "1e" + std::to_string(exponent); }

bool measureDepth(const RunSettings& run, Section& s, std::string& error) {
  const std::vector<double> distances = stripDistances(run.quick);
  const int n = int(distances.size());
  s.title = "Depth precision";
  s.question =
      "How far off are depth-rebuilt positions, and where do near-coplanar surfaces "
      "z-fight, for each depth mode and near-plane placement?";
  std::string modes;
  for (const DepthMode& m : kDepthModes)
    modes += std::string(modes.empty() ? "" : "; ") + m.name + ": " + m.text;
  char workload[512];
  std::snprintf(workload, sizeof workload,
                "%d strips of planes side by side, at view depths 10 to 2000 units, turned %.0f "
                "degrees about the vertical; far = %.0f, near = far / ratio; fov %.0f degrees; "
                "upper row: pairs %.4g units apart, lower row: pairs %.2g%% of the distance "
                "apart; %dx%d",
                n, kTiltDegrees, kFar, kFovDegrees, kFixedGap, kRelativeGap * 100, run.width,
                run.height);
  s.workload = std::string(workload) + "; depth modes: " + modes;
  s.cost =
      "median frame time of the stacked-planes frame (forward, glFinish each frame) over "
      "interleaved runs, ms";
  s.metric = "wrong";
  s.metricText =
      "share of the 1/16-unit pairs' front-plane pixels that do not show the front "
      "plane (the back plane z-fights through, or the near plane cut it away)";
  // Within 10% of the best placement, with half a percent of pixels allowed for the rounding
  // at the farthest strip's edges: any visible shimmer on the details is an artefact.
  s.knee.kind = "relative";
  s.knee.tolerance = 0.1;
  s.knee.floor = 0.005;

  const double shippedRatio = engineFarOverNear();
  const int shippedExponent = int(std::lround(std::log10(shippedRatio)));
  std::vector<int> exponents(std::begin(kRatioExponents), std::end(kRatioExponents));
  if (std::find(exponents.begin(), exponents.end(), shippedExponent) == exponents.end())
    exponents.push_back(shippedExponent), std::sort(exponents.begin(), exponents.end());

  struct Config {
    const DepthMode* mode;
    int exponent;
    RatioResult r;
  };
  std::vector<Config> configs;
  for (const DepthMode& m : kDepthModes)
    for (int k : exponents)
      if (!m.infiniteFar || k == shippedExponent) configs.push_back({&m, k, {}});
  for (Config& c : configs) {
    c.r.nearPlane = kFar / std::pow(10.0, c.exponent);
    // The scale from the rounding model's error (a 2^-24 step near 1) at the farthest depth drawn, with room for the
    // float32 pipeline's share (measured at 2 to 3 times the model); made smaller until the
    // largest error seen stays within kBandUse.
    const double expected = 16 * roundingModel(kFar, c.r.nearPlane, kFar);
    Setup errorSetup{
        distances, c.r.nearPlane, false,
        std::ldexp(1.0, std::clamp(int(std::floor(std::log2(kBandUse * 4 / expected))), -16, 8))};
    for (double bandUse = 1;;) {
      if (!measureDepthError(run, *c.mode, errorSetup, c.r.errorMean, c.r.errorMax, bandUse, error))
        return false;
      if (bandUse < kBandUse) break;
      if (errorSetup.scale < std::ldexp(1.0, -16)) {
        error = "depth errors too large for the positions view at any scale";
        return false;
      }
      errorSetup.scale /= 4;
    }
  }
  // Timed frames, interleaved: every configuration once per round.
  for (int round = 0; round < run.runs; ++round) {
    for (Config& c : configs) {
      Setup pairs{distances, c.r.nearPlane, true, 1.0};
      RenderResult res;
      if (!measurePairs(run, *c.mode, pairs, run.frames, res, c.r.fixedGap, c.r.relativeGap,
                        c.r.depthFormat, error))
        return false;
      c.r.timed.push_back(std::move(res));
    }
  }

  auto at = [&](const std::vector<double>& v, double d) {
    for (int i = 0; i < n; ++i)
      if (distances[size_t(i)] == d) return v[size_t(i)];
    return -1.0;
  };
  Curve errorCurve{"position rebuilt from depth, against the true surface",
                   "view depth (units)",
                   "mean error (world units)",
                   true,
                   true,
                   {}};
  Curve fightFixed{"z-fighting, planes 1/16 unit apart",
                   "view depth (units)",
                   "share of pixels showing the back plane",
                   true,
                   false,
                   {}};
  Curve fightRelative{"z-fighting, planes 0.1% of the distance apart",
                      "view depth (units)",
                      "share of pixels showing the back plane",
                      true,
                      false,
                      {}};
  for (const Config& c : configs) {
    const std::string label = std::string(c.mode->name) + "-" + ratioText(c.exponent);
    Counts fixed, relative;
    Curve::Series err{label, {}, {}}, ff{label, {}, {}}, fr{label, {}, {}};
    for (int i = 0; i < n; ++i) {
      const Counts& f = c.r.fixedGap[size_t(i)];
      const Counts& r = c.r.relativeGap[size_t(i)];
      fixed.front += f.front, fixed.back += f.back, fixed.none += f.none;
      relative.front += r.front, relative.back += r.back, relative.none += r.none;
      if (c.r.errorMean[size_t(i)] >= 0)
        err.x.push_back(distances[size_t(i)]), err.y.push_back(c.r.errorMean[size_t(i)]);
      if (f.front + f.back > 0)  // strips the near plane did not cut
        ff.x.push_back(distances[size_t(i)]), ff.y.push_back(share(f.back, f.total()));
      if (r.front + r.back > 0)
        fr.x.push_back(distances[size_t(i)]), fr.y.push_back(share(r.back, r.total()));
    }
    errorCurve.series.push_back(err);
    fightFixed.series.push_back(ff);
    fightRelative.series.push_back(fr);
    Point p;
    p.label = label;
    p.params = {{"near", c.r.nearPlane}, {"far", kFar}};
    p.textParams = {{"mode", c.mode->name}, {"far_plane", c.mode->infiniteFar ? "infinite" : "finite"},
                    {"depth_format", c.r.depthFormat}};
    p.error = {{"wrong", share(fixed.back + fixed.none, fixed.total())},
               {"zfight", share(fixed.back, fixed.total())},
               {"clipped", share(fixed.none, fixed.total())},
               {"zfight_rel", share(relative.back, relative.total())},
               {"depth_err_100", at(c.r.errorMean, 100)},
               {"depth_err_1000", at(c.r.errorMean, 1000)}};
    p.ms = frameMs(c.r.timed);
    s.points.push_back(p);
    // The standard mode's rounding model (a step of 2^-24 near 1, a 24-bit buffer's or a float's
    // in [0.5, 1)), beside the measured errors.
    if (c.mode == &kDepthModes[0] && c.exponent == shippedExponent) {
      Curve::Series model{"standard depth's rounding alone, " + ratioText(c.exponent), {}, {}};
      for (double d : distances)
        model.x.push_back(d), model.y.push_back(roundingModel(d, c.r.nearPlane, kFar));
      errorCurve.series.push_back(model);
      char note[400];
      std::snprintf(note, sizeof note,
                    "At 1000 units the standard mode's rebuilt positions are off by %.3g units on average at the "
                    "shipped placement, %.1f times its depth step's own rounding (%.3g): the rest is float32 "
                    "arithmetic before and after the buffer (clip-space depth, rasterisation, reconstruction).",
                    at(c.r.errorMean, 1000), at(c.r.errorMean, 1000) / roundingModel(1000, c.r.nearPlane, kFar),
                    roundingModel(1000, c.r.nearPlane, kFar));
      s.notes.push_back(note);
    }
    // The default: auto's choice where the context has clip control, as here (both APIs).
    if (c.mode == &kDepthModes[1] && c.exponent == shippedExponent) {
      s.defaultLabel = label;
      // Where the shipped placement starts to show the city's 1/16-unit details fighting.
      double firstFight = -1;
      for (int i = 0; i < n && firstFight < 0; ++i)
        if (share(c.r.fixedGap[size_t(i)].back, c.r.fixedGap[size_t(i)].total()) >= 0.01)
          firstFight = distances[size_t(i)];
      char note[400];
      if (firstFight > 0)
        std::snprintf(note, sizeof note,
                      "With reversed depth at the shipped near = far/%.0f (fitClipPlanes), planes 1/16 unit "
                      "apart z-fight on 1%% or more of their pixels from %.0f units on (far %.0f).",
                      shippedRatio, firstFight, kFar);
      else
        std::snprintf(note, sizeof note,
                      "With reversed depth at the shipped near = far/%.0f (fitClipPlanes), planes 1/16 unit "
                      "apart z-fight on less than 1%% of their pixels at every distance measured.",
                      shippedRatio);
      s.notes.push_back(note);
    }
  }
  // The infinite far plane beside the finite one at the shipped placement.
  const Config *finite = nullptr, *infinite = nullptr;
  for (const Config& c : configs)
    if (c.exponent == shippedExponent && c.mode == &kDepthModes[1]) finite = &c;
    else if (c.exponent == shippedExponent && c.mode == &kDepthModes[2]) infinite = &c;
  if (finite && infinite) {
    char note[500];
    std::snprintf(note, sizeof note,
                  "With no far plane (reversed, near = %.3g): positions rebuilt at 1000 units are off by %.3g units "
                  "against %.3g with the far plane at %.0f, and %.2f%% of the 1/16-unit pairs' pixels z-fight against "
                  "%.2f%%: reversed float depth loses almost nothing to an infinite far plane, whose use is that nothing "
                  "is ever cut away for distance. It stays off by default: the viewer fits its far plane to the scene.",
                  finite->r.nearPlane, at(infinite->r.errorMean, 1000), at(finite->r.errorMean, 1000), kFar,
                  100 * backShare(infinite->r.fixedGap), 100 * backShare(finite->r.fixedGap));
    s.notes.push_back(note);
  }
  s.curves = {errorCurve, fightFixed, fightRelative};
  // A nearer near plane never helps: with far fixed, errors must not grow as near moves out
  // (the clipped share does, which is why "wrong" is not checked).
  s.checks = {
      {"near", "zfight", 0.01}, {"near", "zfight_rel", 0.01}, {"near", "depth_err_1000", 1e-3}};
  s.defaultReason =
      "fitClipPlanes puts near at far/10^4 so that surfaces a few tenths of a unit "
      "from the camera (a walker beside a wall) stay visible; this scene's nearest "
      "surface is 10 units away, so its error does not count what a farther near "
      "plane would cut";
  s.notes.push_back(
      "Positions are rebuilt the way the compact G-buffer does it (pixel centre and "
      "depth through the inverse view-projection), so the error includes float32 "
      "reconstruction and rasterisation, not only the buffer's rounding; the "
      "'rounding alone' line is the standard mode's depth step's mean error for comparison.");
  s.notes.push_back(
      "Both modes write the same 32-bit float depth buffer: what differs is the mapping. "
      "Standard depth crowds every distance towards 1, where a float has a 24-bit step; "
      "reversed depth puts the far plane at 0, where a float's exponent follows the 1/z of "
      "perspective depth.");
  s.notes.push_back(
      "Frame time hardly depends on the ratio: what the ratio buys is precision, "
      "paid for by cutting away what is nearer than the near plane.");
  return true;
}

const bool registered = registerSection("depth", measureDepth);

}  // namespace
}  // namespace td::report
