#include "SceneFile.h"
#include "core/ErrorId.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <cfloat>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>

#include "Engine.h"
#include "assets/Primitives.h"
#include "assets/ProceduralTextures.h"
#include "render/Material.h"
#include "scene/MeshRenderer.h"
#include "render/SceneRenderer.h"
#include "scene/Camera.h"
#include "scene/FrameTimeOverlay.h"
#include "scene/GuiText.h"
#include "scene/Light.h"
#include "scene/Mesh.h"
#include "scene/Script.h"
#include "scene/FPSController.h"
#include "builders/BuiltinScenes.h"
#include "builders/GltfScene.h"
#include "builders/ModelTextures.h"
#include "core/Log.h"
#include "core/PathConfinement.h"
#include "core/QuotedText.h"

namespace td {

namespace {

// ---------------------------------------------------------------------------------------------
// Built-in scripts and the registry.

// Turns its object about `axis` (the object's own space) at a fixed rate. deltaTime is scaled
// in double, then rounded, as the built-in primitives scene does: the file reproduces it
// bit for bit.
class SpinScript final : public Script {
 public:
  SpinScript(GameObject& owner, const glm::vec3& axis, float degreesPerSecond)
      : Script(owner), axis_(axis), rate_(degreesPerSecond) {}
  void update() override { owner().transform().rotateAround(axis_, float(rate_ * deltaTime())); }

