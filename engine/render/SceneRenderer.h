#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <tuple>

#include "DepthMode.h"
#include "RenderSpace.h"
#include "DrawList.h"
#include "FrameLights.h"
#include "FrameStats.h"
#include "FrameUniforms.h"
#include "GpuMemory.h"
#include "Material.h"
#include "OcclusionCuller.h"
#include "OutputSettings.h"
#include "ShaderLibrary.h"
#include "PassTimer.h"
#include "RenderSettings.h"
#include "RenderTarget.h"
#include "SsaoKernel.h"
#include "SunShadows.h"
#include "TextRenderer.h"
#include "graph/GraphTargets.h"
#include "passes/ScenePasses.h"
#include "platform/Capabilities.h"

namespace td {

class GpuMesh;
class MeshRenderer;
struct PackedMesh;

class Scene;
class Camera;

// The renderer, as a frame graph (RenderGraph): per frame it decides the
// effects the scene's content needs (lights, sun shadows, AO, occlusion culling, text: the
// statistics' `effects` say why), then sets up the render path's passes (forward; or G-buffer,
// the AO passes and lighting) with the shadow pass before and a "gui" pass after when those run.
// Camera matrices and lights live in one uniform block uploaded once per frame; each draw sends
// only its model matrices and the indices of the lights that reach its bounds.
class SceneRenderer final : private SceneDrawing {
 public:
  SceneRenderer(const platform::Capabilities& caps, std::string shaderDirectory);
  ~SceneRenderer();

  // Draws `scene` into `target`. False with `error` (a shader that does not compile, a
  // material that does not fit its shader): never replaced by a silent fallback.
  bool render(Scene& scene, const RenderTarget& target, FrameStats& stats, std::string& error);

  // Linear output: shaders write linear HDR values (into a float target) instead of sRGB.
  void setLinearOutput(bool on) { linearOutput_ = on; }
  // Tests: linear output written as computed, NaN and Inf included (EngineOptions).
  void setUnclampedLinearOutput(bool on) { unclampedLinearOutput_ = on; }
  void setPath(RenderPath p) { path_ = p; }
  RenderPath path() const { return path_; }
  void setVisMode(VisMode v) { vis_ = v; }
  void setSsao(const SsaoSettings& s) {
    ssao_ = s;
    ssao_.radius = safeAoRadius(s.radius);
  }
  void setGBufferLayout(GBufferLayout l) { layout_ = l; }
  void setDepth(DepthMode m) { depth_ = m; }
  void setInfiniteFar(bool on) { infiniteFar_ = on; }
  // Where the scene lies in the world (EngineOptions::worldOffset; RenderSpace).
  void setWorldOffset(const glm::dvec3& offset) { frameSpace_.offset = offset; }
  void setExactSrgb(bool on) { exactSrgb_ = on; }
  // Exposure, tone map, the linear scene colour and post anti-aliasing (OutputSettings).
  void setOutput(const OutputSettings& o) { output_ = o; }
  const OutputSettings& output() const { return output_; }
  // Anisotropic filtering of material textures (1 = off); textures uploaded from then on.
  void setTextureAnisotropy(float maxAnisotropy) { textureAnisotropy_ = maxAnisotropy; }
  void setOcclusion(OcclusionMode m) { occlusionMode_ = m; }
  OcclusionMode occlusion() const { return occlusionMode_; }
  void setOcclusionAutoChunks(int chunks) { occlusionAutoChunks_ = chunks; }
  // Sun shadows (--shadows; SunShadows, docs/shadows.md).
  void setShadows(const ShadowSettings& s) { shadows_ = s; }
  const ShadowSettings& shadows() const { return shadows_; }
  // false: every light for every pixel (EngineOptions::lightRangeCulling).
  void setLightRangeCulling(bool on) { lightRangeCulling_ = on; }

  GpuMemory& memory() { return memory_; }
  ShaderLibrary& shaders() { return shaders_; }
  // For tools that decode the G-buffer themselves (the report's gbuffer section): a render
  // graph target's texture as the last frame left it (0 when it has none), and the defines
  // under which a shader reads the G-buffer as it was written (gbuffer_read.glsl).
  unsigned graphTexture(const std::string& name) const { return targets_.allocated(name); }
  std::vector<std::string> gbufferReadDefines() const { return gbufferDefines(); }

