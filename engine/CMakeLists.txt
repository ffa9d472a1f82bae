# engine/: the one engine core, identical for every target. It includes platform/gl.h and
# never tests which platform it is on. One source per line, grouped by folder.
add_library(teardrop_engine STATIC
  Engine.cpp
  core/AtomicFile.cpp
  core/ErrorId.cpp
  core/Image.cpp
  core/ImageCompare.cpp
  core/InputLimits.cpp
  core/Json.cpp
  core/JsonReader.cpp
  core/LargeAllocator.cpp
  core/Checksum.cpp
  core/Log.cpp
  core/MappedFile.cpp
  core/PathConfinement.cpp
  core/Progress.cpp
  core/QuotedText.cpp
  core/StbImplementation.cpp
  scene/Camera.cpp
  scene/FrameTimeOverlay.cpp
  scene/FPSController.cpp
  scene/NodeAnimation.cpp
  scene/GameObject.cpp
  scene/Input.cpp
  scene/Mesh.cpp
  scene/Scene.cpp
  scene/Script.cpp
  scene/Transform.cpp
  assets/GltfAccessors.cpp
  assets/GltfAnimations.cpp
  assets/GltfLoader.cpp
  assets/GltfMeshes.cpp
  assets/GltfSchema.cpp
  assets/MeshCache.cpp
  assets/MeshChunking.cpp
  assets/ModelLoader.cpp
  assets/ObjLoader.cpp
  assets/ObjLoadReport.cpp
  assets/PackedMesh.cpp
  assets/Dds.cpp
  assets/DdsFlip.cpp
  assets/Primitives.cpp
  assets/ProceduralTextures.cpp
  assets/Tangents.cpp
  assets/TinyGltfImplementation.cpp
  assets/TinyObjImplementation.cpp
  render/PassTimer.cpp
  render/CapabilitiesJson.cpp
  render/EffectMode.cpp
  render/RenderSettings.cpp
  RenderOptionTable.cpp
  render/OutputTransform.cpp
  render/SceneRenderer.cpp
  render/DepthMode.cpp
  render/DrawList.cpp
  render/FrameLights.cpp
  render/ShadowCascades.cpp
  render/SunShadows.cpp
  render/FrameStats.cpp
  render/FrameUniforms.cpp
  render/GpuMesh.cpp
  render/OcclusionCuller.cpp
  render/Material.cpp
  render/graph/GraphTargets.cpp
  render/graph/RenderGraph.cpp
  render/passes/FrameGraph.cpp
  render/passes/FullScreenPass.cpp
  render/passes/FxaaPass.cpp
  render/passes/OutputPass.cpp
  render/passes/RenderPaths.cpp
  render/passes/ScenePasses.cpp
  render/Shader.cpp
  render/SsaoKernel.cpp
  render/ShaderLibrary.cpp
  render/TextRenderer.cpp
  render/Texture.cpp
  text/FontAtlas.cpp
  text/FontValidation.cpp
  text/StbTruetypeImplementation.cpp
  builders/BuiltinScenes.cpp
  builders/GltfScene.cpp
  builders/ModelTextures.cpp
  builders/HardCaseScenes.cpp
  builders/SceneFile.cpp
)
target_include_directories(teardrop_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teardrop_engine PUBLIC teardrop_platform)

# The default GuiText font: DejaVu Sans from Debian's fonts-dejavu-core (free licence, not
# copied into the repository). The web build embeds it at the same path.
set(TEARDROP_DEFAULT_FONT "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH
    "Default TrueType font for GuiText")
if(NOT EXISTS ${TEARDROP_DEFAULT_FONT})
  message(FATAL_ERROR "Missing ${TEARDROP_DEFAULT_FONT} (run ./teardrop setup: fonts-dejavu-core)")
endif()
target_compile_definitions(teardrop_engine PRIVATE TEARDROP_DEFAULT_FONT="${TEARDROP_DEFAULT_FONT}")
# Third-party implementation units are not ours to lint.
set_source_files_properties(core/StbImplementation.cpp assets/TinyObjImplementation.cpp
  text/StbTruetypeImplementation.cpp
  PROPERTIES COMPILE_OPTIONS "-w")
