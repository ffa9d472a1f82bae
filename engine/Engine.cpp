#include "Engine.h"

#include "render/CapabilitiesJson.h"
#include "scene/MeshRenderer.h"
#include "scene/Mesh.h"

#include "core/Clock.h"
#include "core/Log.h"
#include "platform/MainLoop.h"
#include "platform/ShaderSource.h"
#include "platform/gl.h"

namespace td {

Engine::~Engine() {
  // GPU objects in the scene and renderer must go while their context is still current.
  scene_.reset();
  renderer_.reset();
  context_.reset();
}

void Engine::fail(const std::string& message) {
  log::error() << message;
  lastError_ = message;
  failed_ = true;
  quitRequested_ = true;
}

void Engine::createRenderer() {
  renderer_ = std::make_unique<SceneRenderer>(
      context_->capabilities(),
      options_.shaderDirectory.empty() ? platform::shaderDirectory() : options_.shaderDirectory);
  renderer_->setLinearOutput(context_->hasFloatOutput());
  configureRenderer(*renderer_, options_);
}

void configureRenderer(SceneRenderer& renderer, const EngineOptions& o) {
  renderer.setPath(o.renderPath);
  renderer.setVisMode(o.visMode);
  renderer.setSsao(o.ssao);
  renderer.setGBufferLayout(o.gbufferLayout);
  renderer.setDepth(o.depth);
  renderer.setInfiniteFar(o.infiniteFar);
  renderer.setWorldOffset(o.worldOffset);
  renderer.setExactSrgb(o.exactSrgb);
  renderer.setOutput(o.output);
  renderer.setTextureAnisotropy(o.textureAnisotropy);
  renderer.setOcclusion(o.occlusion);
  renderer.setOcclusionAutoChunks(o.occlusionAutoChunks);
  renderer.setShadows(o.shadows);
  renderer.setLightRangeCulling(o.lightRangeCulling);
  renderer.setUnclampedLinearOutput(o.unclampedLinearOutput);
}

void Engine::recreateGpuResources() {
  if (!context_) return;
  // Meshes and textures first: their GPU objects are accounted in the renderer's memory.
  for (const auto& object : scene_->objects()) {
    if (Mesh* mesh = object->getComponent<Mesh>()) mesh->releaseGpu();
    if (MeshRenderer* r = object->getComponent<MeshRenderer>())
      for (const auto& m : r->materials())
        if (m) m->releaseTextures();
  }
  renderer_.reset();
  // Deleting objects of the lost context raises errors (WebGL: "object does not belong to
  // this context") that are not ours to report; drop them so the new renderer's checks see
  // only its own (bounded: a context still lost keeps reporting).
  for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
  }
  createRenderer();  // programs, targets, uniform blocks, the text atlas: all made anew
}

int Engine::run() {
  if (options_.inputLimits) setInputLimits(*options_.inputLimits);
  std::string error;
  context_ = platform::createContext(options_.context, error);
  if (!context_) {
    log::error() << error;
    return 1;
  }
  const platform::Capabilities& caps = context_->capabilities();
  log::info() << caps.describe();
  createRenderer();
  stats_.api = platform::apiName(caps.api);
  stats_.path = renderPathName(options_.renderPath);
  if (options_.renderPath != RenderPath::Forward) stats_.visMode = visModeName(options_.visMode);
  stats_.capabilitiesJson = capabilitiesJson(caps);

  setup();
  auto exitCode = std::make_shared<int>(0);
  platform::runMainLoop([this] { return frame(); },
                        [this, exitCode] {
                          *exitCode = finish();
                          if (deleteWhenFinished_) delete this;
                        });
  return *exitCode;
}

bool Engine::frame() {
  if (quitRequested_) return false;
  if (!context_->pollEvents()) return false;
  const int64_t start = monotonicNs();
  if (renderingPaused_) {
    lastFrameStartNs_ = start;  // no time passes while paused: no jump when it resumes
    return true;
  }
  if (options_.fixedDeltaTime > 0) {
    deltaTime_ = options_.fixedDeltaTime;
  } else {
    deltaTime_ = lastFrameStartNs_ < 0 ? 0.0 : double(start - lastFrameStartNs_) * 1e-9;
  }
  lastFrameStartNs_ = start;
  deltaTime_ *= timeScale_;

  input_.beginFrame();
  inputEvents_.clear();
  context_->drainInputEvents(inputEvents_);
  for (const platform::InputEvent& e : inputEvents_) input_.apply(e);

  scene_->updateScripts(deltaTime_);
  update();
  if (std::optional<bool> lock = input_.takeCursorLockRequest()) context_->setCursorLocked(*lock);
  if (quitRequested_) return false;

  std::vector<std::string> reloadErrors;
  if (options_.hotReloadShaders && double(start - lastShaderPollNs_) >= options_.shaderPollSeconds * 1e9) {
    lastShaderPollNs_ = start;
    renderer_->shaders().reloadChanged(reloadErrors);
  }

  const RenderTarget target{context_->outputFramebuffer(), context_->width(), context_->height(),
                            context_->outputDepthFormat()};
  FrameStats frameStats;
  std::string error;
  if (!renderer_->render(*scene_, target, frameStats, error)) {
    fail(error);
    return false;
  }
  frameStats.shaderErrors.insert(frameStats.shaderErrors.begin(), reloadErrors.begin(),
                                 reloadErrors.end());
  shaderErrors_.insert(shaderErrors_.end(), frameStats.shaderErrors.begin(),
                       frameStats.shaderErrors.end());
  for (const auto& t : context_->ownedTargets()) {
    frameStats.renderTargets.push_back({t.name, t.format, t.width, t.height, int64_t(t.bytes)});
    frameStats.memory.renderTargetBytes += int64_t(t.bytes);
  }
  if (options_.finishEachFrame) glFinish();
  // A bounded history: interactive sessions run for hours; the median needs only recent frames.
  constexpr size_t kFrameHistory = 4096;
  if (stats_.frameMs.size() == kFrameHistory) stats_.frameMs.erase(stats_.frameMs.begin());
  stats_.frameMs.push_back(double(monotonicNs() - start) * 1e-6);
  stats_.lastFrame = frameStats;
  if (!frameStats.path.empty()) stats_.path = frameStats.path;
  stats_.width = target.width;
  stats_.height = target.height;
  frameRendered();
  context_->present();
  ++frameCount_;
  stats_.frames = static_cast<int>(frameCount_);
  if (options_.maxFrames > 0 && frameCount_ >= uint64_t(options_.maxFrames)) return false;
  return !quitRequested_;
}

int Engine::reloadShaders() {
  if (!renderer_) return 0;
  std::vector<std::string> errors;
  const int replaced = renderer_->shaders().reloadAll(errors);
  shaderErrors_.insert(shaderErrors_.end(), errors.begin(), errors.end());
  return replaced;
}

int Engine::finish() {
  scene_->cleanScripts();
  clean();
  return failed_ ? 1 : 0;
}

int runApp(std::unique_ptr<Engine> app, int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  EngineOptions& o = app->options();
  o.context.surface = platform::Surface::Window;
  std::string error;
  if (!platform::applyPlatformOptions(o.context, args, error)) {
    log::error() << error;
    return 2;
  }
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--headless") o.context.surface = platform::Surface::Headless;
    else if (args[i] == "--frames" && i + 1 < args.size()) o.maxFrames = std::stoi(args[++i]);
  }
  Engine* raw = app.release();
  raw->deleteWhenFinished();
  return raw->run();
}

}  // namespace td
