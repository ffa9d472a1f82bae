// gbuffer: the deferred renderer's G-buffer layouts (docs/gbuffer.md) — the wide layout with
// its position target in each format the capabilities can choose (RGBA32F; RGBA16F without
// EXT_color_buffer_float; RGBA32UI float bits without half floats either, forced through
// ContextOptions::disabledExtensions) and the compact layout (octahedral normal, positions
// rebuilt from 24-bit depth).
// Error: what the lighting pass reads back. A probe pass runs gbuffer_read.glsl's
// td_readGBuffer under the frame's own defines and writes the decoded position and normal as
// float bits into RGBA32UI targets (exact readback in every context). The reference is
// analytic: every pixel centre is cast as a ray through the same camera, in double precision,
// against the very triangles drawn (spheres 1, 10, 100 and 1000 units from the camera at the
// world origin), giving the true position and the interpolated vertex normal.
// Cost: the lighting pass's GPU time (timer queries) in the deferred + SSAO frame of the
// primitives scene (the scene docs/gbuffer.md timed), layouts interleaved run by run; the
// G-buffer, SSAO and blur passes and the frame are kept as parameters. The same frames give
// the SSAO picture's agreement with the wide layout's (docs/gbuffer.md claims 1/255).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "ReportRender.h"
#include "assets/Primitives.h"
#include "platform/gl.h"
#include "scene/MeshRenderer.h"
#include "render/Shader.h"
#include "scene/Camera.h"
#include "scene/Light.h"
#include "scene/Mesh.h"
#include "builders/BuiltinScenes.h"

namespace td::report {
namespace {

struct LayoutCase {
  const char* label;
  GBufferLayout layout;
  std::vector<std::string> disabled;  // extensions treated as absent: forces the fallbacks
  const char* expectedPosition;       // the position target that should result ("" compact)
};

const std::vector<LayoutCase>& layoutCases() {
  static const std::vector<LayoutCase> cases = {
      {"wide-f32", GBufferLayout::Wide, {}, "RGBA32F"},
      {"wide-f16", GBufferLayout::Wide, {"EXT_color_buffer_float"}, "RGBA16F"},
      {"wide-bits", GBufferLayout::Wide, {"EXT_color_buffer_float", "EXT_color_buffer_half_float"}, "RGBA32UI"},
      {"compact", GBufferLayout::Compact, {}, ""},
  };
  return cases;
}

// ---- The analytic scene: one sphere per screen quadrant, each at its own distance ----------

constexpr double kDistances[] = {1, 10, 100, 1000};
constexpr int kSpheres = 4;
// Sphere radius as a share of its distance: its disc fits its quadrant of a 45-degree view.
// Every hit lies between 0.84 and 1.0 times the sphere's distance from the origin.
constexpr float kRadiusShare = 0.16f;

struct WorldTriangle {
  glm::dvec3 p[3], n[3];
};

// The triangles drawn, in world space and double precision, per sphere.
using WorldMeshes = std::vector<std::vector<WorldTriangle>>;

glm::vec3 quadrantDirection(int k, float aspect, float fovDegrees) {
  const float tanV = std::tan(glm::radians(fovDegrees) * 0.5f), tanH = tanV * aspect;
  const float sx = (k % 2 == 0) ? -0.5f : 0.5f, sy = (k < 2) ? 0.5f : -0.5f;
  return glm::normalize(glm::vec3(sx * tanH, sy * tanV, -1.0f));
}

// The camera stays at the origin and the rig turns: each view sees the hemisphere of normals
// facing it, so the six together cover every direction (the octahedral folds face -Z) and
// every sign pattern of the position components.
struct View {
  glm::vec3 forward, up;
};
const View kViews[] = {{{0, 0, -1}, {0, 1, 0}}, {{0, 0, 1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 1, 0}},
                       {{1, 0, 0}, {0, 1, 0}},  {{0, -1, 0}, {0, 0, -1}}, {{0, 1, 0}, {0, 0, 1}}};
constexpr int kViewCount = int(sizeof kViews / sizeof kViews[0]);

struct SphereRig {
  GameObject* camera = nullptr;
  GameObject* spheres[kSpheres] = {};
  MeshShape shapes[kSpheres];
};

void buildSpheres(Engine& e, SphereRig& rig) {
  Scene& s = e.scene();
  s.background = glm::vec3(0.0f);
  rig.camera = &s.createObject("camera");
  rig.camera->addComponent<Camera>();
  for (int k = 0; k < kSpheres; ++k) {
    rig.shapes[k] = primitives::uvSphere(kRadiusShare * float(kDistances[k]), 96, 48);
    GameObject& o = s.createObject("sphere");
    o.addComponent<Mesh>()->setData(primitives::single(rig.shapes[k]));
    o.addComponent<MeshRenderer>()->setMaterial(Material::phong(glm::vec3(0.7f), glm::vec3(0.5f), 32.0f));
    rig.spheres[k] = &o;
  }
  GameObject& sun = s.createObject("sun");
  sun.addComponent<Light>();
  sun.transform().lookAt({-0.4f, -0.6f, -1.0f});
}

// Turns the camera (at the origin) to `view` and puts sphere k d_k units away in the middle
// of its quadrant of the picture.
void placeRig(Engine& e, SphereRig& rig, const View& view) {
  Scene& s = e.scene();
  Camera& cam = *rig.camera->getComponent<Camera>();
  rig.camera->transform().setPosition(0, 0, 0);
  rig.camera->transform().lookAt(view.forward, view.up);
  const glm::mat3 turn(rig.camera->transform().worldMatrix());
  const float aspect = float(e.context()->width()) / float(e.context()->height());
  for (int k = 0; k < kSpheres; ++k)
    rig.spheres[k]->transform().setPosition(turn * quadrantDirection(k, aspect, cam.fieldOfView()) *
                                            float(kDistances[k]));
  // The engine's own clip planes for a scene (far past the farthest corner, near = far/10^4):
  // the compact layout's depth precision depends on them.
  fitClipPlanes(s, sceneBounds(s));
}

// What the vertex shader computes in float32 (td_model * position), here in double.
WorldMeshes worldTriangles(const SphereRig& rig) {
  WorldMeshes world(kSpheres);
  for (int k = 0; k < kSpheres; ++k) {
    const MeshShape& shape = rig.shapes[k];
    const glm::dmat4 model(rig.spheres[k]->transform().worldMatrix());
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(model)));
    for (size_t i = 0; i + 2 < shape.indices.size(); i += 3) {
      WorldTriangle t;
      for (int c = 0; c < 3; ++c) {
        const Vertex& v = shape.vertices[shape.indices[i + c]];
        t.p[c] = glm::dvec3(model * glm::dvec4(glm::dvec3(v.position), 1.0));
        t.n[c] = normalMatrix * glm::dvec3(v.normal);
      }
      world[k].push_back(t);
    }
  }
  return world;
}

