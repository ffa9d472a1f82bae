#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "core/InputLimits.h"

#include "platform/Context.h"
#include "render/SceneRenderer.h"
#include "render/FrameStats.h"
#include "scene/Input.h"
#include "scene/Scene.h"

namespace td {

struct EngineOptions {
  platform::ContextOptions context;
  int maxFrames = 0;             // stop after this many frames; 0 = until the window closes
  double fixedDeltaTime = 0.0;   // > 0: every frame advances this many seconds (reproducible)
  bool finishEachFrame = false;  // wait for the GPU each frame, so frame times include it
  RenderPath renderPath = RenderPath::Forward;
  VisMode visMode = VisMode::Lit;  // deferred only
  SsaoSettings ssao;               // ssao only
  GBufferLayout gbufferLayout = GBufferLayout::Wide;
  // The scene's depth (--depth auto|reversed|standard; render/DepthMode.h, docs/depth.md).
  DepthMode depth = DepthMode::Auto;
  // No far plane: nothing is clipped for distance (--far-plane infinite; Camera::projectionMatrix).
  // Off by default: the report's depth section finds it changes neither error nor cost where the
  // far plane is fitted to the scene, as the viewer's cameras are.
  bool infiniteFar = false;
  // Test and debug: the whole scene, camera included, placed this far from the world's origin
  // (--offset X,Y,Z). Rendering is camera-relative (render/RenderSpace.h), so the picture must
  // be the one at the origin (tests/gl/DepthTest.cpp).
  glm::dvec3 worldOffset{0.0};
  // The sRGB encode of 8-bit outputs: a fit within 0.25/255 of the curve (default), or the
  // exact pow() (--srgb exact). docs/srgb.md has the error and the cost.
  bool exactSrgb = false;
  // Exposure, tone map, the linear scene colour and post anti-aliasing (OutputSettings).
  OutputSettings output;
  // Anisotropic filtering of material textures: the most samples along a pixel's footprint
  // (1 = off: trilinear only, the default; clamped to the context's limit, ignored without
  // EXT_texture_filter_anisotropic). The report's filtering section has its error and cost.
  float textureAnisotropy = 1.0f;
  // Occlusion culling of mesh chunks (--occlusion auto|on|off); docs/occlusion.md.
  OcclusionMode occlusion = OcclusionMode::Auto;
  int occlusionAutoChunks = kAutoOcclusionChunks;  // auto: on from this many chunks in view
  // Sun shadows (--shadows auto|on|off and their knobs); docs/shadows.md.
  ShadowSettings shadows;
  // Point lights are evaluated only where their range reaches (per object forward, per pixel
  // deferred). false: every light for every pixel, the reference `teardrop report` measures
  // the culling against (a point light's ambient term is not attenuated by its range).
  bool lightRangeCulling = true;
  // Tests of hard cases: a float output (context.floatOutput, RGBA32F) receives the linear
  // light as computed, NaN and Inf included, instead of clamped to [0, 65504], so a readback
  // sees whatever the lighting produced (tests/gl/NumericHardCasesTest.cpp).
  bool unclampedLinearOutput = false;
  // Shader hot reload: poll the sources' modification times (every shaderPollSeconds) and
  // rebuild what changed; a failing edit keeps the last good program and is reported.
  bool hotReloadShaders = true;
  double shaderPollSeconds = 0.25;
  std::string shaderDirectory;   // empty = the platform's (source tree natively, embedded on web)
  // The bounds input files are checked against (docs/limits.md). Set: run() installs them for
  // the process before setup(), so the loads a setup() makes use them (--input-limit N=V).
  // Unset: the process's current limits stand (core/InputLimits.h).
  std::optional<InputLimits> inputLimits;
};

// Hands every render setting of `o` to `renderer`, which uses them from its next frame on: the
// one place options reach a renderer (at start, and when a scene file's settings arrive).
void configureRenderer(SceneRenderer& renderer, const EngineOptions& o);

// The application: subclass it, build the scene in setup(), animate in update(), release in
// clean(). run() is the Template Method that calls them:
//   create context -> setup() -> every frame { scripts, update(), render, present } -> clean()
class Engine {
 public:
  Engine() { scene_->setInput(&input_); }
  explicit Engine(EngineOptions options) : options_(std::move(options)) {
    scene_->setInput(&input_);
  }
  virtual ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  // Returns 0 on success, 1 when the context could not be created or a frame failed.
  // In the browser it returns as soon as the loop is scheduled (frames run as callbacks).
  int run();

