// filtering: how the city's texture atlas is filtered. Two measures, on the GPU through both
// APIs:
// (1) bleeding across atlas tiles per mip level: the engine's texture (Texture::upload: its
//     mip chain and sampler state) sampled with textureLod at the places a city face samples,
//     against the exact area average of the tile's own texels over the same footprint (CPU);
//     and the share of the filter's weight that comes from outside the tile (the tile black,
//     everything else white). A curve per level; no knob.
// (2) anisotropic filtering (EngineOptions::textureAnisotropy) off/2/4/8/16: a cobbled street
//     of atlas faces seen from eye height, against the same view rendered at 4x the size with
//     the most anisotropy the context has and box-filtered down in linear light. The points.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ReportRender.h"
#include "citygen/city/Atlas.h"
#include "citygen/city/Blocks.h"
#include "citygen/city/Random.h"
#include "platform/gl.h"
#include "render/Material.h"
#include "scene/MeshRenderer.h"
#include "render/Shader.h"
#include "scene/Camera.h"
#include "scene/Mesh.h"
#include "builders/BuiltinScenes.h"

namespace td::report {
namespace {

double decodeSrgb(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double encodeSrgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

// ---- (1) bleeding per mip level ----------------------------------------------------------

constexpr int kSamplesPerSide = 32;  // sample positions per tile side
constexpr int kLevels = 9;           // 256 x 256 down to 1 x 1
static_assert(city::kAtlasPixels == 1 << (kLevels - 1), "the atlas is 256 texels square");

// Where a city face samples: tile `t`'s texels inset by half a texel (ObjWriter's UVs), on an
// even grid; GL texel coordinates (v up, image row 0 at the top, as Texture uploads it).
glm::dvec2 samplePosition(int tile, int i, int j) {
  const int c = tile % city::kAtlasTiles, r = tile / city::kAtlasTiles;
  const double inset = 0.5, span = city::kTilePixels - 2 * inset;
  return {city::kTilePixels * c + inset + span * (i + 0.5) / kSamplesPerSide,
          city::kAtlasPixels - city::kTilePixels * (r + 1) + inset +
              span * (j + 0.5) / kSamplesPerSide};
}

// The same positions in the probe shader: one fragment per (tile, sample i) across and
// (level, sample j) up.
const char* kProbeVertex = R"(
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";
const char* kProbeFragment = R"(
uniform sampler2D atlas;
out vec4 o_sample;
void main() {
  ivec2 f = ivec2(gl_FragCoord.xy);
  int tile = f.x / TD_SAMPLES, i = f.x % TD_SAMPLES, level = f.y / TD_SAMPLES, j = f.y % TD_SAMPLES;
  float span = float(TD_TILE) - 1.0;
  vec2 corner = vec2(TD_TILE * (tile % TD_TILES), TD_ATLAS - TD_TILE * (tile / TD_TILES + 1));
  vec2 texel = corner + 0.5 + span * (vec2(i, j) + 0.5) / float(TD_SAMPLES);
  o_sample = textureLod(atlas, texel / float(TD_ATLAS), float(level));
}
)";

// The exact average of tile `t`'s texels (linear RGB) over a square footprint of `size` texels
// centred at `p`, clipped to the tile: what the face would show if its tile stood alone.
glm::dvec3 tileAlone(const std::vector<glm::dvec3>& linear, int tile, glm::dvec2 p, double size) {
  const int c = tile % city::kAtlasTiles, r = tile / city::kAtlasTiles;
  const double tx0 = city::kTilePixels * c, ty0 = city::kAtlasPixels - city::kTilePixels * (r + 1);
  const double x0 = std::max(tx0, p.x - size / 2),
               x1 = std::min(tx0 + city::kTilePixels, p.x + size / 2);
  const double y0 = std::max(ty0, p.y - size / 2),
               y1 = std::min(ty0 + city::kTilePixels, p.y + size / 2);
  glm::dvec3 sum(0.0);
  double area = 0;
  for (int gy = int(std::floor(y0)); gy < int(std::ceil(y1)); ++gy) {
    const double h = std::min(y1, gy + 1.0) - std::max(y0, double(gy));
    for (int gx = int(std::floor(x0)); gx < int(std::ceil(x1)); ++gx) {
      const double w = (std::min(x1, gx + 1.0) - std::max(x0, double(gx))) * h;
      const int imageRow = city::kAtlasPixels - 1 - gy;
      sum += w * linear[size_t(imageRow) * city::kAtlasPixels + gx];
      area += w;
    }
  }
  return sum / area;
}

struct Bleeding {
  std::vector<double> errorMean, errorMax;  // per level: 8-bit sRGB steps
  std::vector<double> leakMean, leakMax;    // per level: weight from outside the tile
  bool anisotropyAvailable = false;
  float anisotropyLimit = 1;
  std::string renderer;  // GL_RENDERER: the anisotropic filter is the driver's own
};

// One probe draw of `texture` into the bound float target, read back.
bool probe(const Texture& texture, const Shader& program, int width, int height,
           std::vector<float>& out) {
  texture.bind(0);
  glUseProgram(program.program());
  glUniform1i(program.uniform("atlas"), 0);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  out.assign(size_t(width) * height * 4, 0.0f);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, out.data());
  return glGetError() == GL_NO_ERROR;
}

bool measureBleeding(Engine& e, Bleeding& b, std::string& error) {
  const platform::Capabilities& caps = e.context()->capabilities();
  b.anisotropyAvailable = caps.textureFilterAnisotropic.available;
  b.anisotropyLimit = caps.limits.maxTextureAnisotropy;
  b.renderer = caps.renderer;
  if (!caps.colorBufferFloat.available) {
    error = "no float colour targets here (" + caps.colorBufferFloat.reason + ")";
    return false;
  }
  const int tiles = city::kTileCount;
  const int width = tiles * kSamplesPerSide, height = kLevels * kSamplesPerSide;
  const std::vector<std::string> defines = {"TD_SAMPLES=" + std::to_string(kSamplesPerSide),
                                            "TD_TILE=" + std::to_string(city::kTilePixels),
                                            "TD_TILES=" + std::to_string(city::kAtlasTiles),
                                            "TD_ATLAS=" + std::to_string(city::kAtlasPixels)};
  auto program = Shader::fromSources(caps.api, "filtering-probe", kProbeVertex, kProbeFragment,
                                     defines, error);
  if (!program) return false;

  GLint previousFramebuffer = 0, previousViewport[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previousFramebuffer);
  glGetIntegerv(GL_VIEWPORT, previousViewport);
  GLuint target = 0, framebuffer = 0, vao = 0;
  glGenRenderbuffers(1, &target);
  glBindRenderbuffer(GL_RENDERBUFFER, target);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width, height);
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, target);
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glViewport(0, 0, width, height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);

  const Image atlas = city::drawAtlas();
  std::vector<glm::dvec3> linear(size_t(city::kAtlasPixels) * city::kAtlasPixels);
  for (size_t k = 0; k < linear.size(); ++k)
    for (int ch = 0; ch < 3; ++ch) linear[k][ch] = decodeSrgb(atlas.pixels[k * 4 + ch] / 255.0);

  const auto memory = std::make_shared<GpuMemory>();  // the textures below account into it
  bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  std::vector<float> sampled, leaked(size_t(width) * height * 4, 0.0f);
  b.errorMean.assign(kLevels, 0.0), b.errorMax.assign(kLevels, 0.0);
  b.leakMean.assign(kLevels, 0.0), b.leakMax.assign(kLevels, 0.0);
  {
    Texture engineAtlas(atlas, "city_atlas");  // sRGB, as the city's material loads it
    ok = ok && engineAtlas.upload(caps, memory, error) &&
         probe(engineAtlas, *program, width, height, sampled);
  }
  for (int t = 0; ok && t < tiles; ++t) {
    // Linear data, so the weights survive the mip chain's averaging unchanged.
    Image marked = atlas;
    for (size_t k = 0; k < linear.size(); ++k) {
      const int px = int(k % city::kAtlasPixels), py = int(k / city::kAtlasPixels);
      const bool inside =
          (py / city::kTilePixels) * city::kAtlasTiles + px / city::kTilePixels == t;
      for (int ch = 0; ch < 4; ++ch) marked.pixels[k * 4 + ch] = inside && ch < 3 ? 0 : 255;
    }
    Texture leak(std::move(marked), "leak", ColorSpace::Linear);
    std::vector<float> one;
    ok = leak.upload(caps, memory, error) && probe(leak, *program, width, height, one);
    if (!ok) break;
    for (int y = 0; y < height; ++y)  // keep this tile's columns
      for (int x = t * kSamplesPerSide; x < (t + 1) * kSamplesPerSide; ++x)
        for (int ch = 0; ch < 4; ++ch)
          leaked[(size_t(y) * width + x) * 4 + ch] = one[(size_t(y) * width + x) * 4 + ch];
  }
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previousFramebuffer));
  glViewport(previousViewport[0], previousViewport[1], previousViewport[2], previousViewport[3]);
  glBindVertexArray(0);
  glUseProgram(0);
  glEnable(GL_DEPTH_TEST);
  glDeleteVertexArrays(1, &vao);
  glDeleteFramebuffers(1, &framebuffer);
  glDeleteRenderbuffers(1, &target);
  if (!ok) {
    if (error.empty()) error = "the filtering probe failed (GL error or incomplete target)";
    return false;
  }

  for (int level = 0; level < kLevels; ++level) {
    double errorSum = 0, leakSum = 0;
    long samples = 0;
    for (int t = 0; t < tiles; ++t) {
      for (int j = 0; j < kSamplesPerSide; ++j) {
        for (int i = 0; i < kSamplesPerSide; ++i) {
          const size_t k =
              (size_t(level * kSamplesPerSide + j) * width + t * kSamplesPerSide + i) * 4;
          const glm::dvec3 ref =
              tileAlone(linear, t, samplePosition(t, i, j), std::ldexp(1.0, level));
          double diff = 0, leak = 0;
          for (int ch = 0; ch < 3; ++ch) {
            diff += std::abs(encodeSrgb(sampled[k + ch]) - encodeSrgb(ref[ch])) * 255.0 / 3.0;
            leak += leaked[k + ch] / 3.0;
          }
          errorSum += diff, leakSum += leak, ++samples;
          b.errorMax[size_t(level)] = std::max(b.errorMax[size_t(level)], diff);
          b.leakMax[size_t(level)] = std::max(b.leakMax[size_t(level)], leak);
        }
      }
    }
    b.errorMean[size_t(level)] = errorSum / double(samples);
    b.leakMean[size_t(level)] = leakSum / double(samples);
  }
  return true;
}

