#include "RenderOptions.h"

#include <cmath>
#include <cstdio>

#include "RenderOptionTable.h"
#include "core/Json.h"
#include "core/Log.h"
#include "core/Progress.h"
#include "builders/BuiltinScenes.h"
#include "builders/GltfScene.h"
#include "builders/SceneFile.h"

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
    // The render settings every front end shares (engine/RenderOptionTable.h).
    if (flag.rfind("--", 0) == 0 && findRenderOption(flag.substr(2))) {
      if (!next()) return false;
      if (!applyRenderOption(flag.substr(2), value, o.engine, error)) return false;
      if (flag == "--vis") visGiven = true;
      continue;
    }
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
    error = "--vis shows G-buffer channels: it needs --path deferred or ssao";
    return false;
  }
  if (o.engine.visMode == VisMode::Ao && o.engine.renderPath != RenderPath::DeferredSsao) {
    error = "--vis ao needs --path ssao";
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
  if (model.empty() && isGltfPath(o.scene)) model = o.scene;
  if (!model.empty() && isGltfPath(model)) {
    GltfSceneReport report;
    GltfSceneOptions options;
    options.load.allowOutsidePaths = o.load.obj.allowOutsidePaths;
    if (!buildGltfScene(model, scene, error, &report, options)) return false;
    log::info() << "loaded " << report.summary();
    loadJson = report.toJson();
  } else if (!model.empty()) {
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
    // camera, which the renderer reads each frame. --path deferred|ssao or --vis on the
    // command line win over the file; the default (forward, lit) cannot be told from an
    // explicit "--path forward", so then the file decides.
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
