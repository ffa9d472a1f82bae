#include "SceneRenderer.h"
#include "core/ErrorId.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "DrawTransforms.h"
#include "DrawList.h"
#include "Drawables.h"
#include "OutputTransform.h"
#include "Frustum.h"
#include "GpuMesh.h"
#include "scene/MeshRenderer.h"
#include "passes/FrameGraph.h"
#include "passes/FxaaPass.h"
#include "passes/OutputPass.h"
#include "passes/RenderPaths.h"
#include "passes/ScenePasses.h"
#include "core/Log.h"
#include "platform/ClipControl.h"
#include "platform/gl.h"
#include "scene/Camera.h"
#include "scene/Light.h"
#include "scene/Mesh.h"
#include "scene/Scene.h"

namespace td {

namespace {

GpuLight toGpu(const Light& l) {
  GpuLight g{};
  const glm::mat4 w = l.owner().transform().worldMatrix();
  if (l.type == Light::Type::Directional) {
    const glm::vec3 towards = -glm::vec3(w * glm::vec4(0, 0, -1, 0));
    const float len = glm::length(towards);
    g.position = glm::vec4(len > 0 ? towards / len : glm::vec3(0, 1, 0), 0.0f);
  } else {
    g.position = glm::vec4(glm::vec3(w[3]), 1.0f);
  }
  const float i = std::isfinite(l.intensity) ? std::max(l.intensity, 0.0f) : 0.0f;
  g.diffuse = glm::vec4(l.diffuse * i, std::max(l.range, 1e-4f));
  g.specular = glm::vec4(l.specular * i, l.castShadows ? 1.0f : 0.0f);
  g.ambient = glm::vec4(l.ambient * i, 0.0f);
  return g;
}

// Clip depth in [0, 1] for a scene pass's draws where the frame's depth is reversed (DepthMode),
// and GL's default again when the pass ends, however it ends: the passes after it (the shadow
// pass of the next frame, full-screen passes) expect the default.
class ReversedClipDepth {
 public:
  ReversedClipDepth(const platform::Capabilities& caps, bool reversed) : caps_(caps), reversed_(reversed) {}
  ReversedClipDepth(const ReversedClipDepth&) = delete;
  ReversedClipDepth& operator=(const ReversedClipDepth&) = delete;
  ~ReversedClipDepth() {
    if (entered_) platform::setClipDepthZeroToOne(caps_, false);
  }
  bool enter(std::string& error) {
    if (!reversed_) return true;
    if (!platform::setClipDepthZeroToOne(caps_, true)) {
      error = "the context refused clip control, which it reported (" + caps_.clipControl.reason + ")";
      return false;
    }
    return entered_ = true;
  }