// ---- (2) anisotropic filtering on a grazing street ---------------------------------------

constexpr int kGroundHalfWidth = 64, kGroundLength = 128;  // cells of one unit
constexpr float kEyeHeight = 1.7f, kPitchDegrees = 10.0f, kFovDegrees = 45.0f;
constexpr int kReferenceScale = 4;
constexpr double kFarDistance = 30;  // "far": ground seen at under 3.3 degrees
// Timed frames per run of the street: llvmpipe's anisotropic filter takes about 0.3 s a frame
// at 640x360, so the full run's 20 frames would take minutes; 8 still give a stable median.
constexpr int kStreetFrames = 8;

// The tile of ground cell (x, z): a cobbled street 8 cells wide down the view, grass either
// side, with gravel, dirt and sand patches (the city's ground tiles).
uint8_t groundTile(int x, int z) {
  if (x >= -4 && x < 4) return city::kTileCobble;
  const uint32_t h = city::hash(0x51EE7u, 0, x, z);
  switch (h % 11) {
    case 0:
      return city::kTileGravel;
    case 1:
      return city::kTileDirt;
    case 2:
      return city::kTileSand;
    default:
      return city::kTileGrassTop;
  }
}

MeshShape groundShape() {
  MeshShape s;
  s.name = "ground";
  for (int z = -kGroundLength; z < 0; ++z) {
    for (int x = -kGroundHalfWidth; x < kGroundHalfWidth; ++x) {
      // The city's UVs for the tile (ObjWriter): inset half a texel, v up.
      const int t = groundTile(x, z), c = t % city::kAtlasTiles, r = t / city::kAtlasTiles;
      const float n = float(city::kAtlasPixels);
      const float u0 = (16.0f * c + 0.5f) / n, u1 = (16.0f * c + 15.5f) / n;
      const float vTop = (n - 16.0f * r - 0.5f) / n, vBottom = (n - 16.0f * r - 15.5f) / n;
      const uint32_t base = uint32_t(s.vertices.size());
      const glm::vec3 corners[4] = {{x, 0, z + 1}, {x + 1, 0, z + 1}, {x + 1, 0, z}, {x, 0, z}};
      const glm::vec2 uvs[4] = {{u0, vBottom}, {u1, vBottom}, {u1, vTop}, {u0, vTop}};
      for (int k = 0; k < 4; ++k) {
        Vertex v;
        v.position = corners[k];
        v.normal = {0, 1, 0};
        v.uv = uvs[k];
        s.vertices.push_back(v);
        s.bounds.expand(v.position);
      }
      for (uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) s.indices.push_back(base + k);
    }
  }
  return s;
}