// ---- The reference: each pixel centre cast through the camera -------------------------------

struct ReferenceHit {
  int sphere = -1;  // -1: background
  double t = 0;
  glm::dvec3 position{0.0}, normal{0.0};
};

// Every pixel centre as a ray (near point to far point through the inverse view-projection),
// against every triangle whose screen box contains it (Moeller-Trumbore); the nearest hit wins.
std::vector<ReferenceHit> castPixelCentres(const WorldMeshes& world, const glm::dmat4& viewProjection,
                                           int w, int h) {
  const glm::dmat4 inverse = glm::inverse(viewProjection);
  auto unproject = [&](double x, double y, double z) {
    const glm::dvec4 p = inverse * glm::dvec4(x, y, z, 1.0);
    return glm::dvec3(p) / p.w;
  };
  std::vector<ReferenceHit> hits(size_t(w) * h);
  for (int k = 0; k < int(world.size()); ++k) {
    for (const WorldTriangle& tri : world[k]) {
      double minX = 1e30, maxX = -1e30, minY = 1e30, maxY = -1e30;
      bool behind = false;
      for (const glm::dvec3& p : tri.p) {
        const glm::dvec4 c = viewProjection * glm::dvec4(p, 1.0);
        if (c.w <= 0) behind = true;
        const double sx = (c.x / c.w * 0.5 + 0.5) * w, sy = (c.y / c.w * 0.5 + 0.5) * h;
        minX = std::min(minX, sx), maxX = std::max(maxX, sx);
        minY = std::min(minY, sy), maxY = std::max(maxY, sy);
      }
      if (behind) continue;  // never in this scene: every sphere is in front of the camera
      const int x0 = std::max(0, int(std::ceil(minX - 0.5))), x1 = std::min(w - 1, int(std::floor(maxX - 0.5)));
      const int y0 = std::max(0, int(std::ceil(minY - 0.5))), y1 = std::min(h - 1, int(std::floor(maxY - 0.5)));
      const glm::dvec3 e1 = tri.p[1] - tri.p[0], e2 = tri.p[2] - tri.p[0];
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          const double nx = (x + 0.5) / w * 2.0 - 1.0, ny = (y + 0.5) / h * 2.0 - 1.0;
          const glm::dvec3 origin = unproject(nx, ny, -1.0);
          const glm::dvec3 dir = unproject(nx, ny, 1.0) - origin;
          const glm::dvec3 pv = glm::cross(dir, e2);
          const double det = glm::dot(e1, pv);
          if (std::abs(det) < 1e-300) continue;
          const glm::dvec3 tv = origin - tri.p[0];
          const double u = glm::dot(tv, pv) / det;
          const glm::dvec3 qv = glm::cross(tv, e1);
          const double v = glm::dot(dir, qv) / det;
          const double t = glm::dot(e2, qv) / det;
          if (u < 0 || v < 0 || u + v > 1 || t <= 0) continue;
          ReferenceHit& hit = hits[size_t(y) * w + x];
          if (hit.sphere >= 0 && hit.t <= t) continue;
          hit.sphere = k;
          hit.t = t;
          hit.position = origin + t * dir;
          hit.normal = glm::normalize((1 - u - v) * tri.n[0] + u * tri.n[1] + v * tri.n[2]);
        }
      }
    }
  }
  return hits;
}

