#include "BuiltinScenes.h"
#include "HardCaseScenes.h"

#include <algorithm>
#include <cmath>

#include "assets/Primitives.h"
#include "assets/ProceduralTextures.h"
#include "core/Log.h"
#include "builders/ModelTextures.h"
#include "render/Material.h"
#include "scene/MeshRenderer.h"
#include "scene/Camera.h"
#include "scene/FrameTimeOverlay.h"
#include "scene/GuiText.h"
#include "scene/Light.h"
#include "scene/Mesh.h"
#include "scene/Script.h"

namespace td {

namespace {

// Turns its object about the object's own Y axis at a fixed rate (degrees per second).
class Spin final : public Script {
 public:
  Spin(GameObject& owner, float degreesPerSecond) : Script(owner), rate_(degreesPerSecond) {}
  void update() override { owner().transform().rotate(0, float(rate_ * deltaTime()), 0); }

 private:
  float rate_;
};

GameObject& addShape(Scene& scene, const char* name, MeshShape shape,
                     std::shared_ptr<Material> material, const glm::vec3& position) {
  GameObject& o = scene.createObject(name);
  o.addComponent<Mesh>()->setData(primitives::single(std::move(shape)));
  o.addComponent<MeshRenderer>()->setMaterial(std::move(material));
  o.transform().setPosition(position);
  return o;
}

void addCamera(Scene& scene) {
  GameObject& cam = scene.createObject("camera");
  cam.addComponent<Camera>();
}


void buildPrimitives(Scene& scene) {
  scene.background = srgb(0.12f, 0.14f, 0.18f);
  auto floorTex = Texture::checker(256, 8, {210, 210, 200, 255}, {90, 95, 105, 255});
  auto stripes = Texture::checker(64, 4, {255, 255, 255, 255}, {40, 120, 200, 255});

  addShape(scene, "floor", primitives::plane(12, 12, 3),
           Material::phong(glm::vec3(1.0f), glm::vec3(0.1f), 16.0f, floorTex), {0, 0, 0});
  addShape(scene, "cube", primitives::cube(1.4f), Material::basic(srgb(0.95f, 0.55f, 0.15f)),
           {-3.0f, 0.7f, 0.0f})
      .transform()
      .rotate(0, 30, 0);
  addShape(scene, "sphere", primitives::uvSphere(0.9f, 48, 24),
           Material::phong(srgb(0.2f, 0.45f, 0.9f), glm::vec3(0.8f), 64.0f), {-0.9f, 0.9f, 0.6f});
  GameObject& torus = addShape(scene, "torus", primitives::torus(0.8f, 0.3f, 48, 24),
                               Material::phong(srgb(0.85f, 0.15f, 0.2f), glm::vec3(0.6f), 32.0f),
                               {1.3f, 1.1f, 0.2f});
  torus.transform().rotate(70, 0, 0);
  torus.addComponent<Spin>(45.0f);
  addShape(scene, "cylinder", primitives::cylinder(0.6f, 1.6f, 40),
           Material::basic(glm::vec3(1.0f), stripes), {3.2f, 0.8f, -0.4f});
  // A child of the cylinder: proves the hierarchy (it rides on its parent's transform).
  GameObject& cap = addShape(scene, "cylinder-cap", primitives::uvSphere(0.35f, 24, 12),
                             Material::phong(srgb(0.3f, 0.8f, 0.35f)), {0, 1.15f, 0});
  cap.transform().setParent(&scene.find("cylinder")->transform());

  GameObject& lamp = scene.createObject("lamp");
  Light* point = lamp.addComponent<Light>();
  point->type = Light::Type::Point;
  point->diffuse = srgb(1.0f, 0.8f, 0.5f);
  point->intensity = 3.0f;
  point->range = 8.0f;
  point->ambient = glm::vec3(0.0f);
  lamp.transform().setPosition(0.5f, 2.5f, 2.0f);

  addKeyAndFill(scene);
  addCamera(scene);
  placeCamera(scene, {0.0f, 3.6f, 8.5f}, {0.0f, 0.7f, 0.0f});
}

GameObject& addPointLight(Scene& scene, const char* name, const glm::vec3& color,
                          const glm::vec3& position, float intensity, float range) {
  GameObject& o = scene.createObject(name);
  Light* l = o.addComponent<Light>();
  l->type = Light::Type::Point;
  l->diffuse = color;
  l->specular = color;
  l->ambient = glm::vec3(0.0f);
  l->intensity = intensity;
  l->range = range;
  o.transform().setPosition(position);
  return o;
}

// Every shading technique side by side. Front row, left to right:
// basic, basic textured, Phong, Phong textured, normal mapped. Back row: rim, and the four
// generated matcaps. Two coloured point lights show several lights with bounded ranges.
void buildMaterials(Scene& scene) {
  scene.background = srgb(0.1f, 0.11f, 0.14f);
  auto checker = Texture::checker(128, 8, {235, 235, 225, 255}, {60, 110, 170, 255});
  auto floorTex = Texture::checker(256, 16, {120, 120, 125, 255}, {85, 85, 92, 255});
  addShape(scene, "floor", primitives::plane(14, 8, 2),
           Material::phong(glm::vec3(1.0f), glm::vec3(0.05f), 8.0f, floorTex), {0, 0, 0});

  const float front = 1.3f, back = -1.1f, y = 0.7f;
  auto sphere = [] { return primitives::uvSphere(0.62f, 48, 24); };
  addShape(scene, "basic", sphere(), Material::basic(srgb(0.95f, 0.6f, 0.2f)), {-4.0f, y, front});
  addShape(scene, "basic-textured", sphere(), Material::basic(glm::vec3(1.0f), checker),
           {-2.0f, y, front});
  addShape(scene, "phong", sphere(), Material::phong(srgb(0.8f, 0.15f, 0.2f), glm::vec3(0.7f), 64.0f),
           {0.0f, y, front});
  addShape(scene, "phong-textured", sphere(),
           Material::phong(glm::vec3(1.0f), glm::vec3(0.4f), 32.0f, checker), {2.0f, y, front});
  addShape(scene, "normal-mapped", primitives::cube(1.05f),
           Material::normalMapped(srgb(0.75f, 0.75f, 0.7f), procedural::studNormalMap(256, 3)),
           {4.0f, y, front})
      .transform()
      .rotate(0, 30, 0);

  addShape(scene, "rim", sphere(), Material::rim(srgb(0.1f, 0.12f, 0.2f), srgb(0.4f, 0.8f, 1.0f), 2.5f),
           {-4.0f, y, back});
  const auto names = procedural::matcapNames();
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string n = "matcap-" + names[i];
    MeshShape shape = i == 2 ? primitives::torus(0.5f, 0.2f, 48, 24) : sphere();
    GameObject& o = addShape(scene, n.c_str(), std::move(shape),
                             Material::matcap(procedural::matcap(names[i])),
                             {-2.0f + 2.0f * float(i), y, back});
    if (i == 2) o.transform().rotate(60, 0, 0);
  }