 private:
  const platform::Capabilities& caps_;
  bool reversed_, entered_ = false;
};

}  // namespace

SceneRenderer::SceneRenderer(const platform::Capabilities& caps, std::string shaderDirectory)
    : caps_(caps),
      shaders_(caps.api, std::move(shaderDirectory)),
      text_(shaders_, memory_, TEARDROP_DEFAULT_FONT),
      targets_(memory_),
      timer_(caps) {
  defaultMaterial_ = Material::phong(glm::vec3(0.7f));
  defaultMaterial_->setName("default");
}

SceneRenderer::~SceneRenderer() {
  if (emptyVao_) glDeleteVertexArrays(1, &emptyVao_);
}


bool SceneRenderer::hasDrawable(Scene& scene) { return scene.currentCamera() && anyDrawable(scene); }

void SceneRenderer::clearTo(Scene& scene, const RenderTarget& target) {
  // What every path shows where nothing was drawn: the background when lit; the deferred
  // visualisations' "no data" (white for AO, black for the others).
  glm::vec3 c = scene.background;
  if (path_ != RenderPath::Forward && vis_ != VisMode::Lit) c = glm::vec3(vis_ == VisMode::Ao ? 1.0f : 0.0f);
  if (!linearOutput_) c = vis_ == VisMode::Lit || path_ == RenderPath::Forward ? outputTransform(c, output_) : glm::clamp(c, 0.0f, 1.0f);
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
  glViewport(0, 0, target.width, target.height);
  glDepthMask(GL_TRUE);
  glClearColor(c.r, c.g, c.b, 1.0f);
  glClearDepthf(frameReversed_ ? 0.0f : 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

Shader* SceneRenderer::programFor(const Material& m, bool gbuffer,
                                  const std::vector<std::string>& lightVariant, std::string& error,
                                  const std::vector<std::string>& extra) {
  std::vector<std::string> defines = m.defines();
  defines.insert(defines.end(), extra.begin(), extra.end());
  if (gbuffer) {
    defines.push_back("TD_GBUFFER");
    for (const auto& d : gbufferDefines()) defines.push_back(d);
  } else {
    for (const auto& d : outputDefines(linearOutput_ || frameLinear_)) defines.push_back(d);
    if (shaders_.fragmentIncludes(m.shader(), "lighting.glsl")) {
      defines.insert(defines.end(), lightVariant.begin(), lightVariant.end());
      if (sunShadows_) for (const auto& d : shadowDefines(false)) defines.push_back(d);
    }
  }
  return shaders_.get(m.shader(), defines, error);
}

bool SceneRenderer::render(Scene& scene, const RenderTarget& target, FrameStats& stats,
                             std::string& error) {
  stats = FrameStats{};
  // The current camera may choose its own renderer and view; the settings are restored after.
  struct Restore {
    RenderPath& path;
    VisMode& vis;
    RenderPath savedPath;
    VisMode savedVis;
    ~Restore() { path = savedPath, vis = savedVis; }
  } restore{path_, vis_, path_, vis_};
  if (const Camera* cam = scene.currentCamera()) {
    if (cam->renderPath) path_ = *cam->renderPath;
    if (cam->visMode) vis_ = *cam->visMode;
  }
  stats.path = renderPathName(path_);
  const bool drawable = hasDrawable(scene);
  frameReversed_ = depthReversed(depth_, caps_, stats.depth.reason);
  stats.depth.mode = frameReversed_ ? "reversed" : "standard";
  stats.depth.far = infiniteFar_ ? "infinite" : "finite";
  // The depth buffer the scene's passes test against: the output's when forward draws straight
  // into it, else the graph's (scene.depth, gbuffer.depth).
  // The frame's camera, lights and sun shadows, decided before any pass is set up: the sun
  // shadow's pass and atlas exist only when a light casts onto what the view shows.
  const bool sized = target.width > 0 && target.height > 0;
  if (drawable && sized) prepareFrame(scene, target, stats);
  else sunShadows_ = false;
  framePbr_ = frameBlended_ = false;
  if (drawable) scanMaterials(scene);
  // The frame as a graph of pass objects (passes/): the shadow pass when a light casts, the
  // render path's passes, and "gui" over the output when the scene has text.
  FrameGraph frame;
  const RenderGraph::Resource output = frame.output();
  frameShadowMap_ = -1;
  if (sunShadows_) {
    RenderGraph::TextureDesc atlas{caps_.formats.depth};
    atlas.width = sun_.atlasWidth(), atlas.height = sun_.atlasHeight(), atlas.compare = true;
    frameShadowMap_ = frame.createTexture("shadow.map", atlas);
    frame.add(std::make_unique<ShadowPass>(sun_, frameShadowMap_));
  }
  std::string aoReason;
  // AO exists only on the ssao path; its passes are set up only when the view reads AO (the ao
  // view, or the lit view where AO can change what is shown: aoDecision).
  const bool readsAo = drawable && path_ == RenderPath::DeferredSsao &&
                       (vis_ == VisMode::Ao || (vis_ == VisMode::Lit && aoDecision(aoReason)));
  // The post chain, decided before the scene's passes since it decides what they draw into:
  // the scene colour kept linear for the output pass (OutputSettings::hdr), then FXAA.
  const bool lit = path_ == RenderPath::Forward || vis_ == VisMode::Lit;
  std::string hdrReason, aaReason;
  frameLinear_ = hdrDecision(drawable && sized && !linearOutput_ && lit, hdrReason);
  const bool aa = aaDecision(drawable, aaReason) && sized;
  RenderGraph::Resource sceneInto = output, picture = -1, sceneColor = -1;
  // FXAA's input holds the picture's light (RGBA16F) where half floats render, so that its
  // blends add light as the pixel's coverage would; else the encoded picture (RGBA8).
  frameDisplayLinear_ = aa && platform::renderable(platform::TextureFormat::RGBA16F, caps_);
  if (aa) {
    RenderGraph::TextureDesc desc{frameDisplayLinear_ ? platform::TextureFormat::RGBA16F : platform::TextureFormat::RGBA8};
    desc.filtered = true;  // FXAA samples it bilinearly
    sceneInto = picture = frame.createTexture("post.picture", desc);
  }
  if (frameLinear_) sceneInto = sceneColor = frame.createTexture("scene.color", {platform::TextureFormat::RGBA16F});
  SceneDrawing& drawing = *this;
  stats.depth.format = platform::formatName(
      drawable && (path_ != RenderPath::Forward || sceneInto != output) ? caps_.formats.sceneDepth : target.depthFormat);
  if (!drawable) {
    // Nothing to draw (an empty scene, one still loading its model): the frame is a clear.
    // No G-buffer, no AO, no targets: they exist only while there is something to shade.
    frame.add(std::make_unique<ClearPass>(drawing, output));
  } else {
    FrameSetup setup{caps_, drawing, vis_, ssao_, layout_};
    setup.readsAo = readsAo;
    setup.shadowMap = frameShadowMap_;
    if (path_ == RenderPath::Forward) {
      addForwardPath(frame, setup, sceneInto);
    } else {
      setup.blended = frameBlended_;
      setup.gbufferDefines = gbufferDefines();
      setup.lightingDefines = lightingDefines(readsAo);
      setup.updateAoKernel = [this] {
        if (!ssaoKernel_) ssaoKernel_ = std::make_unique<SsaoKernelBuffer>(memory_);
        ssaoKernel_->update(ssao_);
      };
      addDeferredPath(frame, setup, sceneInto);
    }
    if (frameLinear_) addOutputPass(frame, sceneColor, aa ? picture : output, outputDefines(false));
    if (aa) addFxaaPass(frame, picture, output, output_, frameDisplayLinear_, exactSrgb_);
  }
  if (readsAo) {
    const bool horizon = ssao_.estimator == AoEstimator::Horizon;
    stats.ssaoSamples = horizon ? 2 * std::clamp(ssao_.slices, 1, kMaxAoSlices) * std::clamp(ssao_.steps, 1, kMaxAoSteps)
                                : std::clamp(ssao_.samples, 1, kMaxSsaoSamples);
    stats.ssaoRadius = ssao_.radius;
    stats.ssaoEstimator = aoEstimatorName(ssao_.estimator);
    stats.ssaoHalfResolution = ssao_.halfResolution;
  }
  // Why AO and text run, or not (lights and shadows decide in prepareFrame, occlusion in
  // drawScene).
  if (!drawable) {
    stats.decide("ssao", false, "nothing to draw");
    stats.decide("shadows", false, "nothing to draw");
  } else if (!sized) {
    stats.decide("ssao", false, "nothing to draw into (a 0x0 target)");
    stats.decide("shadows", false, "nothing to draw into (a 0x0 target)");
  }
  else if (path_ != RenderPath::DeferredSsao)
    stats.decide("ssao", false, std::string("the ") + renderPathName(path_) + " path has no AO");
  else if (vis_ != VisMode::Lit && vis_ != VisMode::Ao)
    stats.decide("ssao", false, std::string("the view shows ") + visModeName(vis_) + ", which does not read AO");
  else if (vis_ == VisMode::Ao)
    stats.decide("ssao", true, std::string("the view shows AO (") + (ssao_.halfResolution ? "half" : "full") + " resolution)");
  else
    stats.decide("ssao", readsAo, aoReason + (readsAo ? (ssao_.halfResolution ? " (half resolution)" : " (full resolution)") : ""));
  if (drawable && !sized) {
    stats.decide("output", false, "nothing to draw into (a 0x0 target)");
    stats.decide("aa", false, "nothing to draw into (a 0x0 target)");
  } else {
    stats.decide("output", frameLinear_, hdrReason);
    stats.decide("aa", aa, aaReason);
  }
  const bool hasText = text_.hasText(scene);
  stats.decide("text", hasText, hasText ? "the scene has GUI text" : "the scene has no GUI text");
  if (hasText) frame.add(std::make_unique<GuiPass>(text_, output));
  const RenderGraph::Plan plan = frame.compile();
  if (!plan.ok) {
    error = "render graph: " + plan.error;
    return false;
  }
  if (target.width <= 0 || target.height <= 0) {
    // Nothing to draw into (a minimised window, a 0x0 target): not an error, nothing runs.
    stats.culledPasses = plan.passNames;
    stats.memory = memory_;
    return true;
  }
  stats.passes = plan.passNames;
  stats.culledPasses = plan.culledNames;
  const RenderGraph& graph = frame.graph();
  if (!targets_.realize(graph, plan, target.width, target.height, error)) return false;
  stats.renderTargets = targets_.stats();
  for (RenderGraph::Resource r : plan.textures)
    if (graph.name(r).rfind("gbuffer.", 0) == 0) stats.gbufferBytesPerPixel += GraphTargets::bytesPerPixel(graph.desc(r).format);
  if (!emptyVao_) glGenVertexArrays(1, &emptyVao_);
  PassContext ctx{scene, target, output, stats, error, targets_, shaders_, emptyVao_};
  timer_.beginFrame();
  const bool ok = frame.execute(plan, ctx, [&](int pass, bool begin) {
    if (begin) {
      timer_.begin(graph.passName(pass));
      targets_.beginPass(graph, pass);
    } else {
      targets_.endPass();
      timer_.end();
    }
  });
  frameShadowMap_ = -1;  // the frame's graph, whose handle it was, is gone
  stats.passTimes = timer_.latest();
  stats.memory = memory_;
  stats.programs = shaders_.programNames();
  if (!ok) return false;
  const uint64_t checksBefore = errorChecks_;
  const bool clean = checkGlErrors(error);
  stats.glErrorChecked = errorChecks_ != checksBefore;
  stats.glErrorChecks = errorChecks_;
  return clean;
}

bool SceneRenderer::checkGlErrors(std::string& error) {
  // Errors come from making resources (an allocation the driver refuses, a format it lacks),
  // so where a check is a round trip (the browser), frames that made, resized or released
  // none are not checked, except one in every kErrorCheckInterval.
  const uint64_t epoch = uint64_t(memory_.bufferBytes) * 0x9E3779B97F4A7C15ull ^
                         uint64_t(memory_.textureBytes) * 0xC2B2AE3D27D4EB4Full ^
                         uint64_t(memory_.renderTargetBytes) * 0x165667B19E3779F9ull ^
                         (shaders_.generation() << 20) ^ shaders_.programCount();
  const bool check = caps_.frameErrorChecks.available || epoch != checkedEpoch_ ||
                     ++framesSinceCheck_ >= kErrorCheckInterval;
  if (!check) return true;
  checkedEpoch_ = epoch;
  framesSinceCheck_ = 0;
  ++errorChecks_;
  const GLenum glError = glGetError();
  if (glError != GL_NO_ERROR) {
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%X", unsigned(glError));
    error = withErrorId(ErrorId::GlError,
                        std::string("frame: GL error ") + hex +
                            (caps_.frameErrorChecks.available
                                 ? ""
                                 : " (raised during this frame or one of the previous ones)"));
    return false;
  }
  return true;
}

std::vector<std::string> SceneRenderer::gbufferDefines() const {
  // Compact positions come back from depth, which reversed depth stores as near / distance.
  if (layout_ == GBufferLayout::Compact && frameReversed_) return {"TD_GBUFFER_COMPACT", "TD_DEPTH_REVERSED"};
  if (layout_ == GBufferLayout::Compact) return {"TD_GBUFFER_COMPACT"};
  if (caps_.formats.gbufferPosition == platform::TextureFormat::RGBA32UI) return {"TD_GBUFFER_POSITION_BITS"};
  return {};
}

std::vector<std::string> SceneRenderer::outputDefines(bool linear) const {
  // Unclamped only straight into a 32-bit float output: an RGBA16F target (the scene colour, a
  // half-float output) would turn values past 65504 into Inf of its own.
  if (linear && unclampedLinearOutput_ && linearOutput_ && !frameLinear_ &&
      caps_.formats.outputColor == platform::TextureFormat::RGBA32F)
    return {"TD_LINEAR_OUTPUT", "TD_LINEAR_UNCLAMPED"};
  if (linear) return {"TD_LINEAR_OUTPUT"};
  std::vector<std::string> d;
  if (frameDisplayLinear_) d.push_back("TD_OUTPUT_DISPLAY_LINEAR");
  else if (exactSrgb_) d.push_back("TD_SRGB_EXACT");
  if (output_.toneMap != ToneMap::None) d.push_back("TD_TONE_MAP=" + std::to_string(int(output_.toneMap)));
  return d;
}

bool SceneRenderer::hdrDecision(bool picture, std::string& reason) const {
  if (!picture) return reason = "the frame is not a lit picture: nothing to convert", false;
  if (output_.hdr == EffectMode::Off)
    return reason = "off (the setting): the output transform runs in the passes that write the picture", false;
  if (output_.hdr == EffectMode::Auto)
    return reason = "auto: no pass reads the scene colour linear, so the output transform runs in the passes "
                    "that write the picture (exact, no target)", false;
  if (!platform::renderable(platform::TextureFormat::RGBA16F, caps_))
    return reason = "on, but RGBA16F targets do not render here: the output transform runs in the passes that "
                    "write the picture", false;
  return reason = "on (the setting): the scene colour is RGBA16F, the output pass converts it", true;
}

bool SceneRenderer::aaDecision(bool drawable, std::string& reason) const {
  if (!drawable) return reason = "nothing to draw", false;
  if (linearOutput_) return reason = "the output is linear data (a reference), not a picture", false;
  if (output_.aa == EffectMode::Off) return reason = "off (the setting)", false;
  if (output_.aa == EffectMode::On) return reason = "on (the setting)", true;
  if (path_ != RenderPath::Forward && vis_ != VisMode::Lit)
    return reason = std::string("auto: the view shows ") + visModeName(vis_) + ", data that smoothing would change", false;
  return reason = "auto: a lit picture, whose geometric edges FXAA smooths", true;
}

std::vector<std::string> SceneRenderer::lightingDefines(bool withAo) const {
  std::vector<std::string> defines = gbufferDefines();
  for (const auto& d : outputDefines(linearOutput_ || frameLinear_)) defines.push_back(d);
  if (withAo) defines.push_back("TD_SSAO");
  // Per-pixel metallic-roughness only where the frame draws it: Phong-only frames keep their
  // program (and its cost) as it was.
  if (framePbr_) defines.push_back("TD_PBR_MODEL");
  // Every light of the frame, in order, each skipped per pixel out of its range.
  for (const auto& d : lightVariantDefines(frameLights_, true, framePointMask_, frameSpecularMask_))
    defines.push_back(d);
  if (lightRangeCulling_) defines.push_back("TD_PER_PIXEL_RANGE");
  if (sunShadows_) for (const auto& d : shadowDefines(true)) defines.push_back(d);
  return defines;
}

void SceneRenderer::scanMaterials(Scene& scene) {
  forEachDrawable(scene, [&](GameObject&, Mesh&, MeshRenderer& renderer) {
    for (const auto& m : renderer.materials()) {
      if (!m) continue;
      framePbr_ = framePbr_ || m->shader() == "pbr";
      frameBlended_ = frameBlended_ || m->alphaMode() == Material::AlphaMode::Blend;
    }
  });
}

void SceneRenderer::prepareFrame(Scene& scene, const RenderTarget& target, FrameStats& stats) {
  if (!frameUniforms_) frameUniforms_ = std::make_unique<FrameUniforms>(memory_);
  Camera* camera = scene.currentCamera();
  camera->setAspectFromSize(target.width, target.height);
  if (camera->clipPlanesFollowView) {
    Bounds drawn;
    forEachDrawable(scene, [&](GameObject& object, Mesh& mesh, MeshRenderer&) {
      drawn.expand(transformBounds(mesh.data()->bounds(), object.transform().worldMatrix()));
    });
    camera->fitClipPlanes(drawn);
  }
  GpuFrameBlock& block = frameBlock_;
  // Camera-relative (RenderSpace): the frame's space has its origin at the eye, so the view
  // keeps only its rotation (the view's translation is minus the eye's, undone exactly).
  frameSpace_.origin = frameSpace_.offset + glm::dvec3(camera->owner().transform().worldPosition());
  block.view = camera->viewMatrix();
  block.view[3] = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  block.projection = camera->projectionMatrix(frameReversed_, infiniteFar_);
  block.viewProjection = block.projection * block.view;
  block.inverseViewProjection = glm::inverse(block.viewProjection);
  block.cameraPosition = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  // Only lights that can change a visible pixel are uploaded and shaded (FrameLights).
  std::vector<GpuLight>& sceneLights = sceneLights_;
  sceneLights.clear();
  for (Light* l : scene.lights()) {
    GpuLight g = toGpu(*l);
    if (isPointLight(g)) g.position = glm::vec4(frameSpace_.point(glm::vec3(g.position)), 1.0f);
    sceneLights.push_back(g);
  }
  FrameLightChoice& chosen = frameLightChoice_;
  chooseFrameLights(sceneLights, Frustum(block.viewProjection, frameReversed_), lightRangeCulling_, chosen);
  // The sun whose shadow is drawn goes first: the shaders shadow light 0.
  std::string shadowReason;
  int sun = -1;
  if (path_ != RenderPath::Forward && vis_ != VisMode::Lit)
    shadowReason = std::string("the view shows ") + visModeName(vis_) + ", which is not lit";
  else
    sun = chooseShadowLight(chosen.kept, shadows_.mode, shadowReason);
  if (sun > 0) std::rotate(chosen.kept.begin(), chosen.kept.begin() + sun, chosen.kept.begin() + sun + 1);
  int count = 0;
  glm::vec3 ambient(0.0f);
  for (const GpuLight& l : chosen.kept) {
    block.lights[count++] = l;
    ambient += glm::max(glm::vec3(l.ambient), glm::vec3(0.0f));
  }
  // The lit frame's ambient light, largest channel: what AO can darken at most (aoDecision).
  frameAmbient_ = std::max({ambient.r, ambient.g, ambient.b});
  stats.lights = count;
  stats.lightsDark = chosen.dark;
  stats.lightsOutOfView = chosen.outOfView;
  frameLights_ = count;
  framePointMask_ = frameSpecularMask_ = 0;
  for (int i = 0; i < std::min(count, kLightVariants); ++i) {
    framePointMask_ |= isPointLight(block.lights[i]) ? 1u << i : 0u;
    frameSpecularMask_ |= hasSpecular(block.lights[i]) ? 1u << i : 0u;
  }
  {
    char why[160];
    if (sceneLights.empty()) std::snprintf(why, sizeof why, "the scene has no lights: no light loop");
    else if (count == 0) std::snprintf(why, sizeof why, "none of the scene's %zu lights can change a visible pixel (%d dark, %d out of view): no light loop",
                                       sceneLights.size(), chosen.dark, chosen.outOfView);
    else std::snprintf(why, sizeof why, "%d of the scene's %zu lights can change a visible pixel (%d dark, %d out of view left out)",
                       count + chosen.overCapacity, sceneLights.size(), chosen.dark, chosen.outOfView);
    stats.decide("lighting", count > 0, why);
  }
  if (chosen.overCapacity > 0) {
    stats.lightsDropped = chosen.overCapacity;
    log::warning() << "the frame has " << count + chosen.overCapacity << " lights that reach the view; the first "
                   << kMaxLights << " are used";
  }
  sunShadows_ = false;
  if (sun >= 0) {
    std::string none;
    sunShadows_ = sun_.prepare(scene, memory_, *camera, shadows_, caps_.limits.maxTextureSize, frameReversed_, frameSpace_, block,
                               none);
    if (!sunShadows_) shadowReason = none;
    else if (shadows_.mode == ShadowMode::Auto && shadows_.casterBudget > 0)
      sunShadows_ = shadowBudgetFits(sun_.casterTriangles(), shadows_.casterBudget, shadowReason);
  }
  if (sunShadows_) {
    stats.shadows.light = 0;
    stats.shadows.cascades = sun_.cascades();
    stats.shadows.resolution = sun_.resolution();
    stats.shadows.filter = shadowFilter();
    for (int c = 0; c < sun_.cascades(); ++c) stats.shadows.splits.push_back(block.shadowSplits[c]);
  }
  stats.decide("shadows", sunShadows_, shadowReason);
  block.lightCount = glm::ivec4(count, 0, 0, 0);
  block.output = glm::vec4(safeExposure(output_.exposure), 0.0f, 0.0f, 0.0f);
  frameUniforms_->upload(block);
  ++stats.frameBlockUploads;
}

bool SceneRenderer::aoDecision(std::string& reason) const {
  if (ssao_.mode == EffectMode::On) return reason = "on (the setting)", true;
  if (ssao_.mode == EffectMode::Off) return reason = "off (the setting)", false;
  // Non-finite ambient light (a NaN or Inf colour) counts as visible: nothing is skipped for it.
  // In output terms: the ambient light through the output transform (exposure, tone map).
  const float steps = 255.0f * outputTransform(glm::vec3(std::isfinite(frameAmbient_) ? frameAmbient_ : 1.0f), output_).r;
  const bool visible = steps > ssao_.skipSteps;
  char why[200];
  std::snprintf(why, sizeof why, "auto: AO can change an output value by at most %.3g 8-bit steps (ambient light %.3g) %s %.3g",
                double(steps), double(frameAmbient_), visible ? ">" : "<=", double(ssao_.skipSteps));
  reason = why;
  return visible;
}

int SceneRenderer::shadowFilter() const { return std::clamp(shadows_.filter, 1, kMaxShadowFilter); }

std::vector<std::string> SceneRenderer::shadowDefines(bool fromGBuffer) const {
  std::vector<std::string> d{"TD_SHADOWS", "TD_SHADOW_FILTER=" + std::to_string(shadowFilter())};
  // Half-float G-buffer positions (the fallback where 32-bit float targets do not render):
  // 11 bits of mantissa, so a relative error of 2^-11 the shadow lookup must step over.
  if (fromGBuffer && layout_ == GBufferLayout::Wide && caps_.formats.gbufferPosition == platform::TextureFormat::RGBA16F)
    d.push_back("TD_SHADOW_POSITION_ERROR=0.00048828125");
  return d;
}

bool SceneRenderer::drawMeshes(Scene& scene, const RenderTarget& target, FrameStats& stats,
                                std::string& error, bool gbuffer) {
  if (validatedGeneration_ != shaders_.generation()) {
    validated_.clear();  // hot-reloaded programs must be checked again
    validatedGeneration_ = shaders_.generation();
  }
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
  glViewport(0, 0, target.width, target.height);
  glEnable(GL_DEPTH_TEST);
  // Reversed depth: clip depth in [0, 1] for these draws, the far plane at 0, nearer is greater.
  ReversedClipDepth clipDepth(caps_, frameReversed_);
  if (!clipDepth.enter(error)) return false;
  glDepthFunc(frameReversed_ ? GL_GREATER : GL_LESS);
  const float farDepth = frameReversed_ ? 0.0f : 1.0f;
  glDepthMask(GL_TRUE);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glDisable(GL_BLEND);
  // The clear colour goes through what the shaders apply to what they write: the output
  // transform (encoded), the picture's light for FXAA, or linear light.
  const glm::vec3 bg = scene.background;
  if (gbuffer) {
    // Model 0 marks background pixels for the lighting pass.
    const GLuint zeros[4] = {0, 0, 0, 0};
    // Positions' w (shininess, >= 0 on surfaces) is -1 where nothing is drawn: SSAO tells the
    // background from the position alone (td_readPosition).
    const GLfloat noPosition[4] = {0, 0, 0, -1.0f};
    const GLuint noPositionBits[4] = {0, 0, 0, 0xbf800000u};  // -1.0f as bits
    glClearBufferuiv(GL_COLOR, 0, zeros);
    if (layout_ == GBufferLayout::Compact) {
    } else if (caps_.formats.gbufferPosition == platform::TextureFormat::RGBA32UI) {
      glClearBufferuiv(GL_COLOR, 1, noPositionBits);
    } else {
      glClearBufferfv(GL_COLOR, 1, noPosition);
    }
    glClearBufferfv(GL_DEPTH, 0, &farDepth);
  } else {
    const glm::vec3 c = linearOutput_ || frameLinear_ ? bg
                        : frameDisplayLinear_           ? displayLight(bg, output_)
                                                        : outputTransform(bg, output_);
    glClearColor(c.r, c.g, c.b, 1.0f);
    glClearDepthf(farDepth);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  Camera* camera = scene.currentCamera();
  if (!camera) return true;
  const GpuFrameBlock& block = frameBlock_;
  if (!gbuffer && sunShadows_) {
    // The sun's atlas on a unit of its own, above the materials' and the passes' inputs.
    const unsigned atlas = targets_.texture(frameShadowMap_, error);
    if (!atlas) return false;
    glActiveTexture(GL_TEXTURE0 + kShadowTextureUnit);
    glBindTexture(GL_TEXTURE_2D, atlas);
    glActiveTexture(GL_TEXTURE0);
  }
  // What to draw is decided on the CPU (DrawList); this function only binds and draws it.
  drawSources_.clear();
  forEachDrawable(scene, [&](GameObject& object, Mesh& mesh, MeshRenderer& renderer) {
    const GpuMesh& gpu = mesh.gpu(memory_);
    drawSources_.push_back({frameSpace_.matrix(object.transform().worldMatrix()), mesh.data(), &renderer, &gpu,
                            gpu.serial()});
  });
  DrawView view;
  view.viewProjection = block.viewProjection;
  view.zeroToOneDepth = frameReversed_;
  view.eye = glm::vec3(block.cameraPosition);
  view.worldEye = frameSpace_.origin;
  view.nearPlane = camera->nearPlane();
  view.farPlane = camera->farPlane();
  view.lights = block.lights;
  view.lightCount = frameLights_;
  view.lightRangeCulling = lightRangeCulling_;
  view.occlusion = occlusionMode_;
  view.occlusionAutoChunks = occlusionAutoChunks_;
  if (occlusionMode_ != OcclusionMode::Off && !occlusionCuller_)
    occlusionCuller_ = std::make_unique<OcclusionCuller>(caps_);
  drawList_.build(drawSources_, view, occlusionCuller_.get(), stats);

  if (!drawShapes(stats, error, gbuffer, false, 0)) return false;
  if (drawList_.occlusionActive) {
    // The hidden chunks' boxes against everything drawn: their answers arrive next frame.
    Shader* box = shaders_.get("occlusion_box", {}, error);
    if (!box) return false;
    if (!emptyVao_) glGenVertexArrays(1, &emptyVao_);
    stats.occlusion.boxes = occlusionCuller_->drawBoxes(*box, emptyVao_, frameReversed_);
    stats.drawCalls += stats.occlusion.boxes;
    stats.occlusion.queries = occlusionCuller_->queriesIssued();
    occlusionCuller_->endFrame();
  }
  // Forward: the blended materials after every opaque surface, into the same depth buffer. The
  // G-buffer has no room for them: the deferred paths' transparent pass draws them.
  if (!gbuffer && !drawShapes(stats, error, false, true, 0)) return false;
  glBindVertexArray(0);
  glUseProgram(0);
  return true;
}

bool SceneRenderer::drawTransparent(PassContext& ctx, const RenderTarget& into, unsigned sceneDepth) {
  glBindFramebuffer(GL_FRAMEBUFFER, into.framebuffer);
  glViewport(0, 0, into.width, into.height);
  // The shader compares with the G-buffer's depth (its framebuffer here has none of it).
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  ReversedClipDepth clipDepth(caps_, frameReversed_);
  if (!clipDepth.enter(ctx.error)) return false;
  if (sunShadows_) {
    const unsigned atlas = targets_.texture(frameShadowMap_, ctx.error);
    if (!atlas) return false;
    glActiveTexture(GL_TEXTURE0 + kShadowTextureUnit);
    glBindTexture(GL_TEXTURE_2D, atlas);
  }
  glActiveTexture(GL_TEXTURE0 + kSceneDepthTextureUnit);
  glBindTexture(GL_TEXTURE_2D, sceneDepth);
  glActiveTexture(GL_TEXTURE0);
  const bool ok = drawShapes(ctx.stats, ctx.error, false, true, sceneDepth);
  glActiveTexture(GL_TEXTURE0 + kSceneDepthTextureUnit);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glBindVertexArray(0);
  glUseProgram(0);
  return ok;
}

bool SceneRenderer::drawShapes(FrameStats& stats, std::string& error, bool gbuffer, bool blended,
                               unsigned sceneDepth) {
  auto materialOf = [&](const DrawList::Shape& d) {
    const Material* m = drawList_.objects[d.object].source.renderer->materialFor(d.shape);
    return m ? m : defaultMaterial_.get();
  };
  auto isBlended = [&](const DrawList::Shape& d) { return materialOf(d)->alphaMode() == Material::AlphaMode::Blend; };
  blendOrder_.clear();
  if (blended) {
    // Back to front by the distance from the eye (the frame's origin) to the centre of each
    // shape's bounds: exact for separate convex pieces, the usual compromise otherwise.
    std::vector<std::pair<float, size_t>> order;
    for (size_t i = 0; i < drawList_.shapes.size(); ++i) {
      const DrawList::Shape& d = drawList_.shapes[i];
      if (d.runCount == 0 || !isBlended(d)) continue;
      const DrawList::Object& o = drawList_.objects[d.object];
      const Bounds box = transformBounds(o.source.packed->shapes[d.shape].bounds, o.source.model);
      const glm::vec3 c = 0.5f * (box.min + box.max);
      order.push_back({glm::dot(c, c), i});
    }
    if (order.empty()) return true;
    std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    for (const auto& e : order) blendOrder_.push_back(e.second);
    // Premultiplied alpha (pbr.frag writes colour x alpha): over whatever the target holds.
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
  } else {
    for (size_t i = 0; i < drawList_.shapes.size(); ++i)
      if (!isBlended(drawList_.shapes[i])) blendOrder_.push_back(i);
  }
  const std::vector<std::string> sceneDepthDefine =
      sceneDepth ? std::vector<std::string>{"TD_SCENE_DEPTH"} : std::vector<std::string>{};
  bool culling = true;
  for (size_t index : blendOrder_) {
    const DrawList::Shape& d = drawList_.shapes[index];
    if (d.runCount == 0) continue;  // every chunk hidden
    const DrawList::Object& o = drawList_.objects[d.object];
    const auto& shape = o.source.gpu->shapes()[d.shape];
    const Material* m = materialOf(d);
    // Double-sided materials show their back faces (the shaders light them as the side seen).
    if (m->doubleSided() == culling) {
      culling = !m->doubleSided();
      if (culling) glEnable(GL_CULL_FACE);
      else glDisable(GL_CULL_FACE);
    }
    Shader* program = programFor(*m, gbuffer, o.lightVariant, error, sceneDepthDefine);
    if (!program) return false;
    auto key = std::make_tuple(m, m->revision(), static_cast<const Shader*>(program));
    if (!validated_.count(key)) {
      if (!m->validate(*program, error)) {
        // A hot-reloaded program that compiles but no longer fits its material is a
        // failing edit too: report it and go back to the last good program.
        const std::string rejected = program->name();
        if (!shaders_.revert(program)) return false;  // `program` is gone from here on
        stats.shaderErrors.push_back(error + "\n(hot reload: keeping the last good program '" +
                                     rejected + "')");
        log::error() << stats.shaderErrors.back();
        error.clear();
        program = programFor(*m, gbuffer, o.lightVariant, error, sceneDepthDefine);
        if (!program || !m->validate(*program, error)) return false;
        key = std::make_tuple(m, m->revision(), static_cast<const Shader*>(program));
      }
      if (!m->uploadTextures(caps_, memoryOwner_, error, textureAnisotropy_)) return false;
      validated_[key] = true;
    }
    glUseProgram(program->program());
    glUniformMatrix4fv(program->uniform("td_model"), 1, GL_FALSE, glm::value_ptr(o.drawModel));
    glUniformMatrix3fv(program->uniform("td_normalMatrix"), 1, GL_FALSE, glm::value_ptr(o.drawNormalMatrix));
    glUniform1i(program->uniform("td_objectLightCount"), o.lights);
    glUniform4iv(program->uniform("td_objectLights"), kMaxLights / 4, &o.lightIndex[0].x);
    stats.uniformCalls += 4 + m->apply(*program, 0);
    if (sunShadows_) {
      glUniform1i(program->uniform("td_shadowMap"), kShadowTextureUnit);
      glUniform1f(program->uniform("td_ignoresShadows"), o.source.renderer->receiveShadows ? 0.0f : 1.0f);
      stats.uniformCalls += 2;
    }
    if (sceneDepth) {
      glUniform1i(program->uniform("td_sceneDepth"), kSceneDepthTextureUnit);
      glUniform1f(program->uniform("td_depthReversed"), frameReversed_ ? 1.0f : 0.0f);
      stats.uniformCalls += 2;
    }
    glBindVertexArray(shape.vao);
    for (size_t r = d.firstRun; r < d.firstRun + d.runCount; ++r) {
      const DrawList::Run& run = drawList_.runs[r];
      // A mesh drawn by several objects shares its chunks' queries: one in flight already
      // leaves this run a plain draw.
      const bool query = run.query && occlusionCuller_->beginDrawQuery(*run.query);
      glDrawElements(GL_TRIANGLES, GLsizei(run.indexCount), shape.indexType,
                     reinterpret_cast<const void*>(size_t(run.firstIndex) * shape.indexSize));
      if (query) occlusionCuller_->endDrawQuery();
      ++stats.drawCalls;
      stats.triangles += int64_t(run.indexCount / 3);
    }
  }
  if (blended) {
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
  }
  if (!culling) glEnable(GL_CULL_FACE);
  return true;
}

}  // namespace td