const glm::vec3 kEye(0.5f, kEyeHeight, 0.0f);
glm::vec3 viewForward() {
  const float p = glm::radians(kPitchDegrees);
  return {0.0f, -std::sin(p), -std::cos(p)};
}

bool buildStreet(Engine& e, const Image& atlas, const std::shared_ptr<const MeshData>& ground) {
  Scene& scene = e.scene();
  scene.background = srgb(0.55f, 0.7f, 0.9f);
  GameObject& g = scene.createObject("ground");
  g.addComponent<Mesh>()->setData(*ground);
  // A texture per run: each run has its own context.
  g.addComponent<MeshRenderer>()->setMaterial(
      Material::basic(glm::vec3(1.0f), std::make_shared<Texture>(atlas, "city_atlas")));
  Camera* cam = scene.createObject("camera").addComponent<Camera>();
  cam->setFieldOfView(kFovDegrees);
  cam->setClipPlanes(0.1f, 300.0f);
  placeCamera(scene, kEye, kEye + viewForward());
  return true;
}

// Distance from the eye to the ground under pixel (px, py) of a w x h view; < 0: sky.
double groundDistance(int px, int py, int w, int h) {
  const double tanY = std::tan(glm::radians(double(kFovDegrees)) / 2), tanX = tanY * w / h;
  const double x = (px + 0.5) / w * 2 - 1, y = 1 - (py + 0.5) / h * 2;
  const glm::dvec3 f(viewForward()), right(1, 0, 0), up = glm::cross(right, f);
  const glm::dvec3 dir = f + right * (x * tanX) + up * (y * tanY);
  if (dir.y >= 0) return -1;
  return glm::length(dir * (double(kEyeHeight) / -dir.y));
}

