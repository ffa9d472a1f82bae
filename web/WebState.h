#pragma once
// What the page's calls share with the running engine (one instance per viewer: each viewer
// is its own WebAssembly module, so these globals are per viewer).
#include <cstdint>
#include <string>
#include <vector>

#include "Engine.h"

namespace td::web {

struct State {
  bool captureRequested = false;
  std::vector<uint8_t> capture;
  int captureWidth = 0, captureHeight = 0;
  std::string statsJson = "{}";
  uint64_t frames = 0;
  std::string error;
  std::string shaderErrorsJson = "[]";
  std::string loadJson = "null";  // the last model's load report
  bool inputEnabled = true;
  bool contextLost = false;
};
extern State state;
extern Engine* app;

// The frame statistics (the same JSON as `teardrop render --stats`) plus the camera.
std::string statsWithCamera(Engine& engine);

// Render settings between frames. They also hold for scenes loaded later.
void setRenderPath(Engine& engine, RenderPath path);
void setVisMode(Engine& engine, VisMode vis);
void setSsao(Engine& engine, const SsaoSettings& settings);
void setShadows(Engine& engine, const ShadowSettings& settings);

void setInputEnabled(bool on);

// WebGL context loss: rendering pauses; on restore every GPU resource is made again.
void contextLost(Engine& engine);
void contextRestored(Engine& engine);

}  // namespace td::web
