#pragma once
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "assets/ModelLoader.h"
#include "scene/Scene.h"

namespace td {

class Material;
class ModelTextures;

// Names of the scenes built into the engine (for --scene NAME).
std::vector<std::string> builtinSceneNames();

// Fills `scene` with a built-in scene. False with `error` listing the known names.
bool buildBuiltinScene(const std::string& name, Scene& scene, std::string& error);

// One OBJ model, lit by a key and a fill light, with a camera framed on its bounds.
bool buildModelScene(const std::string& objPath, Scene& scene, std::string& error,
                     ObjLoadReport* report = nullptr, const ModelLoadOptions& load = {});

// An engine material for an MTL one: Phong with the file's colours (sRGB), Ns as the
// shininess, map_Kd as the diffuse map (a missing or refused texture shows the placeholder).
// `textures` loads the maps: the materials of one model share it, so each file is decoded
// once and all within model.texture-bytes; `warning` receives why a map is the placeholder
// (empty when none is). Without `textures`, warnings are logged.
std::shared_ptr<Material> fromObjMaterial(const ObjMaterial& o, ModelTextures& textures,
                                          std::string& warning);
std::shared_ptr<Material> fromObjMaterial(const ObjMaterial& o);

// The same scene around a mesh that is already loaded (its materials become engine ones).
void buildMeshScene(std::shared_ptr<const PackedMesh> mesh, Scene& scene);

// Places the scene's current camera so that `bounds` fills the view (from the front-right,
// slightly above) and sets near/far to enclose it.
void frameCamera(Scene& scene, const Bounds& bounds);

// A key light (warm, from above front-left) and a cool fill from the other side, the model
// viewers' lighting.
void addKeyAndFill(Scene& scene);

// Adds a GuiText in the top-left corner showing the frame time and rate.
void addFrameTimeOverlay(Scene& scene);

// Puts the current camera at `eye`, looking at `target`.
void placeCamera(Scene& scene, const glm::vec3& eye, const glm::vec3& target);

// A walker's view of a town model: from inside one corner of `bounds`, at 45% of its height,
// looking across it (the demo's start view; tests render the same view natively).
void placeStreetCamera(Scene& scene, const Bounds& bounds);

// The world-space bounds of every mesh in the scene.
Bounds sceneBounds(Scene& scene);

// Near and far planes that enclose `bounds` from where the current camera stands (far just
// past the farthest corner, near at far/10000: 24-bit depth keeps that ratio artefact-free).
void fitClipPlanes(Scene& scene, const Bounds& bounds);

}  // namespace td