struct StreetError {
  double mean = 0, farMean = 0;
};

// Mean |picture - reference| over RGB, 8-bit steps, where the reference's whole block is ground.
StreetError streetError(const Image& picture, const Image& reference) {
  const int w = picture.width, h = picture.height, s = kReferenceScale;
  const uint8_t* sky = &reference.pixels[0];  // the top-left corner is sky
  double sum = 0, farSum = 0;
  long count = 0, farCount = 0;
  for (int py = 0; py < h; ++py) {
    for (int px = 0; px < w; ++px) {
      glm::dvec3 acc(0.0);
      bool ground = true;
      for (int sy = 0; sy < s && ground; ++sy)
        for (int sx = 0; sx < s; ++sx) {
          const uint8_t* r =
              &reference.pixels[(size_t(py * s + sy) * reference.width + px * s + sx) * 4];
          if (r[0] == sky[0] && r[1] == sky[1] && r[2] == sky[2]) ground = false;
          for (int ch = 0; ch < 3; ++ch) acc[ch] += decodeSrgb(r[ch] / 255.0);
        }
      if (!ground) continue;
      const uint8_t* p = &picture.pixels[(size_t(py) * w + px) * 4];
      double d = 0;
      for (int ch = 0; ch < 3; ++ch)
        d += std::abs(p[ch] - 255.0 * encodeSrgb(acc[ch] / (s * s))) / 3.0;
      sum += d, ++count;
      if (groundDistance(px, py, w, h) > kFarDistance) farSum += d, ++farCount;
    }
  }
  return {count ? sum / count : 0.0, farCount ? farSum / farCount : 0.0};
}