  // Seconds the previous frame took (fixed when options.fixedDeltaTime > 0); 0 before the
  // first frame. Multiply speeds by it to make motion independent of the frame rate.
  double deltaTime() const { return deltaTime_; }
  // Scales deltaTime (1 = real time, 0 = paused: frames still render, nothing moves).
  void setTimeScale(double scale) { timeScale_ = scale > 0 ? scale : 0.0; }
  double timeScale() const { return timeScale_; }
  uint64_t frameCount() const { return frameCount_; }

  Scene& scene() { return *scene_; }
  GameObject& createObject(const std::string& name = "GameObject") {
    return scene_->createObject(name);
  }
  // Keyboard and mouse this frame, fed from the context's events before the scripts run;
  // cursor-lock requests made during the frame reach the context at its end.
  Input& input() { return input_; }
  EngineOptions& options() { return options_; }
  platform::Context* context() const { return context_.get(); }
  // The renderer (null before run() created it): its settings may change between frames.
  SceneRenderer* renderer() const { return renderer_.get(); }
  const RunStats& stats() const { return stats_; }

  void quit() { quitRequested_ = true; }

  // Rebuilds every shader now (the browser's reload call; natively files are watched).
  // Returns how many programs were replaced; failures go to shaderErrors().
  int reloadShaders();
  // Reports of hot-reload failures since the run began (the last good program was kept).
  const std::vector<std::string>& shaderErrors() const { return shaderErrors_; }
  // Makes every GPU resource again (after the GL context was lost and restored: the old
  // objects are gone with it): the renderer with its programs and targets, every mesh's
  // buffers and every material's textures (on next use). The scene itself is untouched.
  void recreateGpuResources();
  // While paused no frame is rendered (a lost context); scripts and time stand still too.
  void setRenderingPaused(bool paused) { renderingPaused_ = paused; }

  // Ends the run with exit code 1 after logging `message` (fatal errors in setup or update).
  void fail(const std::string& message);
  bool failed() const { return failed_; }
  const std::string& lastError() const { return lastError_; }

  // For runApp(): the engine deletes itself when its loop ends (needed in the browser, where
  // run() returns before the last frame).
  void deleteWhenFinished() { deleteWhenFinished_ = true; }

 protected:
  virtual void setup() {}
  virtual void update() {}
  virtual void clean() {}
  // Called after each frame is rendered, before it is presented: the output still holds the
  // frame (read pixels here; in a browser the canvas is cleared once presented).
  virtual void frameRendered() {}

 private:
  bool frame();
  void createRenderer();
  int finish();

  EngineOptions options_;
  // Declaration order is destruction order reversed: the scene (GPU meshes) goes first, then
  // the renderer, then the context they were created in.
  std::unique_ptr<platform::Context> context_;
  std::unique_ptr<SceneRenderer> renderer_;
  Input input_;  // before scene_: it outlives the scripts that hold it
  std::unique_ptr<Scene> scene_ = std::make_unique<Scene>();
  std::vector<platform::InputEvent> inputEvents_;  // reused each frame
  RunStats stats_;
  double deltaTime_ = 0.0;
  double timeScale_ = 1.0;
  uint64_t frameCount_ = 0;
  int64_t lastFrameStartNs_ = -1;
  int64_t lastShaderPollNs_ = 0;
  std::string lastError_;
  std::vector<std::string> shaderErrors_;
  bool quitRequested_ = false, failed_ = false, deleteWhenFinished_ = false;
  bool renderingPaused_ = false;
};

// Parses the platform flags (--api, --disable-extensions and their environment variables) and
// --frames N, then runs `app`. Used by TEARDROP_MAIN.
int runApp(std::unique_ptr<Engine> app, int argc, char** argv);

}  // namespace td

// Declares main() for an Engine subclass.
#define TEARDROP_MAIN(AppType)                                        \
  int main(int argc, char** argv) {                                   \
    return ::td::runApp(std::make_unique<AppType>(), argc, argv);     \
  }