// ---- The probe: the G-buffer decoded by the shaders' own code --------------------------------

const char* kProbeFragment = R"(
#include "common.glsl"
// gbuffer.glsl for td_octDecode: without TD_GBUFFER it also declares o_color (location 0), unused.
#include "gbuffer.glsl"
#include "gbuffer_read.glsl"
layout(location = 1) out highp uvec4 o_probePosition;  // world xyz as float bits, w: the model
layout(location = 2) out highp uvec4 o_probeNormal;    // the decoded normal as float bits
void main() {
  TdGSample g = td_readGBuffer(ivec2(gl_FragCoord.xy));
  o_probePosition = uvec4(floatBitsToUint(g.position.xyz), g.model);
  o_probeNormal = uvec4(floatBitsToUint(g.normal), 0u);
}
)";

struct DecodedGBuffer {
  int width = 0, height = 0;
  std::vector<glm::vec3> position, normal;
  std::vector<bool> surface;  // something was drawn there (model != background)
};

bool readText(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  out = s.str();
  return true;
}

// Runs after a deferred frame (Engine::frameRendered): the G-buffer targets still hold it.
bool decodeGBuffer(Engine& e, DecodedGBuffer& out, std::string& error) {
  SceneRenderer& r = *e.renderer();
  const int w = e.context()->width(), h = e.context()->height();
  const std::vector<std::string> defines = r.gbufferReadDefines();
  const bool compact = std::find(defines.begin(), defines.end(), "TD_GBUFFER_COMPACT") != defines.end();
  std::string vertex;
  if (!readText(r.shaders().directory() + "/fullscreen.vert", vertex)) {
    error = "gbuffer probe: cannot read " + r.shaders().directory() + "/fullscreen.vert";
    return false;
  }
  std::unique_ptr<Shader> probe = Shader::fromSources(e.context()->capabilities().api, "gbuffer_probe", vertex,
                                                      kProbeFragment, defines, error, r.shaders().directory());
  if (!probe) return false;
  const unsigned packed = r.graphTexture("gbuffer.packed");
  const unsigned position = r.graphTexture(compact ? "gbuffer.depth" : "gbuffer.position");
  if (!packed || !position) {
    error = "gbuffer probe: the frame left no G-buffer";
    return false;
  }
  GLint previousFramebuffer = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previousFramebuffer);
  GLuint targets[2] = {0, 0}, fbo = 0, vao = 0;
  glGenTextures(2, targets);
  for (GLuint t : targets) {
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32UI, w, h, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  }
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, targets[0], 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_TEXTURE_2D, targets[1], 0);
  const GLenum buffers[3] = {GL_NONE, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  glDrawBuffers(3, buffers);
  bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  if (ok) {
    glViewport(0, 0, w, h);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glUseProgram(probe->program());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, packed);
    glUniform1i(probe->uniform("td_gbufferPacked"), 0);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, position);
    glUniform1i(probe->uniform(compact ? "td_gbufferDepth" : "td_gbufferPosition"), 1);
    glActiveTexture(GL_TEXTURE0);
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    std::vector<uint32_t> bits[2];
    for (int i = 0; i < 2; ++i) {
      bits[i].resize(size_t(w) * h * 4);
      glReadBuffer(GLenum(GL_COLOR_ATTACHMENT1 + i));
      glReadPixels(0, 0, w, h, GL_RGBA_INTEGER, GL_UNSIGNED_INT, bits[i].data());
    }
    auto asFloat = [](uint32_t u) {
      float f;
      std::memcpy(&f, &u, sizeof f);
      return f;
    };
    out.width = w, out.height = h;
    out.position.resize(size_t(w) * h);
    out.normal.resize(size_t(w) * h);
    out.surface.resize(size_t(w) * h);
    for (size_t p = 0; p < size_t(w) * h; ++p) {
      const uint32_t* a = &bits[0][p * 4];
      const uint32_t* b = &bits[1][p * 4];
      out.position[p] = {asFloat(a[0]), asFloat(a[1]), asFloat(a[2])};
      out.normal[p] = {asFloat(b[0]), asFloat(b[1]), asFloat(b[2])};
      out.surface[p] = a[3] != 0;  // TD_MODEL_BACKGROUND is 0
    }
  }
  glUseProgram(0);
  glEnable(GL_DEPTH_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previousFramebuffer));
  if (vao) glDeleteVertexArrays(1, &vao);
  glDeleteFramebuffers(1, &fbo);
  glDeleteTextures(2, targets);
  const GLenum glError = glGetError();
  if (!ok || glError != GL_NO_ERROR) {
    error = ok ? "gbuffer probe: GL error " + std::to_string(glError) : "gbuffer probe: framebuffer incomplete";
    return false;
  }
  return true;
}