std::string anisotropyLabel(float a) { return "aniso-" + std::to_string(int(std::lround(a))); }

bool measureFiltering(const RunSettings& run, Section& s, std::string& error) {
  s.title = "Texture filtering";
  s.question =
      "How much do neighbouring atlas tiles bleed into a face at each mip level, and "
      "what does anisotropic filtering buy on a street seen at a grazing angle?";
  char workload[400];
  std::snprintf(workload, sizeof workload,
                "bleeding: the city atlas (%dx%d, %d-texel tiles) sampled at %dx%d places of each "
                "of its %d tiles per mip level; anisotropy: a %dx%d-cell street of atlas faces "
                "from %.1f units above it, pitched %.0f degrees down, %dx%d, reference %dx the "
                "size",
                city::kAtlasPixels, city::kAtlasPixels, city::kTilePixels, kSamplesPerSide,
                kSamplesPerSide, int(city::kTileCount), 2 * kGroundHalfWidth, kGroundLength,
                kEyeHeight, kPitchDegrees, run.width, run.height, kReferenceScale);
  s.workload = workload;
  s.cost = "median frame time of the street frame (forward, glFinish each frame; at most " +
           std::to_string(kStreetFrames) + " frames a run) over interleaved runs, ms";
  s.metric = "mean";
  s.metricText =
      "mean |picture - reference| over the street's pixels, RGB, in 8-bit steps; the "
      "reference is rendered at 4x the size with the most anisotropy the context has "
      "and box-filtered down in linear light";
  // Within 10% of the best setting: beyond that the differences are the reference's own
  // supersampling, not filtering a viewer would notice.
  s.knee.kind = "relative";
  s.knee.tolerance = 0.1;
  s.knee.floor = 0;
  const float shipped = EngineOptions{}.textureAnisotropy;
  s.defaultLabel = anisotropyLabel(shipped);
  s.defaultReason = "on the CPU rasterisers this report runs on (llvmpipe, and SwiftShader in the browser), "
                    "turning anisotropic filtering on at all multiplies the textured frame's cost for a small "
                    "gain (the reading gives both); GPUs filter anisotropically in hardware at little cost, "
                    "where EngineOptions::textureAnisotropy = 8 is the better setting";

  // (1) Bleeding, in one context: the probe runs in setup, before any frame.
  Bleeding bleeding;
  {
    RenderJob job;
    job.build = [&](Engine& e, std::string& err) { return measureBleeding(e, bleeding, err); };
    RenderResult unused;
    if (!renderJob(run, job, 1, unused, error)) return false;
  }
  Curve leakCurve{"atlas bleeding: weight from neighbouring tiles",
                  "mip level",
                  "share of the sampled colour from outside the tile",
                  false,
                  false,
                  {}};
  Curve errorCurve{"atlas bleeding: colour against the tile alone",
                   "mip level",
                   "|sampled - tile alone| (8-bit steps)",
                   false,
                   false,
                   {}};
  Curve::Series leakMean{"mean", {}, {}}, leakMax{"max", {}, {}}, errMean{"mean", {}, {}},
      errMax{"max", {}, {}};
  for (int level = 0; level < kLevels; ++level) {
    leakMean.x.push_back(level), leakMean.y.push_back(bleeding.leakMean[size_t(level)]);
    leakMax.x.push_back(level), leakMax.y.push_back(bleeding.leakMax[size_t(level)]);
    errMean.x.push_back(level), errMean.y.push_back(bleeding.errorMean[size_t(level)]);
    errMax.x.push_back(level), errMax.y.push_back(bleeding.errorMax[size_t(level)]);
  }
  leakCurve.series = {leakMean, leakMax};
  errorCurve.series = {errMean, errMax};
  s.curves = {leakCurve, errorCurve};
  char note[600];
  std::snprintf(note, sizeof note,
                "Atlas layout: %d x %d tiles of %d x %d texels with no gutter; faces use their "
                "tile's UVs inset by half a texel, which keeps bilinear filtering inside the tile "
                "at level 0 only. Weight from outside the tile, mean (max): level 0 %.3f (%.3f), "
                "level 1 %.3f (%.3f), level 2 %.3f (%.3f), level 4 %.3f (%.3f), level 5 %.3f "
                "(%.3f); from level 5 on one texel holds more than one tile.",
                city::kAtlasTiles, city::kAtlasTiles, city::kTilePixels, city::kTilePixels,
                bleeding.leakMean[0], bleeding.leakMax[0], bleeding.leakMean[1],
                bleeding.leakMax[1], bleeding.leakMean[2], bleeding.leakMax[2],
                bleeding.leakMean[4], bleeding.leakMax[4], bleeding.leakMean[5],
                bleeding.leakMax[5]);
  s.notes.push_back(note);

  // (2) Anisotropy: every setting once per round, then the reference.
  std::vector<float> settings =
      run.quick ? std::vector<float>{1, 4, 16} : std::vector<float>{1, 2, 4, 8, 16};
  if (!bleeding.anisotropyAvailable) {
    settings = {1};
    s.notes.push_back(
        "EXT_texture_filter_anisotropic is missing here: only trilinear filtering "
        "was measured.");
  } else if (bleeding.anisotropyLimit < settings.back()) {
    std::snprintf(note, sizeof note,
                  "This context allows at most %.0fx anisotropy: higher "
                  "settings are clamped to it.",
                  double(bleeding.anisotropyLimit));
    s.notes.push_back(note);
  }
  const Image atlas = city::drawAtlas();
  auto ground = std::make_shared<MeshData>();
  ground->shapes.push_back(groundShape());
  std::vector<std::vector<RenderResult>> results(settings.size());
  for (int round = 0; round < run.runs; ++round) {
    for (size_t k = 0; k < settings.size(); ++k) {
      RenderJob job;
      job.options.textureAnisotropy = settings[k];
      job.options.occlusion = OcclusionMode::Off;
      job.build = [&](Engine& e, std::string&) { return buildStreet(e, atlas, ground); };
      RenderResult res;
      if (!renderJob(run, job, std::min(run.frames, kStreetFrames), res, error)) return false;
      results[k].push_back(std::move(res));
    }
  }
  RenderResult reference;
  {
    RenderJob job;
    job.options.textureAnisotropy = std::max(16.0f, bleeding.anisotropyLimit);
    job.options.occlusion = OcclusionMode::Off;
    job.width = run.width * kReferenceScale, job.height = run.height * kReferenceScale;
    job.build = [&](Engine& e, std::string&) { return buildStreet(e, atlas, ground); };
    if (!renderJob(run, job, 1, reference, error)) return false;
  }
  for (size_t k = 0; k < settings.size(); ++k) {
    const StreetError e = streetError(results[k].back().picture, reference.picture);
    Point p;
    p.label = anisotropyLabel(settings[k]);
    p.params = {{"anisotropy", settings[k]}};
    p.error = {{"mean", e.mean}, {"far_mean", e.farMean}};
    p.ms = frameMs(results[k]);
    s.points.push_back(p);
  }
  s.checks = {{"anisotropy", "mean", 0.05}, {"anisotropy", "far_mean", 0.05}};
  // A driver may ignore the limit (a true elliptical filter whatever it is): say so when every
  // setting above 1 drew the same picture.
  bool allSame = settings.size() > 2;
  for (size_t k = 2; k < settings.size(); ++k)
    allSame = allSame && results[k].back().picture.pixels == results[1].back().picture.pixels;
  if (allSame) {
    s.notes.push_back("On " + bleeding.renderer +
                      " every setting above 1 draws the identical "
                      "picture: Mesa's software sampler (lp_build_sample_aniso) runs an "
                      "elliptical weighted average over the whole footprint whatever the limit, "
                      "hence the cost. GPUs filter anisotropically in their texture units, where "
                      "the settings differ and cost far less; not measured here: these times "
                      "are the software rasteriser's.");
  }
  s.notes.push_back(
      "far_mean counts only the ground more than 30 units away (seen at under "
      "3.3 degrees), where the footprint is longest.");
  return true;
}

const bool registered = registerSection("filtering", measureFiltering);

}  // namespace
}  // namespace td::report
