#pragma once
#include <algorithm>
#include <climits>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "assets/ModelLoader.h"
#include "core/InputLimits.h"
#include "core/JsonReader.h"
#include "RenderOptionTable.h"
#include "render/RenderSettings.h"
#include "render/ShadowCascades.h"
#include "render/SsaoKernel.h"
#include "scene/Scene.h"

namespace td {

struct EngineOptions;
class SceneRenderer;

// Scenes as data: a JSON file of objects with their transform, mesh, material, light, camera,
// text and scripts (docs/scene-files.md has the format and an example).

// What a scene file asks of the renderer. These are engine options rather than scene state,
// so the loader returns them for the caller to apply; unset means "as the caller chose".
struct SceneFileSettings {
  // The "renderer" block: rows of the render option table and their values, each with its
  // place in the file (merged by applySceneFileSettings through applyRenderOverlay).
  RenderOverlay render;
  std::optional<RenderPath> renderPath() const;  // "path", when the file sets it
  std::optional<VisMode> visMode() const;        // "vis"
  // Unknown keys, missing textures (shown as the placeholder) and the model loader's warnings,
  // each naming the file and where: "FILE:LINE:COL: objects[2].light: unknown key 'colour'".
  std::vector<std::string> warnings;
  std::vector<ObjLoadReport> models;  // one per model file loaded, in file order
};

// What one file may ask for. Generated meshes and textures, summed over all its objects: each
// primitive and generated texture has its own bound (4 M vertices, 4096 x 4096 texels), but a
// file could ask for the largest in every object, gigabytes from kilobytes; over a budget is
// an error naming the object. Models and texture files are bounded by their own size instead.
// The defaults are the process's InputLimits (docs/limits.md) when the struct is made.
struct SceneFileLimits {
  int64_t generatedVertices = inputLimits().generatedVertices;  // scene.generated-vertices
  int64_t generatedTexels = inputLimits().generatedTexels;      // scene.generated-texels
  // scene.parent-depth: how long a chain of parents may be. World matrices cost linear time
  // in the depth (Transform), but no scene needs thousands of ancestors: a file of 100000
  // chained objects is refused by name.
  int parentDepth = int(std::min<int64_t>(inputLimits().parentDepth, INT32_MAX));
};

// Before the engine starts: copies what the file set into `options`, as the same command-line
// flags would (the file's keys are the option table's rows).
void applySceneFileSettings(const SceneFileSettings& settings, EngineOptions& options);

// While the engine runs, with its renderer at hand: the same on `options` (the engine's), then
// all of them handed to `renderer` (configureRenderer), which uses them from the next frame on.
void applySceneFileSettings(const SceneFileSettings& settings, EngineOptions& options,
                            SceneRenderer& renderer);

// Once the engine runs, with only its scene at hand (the renderer took the options when the
// engine started): the render path and view become the current camera's override, unless that
// camera chose its own. Returns the settings that can no longer take effect (G-buffer layout,
// SSAO), named for a warning.
std::vector<std::string> applySceneFileSettings(const SceneFileSettings& settings, Scene& scene);

// Loads the scene file at `path` into `scene`: model, texture and font paths in it are relative
// to the file's folder. False with `error` as "FILE:LINE:COL: objects[2].light.type (object
// 'lamp'): what is wrong". The file is parsed, checked and its models and textures loaded
// before the scene is touched, so a bad file leaves the scene as it was; only a script
// factory failing (bad script parameters) can leave the objects built so far behind.
bool loadSceneFile(const std::string& path, Scene& scene, SceneFileSettings& settings,
                   std::string& error, const ModelLoadOptions& load = {},
                   const SceneFileLimits& limits = {});

// The same for text in memory (the browser page): `nameForErrors` names it in messages and
// relative paths resolve against `baseFolder` ("" = the working directory).
bool loadSceneText(std::string_view text, const std::string& nameForErrors,
                   const std::string& baseFolder, Scene& scene, SceneFileSettings& settings,
                   std::string& error, const ModelLoadOptions& load = {},
                   const SceneFileLimits& limits = {});

// Scripts in scene files are made by name: a factory adds its Script to the object, reading
// its parameters from `params` (the script's JSON object, "type" included). False with `error`
// saying what is wrong with the parameters; the loader adds the file and object to it.
using SceneScriptFactory =
    std::function<bool(GameObject& object, const JsonValue& params, std::string& error)>;

// Registers (or replaces) the factory for a script type. `parameters` lists the keys it reads:
// others are warned about, as everywhere in the file (empty: the factory checks its own).
// Built in: "spin" {axis, degrees_per_second} and "frame_time" (the frame-time overlay text).
// Register before loading; registration is thread-safe.
void registerSceneScript(const std::string& type, SceneScriptFactory factory,
                         std::vector<std::string> parameters = {});
bool isSceneScriptRegistered(const std::string& type);
std::vector<std::string> sceneScriptTypes();  // sorted

}  // namespace td