// ---- Accuracy: decoded against the reference -----------------------------------------------

struct Accuracy {
  double normalMax = 0, normalP99 = 0;
  double relative[kSpheres] = {}, absolute[kSpheres] = {};
  std::vector<double> normalErrors;
  long pixels = 0;          // interior pixels compared
  long coverageMisses = 0;  // interior pixels where the G-buffer holds no surface
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const size_t i = std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + long(i), v.end());
  return v[i];
}

// Adds one view's pixels. Only pixels whose eight neighbours hit the same sphere count: at a
// silhouette the rasteriser's snapped vertices and the exact ray may disagree on coverage,
// which no layout causes.
void compare(const DecodedGBuffer& g, const std::vector<ReferenceHit>& ref, Accuracy& a) {
  const int w = g.width, h = g.height;
  for (int y = 1; y + 1 < h; ++y) {
    for (int x = 1; x + 1 < w; ++x) {
      const ReferenceHit& r = ref[size_t(y) * w + x];
      if (r.sphere < 0) continue;
      bool interior = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) interior = interior && ref[size_t(y + dy) * w + x + dx].sphere == r.sphere;
      if (!interior) continue;
      const size_t p = size_t(y) * w + x;
      ++a.pixels;
      if (!g.surface[p]) {
        ++a.coverageMisses;
        continue;
      }
      const glm::dvec3 n = glm::normalize(glm::dvec3(g.normal[p]));
      // atan2 of |cross| and dot keeps thousandths of a degree exact where acos(dot) would not.
      const double degrees = std::atan2(glm::length(glm::cross(n, r.normal)), glm::dot(n, r.normal)) * 180.0 / M_PI;
      a.normalErrors.push_back(degrees);
      a.normalMax = std::max(a.normalMax, degrees);
      const double err = glm::length(glm::dvec3(g.position[p]) - r.position);
      a.absolute[r.sphere] = std::max(a.absolute[r.sphere], err);
      a.relative[r.sphere] = std::max(a.relative[r.sphere], err / glm::length(r.position));
    }
  }
}

EngineOptions optionsFor(const LayoutCase& c, RenderPath path, VisMode vis) {
  EngineOptions o = RenderJob{}.options;  // post AA off, as every section's
  o.renderPath = path;
  o.visMode = vis;
  o.gbufferLayout = c.layout;
  o.context.disabledExtensions = c.disabled;
  return o;
}