 private:
  static bool hasDrawable(Scene& scene);  // a camera and at least one mesh it could draw
  // The frame's camera and lights into the frame block, the sun shadow's decision and
  // cascades with them, uploaded once: before any pass is set up, since the shadow pass
  // exists only when a light casts.
  void prepareFrame(Scene& scene, const RenderTarget& target, FrameStats& stats);
  int shadowFilter() const;
  // Whether the lit ssao view computes AO this frame (SsaoSettings::mode), and why.
  bool aoDecision(std::string& reason) const;
  // TD_SHADOWS, its filter, and (fromGBuffer) the error of half-float positions.
  std::vector<std::string> shadowDefines(bool fromGBuffer) const;
  // SceneDrawing, for the scene passes (passes/ScenePasses.h).
  bool drawScene(PassContext& ctx, const RenderTarget& into, bool gbuffer) override {
    return drawMeshes(ctx.scene, into, ctx.stats, ctx.error, gbuffer);
  }
  void clearOutput(PassContext& ctx) override { clearTo(ctx.scene, ctx.output); }
  bool drawTransparent(PassContext& ctx, const RenderTarget& into, unsigned sceneDepth) override;
  // Whether the scene's drawn materials include pbr ones (the deferred lighting's TD_PBR_MODEL)
  // and blended ones (the deferred paths' transparent pass): framePbr_, frameBlended_.
  void scanMaterials(Scene& scene);
  // The draw list's shapes of one kind: opaque and masked (`blended` false) in the list's near
  // to far order, or the blended ones back to front; forward-lit, or into the G-buffer.
  // `sceneDepth`: blended shapes test that depth texture themselves (TD_SCENE_DEPTH), 0: the
  // bound depth buffer tests them.
  bool drawShapes(FrameStats& stats, std::string& error, bool gbuffer, bool blended, unsigned sceneDepth);
  void clearTo(Scene& scene, const RenderTarget& target);
  Shader* programFor(const Material& m, bool gbuffer, const std::vector<std::string>& lightVariant,
                     std::string& error, const std::vector<std::string>& extra = {});
  bool drawMeshes(Scene& scene, const RenderTarget& target, FrameStats& stats, std::string& error,
                  bool gbuffer);
  // The deferred lighting program's variant: the frame's lights, AO, shadows, the G-buffer.
  std::vector<std::string> lightingDefines(bool withAo) const;
  // How a program that writes the picture ends: linear (TD_LINEAR_OUTPUT) when the frame keeps
  // its scene colour linear or the output is linear, else the output transform's variant.
  std::vector<std::string> outputDefines(bool linear) const;
  // The post chain's decisions (stats.effects "output" and "aa"), made before the scene's
  // passes are set up, since they decide what those passes draw into.
  bool hdrDecision(bool picture, std::string& reason) const;
  bool aaDecision(bool drawable, std::string& reason) const;
  std::vector<std::string> gbufferDefines() const;
  const platform::Capabilities& caps_;
  // Shared so that textures, which users may hold past the engine, can tell that their
  // renderer (and its context) is gone: they keep a weak_ptr to it (Texture::upload).
  std::shared_ptr<GpuMemory> memoryOwner_ = std::make_shared<GpuMemory>();
  GpuMemory& memory_ = *memoryOwner_;
  ShaderLibrary shaders_;
  std::unique_ptr<FrameUniforms> frameUniforms_;
  TextRenderer text_;
  GraphTargets targets_;
  PassTimer timer_;
  unsigned emptyVao_ = 0;  // full-screen passes draw without vertex buffers
  RenderPath path_ = RenderPath::Forward;
  VisMode vis_ = VisMode::Lit;
  SsaoSettings ssao_;
  GBufferLayout layout_ = GBufferLayout::Wide;
  DepthMode depth_ = DepthMode::Auto;
  bool infiniteFar_ = false;
  bool frameReversed_ = false;  // this frame's depth is reversed (depth_, the context)
  RenderSpace frameSpace_;      // this frame's camera-relative space
  std::unique_ptr<SsaoKernelBuffer> ssaoKernel_;
  std::shared_ptr<Material> defaultMaterial_;
  // (material, its revision, program) pairs already validated.
  std::map<std::tuple<const Material*, uint64_t, const Shader*>, bool> validated_;
  uint64_t validatedGeneration_ = 0;
  bool linearOutput_ = false;
  bool unclampedLinearOutput_ = false;
  bool exactSrgb_ = false;
  OutputSettings output_;
  bool frameLinear_ = false;  // this frame's scene passes write linear colour (the output pass converts)
  bool frameDisplayLinear_ = false;  // ... or the picture's light, unencoded (FXAA encodes)
  float textureAnisotropy_ = 1.0f;
  // What the scene passes draw this frame (DrawList) and the objects it was built from: kept
  // between frames (cleared, not freed), so no allocation per frame once they have grown.
  std::vector<DrawSource> drawSources_;
  DrawList drawList_;
  OcclusionMode occlusionMode_ = OcclusionMode::Auto;
  int occlusionAutoChunks_ = kAutoOcclusionChunks;
  std::unique_ptr<OcclusionCuller> occlusionCuller_;
  bool lightRangeCulling_ = true;
  ShadowSettings shadows_;
  SunShadows sun_;
  bool sunShadows_ = false;  // this frame draws and samples the sun's shadow
  RenderGraph::Resource frameShadowMap_ = -1;  // ... its atlas in the frame's graph, while it runs
  // Above the units materials and full-screen passes bind (from 0 up); GLES 3.0 has 16.
  static constexpr int kShadowTextureUnit = 15;
  static constexpr int kSceneDepthTextureUnit = 14;  // the transparent pass's opaque depth
  bool framePbr_ = false;      // the scene draws pbr materials (scanMaterials)
  bool frameBlended_ = false;  // ... and blended ones
  std::vector<size_t> blendOrder_;  // the draw list's blended shapes, back to front
  GpuFrameBlock frameBlock_{};  // this frame's camera, lights and shadow cascades
  // The frame's lights before and after FrameLights' choice: kept between frames (cleared,
  // not freed), as the draw list is.
  std::vector<GpuLight> sceneLights_;
  FrameLightChoice frameLightChoice_;
  float frameAmbient_ = 0.0f;  // the kept lights' ambient light, largest channel (linear)
  int frameLights_ = 0;  // lights in this frame's block (the deferred program's variant)
  unsigned framePointMask_ = 0;     // ... bit k: light k is a point light
  unsigned frameSpecularMask_ = 0;  // ... bit k: light k has a specular colour
  // glGetError() policy (Capabilities::frameErrorChecks): the resources last checked, frames
  // since, and how many checks ran (frame statistics).
  static constexpr int kErrorCheckInterval = 120;
  bool checkGlErrors(std::string& error);
  uint64_t checkedEpoch_ = ~0ull;
  int framesSinceCheck_ = 0;
  uint64_t errorChecks_ = 0;
};

}  // namespace td
