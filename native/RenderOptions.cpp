#include "RenderOptions.h"

#include <cmath>
#include <cstdio>

#include "core/Json.h"
#include "core/Log.h"
#include "core/Progress.h"
#include "scenes/BuiltinScenes.h"
#include "scenes/SceneFile.h"

namespace td::cli {

namespace {
bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool parseInt(const std::string& s, int& out) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end || v < 0 || v > 1 << 20) return false;
  out = int(v);
  return true;
}
}  // namespace

bool parseRenderOptions(std::vector<std::string> args, RenderOptions& o, std::string& error) {
  if (!platform::applyPlatformOptions(o.engine.context, args, error)) return false;
  bool visGiven = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    std::string value;
    const auto eq = a.find('=');
    std::string flag = a.substr(0, eq);
    const bool inlineValue = eq != std::string::npos;
    auto next = [&]() -> bool {
      if (inlineValue) {
        value = a.substr(eq + 1);
        return true;
      }
      if (i + 1 >= args.size()) {
        error = flag + " needs a value";
        return false;
      }
      value = args[++i];
      return true;
    };
    if (flag == "--overlay") {
      o.overlay = true;
    } else if (flag == "--scene") {
      if (!next()) return false;
      o.scene = value;
    } else if (flag == "--model") {
      if (!next()) return false;
      o.model = value;
    } else if (flag == "--compact") {
      o.load.obj.encoding = VertexEncoding::Compact;
    } else if (flag == "--allow-outside-paths") {
      o.load.obj.allowOutsidePaths = true;  // a model's MTL and textures may leave its folder
    } else if (flag == "--input-limit") {
      if (!next()) return false;
      if (!o.engine.inputLimits) o.engine.inputLimits = inputLimits();
      if (!parseInputLimit(value, *o.engine.inputLimits, error)) return false;
    } else if (flag == "--cache") {
      if (!next()) return false;
      if (value == "off") o.load.cache = CachePolicy::Off;
      else if (value == "read") o.load.cache = CachePolicy::Read;
      else if (value == "write") o.load.cache = CachePolicy::ReadWrite;
      else {
        error = "--cache " + value + ": expected off, read or write";
        return false;
      }
    } else if (flag == "--renderer") {
      if (!next()) return false;
      if (!parseRenderPath(value, o.engine.renderPath)) {
        error = "--renderer " + value + ": expected forward, deferred or ssao";
        return false;
      }
      o.renderer = value;
    } else if (flag == "--vis") {
      if (!next()) return false;
      if (!parseVisMode(value, o.engine.visMode)) {
        error = "--vis " + value + ": expected lit, normals, positions, albedo, material or ao";
        return false;
      }
      visGiven = true;
    } else if (flag == "--srgb") {
      if (!next()) return false;
      if (value != "fast" && value != "exact") {
        error = "--srgb " + value + ": expected fast or exact";
        return false;
      }
      o.engine.exactSrgb = value == "exact";
    } else if (flag == "--occlusion") {
      if (!next()) return false;
      if (!parseOcclusionMode(value, o.engine.occlusion)) {
        error = "--occlusion " + value + ": expected auto, on or off";
        return false;
      }
    } else if (flag == "--occlusion-auto-chunks") {
      if (!next()) return false;
      int& n = o.engine.occlusionAutoChunks;
      if (!parseInt(value, n) || n < 1 || n > kMaxAutoOcclusionChunks) {
        error = "--occlusion-auto-chunks " + value + ": expected 1 to " + std::to_string(kMaxAutoOcclusionChunks);
        return false;
      }
    } else if (flag == "--shadows") {
      if (!next()) return false;
      if (!parseShadowMode(value, o.engine.shadows.mode)) {
        error = "--shadows " + value + ": expected auto, on or off";
        return false;
      }
    } else if (flag == "--shadow-cascades" || flag == "--shadow-resolution" || flag == "--shadow-filter") {
      if (!next()) return false;
      ShadowSettings& sh = o.engine.shadows;
      int& n = flag == "--shadow-cascades" ? sh.cascades : flag == "--shadow-resolution" ? sh.resolution : sh.filter;
      const int least = flag == "--shadow-resolution" ? 16 : 1;
      const int most = flag == "--shadow-cascades" ? kMaxShadowCascades
                       : flag == "--shadow-resolution" ? kMaxShadowResolution : kMaxShadowFilter;
      if (!parseInt(value, n) || n < least || n > most) {
        error = flag + " " + value + ": expected " + std::to_string(least) + " to " + std::to_string(most);
        return false;
      }
    } else if (flag == "--shadow-distance") {
      if (!next()) return false;
      char* end = nullptr;
      o.engine.shadows.distance = std::strtof(value.c_str(), &end);
      if (value.empty() || *end || !(o.engine.shadows.distance >= 0) || !std::isfinite(o.engine.shadows.distance)) {
        error = "--shadow-distance " + value + ": expected a distance in world units (0: the camera's far plane)";
        return false;
      }
    } else if (flag == "--gbuffer") {
      if (!next()) return false;
      if (!parseGBufferLayout(value, o.engine.gbufferLayout)) {
        error = "--gbuffer " + value + ": expected wide or compact";
        return false;
      }
    } else if (flag == "--ao-samples") {
      if (!next()) return false;
      if (!parseInt(value, o.engine.ssao.samples) || o.engine.ssao.samples < 1 ||
          o.engine.ssao.samples > kMaxSsaoSamples) {
        error = "--ao-samples " + value + ": expected 1 to " + std::to_string(kMaxSsaoSamples);
        return false;
      }
    } else if (flag == "--ao") {
      if (!next()) return false;
      if (!parseEffectMode(value, o.engine.ssao.mode)) {
        error = "--ao " + value + ": expected auto, on or off";
        return false;
      }
    } else if (flag == "--ao-skip-steps") {
      if (!next()) return false;
      char* end = nullptr;
      const float steps = std::strtof(value.c_str(), &end);
      if (value.empty() || *end || !(steps >= 0.0f) || !std::isfinite(steps)) {
        error = "--ao-skip-steps " + value + ": expected 8-bit steps, 0 or more";
        return false;
      }
      o.engine.ssao.skipSteps = steps;
    } else if (flag == "--ao-estimator") {
      if (!next()) return false;
      if (!parseAoEstimator(value, o.engine.ssao.estimator)) {
        error = "--ao-estimator " + value + ": expected hemisphere or horizon";
        return false;
      }
    } else if (flag == "--ao-resolution") {
      if (!next()) return false;
      if (value != "full" && value != "half") {
        error = "--ao-resolution " + value + ": expected full or half";
        return false;
      }
      o.engine.ssao.halfResolution = value == "half";
    } else if (flag == "--ao-slices" || flag == "--ao-steps") {
      if (!next()) return false;
      const bool slices = flag == "--ao-slices";
      int& n = slices ? o.engine.ssao.slices : o.engine.ssao.steps;
      const int most = slices ? kMaxAoSlices : kMaxAoSteps;
      if (!parseInt(value, n) || n < 1 || n > most) {
        error = flag + " " + value + ": expected 1 to " + std::to_string(most);
        return false;
      }
    } else if (flag == "--ao-radius") {
      if (!next()) return false;
      char* end = nullptr;
      o.engine.ssao.radius = std::strtof(value.c_str(), &end);
      if (value.empty() || *end || !(o.engine.ssao.radius > 0)) {
        error = "--ao-radius " + value + ": expected a positive distance in world units";
        return false;
      }
    } else if (flag == "--ao-intensity") {
      if (!next()) return false;
      char* end = nullptr;
      o.engine.ssao.intensity = std::strtof(value.c_str(), &end);
      if (value.empty() || *end || !(o.engine.ssao.intensity >= 0)) {
        error = "--ao-intensity " + value + ": expected a number >= 0 (0: no darkening)";
        return false;
      }
    } else if (flag == "--size") {
      if (!next()) return false;
      const auto x = value.find('x');
      if (x == std::string::npos || !parseInt(value.substr(0, x), o.width) ||
          !parseInt(value.substr(x + 1), o.height)) {
        error = "--size " + value + ": expected WIDTHxHEIGHT, e.g. 1280x720";
        return false;
      }
    } else if (flag == "--frames") {
      if (!next()) return false;
      if (!parseInt(value, o.frames) || o.frames < 1) {
        error = "--frames " + value + ": expected a positive integer";
        return false;
      }
      o.framesGiven = true;
    } else if (flag == "--out") {
      if (!next()) return false;
      o.out = value;
    } else if (flag == "--stats") {
      if (!next()) return false;
      o.stats = value;
    } else if (flag == "--camera") {
      if (!next()) return false;
      float v[6];
      char tail = 0;
      if (std::sscanf(value.c_str(), "%f,%f,%f,%f,%f,%f%c", &v[0], &v[1], &v[2], &v[3], &v[4],
                      &v[5], &tail) != 6) {
        error = "--camera " + value + ": expected ex,ey,ez,tx,ty,tz";
        return false;
      }
      o.camera = {{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
    } else {
      error = "unknown option '" + a + "'";
      return false;
    }
  }
  if (visGiven && o.engine.renderPath == RenderPath::Forward) {
    error = "--vis shows G-buffer channels: it needs --renderer deferred or ssao";
    return false;
  }
  if (o.engine.visMode == VisMode::Ao && o.engine.renderPath != RenderPath::DeferredSsao) {
    error = "--vis ao needs --renderer ssao";
    return false;
  }
  o.engine.context.width = o.width;
  o.engine.context.height = o.height;
  o.engine.maxFrames = o.frames;
  return true;
}

bool buildRequestedScene(const RenderOptions& o, Scene& scene, std::string& loadJson,
                         std::string& error, Engine* engine) {
  std::string model = o.model;
  if (model.empty() && (endsWith(o.scene, ".obj") || endsWith(o.scene, ".tdmesh")))
    model = o.scene;
  if (!model.empty()) {
    ObjLoadReport report;
    ModelLoadOptions load = o.load;
    load.obj.progress = terminalProgressBar();
    if (!buildModelScene(model, scene, error, &report, load)) return false;
    log::info() << "loaded " << report.summary();
    size_t from = 0;
    while (from < report.warnings.size()) {
      size_t nl = report.warnings.find('\n', from);
      if (nl == std::string::npos) nl = report.warnings.size();
      if (nl > from) log::warning() << report.warnings.substr(from, nl - from);
      from = nl + 1;
    }
    loadJson = report.toJson();
  } else if (endsWith(o.scene, ".json")) {
    SceneFileSettings settings;
    ModelLoadOptions load = o.load;
    load.obj.progress = terminalProgressBar();
    if (!loadSceneFile(o.scene, scene, settings, error, load)) return false;
    for (const auto& w : settings.warnings) log::warning() << w;
    for (const auto& r : settings.models) log::info() << "loaded " << r.summary();
    // The statistics' "load": the report of the file's model, or an array when it has several.
    if (settings.models.size() == 1) loadJson = settings.models[0].toJson();
    if (settings.models.size() > 1) {
      loadJson.assign(1, '[');  // not = "[": GCC 12 -Wrestrict false positive
      for (size_t i = 0; i < settings.models.size(); ++i) {
        if (i) loadJson += ',';
        loadJson += settings.models[i].toJson();
      }
      loadJson += ']';
    }
    // The engine is running (this is its setup()), so the file's path and view go to the
    // camera, which the renderer reads each frame. --renderer deferred|ssao or --vis on the
    // command line win over the file; the default (forward, lit) cannot be told from an
    // explicit "--renderer forward", so then the file decides.
    if (o.engine.renderPath == RenderPath::Forward && o.engine.visMode == VisMode::Lit && engine &&
        engine->renderer()) {
      applySceneFileSettings(settings, engine->options(), *engine->renderer());
    } else if (o.engine.renderPath == RenderPath::Forward && o.engine.visMode == VisMode::Lit) {
      const std::vector<std::string> late = applySceneFileSettings(settings, scene);
      if (!late.empty()) {
        auto warning = log::warning();
        warning << o.scene << ":";
        for (const auto& n : late) warning << " " << n;
        warning << " must be chosen before the engine starts; not applied (use --gbuffer, "
                   "--ao-samples, --ao-radius)";
      }
    }
  } else if (!buildBuiltinScene(o.scene, scene, error)) {
    return false;
  }
  if (o.camera) {
    placeCamera(scene, o.camera->first, o.camera->second);
    fitClipPlanes(scene, sceneBounds(scene));  // the framing's planes fit its own viewpoint
  }
  if (o.overlay) addFrameTimeOverlay(scene);
  return true;
}

}  // namespace td::cli
