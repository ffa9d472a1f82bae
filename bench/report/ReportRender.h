#pragma once
// Headless runs for the report's sections: a scene built by a callback, rendered for a number
// of frames with glFinish each frame (so on llvmpipe a frame's time is the GPU's too), the
// frame times, the last frame's statistics and its picture kept.
#include <functional>
#include <string>
#include <vector>

#include "Engine.h"
#include "ReportSection.h"
#include "core/Image.h"

namespace td::report {

struct RenderJob {
  // The API, frames and timing settings are filled from RunSettings. Post anti-aliasing is
  // off: each section measures its own approximation's error and cost, and FXAA, an
  // approximation of its own, would blend into every picture compared.
  EngineOptions options = [] {
    EngineOptions o;
    o.output.aa = EffectMode::Off;
    return o;
  }();
  int width = 0, height = 0;  // 0: the run's size
  std::function<bool(Engine&, std::string& error)> build;     // in setup()
  std::function<void(Engine&, int frame)> beforeFrame;         // optional: move the camera
  std::function<void(Engine&, int frame)> afterFrame;          // optional: read the picture
};

struct RenderResult {
  std::vector<double> frameMs;  // timed frames only (the warm-up dropped)
  FrameStats last;
  Image picture;             // the last frame, RGBA8 (empty with a float output)
  std::vector<float> floats;  // the last frame, RGBA32F (float outputs only)
};

// Renders `frames` timed frames after kWarmupFrames at the run's size and API.
bool renderJob(const RunSettings& run, RenderJob job, int frames, RenderResult& out,
               std::string& error);

// Interleaved measuring: `rounds` rounds, each measuring every one of `cases` once, the order
// rotated by one each round, so that no case always runs first (cold caches, shader compiles)
// or always after the same neighbour, and slow drift on a shared machine falls on every case
// alike. `measure(c, round)` measures case c; the first false stops it and is returned.
bool interleave(int rounds, size_t cases, const std::function<bool(size_t c, int round)>& measure);

// The median of a pass's GPU time over the given results (0 when no result timed it).
double passMs(const std::vector<RenderResult>& runs, const std::string& pass);
// The median over runs of each run's median frame time.
double frameMs(const std::vector<RenderResult>& runs);

}  // namespace td::report