// One frame per view after the warm-up; each is decoded and compared as it is drawn.
bool measureAccuracy(const RunSettings& run, const LayoutCase& c, Accuracy& out, FrameStats& stats,
                     std::string& error) {
  RenderJob job;
  job.options = optionsFor(c, RenderPath::Deferred, VisMode::Lit);
  SphereRig rig;
  std::string probeError;
  int decodedViews = 0;
  out = Accuracy{};
  auto viewOf = [](int frame) { return std::clamp(frame - kWarmupFrames, 0, kViewCount - 1); };
  job.build = [&](Engine& e, std::string&) {
    buildSpheres(e, rig);
    placeRig(e, rig, kViews[0]);
    return true;
  };
  job.beforeFrame = [&](Engine& e, int frame) { placeRig(e, rig, kViews[viewOf(frame)]); };
  job.afterFrame = [&](Engine& e, int frame) {
    if (frame < kWarmupFrames || !probeError.empty()) return;
    DecodedGBuffer decoded;
    if (!decodeGBuffer(e, decoded, probeError)) return;
    const Camera& cam = *e.scene().currentCamera();
    const glm::dmat4 viewProjection = glm::dmat4(cam.projectionMatrix()) * glm::dmat4(cam.viewMatrix());
    compare(decoded, castPixelCentres(worldTriangles(rig), viewProjection, decoded.width, decoded.height), out);
    ++decodedViews;
  };
  RenderResult res;
  if (!renderJob(run, job, kViewCount, res, error)) return false;
  if (!probeError.empty() || decodedViews != kViewCount) {
    error = c.label + std::string(": ") + (probeError.empty() ? "not every view was decoded" : probeError);
    return false;
  }
  out.normalP99 = percentile(out.normalErrors, 0.99);
  out.normalErrors.clear();
  stats = res.last;
  return true;
}

// ---- Cost and the SSAO picture ---------------------------------------------------------------

struct Agreement {
  int maxChannel = 0;      // in 8-bit steps
  double differing = 0;    // share of pixels with any channel different
};

Agreement agreement(const Image& a, const Image& b) {
  Agreement r;
  long differing = 0, pixels = 0;
  for (size_t i = 0; i + 3 < a.pixels.size() && i + 3 < b.pixels.size(); i += 4) {
    ++pixels;
    int worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(a.pixels[i + c]) - int(b.pixels[i + c])));
    differing += worst > 0;
    r.maxChannel = std::max(r.maxChannel, worst);
  }
  r.differing = pixels ? double(differing) / double(pixels) : 0.0;
  return r;
}

bool buildPrimitives(Engine& e, std::string& error) { return buildBuiltinScene("primitives", e.scene(), error); }

std::string positionTarget(const FrameStats& f) {
  for (const RenderTargetStat& t : f.renderTargets)
    if (t.name == "gbuffer.position") return t.format;
  return "none (from gbuffer.depth)";
}