  addKeyAndFill(scene);
  addPointLight(scene, "warm-lamp", srgb(1.0f, 0.55f, 0.25f), {-2.5f, 1.8f, 2.6f}, 4.0f, 5.0f);
  addPointLight(scene, "cool-lamp", srgb(0.3f, 0.6f, 1.0f), {3.0f, 1.6f, 2.6f}, 4.0f, 5.0f);
  addCamera(scene);
  placeCamera(scene, {0.0f, 3.4f, 9.0f}, {0.0f, 0.55f, 0.0f});
}

// Metallic-roughness: a grid of spheres, metallic 0 to 1 bottom to top, roughness 0 to 1 left
// to right, under a key light, a point light and the sky the lights' ambient colours make
// (docs/pbr.md). No floor: the metals reflect the analytic sky, not a floor it cannot see.
void buildPbr(Scene& scene) {
  scene.background = srgb(0.18f, 0.2f, 0.24f);
  constexpr int kSteps = 5;
  const glm::vec4 gold(srgb(1.0f, 0.78f, 0.34f), 1.0f);
  for (int m = 0; m < kSteps; ++m) {
    for (int r = 0; r < kSteps; ++r) {
      const float metallic = float(m) / float(kSteps - 1), roughness = float(r) / float(kSteps - 1);
      const std::string name = "pbr-m" + std::to_string(m) + "-r" + std::to_string(r);
      addShape(scene, name.c_str(), primitives::uvSphere(0.42f, 40, 20), Material::pbr(gold, metallic, roughness),
               {1.0f * float(r - kSteps / 2), 1.0f * float(m - kSteps / 2), 0.0f});
    }
  }
  GameObject& sun = scene.createObject("sun");
  Light* key = sun.addComponent<Light>();
  key->diffuse = srgb(1.0f, 0.97f, 0.9f);
  key->intensity = 2.0f;
  key->ambient = glm::vec3(0.2f);  // doubled by the intensity: the sky's radiance, 0.4
  sun.transform().lookAt({-0.4f, -0.5f, -1.0f});
  addPointLight(scene, "cool-lamp", srgb(0.4f, 0.6f, 1.0f), {2.8f, 1.5f, 2.2f}, 3.0f, 6.0f);
  addCamera(scene);
  placeCamera(scene, {0.0f, 0.0f, 7.2f}, {0.0f, 0.0f, 0.0f});
}

}  // namespace