 private:
  glm::vec3 axis_;
  float rate_;
};

bool makeSpin(GameObject& o, const JsonValue& params, std::string& error) {
  glm::vec3 axis(0, 1, 0);
  if (const JsonValue* a = params.find("axis")) {
    if (!a->isArray() || a->size() != 3 || !(*a)[0].isNumber() || !(*a)[1].isNumber() ||
        !(*a)[2].isNumber()) {
      error = "axis: expected [x, y, z]";
      return false;
    }
    axis = {float((*a)[0].asNumber()), float((*a)[1].asNumber()), float((*a)[2].asNumber())};
    if (!(glm::length(axis) > 1e-6f) || !std::isfinite(glm::length(axis))) {
      error = "axis: must be a non-zero direction";
      return false;
    }
  }
  float rate = 45.0f;
  if (const JsonValue* r = params.find("degrees_per_second")) {
    if (!r->isNumber()) {
      error = std::string("degrees_per_second: expected a number, found ") + r->typeName();
      return false;
    }
    if (!(std::fabs(r->asNumber()) <= FLT_MAX)) {
      char value[32];
      std::snprintf(value, sizeof value, "%.9g", r->asNumber());
      error = std::string("degrees_per_second: ") + value +
              " is out of range for a float (at most 3.4e38 either way)";
      return false;
    }
    rate = float(r->asNumber());
  }
  o.addComponent<SpinScript>(axis, rate);
  return true;
}

bool makeFrameTime(GameObject& o, const JsonValue&, std::string&) {
  o.addComponent<FrameTimeOverlay>();
  return true;
}

// The walking camera (engine/scene/FPSController.h), reading the Input of the engine that
// owns the scene. Parameters: max_speed (m/s), acceleration (m/s^2), boost, damping (1/s),
// mouse_sensitivity (degrees per pixel), smoothing_time (s), max_pitch (degrees).
bool makeFpsController(GameObject& o, const JsonValue& params, std::string& error) {
  Input* input = o.scene() ? o.scene()->input() : nullptr;
  if (!input) {
    error = "fps_controller needs a scene run by an engine (it reads the engine's input)";
    return false;
  }
  auto* c = o.addComponent<FPSController>(*input);
  const std::pair<const char*, float*> fields[] = {
      {"max_speed", &c->maxSpeed},          {"acceleration", &c->acceleration},
      {"boost", &c->boostFactor},           {"damping", &c->damping},
      {"mouse_sensitivity", &c->mouseSensitivity}, {"smoothing_time", &c->smoothingTime},
      {"max_pitch", &c->maxPitch}};
  for (const auto& [name, field] : fields) {
    if (const JsonValue* v = params.find(name)) {
      if (!v->isNumber() || !(v->asNumber() >= 0) || !(v->asNumber() <= FLT_MAX)) {
        error = std::string(name) + ": expected a number >= 0";
        return false;
      }
      *field = float(v->asNumber());
    }
  }
  return true;
}

struct ScriptType {
  SceneScriptFactory factory;
  std::vector<std::string> parameters;
};

struct ScriptRegistry {
  std::mutex mutex;
  std::map<std::string, ScriptType> types;
};

ScriptRegistry& registry() {
  static ScriptRegistry* r = [] {
    auto* reg = new ScriptRegistry;  // never destroyed: factories may be looked up at exit
    reg->types["spin"] = {makeSpin, {"axis", "degrees_per_second"}};
    reg->types["frame_time"] = {makeFrameTime, {}};
    reg->types["fps_controller"] = {makeFpsController,
                                    {"max_speed", "acceleration", "boost", "damping",
                                     "mouse_sensitivity", "smoothing_time", "max_pitch"}};
    return reg;
  }();
  return *r;
}

std::optional<ScriptType> findScriptType(const std::string& type) {
  ScriptRegistry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  auto it = r.types.find(type);
  if (it == r.types.end()) return std::nullopt;
  return it->second;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// ---------------------------------------------------------------------------------------------
// The reader: phase 1 checks the whole file and loads every resource into ObjectSpecs; phase 2
// creates the objects, so a bad file never leaves half a scene.

struct ScriptSpec {
  SceneScriptFactory factory;
  const JsonValue* params;
  std::string where;  // the message prefix for the factory's errors
};

struct ObjectSpec {
  std::string name;
  std::string path;  // objects[i]
  std::string parentName;
  const JsonValue* parentAt = nullptr;
  int parent = -1;                                      // index into the specs
  std::vector<std::function<void(GameObject&)>> steps;  // components, in the order added
  std::vector<ScriptSpec> scripts;
  bool hasCamera = false;
  // A glTF model (mesh.model FILE.gltf|FILE.glb): its node trees go under the object.
  std::shared_ptr<const GltfModel> gltf;
};

using Keys = std::initializer_list<const char*>;

std::string child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

class SceneReader {
 public:
  SceneReader(std::string name, std::string baseFolder, const ModelLoadOptions& load,
              const SceneFileLimits& limits, SceneFileSettings& settings, std::string& error)
      : name_(std::move(name)),
        base_(std::move(baseFolder)),
        load_(load),
        limits_(limits),
        settings_(settings),
        error_(error) {}

  bool read(const JsonValue& root);
  bool build(Scene& scene);

 private:
  // Messages: "FILE:LINE:COL: path (object 'name'): message".
  std::string where(const JsonValue& at, const std::string& path) const {
    std::string s = name_;
    if (at.line() > 0) s += ":" + std::to_string(at.line()) + ":" + std::to_string(at.column());
    if (!path.empty()) s += ": " + path;
    if (!object_.empty()) s += " (object " + quotedText(object_) + ")";
    return s;
  }
  // A message that already ends with an id (a model's loader error) keeps it: it names the cause.
  bool fail(const JsonValue& at, const std::string& path, const std::string& message,
            ErrorId id = ErrorId::SceneInvalid) {
    error_ = withErrorId(id, where(at, path) + ": " + message);
    return false;
  }
  void warn(const JsonValue& at, const std::string& path, const std::string& message) {
    settings_.warnings.push_back(where(at, path) + ": " + message);
  }
  bool typeError(const JsonValue& v, const std::string& path, const std::string& expected) {
    return fail(v, path, "expected " + expected + ", found " + v.typeName());
  }

  // Unknown keys are warnings: a typo must be visible, but a newer file still loads.
  void checkKeys(const JsonValue& object, const std::string& path,
                 const std::vector<std::string>& known) {
    for (const auto& [key, value] : object.members())
      if (std::find(known.begin(), known.end(), key) == known.end())
        warn(value, child(path, key.size() > kQuotedChars ? quotedText(key) : key),
             "unknown key, ignored (known here: " + joined(known) + ")");
  }
  void checkKeys(const JsonValue& object, const std::string& path, Keys known) {
    checkKeys(object, path, std::vector<std::string>(known.begin(), known.end()));
  }
  bool unknownScript(const JsonValue& type, const std::string& path) {
    return fail(type, path,
                "unknown script type " + quotedText(type.asString()) +
                    " (registered: " + joined(sceneScriptTypes()) + ")");
  }
  bool section(const JsonValue& v, const std::string& path) {
    return v.isObject() || typeError(v, path, "an object");
  }
  // A setting written as its mode alone ("auto") or as an object with "mode" and more keys:
  // reads the mode (empty when the object leaves it out) and checks the object's keys; the
  // caller reads the other keys.
  bool modeOrObject(const JsonValue& v, const std::string& path, Keys known, std::string& mode) {
    if (v.isString()) {
      mode = v.asString();
      return true;
    }
    if (!section(v, path)) return false;
    checkKeys(v, path, known);
    return string(v, "mode", path, mode);
  }
  // An auto|on|off mode read by modeOrObject, parsed into out; a failure names the path.
  template <class Mode>
  bool autoOnOff(const JsonValue& v, const std::string& path, const std::string& mode, const char* what,
                 bool (*parse)(const std::string&, Mode&), std::optional<Mode>& out) {
    if (mode.empty()) return true;
    Mode m;
    if (!parse(mode, m))
      return fail(v.isString() ? v : v.get("mode"), path,
                  std::string("unknown ") + what + " mode " + quotedText(mode) + " (expected auto, on or off)");
    out = m;
    return true;
  }
  // Counts what the file generates against its budget before it is made, so a file over
  // SceneFileLimits costs nothing.
  bool charge(const JsonValue& at, const std::string& path, const char* what, int64_t amount,
              int64_t budget, int64_t& used) {
    if (amount <= budget - used) {
      used += amount;
      return true;
    }
    return fail(at, path,
                "the file's generated " + std::string(what) + " would reach " +
                    std::to_string(used + amount) + ", over the budget of " +
                    std::to_string(budget) + " (scene.generated-" + what + ")",
                ErrorId::SceneOverBudget);
  }
  bool texels(const JsonValue& at, const std::string& path, int size) {
    return charge(at, path, "texels", int64_t(size) * size, limits_.generatedTexels, texelsUsed_);
  }
  bool vertices(const JsonValue& at, const std::string& path, int64_t count) {
    return charge(at, path, "vertices", count, limits_.generatedVertices, verticesUsed_);
  }

  // Optional members: an absent key leaves `out` as it is; a present one must be right.
  bool number(const JsonValue& obj, const char* key, const std::string& path, float& out) {
    const JsonValue* v = obj.find(key);
    if (!v) return true;
    if (!v->isNumber()) return typeError(*v, child(path, key), "a number");
    if (!(std::fabs(v->asNumber()) <= FLT_MAX))
      return fail(*v, child(path, key), "out of range for a float");
    out = float(v->asNumber());
    return true;
  }
  bool positive(const JsonValue& obj, const char* key, const std::string& path, float& out) {
    const float before = out;
    if (!number(obj, key, path, out)) return false;
    if (out > 0.0f) return true;
    out = before;
    return fail(obj.get(key), child(path, key), "must be greater than 0");
  }
  bool integer(const JsonValue& obj, const char* key, const std::string& path, int& out, int lo,
               int hi) {
    const JsonValue* v = obj.find(key);
    if (!v) return true;
    if (!v->isInt() || v->asInt() < lo || v->asInt() > hi)
      return fail(*v, child(path, key),
                  "expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi) +
                      ", found " + (v->isNumber() ? jsonNumber(*v) : v->typeName()));
    out = v->asInt();
    return true;
  }
  static std::string jsonNumber(const JsonValue& v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v.asNumber());
    return buf;
  }
  bool boolean(const JsonValue& obj, const char* key, const std::string& path, bool& out) {
    const JsonValue* v = obj.find(key);
    if (!v) return true;
    if (!v->isBool()) return typeError(*v, child(path, key), "true or false");
    out = v->asBool();
    return true;
  }
  bool string(const JsonValue& obj, const char* key, const std::string& path, std::string& out) {
    const JsonValue* v = obj.find(key);
    if (!v) return true;
    if (!v->isString()) return typeError(*v, child(path, key), "a string");
    out = v->asString();
    return true;
  }
  // An array of exactly n finite numbers.
  bool numbers(const JsonValue& v, const std::string& path, size_t n, float* out) {
    const std::string expected = "an array of " + std::to_string(n) + " numbers";
    if (!v.isArray() || v.size() != n) {
      if (v.isArray())
        return fail(v, path, "expected " + expected + ", found " + std::to_string(v.size()));
      return typeError(v, path, expected);
    }
    for (size_t i = 0; i < n; ++i) {
      if (!v[i].isNumber() || !(std::fabs(v[i].asNumber()) <= FLT_MAX))
        return typeError(v[i], path + "[" + std::to_string(i) + "]", "a finite number");
      out[i] = float(v[i].asNumber());
    }
    return true;
  }
  bool vec3(const JsonValue& obj, const char* key, const std::string& path, glm::vec3& out) {
    const JsonValue* v = obj.find(key);
    return !v || numbers(*v, child(path, key), 3, &out.x);
  }
  bool vec2(const JsonValue& obj, const char* key, const std::string& path, glm::vec2& out) {
    const JsonValue* v = obj.find(key);
    return !v || numbers(*v, child(path, key), 2, &out.x);
  }
  bool color(const JsonValue& obj, const char* key, const std::string& path, glm::vec3& out) {
    const JsonValue* v = obj.find(key);
    if (!v) return true;
    glm::vec4 c(out, 1.0f);
    if (!colorValue(*v, child(path, key), false, c)) return false;
    out = glm::vec3(c);
    return true;
  }
  bool color4(const JsonValue& obj, const char* key, const std::string& path, glm::vec4& out) {
    const JsonValue* v = obj.find(key);
    return !v || colorValue(*v, child(path, key), true, out);
  }
  // [r, g, b] or "#rrggbb" are sRGB, as a colour picker shows them, and become linear; a
  // {"linear": [r, g, b] or g} colour is taken as it is (light levels, specular factors).
  // With alpha: [r, g, b, a], "#rrggbbaa" (alpha is never sRGB-encoded).
  bool colorValue(const JsonValue& v, const std::string& path, bool alpha, glm::vec4& out);
  bool colorBytes(const JsonValue& v, const std::string& path, glm::u8vec4& out);

  std::string resolve(const std::string& relative) const {
    const std::filesystem::path p(relative);
    if (p.is_absolute() || base_.empty()) return p.lexically_normal().string();
    return (std::filesystem::path(base_) / p).lexically_normal().string();
  }
  // The file's models, textures and fonts come from its folder, as a model's own files do
  // (core/PathConfinement.h), unless the user or the file allows outside paths.
  bool inside(const std::string& resolved, std::string& why) const {
    return PathConfinement(base_, load_.obj.allowOutsidePaths, "the scene file's folder")
        .allows(resolved, why);
  }

  // A camera's "renderer": its own path and view.
  bool renderer(const JsonValue& v, const std::string& path, std::optional<RenderPath>& outPath,
                std::optional<VisMode>& outVis);
  // The engine-level block, into settings_.render (a RenderOverlay); one value of it.
  bool renderSettings(const JsonValue& v, const std::string& path);
  bool renderSetting(const JsonValue& v, const std::string& path, const std::string& option);
  bool visFitsPath(const JsonValue& at, const std::string& path, VisMode m, std::optional<RenderPath> effective);
  bool texture(const JsonValue& v, const std::string& path, ColorSpace space,
               std::shared_ptr<Texture>& out);
  bool object(const JsonValue& v, size_t index);
  bool transform(const JsonValue& v, const std::string& path, ObjectSpec& spec);
  bool mesh(const JsonValue& v, const std::string& path, ObjectSpec& spec,
            std::shared_ptr<const PackedMesh>& model, const std::vector<ObjMaterial>*& mtl);
  bool material(const JsonValue& v, const std::string& path, std::shared_ptr<Material>& out);
  bool light(const JsonValue& v, const std::string& path, ObjectSpec& spec);
  bool camera(const JsonValue& v, const std::string& path, ObjectSpec& spec);
  bool guiText(const JsonValue& v, const std::string& path, ObjectSpec& spec);
  bool scripts(const JsonValue& v, const std::string& path, ObjectSpec& spec);
  bool resolveParents();

  std::string name_, base_;
  ModelLoadOptions load_;
  SceneFileLimits limits_;
  int64_t texelsUsed_ = 0, verticesUsed_ = 0;
  SceneFileSettings& settings_;
  std::string& error_;
  std::string object_;  // the object being read, for messages
  std::optional<glm::vec3> background_;
  std::vector<ObjectSpec> specs_;
  // Loaded once per file, shared by every object that names them.
  // Texture files, the scene's and its models' materials': each decoded once, all together
  // within model.texture-bytes.
  ModelTextures textures_;
  std::map<std::pair<std::string, int>, std::shared_ptr<PackedMesh>> models_;
  std::map<std::string, std::shared_ptr<const GltfModel>> gltfModels_;
};

bool SceneReader::colorValue(const JsonValue& v, const std::string& path, bool alpha,
                             glm::vec4& out) {
  const std::string expected = alpha ? "a colour: [r, g, b(, a)] (sRGB, 0 to 1), \"#rrggbb(aa)\" "
                                       "or {\"linear\": [r, g, b(, a)]}"
                                     : "a colour: [r, g, b] (sRGB, 0 to 1), \"#rrggbb\" or "
                                       "{\"linear\": [r, g, b]}";
  if (v.isString()) {
    const std::string& s = v.asString();
    const bool shapeOk = s.size() == 7 || (alpha && s.size() == 9);
    if (!shapeOk || s[0] != '#' || !std::all_of(s.begin() + 1, s.end(), [](char c) {
          return std::isxdigit((unsigned char)c);
        }))
      return fail(v, path, "expected " + expected + ", found " + quotedText(s));
    float c[4] = {0, 0, 0, 1};
    for (size_t i = 0; i + 1 < s.size(); i += 2)
      c[i / 2] = float(std::stoi(s.substr(i + 1, 2), nullptr, 16)) / 255.0f;
    out = glm::vec4(srgb(c[0], c[1], c[2]), c[3]);
    return true;
  }
  if (v.isArray()) {
    const size_t n = v.size() == 4 && alpha ? 4 : 3;
    float c[4] = {0, 0, 0, 1};
    if (!numbers(v, path, n, c)) return false;
    for (size_t i = 0; i < n; ++i)
      if (c[i] < 0.0f || c[i] > 1.0f)
        return fail(v[i], path + "[" + std::to_string(i) + "]",
                    "sRGB components are from 0 to 1 (use {\"linear\": ...} for more light)");
    out = glm::vec4(srgb(c[0], c[1], c[2]), c[3]);
    return true;
  }
  if (v.isObject() && v.size() == 1 && v.has("linear")) {
    const JsonValue& l = v.get("linear");
    const std::string lpath = path + ".linear";
    if (l.isNumber()) {
      float g = 0;
      if (!number(v, "linear", path, g)) return false;
      if (g < 0.0f) return fail(l, lpath, "must not be negative");
      out = glm::vec4(glm::vec3(g), out.a);
      return true;
    }
    const size_t n = l.isArray() && l.size() == 4 && alpha ? 4 : 3;
    float c[4] = {0, 0, 0, 1};
    if (!numbers(l, lpath, n, c)) return false;
    for (size_t i = 0; i < n; ++i)
      if (c[i] < 0.0f)
        return fail(l[i], lpath + "[" + std::to_string(i) + "]", "must not be negative");
    out = glm::vec4(c[0], c[1], c[2], c[3]);
    return true;
  }
  return typeError(v, path, expected);
}

// Texel colours for generated textures: stored as sRGB bytes, so "#d2d2c8" is exactly 210, 210,
// 200 (and [r, g, b] rounds to the nearest byte).
bool SceneReader::colorBytes(const JsonValue& v, const std::string& path, glm::u8vec4& out) {
  if (v.isObject())
    return fail(v, path, "texel colours are sRGB: [r, g, b(, a)] or \"#rrggbb(aa)\"");
  glm::vec4 linear;
  if (!colorValue(v, path, true, linear)) return false;
  float c[4] = {0, 0, 0, 1};
  if (v.isString()) {
    const std::string& s = v.asString();
    for (size_t i = 0; i + 1 < s.size(); i += 2)
      out[int(i / 2)] = uint8_t(std::stoi(s.substr(i + 1, 2), nullptr, 16));
    if (s.size() == 7) out.a = 255;
    return true;
  }
  numbers(v, path, v.size(), c);
  for (int i = 0; i < 4; ++i) out[i] = uint8_t(std::lround(std::clamp(c[i], 0.0f, 1.0f) * 255.0f));
  return true;
}

bool SceneReader::renderer(const JsonValue& v, const std::string& path, std::optional<RenderPath>& outPath,
                           std::optional<VisMode>& outVis) {
  if (!section(v, path)) return false;
  // A camera's own choice: its path and view (Camera::renderPath, visMode).
  checkKeys(v, path, {"path", "vis"});
  std::string name;
  if (!string(v, "path", path, name)) return false;
  if (v.has("path")) {
    RenderPath p;
    if (!parseRenderPath(name, p))
      return fail(v.get("path"), path + ".path",
                  "unknown render path " + quotedText(name) + " (expected forward, deferred or ssao)");
    outPath = p;
  }
  if (!string(v, "vis", path, name)) return false;
  if (v.has("vis")) {
    VisMode m;
    if (!parseVisMode(name, m))
      return fail(
          v.get("vis"), path + ".vis",
          "unknown view " + quotedText(name) + " (expected lit, normals, positions, albedo, material or ao)");
    if (!visFitsPath(v.get("vis"), path + ".vis", m, outPath ? outPath : settings_.renderPath())) return false;
    outVis = m;
  }
  return true;
}

bool SceneReader::visFitsPath(const JsonValue& at, const std::string& path, VisMode m,
                              std::optional<RenderPath> effective) {
  // As on the command line: G-buffer views need a G-buffer, the AO view needs SSAO.
  if (m != VisMode::Lit && (!effective || *effective == RenderPath::Forward))
    return fail(at, path, quotedText(visModeName(m)) + " shows G-buffer channels: it needs path deferred or ssao");
  if (m == VisMode::Ao && *effective != RenderPath::DeferredSsao) return fail(at, path, "'ao' needs path ssao");
  return true;
}

namespace {

// The render settings' sections in a scene file's "renderer" block: a section's "mode" is the
// row `mode`, its other keys the rows named `prefix` + key (with '-' for '_').
struct SettingsSection {
  const char* key;     // "ssao"
  const char* mode;    // "ao"
  const char* prefix;  // "ao-"
};
constexpr SettingsSection kSections[] = {
    {"ssao", "ao", "ao-"}, {"shadows", "shadows", "shadow-"}, {"occlusion", "occlusion", "occlusion-"}};

// A table row's name as a scene-file key ("tone-map" is "tone_map"), and back.
std::string jsonKey(std::string option) {
  std::replace(option.begin(), option.end(), '-', '_');
  return option;
}
std::string optionName(std::string key) {
  std::replace(key.begin(), key.end(), '_', '-');
  return key;
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

// The section a table row belongs to, or null for the block's own keys.
const SettingsSection* sectionOf(const std::string& option) {
  for (const SettingsSection& s : kSections)
    if (option == s.mode || startsWith(option, s.prefix)) return &s;
  return nullptr;
}

}  // namespace

bool SceneReader::renderSetting(const JsonValue& v, const std::string& path, const std::string& option) {
  // Values as the command line would give them, checked by the same table row.
  std::string text;
  if (v.isString()) text = v.asString();
  else if (v.isBool()) text = v.asBool() ? "1" : "0";
  else if (v.isNumber()) text = jsonNumber(v);
  else return typeError(v, path, "a string or a number");
  const RenderOption* row = findRenderOption(option);
  EngineOptions scratch;
  if (!row || !row->apply(text, scratch))
    return fail(v, path, "expected " + (row ? row->expected : std::string("a render setting")) + ", found " +
                             (v.isString() ? quotedText(text) : text));
  settings_.render.set(option, text, path);
  return true;
}

bool SceneReader::renderSettings(const JsonValue& v, const std::string& path) {
  // Every key is a row of the render option table (RenderOptionTable), so a setting added
  // there is a scene-file key too: the row's name with '_' ("path", "tone_map"), and three
  // sections group theirs (kSections).
  std::vector<std::string> known;
  for (const SettingsSection& s : kSections) known.push_back(s.key);
  for (const RenderOption& row : renderOptionTable())
    if (!sectionOf(row.name)) known.push_back(jsonKey(row.name));
  checkKeys(v, path, known);
  // The path first, wherever it is written: the view's check reads it.
  if (const JsonValue* p = v.find("path"))
    if (!renderSetting(*p, child(path, "path"), "path")) return false;
  for (const auto& [key, value] : v.members()) {
    if (key == "path" || std::find(known.begin(), known.end(), key) == known.end()) continue;
    const std::string at = child(path, key);
    const SettingsSection* section = nullptr;
    for (const SettingsSection& s : kSections)
      if (key == s.key) section = &s;
    if (!section) {
      const std::string option = optionName(key);
      if (!renderSetting(value, at, option)) return false;
      if (option == "vis") {
        VisMode m;
        parseVisMode(value.asString(), m);  // the row accepted it
        if (!visFitsPath(value, at, m, settings_.renderPath())) return false;
      }
      continue;
    }
    // A section: its mode alone ("off"), or an object of its rows.
    if (value.isString()) {
      if (!renderSetting(value, at, section->mode)) return false;
      continue;
    }
    if (!this->section(value, at)) return false;
    std::vector<std::string> rows{"mode"};
    for (const RenderOption& row : renderOptionTable())
      if (startsWith(row.name, section->prefix)) rows.push_back(jsonKey(row.name + std::strlen(section->prefix)));
    checkKeys(value, at, rows);
    for (const auto& [rowKey, rowValue] : value.members()) {
      if (std::find(rows.begin(), rows.end(), rowKey) == rows.end()) continue;
      const std::string option = optionName(rowKey == "mode" ? section->mode : section->prefix + rowKey);
      if (!renderSetting(rowValue, child(at, rowKey), option)) return false;
    }
  }
  return true;
}

bool SceneReader::texture(const JsonValue& v, const std::string& path, ColorSpace space,
                          std::shared_ptr<Texture>& out) {
  const char* expected =
      "a texture: \"file.png\", {\"file\": ..., \"color_space\": ...}, {\"checker\": {...}}, "
      "{\"matcap\": NAME} or {\"normal_studs\": {...}}";
  std::string file;
  const JsonValue* fileAt = &v;
  std::string filePath = path;
  if (v.isString()) {
    file = v.asString();
  } else if (!v.isObject() || v.size() == 0) {
    return typeError(v, path, expected);
  } else if (v.has("file")) {
    checkKeys(v, path, {"file", "color_space"});
    if (!string(v, "file", path, file)) return false;
    fileAt = &v.get("file");
    filePath = path + ".file";
    std::string cs;
    if (!string(v, "color_space", path, cs)) return false;
    if (cs == "linear")
      space = ColorSpace::Linear;
    else if (cs == "srgb")
      space = ColorSpace::Srgb;
    else if (v.has("color_space"))
      return fail(v.get("color_space"), path + ".color_space", "expected \"srgb\" or \"linear\"");
  } else if (const JsonValue* c = v.find("checker")) {
    checkKeys(v, path, {"checker"});
    const std::string cpath = path + ".checker";
    if (!section(*c, cpath)) return false;
    checkKeys(*c, cpath, {"size", "cells", "colors"});
    int size = 64, cells = 8;
    if (!integer(*c, "size", cpath, size, 1, 4096) ||
        !integer(*c, "cells", cpath, cells, 1, size) || !texels(*c, cpath, size))
      return false;
    glm::u8vec4 a(255), b(0, 0, 0, 255);
    if (const JsonValue* colors = c->find("colors")) {
      if (!colors->isArray() || colors->size() != 2)
        return typeError(*colors, cpath + ".colors", "an array of 2 colours");
      if (!colorBytes((*colors)[0], cpath + ".colors[0]", a) ||
          !colorBytes((*colors)[1], cpath + ".colors[1]", b))
        return false;
    }
    out = Texture::checker(size, cells, a, b);
    return true;
  } else if (const JsonValue* m = v.find("matcap")) {
    checkKeys(v, path, {"matcap"});
    const auto names = procedural::matcapNames();
    if (!m->isString() || std::find(names.begin(), names.end(), m->asString()) == names.end())
      return fail(*m, path + ".matcap", "expected one of the generated matcaps: " + joined(names));
    if (!texels(*m, path + ".matcap", procedural::kMatcapSize)) return false;
    out = procedural::matcap(m->asString());
    return true;
  } else if (const JsonValue* s = v.find("normal_studs")) {
    checkKeys(v, path, {"normal_studs"});
    const std::string spath = path + ".normal_studs";
    if (!section(*s, spath)) return false;
    checkKeys(*s, spath, {"size", "cells"});
    int size = 256, cells = 4;
    if (!integer(*s, "size", spath, size, 8, 4096) || !integer(*s, "cells", spath, cells, 1, 64) ||
        !texels(*s, spath, size))
      return false;
    out = procedural::studNormalMap(size, cells);
    return true;
  } else {
    return typeError(v, path, expected);
  }
  if (file.empty()) return fail(*fileAt, filePath, "the texture file name is empty");
  const std::string resolved = resolve(file);
  // As Texture::fromFileOrPlaceholder: a missing or refused texture shows, it does not stop
  // the scene.
  std::string warning;
  if (!inside(resolved, warning)) {
    warn(*fileAt, filePath, warning + " (showing the placeholder texture)");
    out = Texture::placeholder();
    return true;
  }
  out = textures_.load(resolved, space, warning);
  if (!warning.empty()) warn(*fileAt, filePath, warning);
  return true;
}

bool SceneReader::material(const JsonValue& v, const std::string& path,
                           std::shared_ptr<Material>& out) {
  if (!section(v, path)) return false;
  std::string type = "phong", name;
  if (!string(v, "type", path, type) || !string(v, "name", path, name)) return false;
  glm::vec3 diffuse(1.0f);
  std::shared_ptr<Texture> map;
  const auto diffuseMap = [&]() {
    const JsonValue* t = v.find("texture");
    return !t || texture(*t, path + ".texture", ColorSpace::Srgb, map);
  };
  if (type == "basic") {
    checkKeys(v, path, {"type", "name", "color", "texture"});
    if (!color(v, "color", path, diffuse) || !diffuseMap()) return false;
    out = Material::basic(diffuse, map);
  } else if (type == "phong") {
    checkKeys(v, path, {"type", "name", "diffuse", "specular", "shininess", "texture"});
    glm::vec3 specular(0.5f);
    float shininess = 32.0f;
    if (!color(v, "diffuse", path, diffuse) || !color(v, "specular", path, specular) ||
        !positive(v, "shininess", path, shininess) || !diffuseMap())
      return false;
    out = Material::phong(diffuse, specular, shininess, map);
  } else if (type == "rim") {
    checkKeys(v, path, {"type", "name", "diffuse", "rim_color", "rim_power"});
    glm::vec3 rimColor(1.0f);
    float power = 3.0f;
    if (!color(v, "diffuse", path, diffuse) || !color(v, "rim_color", path, rimColor) ||
        !positive(v, "rim_power", path, power))
      return false;
    out = Material::rim(diffuse, rimColor, power);
  } else if (type == "matcap") {
    checkKeys(v, path, {"type", "name", "matcap"});
    const JsonValue* m = v.find("matcap");
    if (!m) return fail(v, path, "a matcap material needs \"matcap\": a texture");
    std::shared_ptr<Texture> matcap;
    if (!texture(*m, path + ".matcap", ColorSpace::Srgb, matcap)) return false;
    out = Material::matcap(matcap);
  } else if (type == "normal_mapped") {
    checkKeys(v, path, {"type", "name", "diffuse", "normal_map", "normal_scale", "texture"});
    const JsonValue* n = v.find("normal_map");
    if (!n) return fail(v, path, "a normal_mapped material needs \"normal_map\": a texture");
    std::shared_ptr<Texture> normals;
    float scale = 1.0f;
    // Normal maps are data: Linear, unless the file says otherwise.
    if (!color(v, "diffuse", path, diffuse) ||
        !texture(*n, path + ".normal_map", ColorSpace::Linear, normals) ||
        !number(v, "normal_scale", path, scale) || !diffuseMap())
      return false;
    out = Material::normalMapped(diffuse, normals, scale, map);
  } else {
    return fail(v.get("type"), path + ".type",
                "unknown material type " + quotedText(type) +
                    " (expected basic, phong, rim, matcap or normal_mapped)");
  }
  if (!name.empty()) out->setName(name);
  return true;
}

bool SceneReader::transform(const JsonValue& v, const std::string& path, ObjectSpec& spec) {
  if (!section(v, path)) return false;
  checkKeys(v, path, {"position", "rotation", "quaternion", "look_at", "up", "scale"});
  glm::vec3 position(0.0f), euler(0.0f), target(0.0f), up(0, 1, 0), scale(1.0f);
  glm::vec4 q(0, 0, 0, 1);
  if (!vec3(v, "position", path, position) || !vec3(v, "rotation", path, euler) ||
      !vec3(v, "look_at", path, target) || !vec3(v, "up", path, up))
    return false;
  if (const JsonValue* qv = v.find("quaternion")) {
    if (!numbers(*qv, path + ".quaternion", 4, &q.x)) return false;
    if (!(glm::length(q) > 1e-6f)) return fail(*qv, path + ".quaternion", "must not be zero");
  }
  const int orientations =
      int(v.has("rotation")) + int(v.has("quaternion")) + int(v.has("look_at"));
  if (orientations > 1)
    return fail(v, path, "give one of rotation, quaternion and look_at, not several");
  if (v.has("up") && !v.has("look_at")) warn(v.get("up"), path + ".up", "only used with look_at");
  if (const JsonValue* s = v.find("scale")) {
    if (s->isNumber()) {
      float u = 1.0f;
      if (!number(v, "scale", path, u)) return false;
      scale = glm::vec3(u);
    } else if (!numbers(*s, path + ".scale", 3, &scale.x)) {
      return false;
    }
  }
  const bool hasRotation = v.has("rotation"), hasQuaternion = v.has("quaternion"),
             hasLookAt = v.has("look_at");
  spec.steps.push_back([=](GameObject& o) {
    Transform& t = o.transform();
    t.setPosition(position);
    // Euler angles as Transform::rotate takes them: about the object's own x, then y, then z.
    if (hasRotation) t.rotate(euler.x, euler.y, euler.z);
    if (hasQuaternion) t.setRotation(glm::quat(q.w, q.x, q.y, q.z));  // the file says x, y, z, w
    if (hasLookAt) t.lookAt(target, up);
    t.setScale(scale);
  });
  return true;
}

bool SceneReader::mesh(const JsonValue& v, const std::string& path, ObjectSpec& spec,
                       std::shared_ptr<const PackedMesh>& model,
                       const std::vector<ObjMaterial>*& mtl) {
  if (!section(v, path)) return false;
  if (v.has("model") == v.has("primitive"))
    return fail(v, path,
                "a mesh is {\"primitive\": cube|plane|sphere|torus|cylinder, ...} or "
                "{\"model\": \"file.obj\"}");
  if (v.has("model")) {
    checkKeys(v, path, {"model", "compact"});
    std::string file;
    bool compact = load_.obj.encoding == VertexEncoding::Compact;
    if (!string(v, "model", path, file) || !boolean(v, "compact", path, compact)) return false;
    if (file.empty()) return fail(v.get("model"), path + ".model", "the model file name is empty");
    ModelLoadOptions options = load_;
    options.obj.encoding = compact ? VertexEncoding::Compact : VertexEncoding::Exact;
    const std::string resolved = resolve(file);
    if (std::string why; !inside(resolved, why)) return fail(v.get("model"), path + ".model", why);
    if (isGltfPath(resolved)) {
      if (v.has("compact")) warn(v.get("compact"), path + ".compact", "a glTF model is drawn as its file stores it; ignored");
      auto& gltf = gltfModels_[resolved];
      if (!gltf) {
        auto loaded = std::make_shared<GltfModel>();
        GltfLoadOptions gltfOptions;
        gltfOptions.allowOutsidePaths = load_.obj.allowOutsidePaths;
        std::string error;
        if (!loadGltf(resolved, *loaded, error, gltfOptions)) return fail(v.get("model"), path + ".model", error);
        for (const std::string& w : loaded->warnings) settings_.warnings.push_back(w);
        gltf = std::move(loaded);
      }
      spec.gltf = gltf;
      return true;
    }
    auto& cached = models_[{resolved, int(options.obj.encoding)}];
    if (!cached) {
      auto data = std::make_shared<PackedMesh>();
      ObjLoadReport report;
      std::string error;
      if (!loadModel(resolved, options, *data, error, &report)) {
        // The loader's messages start with the file they are about; others get its name.
        if (error.rfind(resolved, 0) != 0) error = resolved + ": " + error;
        return fail(v.get("model"), path + ".model", error);
      }
      size_t from = 0;
      while (from < report.warnings.size()) {
        size_t nl = report.warnings.find('\n', from);
        if (nl == std::string::npos) nl = report.warnings.size();
        if (nl > from) settings_.warnings.push_back(report.warnings.substr(from, nl - from));
        from = nl + 1;
      }
      settings_.models.push_back(std::move(report));
      cached = std::move(data);
    }
    model = cached;
    mtl = &cached->materials;
    spec.steps.push_back([model](GameObject& o) { o.addComponent<Mesh>()->setData(model); });
    return true;
  }
  std::string primitive;
  if (!string(v, "primitive", path, primitive)) return false;
  // Vertex grids stay below 4 M vertices: a typo like 100000 segments must not exhaust memory.
  const auto gridOk = [&](int a, int b) {
    if (int64_t(a + 1) * (b + 1) <= (int64_t(1) << 22)) return true;
    return fail(v, path, "too many segments: " + std::to_string(a) + " x " + std::to_string(b));
  };
  MeshShape shape;
  if (primitive == "cube") {
    checkKeys(v, path, {"primitive", "size"});
    float size = 1.0f;
    if (!positive(v, "size", path, size)) return false;
    shape = primitives::cube(size);
  } else if (primitive == "plane") {
    checkKeys(v, path, {"primitive", "width", "depth", "uv_repeat"});
    float width = 1.0f, depth = 1.0f, repeat = 1.0f;
    if (!positive(v, "width", path, width) || !positive(v, "depth", path, depth) ||
        !positive(v, "uv_repeat", path, repeat))
      return false;
    shape = primitives::plane(width, depth, repeat);
  } else if (primitive == "sphere") {
    checkKeys(v, path, {"primitive", "radius", "segments", "rings"});
    float radius = 0.5f;
    int segments = 32, rings = 16;
    if (!positive(v, "radius", path, radius) || !integer(v, "segments", path, segments, 3, 4096) ||
        !integer(v, "rings", path, rings, 2, 4096) || !gridOk(segments, rings) ||
        !vertices(v, path, int64_t(segments + 1) * (rings + 1)))
      return false;
    shape = primitives::uvSphere(radius, segments, rings);
  } else if (primitive == "torus") {
    checkKeys(v, path,
              {"primitive", "major_radius", "minor_radius", "major_segments", "minor_segments"});
    float major = 0.5f, minor = 0.2f;
    int majorSegments = 48, minorSegments = 24;
    if (!positive(v, "major_radius", path, major) || !positive(v, "minor_radius", path, minor) ||
        !integer(v, "major_segments", path, majorSegments, 3, 4096) ||
        !integer(v, "minor_segments", path, minorSegments, 3, 4096) ||
        !gridOk(majorSegments, minorSegments) ||
        !vertices(v, path, int64_t(majorSegments + 1) * (minorSegments + 1)))
      return false;
    shape = primitives::torus(major, minor, majorSegments, minorSegments);
  } else if (primitive == "cylinder") {
    checkKeys(v, path, {"primitive", "radius", "height", "segments"});
    float radius = 0.5f, height = 1.0f;
    int segments = 32;
    if (!positive(v, "radius", path, radius) || !positive(v, "height", path, height) ||
        !integer(v, "segments", path, segments, 3, 1 << 20) ||
        !vertices(v, path, 4 * int64_t(segments) + 6))  // the side's grid and two capped fans
      return false;
    shape = primitives::cylinder(radius, height, segments);
  } else {
    return fail(
        v.get("primitive"), path + ".primitive",
        "unknown primitive " + quotedText(primitive) + " (expected cube, plane, sphere, torus or cylinder)");
  }
  auto data = std::make_shared<MeshData>(primitives::single(std::move(shape)));
  spec.steps.push_back([data](GameObject& o) { o.addComponent<Mesh>()->setData(*data); });
  return true;
}

bool SceneReader::light(const JsonValue& v, const std::string& path, ObjectSpec& spec) {
  if (!section(v, path)) return false;
  checkKeys(v, path, {"type", "color", "diffuse", "specular", "ambient", "intensity", "range", "shadows"});
  std::string type;
  if (!string(v, "type", path, type)) return false;
  if (!v.has("type")) return fail(v, path, "a light needs \"type\": directional or point");
  Light::Type t;
  if (type == "directional")
    t = Light::Type::Directional;
  else if (type == "point")
    t = Light::Type::Point;
  else if (type == "spot")
    return fail(v.get("type"), path + ".type",
                "spot lights are not in the engine yet (expected directional or point)");
  else
    return fail(v.get("type"), path + ".type",
                "unknown light type " + quotedText(type) + " (expected directional or point)");
  // Light's own defaults, from a default-constructed one (one place keeps them).
  GameObject holder;
  const Light defaults(holder);
  glm::vec3 ambient = defaults.ambient, diffuse = defaults.diffuse, specular = defaults.specular;
  float intensity = defaults.intensity, range = defaults.range;
  if (!color(v, "color", path, diffuse)) return false;
  if (v.has("color")) specular = diffuse;  // the light's colour, in highlights too
  if (!color(v, "diffuse", path, diffuse) || !color(v, "specular", path, specular) ||
      !color(v, "ambient", path, ambient) || !number(v, "intensity", path, intensity) ||
      !positive(v, "range", path, range))
    return false;
  if (intensity < 0.0f)
    return fail(v.get("intensity"), path + ".intensity", "must not be negative");
  if (t == Light::Type::Directional && v.has("range"))
    warn(v.get("range"), path + ".range", "directional lights have no range; ignored");
  bool shadows = defaults.castShadows;
  if (!boolean(v, "shadows", path, shadows)) return false;
  if (t == Light::Type::Point && shadows)
    warn(v.get("shadows"), path + ".shadows", "point lights cast no shadows yet; ignored");
  spec.steps.push_back([=](GameObject& o) {
    Light* light = o.addComponent<Light>();
    light->type = t;
    light->ambient = ambient;
    light->diffuse = diffuse;
    light->specular = specular;
    light->intensity = intensity;
    light->range = range;
    light->castShadows = shadows && t == Light::Type::Directional;
  });
  return true;
}

bool SceneReader::camera(const JsonValue& v, const std::string& path, ObjectSpec& spec) {
  if (!section(v, path)) return false;
  checkKeys(v, path, {"fov", "near", "far", "renderer"});
  GameObject holder;
  const Camera defaults(holder);
  float fov = defaults.fieldOfView(), nearPlane = defaults.nearPlane(),
        farPlane = defaults.farPlane();
  if (!number(v, "fov", path, fov) || !positive(v, "near", path, nearPlane) ||
      !positive(v, "far", path, farPlane))
    return false;
  if (!(fov > 0.0f && fov < 180.0f))
    return fail(v.get("fov"), child(path, "fov"), "a vertical field of view in degrees: 0 to 180");
  if (!(nearPlane < farPlane))
    return fail(v.has("far") ? v.get("far") : v.get("near"), path,
                "near (" + std::to_string(nearPlane) + ") must be less than far (" +
                    std::to_string(farPlane) + ")");
  std::optional<RenderPath> renderPath;
  std::optional<VisMode> visMode;
  if (const JsonValue* r = v.find("renderer"))
    if (!renderer(*r, child(path, "renderer"), renderPath, visMode)) return false;
  const bool planes = v.has("near") || v.has("far");
  spec.steps.push_back([=](GameObject& o) {
    Camera* c = o.addComponent<Camera>();
    c->setFieldOfView(fov);
    if (planes) c->setClipPlanes(nearPlane, farPlane);
    c->renderPath = renderPath;
    c->visMode = visMode;
  });
  spec.hasCamera = true;
  return true;
}

bool SceneReader::guiText(const JsonValue& v, const std::string& path, ObjectSpec& spec) {
  if (!section(v, path)) return false;
  checkKeys(v, path, {"text", "position", "size", "color", "font"});
  GameObject holder;
  const GuiText defaults(holder);
  std::string text = defaults.text, font;
  glm::vec2 position = defaults.position;
  float size = defaults.size;
  glm::vec4 color = defaults.color;
  if (const JsonValue* t = v.find("text")) {
    if (!t->isString()) return typeError(*t, child(path, "text"), "a string");
    // Laid out and drawn every frame: 5 MB of text cost 2 GB and seconds. Longer text is cut
    // at text.chars characters (UTF-8), before it is copied.
    const std::string& full = t->asString();
    const int64_t most = inputLimits().textChars;
    int64_t chars = 0;
    size_t cut = 0;
    while (cut < full.size()) {
      if ((static_cast<unsigned char>(full[cut]) & 0xC0) != 0x80 && chars++ == most) break;
      ++cut;
    }
    if (cut < full.size()) {
      int64_t total = chars;
      for (size_t i = cut + 1; i < full.size(); ++i)
        total += (static_cast<unsigned char>(full[i]) & 0xC0) != 0x80;
      warn(*t, child(path, "text"),
           std::to_string(total) + " characters is " + overLimit(&InputLimits::textChars) +
               "; cut there (it begins " + quotedText(full) + ") [" +
               std::string(errorIdName(ErrorId::InputLimit)) + "]");
    }
    text.assign(full, 0, cut);
  }
  if (!vec2(v, "position", path, position) || !positive(v, "size", path, size) ||
      !color4(v, "color", path, color) || !string(v, "font", path, font))
    return false;
  if (!font.empty()) {
    font = resolve(font);
    if (std::string why; !inside(font, why)) return fail(v.get("font"), child(path, "font"), why);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(font, ec))
      return fail(v.get("font"), child(path, "font"), "font file not found: " + cappedText(font));
  }
  spec.steps.push_back([=](GameObject& o) {
    GuiText* g = o.addComponent<GuiText>();
    g->text = text;
    g->position = position;
    g->size = size;
    g->color = color;
    g->font = font;
  });
  return true;
}

bool SceneReader::scripts(const JsonValue& v, const std::string& path, ObjectSpec& spec) {
  if (!v.isArray()) return typeError(v, path, "an array of scripts");
  for (size_t i = 0; i < v.size(); ++i) {
    const JsonValue& s = v[i];
    const std::string spath = path + "[" + std::to_string(i) + "]";
    if (!section(s, spath)) return false;
    std::string type;
    if (!string(s, "type", spath, type)) return false;
    if (!s.has("type")) return fail(s, spath, "a script needs \"type\"");
    const std::optional<ScriptType> found = findScriptType(type);
    if (!found) return unknownScript(s.get("type"), child(spath, "type"));
    if (!found->parameters.empty()) {
      std::vector<std::string> known = found->parameters;
      known.insert(known.begin(), "type");
      checkKeys(s, spath, known);
    }
    spec.scripts.push_back({found->factory, &s, where(s, spath) + " (script " + quotedText(type) + ")"});
  }
  return true;
}

bool SceneReader::object(const JsonValue& v, size_t index) {
  const std::string path = "objects[" + std::to_string(index) + "]";
  object_.clear();
  if (!section(v, path)) return false;
  ObjectSpec spec;
  spec.path = path;
  if (!string(v, "name", path, spec.name)) return false;
  object_ = spec.name;
  if (spec.name.empty()) spec.name = "GameObject";  // the engine's default name
  checkKeys(v, path,
            {"name", "parent", "active", "transform", "mesh", "material", "light", "camera",
             "gui_text", "scripts", "cast_shadows", "receive_shadows"});
  bool active = true, castShadows = true, receiveShadows = true;
  if (!string(v, "parent", path, spec.parentName) || !boolean(v, "active", path, active) ||
      !boolean(v, "cast_shadows", path, castShadows) || !boolean(v, "receive_shadows", path, receiveShadows))
    return false;
  if (v.has("parent")) spec.parentAt = &v.get("parent");
  if (const JsonValue* t = v.find("transform"))
    if (!transform(*t, child(path, "transform"), spec)) return false;

  std::shared_ptr<const PackedMesh> model;
  const std::vector<ObjMaterial>* mtl = nullptr;
  const JsonValue* m = v.find("mesh");
  if (m && !mesh(*m, child(path, "mesh"), spec, model, mtl)) return false;
  std::shared_ptr<Material> material;
  if (const JsonValue* mat = v.find("material")) {
    if (!this->material(*mat, child(path, "material"), material)) return false;
    if (!m) warn(*mat, child(path, "material"), "no mesh to draw with it; ignored");
  }
  if (m && spec.gltf) {
    if (material) warn(v.get("material"), child(path, "material"), "a glTF model brings its own materials; ignored");
  } else if (m) {
    std::vector<std::shared_ptr<Material>> perShape;
    if (material) {
      perShape.push_back(material);
    } else if (model) {
      // As --model shows a model: each shape's MTL material, a neutral grey where it has none.
      std::vector<std::shared_ptr<Material>> fromFile;
      std::string warning;
      for (const ObjMaterial& o : *mtl) {
        fromFile.push_back(fromObjMaterial(o, textures_, warning));
        if (!warning.empty()) warn(*m, child(path, "mesh"), warning);
      }
      const auto grey = Material::phong(srgb(0.78f, 0.78f, 0.75f), glm::vec3(0.3f), 32.0f);
      for (const PackedShape& s : model->shapes)
        perShape.push_back(s.materialIndex >= 0 ? fromFile[size_t(s.materialIndex)] : grey);
    }
    // No material at all: the renderer's default one.
    spec.steps.push_back([perShape, castShadows, receiveShadows](GameObject& o) {
      MeshRenderer* r = o.addComponent<MeshRenderer>();
      r->setMaterials(perShape);
      r->castShadows = castShadows;
      r->receiveShadows = receiveShadows;
    });
  } else if (v.has("cast_shadows") || v.has("receive_shadows")) {
    warn(v.has("cast_shadows") ? v.get("cast_shadows") : v.get("receive_shadows"), path,
         "cast_shadows/receive_shadows need a mesh; ignored");
  }
  if (const JsonValue* l = v.find("light"))
    if (!light(*l, child(path, "light"), spec)) return false;
  if (const JsonValue* c = v.find("camera"))
    if (!camera(*c, child(path, "camera"), spec)) return false;
  if (const JsonValue* g = v.find("gui_text"))
    if (!guiText(*g, child(path, "gui_text"), spec)) return false;
  if (const JsonValue* s = v.find("scripts"))
    if (!scripts(*s, child(path, "scripts"), spec)) return false;
  if (!active) spec.steps.push_back([](GameObject& o) { o.setActive(false); });
  specs_.push_back(std::move(spec));
  return true;
}

bool SceneReader::resolveParents() {
  std::map<std::string, std::vector<int>> byName;
  for (size_t i = 0; i < specs_.size(); ++i) byName[specs_[i].name].push_back(int(i));
  for (size_t i = 0; i < specs_.size(); ++i) {
    ObjectSpec& spec = specs_[i];
    if (!spec.parentAt) continue;
    object_ = spec.name;
    const std::string path = child(spec.path, "parent");
    auto it = byName.find(spec.parentName);
    if (it == byName.end())
      return fail(*spec.parentAt, path,
                  "no object in this file is named " + quotedText(spec.parentName), ErrorId::SceneParent);
    if (it->second.size() > 1)
      return fail(*spec.parentAt, path,
                  std::to_string(it->second.size()) + " objects are named " + quotedText(spec.parentName) +
                      ": a parent's name must be unique",
                  ErrorId::SceneParent);
    if (it->second[0] == int(i))
      return fail(*spec.parentAt, path, "an object cannot parent itself", ErrorId::SceneParent);
    spec.parent = it->second[0];
  }
  // One parent each, so following parents either ends or loops; 1 = on the current walk.
  std::vector<int> state(specs_.size(), 0);
  for (size_t start = 0; start < specs_.size(); ++start) {
    std::vector<int> walk;
    int j = int(start);
    while (j >= 0 && state[size_t(j)] == 0) {
      state[size_t(j)] = 1;
      walk.push_back(j);
      j = specs_[size_t(j)].parent;
    }
    if (j >= 0 && state[size_t(j)] == 1) {
      const auto named = [&](int k) { return cappedText(specs_[size_t(k)].name); };
      // At most 16 of them: a cycle through 100000 objects is one line, not megabytes.
      std::string cycle = named(j);
      size_t length = 1;
      for (int k = specs_[size_t(j)].parent; k != j; k = specs_[size_t(k)].parent, ++length)
        if (length < 16) cycle += " -> " + named(k);
      if (length > 16) cycle += " -> ... (" + std::to_string(length) + " objects)";
      cycle += " -> " + named(j);
      object_ = specs_[size_t(j)].name;
      return fail(*specs_[size_t(j)].parentAt, child(specs_[size_t(j)].path, "parent"),
                  "the parents form a cycle: " + cycle, ErrorId::SceneParent);
    }
    for (int k : walk) state[size_t(k)] = 2;
  }
  // Ancestors per object, from the root down (each walk stops at one already counted).
  std::vector<int> depth(specs_.size(), -1);
  for (size_t start = 0; start < specs_.size(); ++start) {
    std::vector<int> walk;
    for (int j = int(start); j >= 0 && depth[size_t(j)] < 0; j = specs_[size_t(j)].parent)
      walk.push_back(j);
    for (auto it = walk.rbegin(); it != walk.rend(); ++it) {
      const int parent = specs_[size_t(*it)].parent;
      depth[size_t(*it)] = parent < 0 ? 0 : depth[size_t(parent)] + 1;
      if (depth[size_t(*it)] > limits_.parentDepth) {
        const ObjectSpec& deep = specs_[size_t(*it)];
        object_ = deep.name;
        return fail(*deep.parentAt, child(deep.path, "parent"),
                    "more than " + std::to_string(limits_.parentDepth) +
                        " ancestors (scene.parent-depth)",
                    ErrorId::SceneParent);
      }
    }
  }
  object_.clear();
  return true;
}

bool SceneReader::read(const JsonValue& root) {
  if (!root.isObject()) return typeError(root, "", "an object with \"objects\"");
  checkKeys(root, "", {"version", "background", "renderer", "allow_outside_paths", "objects"});
  if (const JsonValue* version = root.find("version"))
    if (!version->isInt() || version->asInt() != 1)
      return fail(*version, "version", "this engine reads version 1 scene files");
  // The file's own say on where its files and its models' files may come from: true lets
  // them lie outside its folder (as --allow-outside-paths does); false keeps the default.
  bool allowOutside = false;
  if (!boolean(root, "allow_outside_paths", "", allowOutside)) return false;
  if (allowOutside) load_.obj.allowOutsidePaths = true;
  if (root.has("background")) {
    glm::vec3 background(0.0f);
    if (!color(root, "background", "", background)) return false;
    background_ = background;
  }
  // Before the objects: a camera's view is checked against the file's render path.
  if (const JsonValue* r = root.find("renderer"))
    if (!section(*r, "renderer") || !renderSettings(*r, "renderer")) return false;
  if (const JsonValue* objects = root.find("objects")) {
    if (!objects->isArray()) return typeError(*objects, "objects", "an array of objects");
    // Unknown script types first: they must not wait for a town's model to load.
    for (size_t i = 0; i < objects->size(); ++i) {
      const JsonValue& o = (*objects)[i];
      object_ = o.get("name").asString();
      const JsonValue& list = o.get("scripts");
      for (size_t j = 0; j < list.size() && list.isArray(); ++j) {
        const JsonValue& type = list[j].get("type");
        if (type.isString() && !isSceneScriptRegistered(type.asString()))
          return unknownScript(
              type, "objects[" + std::to_string(i) + "].scripts[" + std::to_string(j) + "].type");
      }
    }
    for (size_t i = 0; i < objects->size(); ++i)
      if (!object((*objects)[i], i)) return false;
  }
  object_.clear();
  if (!resolveParents()) return false;
  if (std::none_of(specs_.begin(), specs_.end(), [](const ObjectSpec& s) { return s.hasCamera; }))
    warn(root.has("objects") ? root.get("objects") : root, "objects",
         "no object has a camera: nothing will be drawn");
  return true;
}

bool SceneReader::build(Scene& scene) {
  if (background_) scene.background = *background_;
  std::vector<GameObject*> made;
  made.reserve(specs_.size());
  for (const ObjectSpec& spec : specs_) {
    GameObject& o = scene.createObject(spec.name);
    for (const auto& step : spec.steps) step(o);
    if (spec.gltf) {
      GltfSceneReport report;
      GameObject& model = addGltfModel(*spec.gltf, spec.name + " (glTF)", scene, textures_, &report);
      model.transform().setParent(&o.transform());
      for (const std::string& w : report.warnings)
        if (std::find(settings_.warnings.begin(), settings_.warnings.end(), w) == settings_.warnings.end())
          settings_.warnings.push_back(w);
    }
    made.push_back(&o);
  }
  for (size_t i = 0; i < specs_.size(); ++i)
    if (specs_[i].parent >= 0)
      made[i]->transform().setParent(&made[size_t(specs_[i].parent)]->transform());
  // Scripts last: a factory may look for other objects of the file (a camera rig, say).
  for (size_t i = 0; i < specs_.size(); ++i)
    for (const ScriptSpec& s : specs_[i].scripts) {
      std::string error;
      if (!s.factory(*made[i], *s.params, error)) {
        error_ = withErrorId(ErrorId::SceneInvalid, s.where + ": " + error);
        return false;
      }
    }
  return true;
}

}  // namespace

std::optional<RenderPath> SceneFileSettings::renderPath() const {
  RenderPath p;
  const std::string* v = render.value("path");
  if (v && parseRenderPath(*v, p)) return p;
  return std::nullopt;
}

std::optional<VisMode> SceneFileSettings::visMode() const {
  VisMode m;
  const std::string* v = render.value("vis");
  if (v && parseVisMode(*v, m)) return m;
  return std::nullopt;
}

void applySceneFileSettings(const SceneFileSettings& s, EngineOptions& options) {
  std::string error;
  // The reader checked every value against its row: a refusal here is a bug, not input.
  if (!applyRenderOverlay(s.render, options, error)) log::error() << "scene file settings: " << error;
}

void applySceneFileSettings(const SceneFileSettings& s, EngineOptions& options,
                            SceneRenderer& renderer) {
  applySceneFileSettings(s, options);
  configureRenderer(renderer, options);
}

std::vector<std::string> applySceneFileSettings(const SceneFileSettings& s, Scene& scene) {
  std::vector<std::string> late;
  Camera* cam = scene.currentCamera();
  const std::optional<RenderPath> path = s.renderPath();
  const std::optional<VisMode> vis = s.visMode();
  // A camera that chose its renderer keeps its whole choice: a file's G-buffer view means
  // nothing to a forward camera.
  if (cam && !cam->renderPath) {
    cam->renderPath = path;
    if (!cam->visMode) cam->visMode = vis;
  } else if (!cam && (path || vis)) {
    late.push_back("renderer.path/vis (no camera)");
  }
  for (const RenderOverlay::Entry& e : s.render.entries)
    if (e.option != "path" && e.option != "vis") late.push_back(e.where);
  return late;
}

bool loadSceneText(std::string_view text, const std::string& nameForErrors,
                   const std::string& baseFolder, Scene& scene, SceneFileSettings& settings,
                   std::string& error, const ModelLoadOptions& load,
                   const SceneFileLimits& limits) {
  settings = SceneFileSettings{};
  JsonValue root;
  if (!parseJson(text, root, error, nameForErrors)) return false;
  SceneReader reader(nameForErrors, baseFolder, load, limits, settings, error);
  return reader.read(root) && reader.build(scene);
}

bool loadSceneFile(const std::string& path, Scene& scene, SceneFileSettings& settings,
                   std::string& error, const ModelLoadOptions& load,
                   const SceneFileLimits& limits) {
  settings = SceneFileSettings{};
  JsonValue root;
  if (!readJsonFile(path, root, error)) return false;
  SceneReader reader(path, std::filesystem::path(path).parent_path().string(), load, limits,
                     settings, error);
  return reader.read(root) && reader.build(scene);
}

void registerSceneScript(const std::string& type, SceneScriptFactory factory,
                         std::vector<std::string> parameters) {
  ScriptRegistry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.types[type] = {std::move(factory), std::move(parameters)};
}

bool isSceneScriptRegistered(const std::string& type) { return findScriptType(type).has_value(); }

std::vector<std::string> sceneScriptTypes() {
  ScriptRegistry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& [name, type] : r.types) names.push_back(name);
  return names;
}

}  // namespace td
