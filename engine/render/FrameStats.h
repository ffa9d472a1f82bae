#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "GpuMemory.h"

namespace td {

struct PassTime {
  std::string pass;
  double ms = 0;
  bool gpu = false;  // GL_TIME_ELAPSED; false: CPU submission time
};

struct RenderTargetStat {
  std::string name, format;
  int width = 0, height = 0;
  int64_t bytes = 0;
};

// What one frame did. The engine keeps the last frame's and the frame times of the run.
struct FrameStats {
  std::string path;                       // the render path this frame used (a camera may choose)
  std::vector<std::string> passes;        // passes that ran, in order
  std::vector<std::string> culledPasses;  // passes set up but skipped (nothing reads them)
  std::vector<PassTime> passTimes;        // the latest complete timings, per pass
  int drawCalls = 0;
  int64_t triangles = 0;
  int objectsDrawn = 0;
  int chunksDrawn = 0;   // spatial pieces of meshes drawn
  int chunksCulled = 0;  // ... skipped: outside the camera's frustum
  // Occlusion culling (OcclusionCuller): whether it ran, chunks skipped as hidden behind
  // nearer ones, queries issued (draws and test boxes), boxes drawn, results read, and
  // whether this frame started over (first frame, camera cut).
  struct Occlusion {
    bool active = false;
    int chunksHidden = 0, queries = 0, boxes = 0, results = 0;
    bool restarted = false;
  } occlusion;
  // The scene's depth (DepthMode): "reversed" or "standard", the depth buffer's format, why, and
  // the far plane ("finite" or "infinite", EngineOptions::infiniteFar).
  struct Depth {
    std::string mode, format, reason, far;
  } depth;
  int lights = 0;                  // in the frame's light block
  int lightsDropped = 0;           // beyond the block's capacity
  int lightsDark = 0;              // left out: no colour after intensity (FrameLights)
  int lightsOutOfView = 0;         // left out: point light whose range misses the view
  int lightsSkipped = 0;           // whose range reaches no drawn object
  int lightObjectPairsCulled = 0;  // (light, object) pairs not evaluated: out of range
  int frameBlockUploads = 0;       // per-frame uniform block uploads (1 when anything drew)
  int uniformCalls = 0;            // per-draw glUniform* calls
  bool glErrorChecked = false;     // this frame ended with a glGetError() (see Capabilities)
  uint64_t glErrorChecks = 0;      // ... how many frames of this renderer did so far
  std::vector<RenderTargetStat> renderTargets;
  int gbufferBytesPerPixel = 0;  // 0 when the frame has no G-buffer
  int ssaoSamples = 0;           // depth reads a pixel (kernel points, or 2 x slices x steps); 0: no AO
  float ssaoRadius = 0.0f;
  std::string ssaoEstimator;     // "hemisphere" or "horizon" when AO ran
  bool ssaoHalfResolution = false;  // AO computed at half width and height, then upsampled
  // Sun shadows (SunShadows): the casting light (its index in the frame's block, always 0;
  // -1: none), the atlas' cascades and their texels per side, the PCF taps per side, where
  // each cascade ends, and the caster pass's draws and triangles.
  struct Shadows {
    int light = -1;
    int cascades = 0, resolution = 0, filter = 0;
    std::vector<float> splits;
    int draws = 0;
    int64_t triangles = 0;
  } shadows;
  // Why each effect ran or did not, from the scene's content and the settings: "ssao",
  // "lighting", "shadows", "text", "occlusion" (stats JSON "effects": {name: {"ran", "reason"}}).
  struct Effect {
    std::string name;
    bool ran = false;
    std::string reason;
  };
  std::vector<Effect> effects;
  void decide(const std::string& name, bool ran, std::string reason) {
    effects.push_back({name, ran, std::move(reason)});
  }
  GpuMemory memory;
  std::vector<std::string> programs;  // shader variants compiled so far
  std::vector<std::string> shaderErrors;  // hot-reload failures this frame (last good kept)
};

// Statistics of a run, as written by `teardrop render --stats`.
struct RunStats {
  std::string api, path, scene, visMode;
  int width = 0, height = 0, frames = 0;
  FrameStats lastFrame;
  std::vector<double> frameMs;  // CPU time of each frame, including GPU completion when headless
  std::string capabilitiesJson;
  std::string extraJson;  // optional object merged as "extra"
  std::string toJson() const;
};

double median(std::vector<double> values);

}  // namespace td