void addKeyAndFill(Scene& scene) {
  GameObject& sun = scene.createObject("sun");
  Light* key = sun.addComponent<Light>();
  key->type = Light::Type::Directional;
  key->diffuse = srgb(1.0f, 0.96f, 0.88f);
  key->ambient = glm::vec3(0.06f);
  sun.transform().lookAt({-0.5f, -1.0f, -0.35f});

  GameObject& fill = scene.createObject("fill");
  Light* f = fill.addComponent<Light>();
  f->type = Light::Type::Directional;
  f->diffuse = srgb(0.35f, 0.42f, 0.55f);
  f->specular = glm::vec3(0.0f);
  f->ambient = glm::vec3(0.02f);
  fill.transform().lookAt({0.6f, -0.3f, 0.8f});
}

std::vector<std::string> builtinSceneNames() { return {"primitives", "materials", "pbr", "shadows", "empty"}; }

bool buildBuiltinScene(const std::string& name, Scene& scene, std::string& error) {
  if (name == "primitives") {
    buildPrimitives(scene);
    return true;
  }
  if (name == "materials") {
    buildMaterials(scene);
    return true;
  }
  if (name == "pbr") {
    buildPbr(scene);
    return true;
  }
  if (name == "shadows") {
    // Sun shadows' hard cases (HardCaseScenes), seen across the sun's direction: the box's
    // shadow side and the wall's sunlit face both in view.
    scene.background = srgb(0.55f, 0.68f, 0.85f);
    addSunShadowCase(scene);
    addCamera(scene);
    placeCamera(scene, {2.0f, 5.0f, 12.0f}, {2.0f, 0.5f, 0.0f});
    return true;
  }
  if (name == "empty") {
    scene.background = srgb(0.12f, 0.14f, 0.18f);
    addCamera(scene);
    return true;
  }
  error = "unknown scene '" + name + "' (built-in scenes:";
  for (const auto& n : builtinSceneNames()) error += " " + n;
  error += "; or give an .obj file)";
  return false;
}

// An engine material for an MTL one: Phong with the file's colours (sRGB as exporters write
// them), Ns as the shininess, map_Kd as the diffuse map. The ambient factor stays 1: MTL
// files mostly leave Ka at 0, which would make the scene's ambient light vanish. A missing
// texture shows the placeholder and is logged with its name.
std::shared_ptr<Material> fromObjMaterial(const ObjMaterial& o, ModelTextures& textures,
                                          std::string& warning) {
  auto toLinear = [](const glm::vec3& c) { return srgb(c.r, c.g, c.b); };
  std::shared_ptr<Texture> map;
  warning.clear();
  // Refused (outside the model's folder): the loader warned, naming it; it is never read.
  if (o.diffuseMapRefused) map = Texture::placeholder();
  else if (!o.diffuseMap.empty()) map = textures.load(o.diffuseMap, ColorSpace::Srgb, warning);
  // Kd multiplies map_Kd (MTL specification), so one formula serves both.
  auto m = Material::phong(toLinear(o.diffuse), toLinear(o.specular), std::max(o.shininess, 1.0f),
                           map);
  m->setName(o.name);
  return m;
}

std::shared_ptr<Material> fromObjMaterial(const ObjMaterial& o) {
  ModelTextures textures;
  std::string warning;
  auto m = fromObjMaterial(o, textures, warning);
  if (!warning.empty()) log::warning() << warning;
  return m;
}

