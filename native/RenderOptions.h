#pragma once
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "Engine.h"
#include "assets/ModelLoader.h"

namespace td::cli {

// Options shared by `render` and `view`: what to show and how.
struct RenderOptions {
  std::string scene = "primitives";  // built-in name, or an .obj file
  std::string model;                 // --model FILE.obj|FILE.tdmesh (wins over --scene)
  ModelLoadOptions load;             // --compact, --cache off|read|write
  std::optional<std::pair<glm::vec3, glm::vec3>> camera;  // eye, target
  int width = 1280, height = 720;
  int frames = 1;
  bool framesGiven = false;  // view runs until closed unless --frames is given
  std::string out = "out/render.png";
  std::string stats;  // JSON path; empty = none
  bool overlay = false;  // GuiText frame-time overlay
  EngineOptions engine;
};

// Parses `args` (platform flags included). False with `error` naming the bad option.
bool parseRenderOptions(std::vector<std::string> args, RenderOptions& out, std::string& error);

// Builds the scene the options ask for into `scene`; `loadJson` receives the load report.
// `engine`, when given, is the running engine: a scene file's renderer settings then all apply
// to it (else only its path and view, through the camera).
bool buildRequestedScene(const RenderOptions& o, Scene& scene, std::string& loadJson,
                         std::string& error, Engine* engine = nullptr);

}  // namespace td::cli