bool measureGBuffer(const RunSettings& run, Section& s, std::string& error) {
  s.title = "G-buffer layouts";
  s.question = "How much position and normal precision does each G-buffer layout keep, and what does "
               "reading it cost the lighting pass?";
  s.workload = "error: four spheres (radius 0.16 d) at d = 1, 10, 100, 1000 units from the camera at the world "
               "origin, one per quadrant, seen in six directions (+-X, +-Y, +-Z), deferred, " +
               std::to_string(run.width) + "x" + std::to_string(run.height) +
               ", every interior pixel against a double-precision ray cast of its centre; cost and SSAO agreement: "
               "the primitives scene, deferred + SSAO, same size";
  s.cost = "GPU time of the lighting pass (timer queries; CPU submission time where the context has none) in "
           "the deferred + SSAO frame, median over interleaved runs, ms";
  // Position, not normals, is where the layouts part: every layout's normal is within 0.03
  // degrees (5e-4 rad: N.L moves by a tenth of an 8-bit step), while position precision drops
  // with the format (11-bit mantissas) or with depth (24 bits, ~1/z). 100 units is a
  // street-to-skyline distance in the city: the compact layout's depth error has grown with
  // distance there, and the half-float error is the same share at every distance.
  s.metric = "pos_rel_100";
  s.metricText = "largest position error of surfaces ~100 units away, as a fraction of their distance";
  // The knee keeps lighting within one 8-bit step (1/255, linear). A relative position error e
  // turns the directions to the eye and to lights at comparable distances by up to e radians:
  // N.L moves by at most e, and a Blinn-Phong lobe pow(N.H, s) by at most e times its
  // steepest slope, sqrt(s) (1 - 1/s)^((s-1)/2), with s = 64, the glossiest built-in material.
  const double shininess = 64.0;
  const double slope = std::sqrt(shininess) * std::pow(1.0 - 1.0 / shininess, (shininess - 1.0) / 2.0);
  s.knee.kind = "absolute";
  s.knee.bound = 1.0 / (255.0 * std::max(1.0, slope));
  const EngineOptions defaults;
  for (const LayoutCase& c : layoutCases())
    if (c.layout == defaults.gbufferLayout && c.disabled.empty()) s.defaultLabel = c.label;
  s.defaultReason = "wide-bits keeps the same 32-bit positions (the same error) as raw bits in an integer "
                    "target, the fallback for contexts whose float targets do not render; where they do, "
                    "float positions are the format every GPU renders natively, and llvmpipe's timings alone "
                    "do not justify trading it for bit casts in every G-buffer read";

  // A fallback this context cannot be forced into (desktop GL lists no
  // EXT_color_buffer_half_float, so disabling float targets there goes straight to RGBA32UI)
  // would only repeat another point under a wrong name: it is left out, with a note.
  std::vector<LayoutCase> cases;
  std::vector<Accuracy> accuracy;
  for (const LayoutCase& c : layoutCases()) {
    Accuracy a;
    FrameStats stats;
    if (!measureAccuracy(run, c, a, stats, error)) return false;
    const std::string got = positionTarget(stats);
    if (*c.expectedPosition && got != c.expectedPosition) {
      s.notes.push_back(std::string(c.label) + " is left out: with " + c.disabled.back() +
                        " disabled this context chose a " + got + " position target, not " + c.expectedPosition +
                        " (platform/Capabilities.cpp's fallback chain).");
      continue;
    }
    cases.push_back(c);
    accuracy.push_back(std::move(a));
  }

  // Timed SSAO frames, interleaved; the last run's picture is compared with the first case's
  // (wide-f32, the most precise layout).
  std::vector<std::vector<RenderResult>> timed(cases.size());
  if (!interleave(run.runs, cases.size(), [&](size_t i, int) {
        RenderJob job;
        job.options = optionsFor(cases[i], RenderPath::DeferredSsao, VisMode::Lit);
        job.build = buildPrimitives;
        RenderResult res;
        if (!renderJob(run, job, run.frames, res, error)) return false;
        timed[i].push_back(std::move(res));
        return true;
      }))
    return false;
  // The AO alone (the ao view), once per layout.
  std::vector<Image> aoViews(cases.size());
  for (size_t i = 0; i < cases.size(); ++i) {
    RenderJob job;
    job.options = optionsFor(cases[i], RenderPath::DeferredSsao, VisMode::Ao);
    job.build = buildPrimitives;
    RenderResult res;
    if (!renderJob(run, job, 1, res, error)) return false;
    aoViews[i] = std::move(res.picture);
  }

  Curve relative{"position error against distance", "distance from the camera at the origin (units)",
                 "largest error / distance", true, true, {}};
  Curve absolute{"absolute position error against distance", "distance from the camera at the origin (units)",
                 "largest error (units)", true, true, {}};
  bool cpuTimed = false;
  for (size_t i = 0; i < cases.size(); ++i) {
    const LayoutCase& c = cases[i];
    const Accuracy& a = accuracy[i];
    const FrameStats& last = timed[i].back().last;
    const Agreement lit = agreement(timed[0].back().picture, timed[i].back().picture);
    const Agreement ao = agreement(aoViews[0], aoViews[i]);
    bool gpu = false;
    for (const PassTime& t : last.passTimes) gpu = gpu || (t.pass == "lighting" && t.gpu);
    cpuTimed = cpuTimed || !gpu;
    std::string disabled;
    for (const std::string& d : c.disabled) disabled += (disabled.empty() ? "" : ",") + d;
    Point p;
    p.label = c.label;
    p.params = {{"bytes_per_pixel", double(last.gbufferBytesPerPixel)},
                {"gbuffer_ms", passMs(timed[i], "gbuffer")},
                {"ssao_ms", passMs(timed[i], "ssao")},
                {"ssao_blur_ms", passMs(timed[i], "ssao-blur-x") + passMs(timed[i], "ssao-blur-y")},
                {"frame_ms", frameMs(timed[i])},
                {"pixels_compared", double(a.pixels)}};
    p.textParams = {{"layout", gbufferLayoutName(c.layout)},
                    {"position_target", positionTarget(last)},
                    {"disabled_extensions", disabled.empty() ? "none" : disabled},
                    {"timing", gpu ? "gpu" : "cpu"}};
    p.error = {{"normal_max_deg", a.normalMax}, {"normal_p99_deg", a.normalP99}};
    for (int k = 0; k < kSpheres; ++k) {
      const std::string d = std::to_string(int(kDistances[k]));
      p.error.push_back({"pos_rel_" + d, a.relative[k]});
    }
    for (int k = 0; k < kSpheres; ++k) {
      const std::string d = std::to_string(int(kDistances[k]));
      p.error.push_back({"pos_abs_" + d, a.absolute[k]});
    }
    p.error.push_back({"ssao_lit_max_8bit", double(lit.maxChannel)});
    p.error.push_back({"ssao_lit_differing", lit.differing});
    p.error.push_back({"ssao_ao_max_8bit", double(ao.maxChannel)});
    p.error.push_back({"ssao_ao_differing", ao.differing});
    p.ms = passMs(timed[i], "lighting");
    s.points.push_back(p);

    Curve::Series rel{c.label, {}, {}}, abs{c.label, {}, {}};
    for (int k = 0; k < kSpheres; ++k) {
      rel.x.push_back(kDistances[k]), rel.y.push_back(a.relative[k]);
      abs.x.push_back(kDistances[k]), abs.y.push_back(a.absolute[k]);
    }
    relative.series.push_back(rel);
    absolute.series.push_back(abs);

    if (a.coverageMisses > 0)
      s.notes.push_back(std::string(c.label) + ": " + std::to_string(a.coverageMisses) +
                        " interior pixels hold no surface in the G-buffer.");
  }
  s.curves = {relative, absolute};
  for (size_t i = 0; i < cases.size(); ++i) {
    const Point& p = s.points[i];
    const Accuracy& a = accuracy[i];
    const double metric = a.relative[2], worst = *std::max_element(a.relative, a.relative + kSpheres);
    char line[320];
    if (std::abs(metric - s.knee.bound) < 0.02 * s.knee.bound) {
      std::snprintf(line, sizeof line,
                    "%s's pos_rel_100 (%.4g) lies within 2%% of the knee's bound (%.4g); its largest relative "
                    "error at any distance is %.4g.",
                    p.label.c_str(), metric, s.knee.bound, worst);
      s.notes.push_back(line);
    }
    // Round to nearest keeps each half-float component within 2^-11 of itself; beyond that the
    // conversion into the RGBA16F target truncates (2^-10).
    if (positionTarget(timed[i].back().last) == "RGBA16F" && worst > std::ldexp(1.0, -11) * 1.01) {
      std::snprintf(line, sizeof line,
                    "%s: the largest relative error, %.4g, exceeds the 2^-11 (%.4g) that rounding to nearest "
                    "allows: this driver's conversion into RGBA16F does not round to nearest (truncation "
                    "allows 2^-10 = %.4g).",
                    p.label.c_str(), worst, std::ldexp(1.0, -11), std::ldexp(1.0, -10));
      s.notes.push_back(line);
    }
  }
  // No checks: the layouts are not an ordered parameter, and error grows with distance by design.
  s.notes.push_back("Errors are of what the lighting pass reads (gbuffer_read.glsl run by a probe pass, read back "
                    "as float bits) against the true surface; the camera is at the world origin, so distance from "
                    "the origin and from the camera coincide. RGBA16F error scales with distance from the world "
                    "origin, the compact layout's with distance from the camera (and the near plane, here the "
                    "engine's far/10000).");
  s.notes.push_back("ssao_*: the deferred + SSAO picture of the primitives scene (lit, and the ao view) against "
                    "wide-f32's, in 8-bit steps and the share of pixels that differ; docs/gbuffer.md's claim "
                    "and Ssao.CompactLayoutAgreesWithTheWideLayout's tolerance can be read from them.");
  if (cpuTimed)
    s.notes.push_back("This context has no GPU timer queries: pass times are CPU submission times, not GPU work.");
  return true;
}

const bool registered = registerSection("gbuffer", measureGBuffer);

}  // namespace
}  // namespace td::report