bool buildModelScene(const std::string& objPath, Scene& scene, std::string& error,
                     ObjLoadReport* report, const ModelLoadOptions& load) {
  auto data = std::make_shared<PackedMesh>();
  if (!loadModel(objPath, load, *data, error, report)) return false;
  buildMeshScene(std::move(data), scene);
  return true;
}

void buildMeshScene(std::shared_ptr<const PackedMesh> data, Scene& scene) {
  const Bounds bounds = data->bounds();
  scene.background = srgb(0.12f, 0.14f, 0.18f);
  // One material per shape: the shape's MTL material, or a neutral grey without one.
  std::vector<std::shared_ptr<Material>> fromFile;
  ModelTextures textures;
  std::string warning;
  for (const ObjMaterial& o : data->materials) {
    fromFile.push_back(fromObjMaterial(o, textures, warning));
    if (!warning.empty()) log::warning() << warning;
  }
  const auto grey = Material::phong(srgb(0.78f, 0.78f, 0.75f), glm::vec3(0.3f), 32.0f);
  std::vector<std::shared_ptr<Material>> perShape;
  for (const PackedShape& s : data->shapes)
    perShape.push_back(s.materialIndex >= 0 ? fromFile[size_t(s.materialIndex)] : grey);
  GameObject& model = scene.createObject("model");
  model.addComponent<Mesh>()->setData(std::move(data));
  model.addComponent<MeshRenderer>()->setMaterials(std::move(perShape));
  addKeyAndFill(scene);
  addCamera(scene);
  frameCamera(scene, bounds);
}

void addFrameTimeOverlay(Scene& scene) {
  GameObject& o = scene.createObject("frame-time-overlay");
  GuiText* text = o.addComponent<GuiText>();
  text->position = {10.0f, 8.0f};
  text->size = 18.0f;
  text->color = glm::vec4(srgb(0.95f, 0.95f, 0.9f), 1.0f);
  o.addComponent<FrameTimeOverlay>();
}

void placeCamera(Scene& scene, const glm::vec3& eye, const glm::vec3& target) {
  Camera* cam = scene.currentCamera();
  if (!cam) return;
  Transform& t = cam->owner().transform();
  t.setPosition(eye);
  t.lookAt(target);
}

void placeStreetCamera(Scene& scene, const Bounds& bounds) {
  if (bounds.empty()) return;
  const glm::vec3 size = bounds.max - bounds.min;
  const glm::vec3 target(bounds.min.x + 0.5f * size.x, bounds.min.y + 0.45f * size.y,
                         bounds.min.z + 0.5f * size.z);
  const glm::vec3 eye = target + glm::vec3(-0.3f * size.x, 0.0f, 0.3f * size.z);
  placeCamera(scene, eye, target);
  fitClipPlanes(scene, bounds);
}

Bounds sceneBounds(Scene& scene) {
  Bounds all;
  for (const auto& object : scene.objects()) {
    const Mesh* mesh = object->getComponent<Mesh>();
    if (!mesh || !mesh->data()) continue;
    const Bounds b = mesh->data()->bounds();
    if (b.empty()) continue;
    const glm::mat4 m = object->transform().worldMatrix();
    for (int i = 0; i < 8; ++i) {
      const glm::vec3 corner(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y,
                             i & 4 ? b.max.z : b.min.z);
      all.expand(glm::vec3(m * glm::vec4(corner, 1.0f)));
    }
  }
  return all;
}

void fitClipPlanes(Scene& scene, const Bounds& bounds) {
  if (Camera* cam = scene.currentCamera()) cam->fitClipPlanes(bounds);
}

void frameCamera(Scene& scene, const Bounds& bounds) {
  Camera* cam = scene.currentCamera();
  if (!cam || bounds.empty()) return;
  const glm::vec3 c = bounds.center();
  const float r = std::max(bounds.radius(), 1e-3f);
  // Distance at which a sphere of radius r fits the vertical field of view, with 10% margin.
  const float halfFov = glm::radians(cam->fieldOfView()) * 0.5f;
  const float distance = 1.1f * r / std::sin(halfFov);
  const glm::vec3 dir = glm::normalize(glm::vec3(0.55f, 0.4f, 1.0f));
  placeCamera(scene, c + dir * distance, c);
  cam->setClipPlanes(std::max(distance - 2.0f * r, distance * 1e-3f), distance + 2.0f * r);
}

}  // namespace td
