// Fuzzes scene files: the JSON reader (nesting depth included) and the scene reader behind
// it (every section, parent references and their cycles, generated meshes and textures).
// Paths resolve in a folder that does not exist, so models and texture files fail to load
// as a missing file would. The generation budget is smaller than the engine's
// (SceneFileLimits{}) so a run stays cheap; tests/unit/SceneFileTest.cpp covers the real one.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/InputLimits.h"
#include "scene/Transform.h"
#include "builders/SceneFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // gui_text's limit within -max_len (text.chars, docs/limits.md).
  static const bool limited = [] {
    td::InputLimits l = td::inputLimits();
    l.textChars = 256;
    td::setInputLimits(l);
    return true;
  }();
  (void)limited;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  td::ModelLoadOptions load;
  load.cache = td::CachePolicy::Off;
  td::SceneFileLimits limits;
  limits.generatedVertices = 1 << 16;
  limits.generatedTexels = 1 << 18;
  limits.parentDepth = 8;  // reachable within -max_len
  td::Scene scene;
  td::SceneFileSettings settings;
  std::string error;
  const std::string name = "fuzz.json";
  if (!td::loadSceneText(text, name, "/nonexistent-fuzz-scene", scene, settings, error, load,
                         limits)) {
    if (error.rfind(name, 0) != 0) std::abort();  // every error names the file
    return 0;
  }
  for (const std::string& w : settings.warnings)
    if (w.empty()) std::abort();
  // Walking the hierarchy proves the parents form a tree (a cycle would never end).
  for (const auto& o : scene.objects()) {
    size_t depth = 0;
    for (const td::Transform* t = &o->transform(); t; t = t->parent())
      if (++depth > scene.objects().size()) std::abort();
  }
  return 0;
}
