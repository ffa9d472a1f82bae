#include <gtest/gtest.h>

#include "ErrorAssertions.h"
#include "scene/FPSController.h"
#include "scene/Input.h"
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/gtc/quaternion.hpp>
#include <string>
#include <vector>

#include "Engine.h"
#include "citygen/CityGenerator.h"
#include "render/Material.h"
#include "scene/MeshRenderer.h"
#include "scene/Camera.h"
#include "scene/FrameTimeOverlay.h"
#include "scene/GuiText.h"
#include "scene/Light.h"
#include "scene/Mesh.h"
#include "builders/BuiltinScenes.h"
#include "builders/SceneFile.h"

namespace td {
namespace {

namespace fs = std::filesystem;

const std::string kScenes = std::string(TEARDROP_TEST_DIR) + "/../scenes";
const std::string kModels = std::string(TEARDROP_TESTDATA_DIR) + "/obj/tinyobjloader-models";

fs::path tempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("teardrop-scenefile-" + std::to_string(getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void writeFile(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

ModelLoadOptions noCache() {
  ModelLoadOptions o;
  o.cache = CachePolicy::Off;
  return o;
}

// Loads `text` as "test.json" with paths relative to `base`; the error when it fails.
struct Loaded {
  bool ok = false;
  std::string error;
  SceneFileSettings settings;
};
Loaded load(const std::string& text, Scene& scene, const std::string& base = "") {
  Loaded r;
  r.ok = loadSceneText(text, "test.json", base, scene, r.settings, r.error, noCache());
  return r;
}

bool hasWarning(const SceneFileSettings& s, const std::string& part) {
  for (const auto& w : s.warnings)
    if (w.find(part) != std::string::npos) return true;
  return false;
}

template <typename T>
const T& param(const Material& m, const std::string& name) {
  const MaterialValue* v = m.get(name);
  EXPECT_NE(v, nullptr) << name;
  static const T fallback{};
  return v && std::holds_alternative<T>(*v) ? std::get<T>(*v) : fallback;
}

void expectSameMatrix(const glm::mat4& a, const glm::mat4& b, const std::string& what) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_EQ(a[c][r], b[c][r]) << what << " [" << c << "][" << r << "]";
}

TEST(SceneFile, AppliesEverySectionOfAnObject) {
  Scene scene;
  const Loaded r = load(R"({
    "version": 1,
    "background": "#336699",
    "objects": [
      {"name": "child", "parent": "base",
       "transform": {"position": [0, 2, 0], "quaternion": [0, 0.7071068, 0, 0.7071068]}},
      {"name": "base",
       "transform": {"position": [1, 2, 3], "rotation": [10, 20, 30], "scale": [2, 3, 4]},
       "mesh": {"primitive": "sphere", "radius": 2, "segments": 8, "rings": 4},
       "material": {"type": "phong", "diffuse": [0.5, 0.25, 1],
                    "specular": {"linear": [0.1, 0.2, 0.3]},
                    "shininess": 12, "name": "shiny"}},
      {"name": "lamp", "transform": {"position": [0, 5, 0], "scale": 0.5},
       "light": {"type": "point", "color": [1, 0.5, 0], "ambient": {"linear": 0.01},
                 "intensity": 4, "range": 9}},
      {"name": "eye", "transform": {"position": [0, 1, 10], "look_at": [0, 1, 0]},
       "camera": {"fov": 60, "near": 0.5, "far": 50,
                  "renderer": {"path": "deferred", "vis": "normals"}}},
      {"name": "label", "active": false,
       "gui_text": {"text": "hello", "position": [4, 5], "size": 22, "color": [1, 0, 0, 0.5]}}
    ]})",
                        scene);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.settings.warnings.empty()) << r.settings.warnings[0];
  ASSERT_EQ(scene.objects().size(), 5u);
  EXPECT_EQ(scene.objects()[0]->name(), "child");  // file order is creation order
  EXPECT_EQ(scene.background, srgb(0x33 / 255.0f, 0x66 / 255.0f, 0x99 / 255.0f));

  GameObject* base = scene.find("base");
  GameObject* child = scene.find("child");
  ASSERT_TRUE(base && child);
  Transform expected(*base);  // the file's Euler angles mean what Transform::rotate means
  expected.rotate(10, 20, 30);
  EXPECT_EQ(base->transform().rotation(), expected.rotation());
  EXPECT_EQ(base->transform().position(), glm::vec3(1, 2, 3));
  EXPECT_EQ(base->transform().scale(), glm::vec3(2, 3, 4));
  // A parent named later in the file still works; the child keeps its local values.
  EXPECT_EQ(child->transform().parent(), &base->transform());
  EXPECT_EQ(child->transform().position(), glm::vec3(0, 2, 0));
  EXPECT_NEAR(glm::angle(child->transform().rotation()), glm::radians(90.0f), 1e-5f);
  EXPECT_NEAR(glm::axis(child->transform().rotation()).y, 1.0f, 1e-5f);

  const Mesh* mesh = base->getComponent<Mesh>();
  ASSERT_TRUE(mesh && mesh->data());
  EXPECT_EQ(mesh->data()->vertexCount(), size_t(9 * 5));  // (segments + 1) x (rings + 1)
  EXPECT_FLOAT_EQ(mesh->data()->bounds().max.y, 2.0f);
  const MeshRenderer* renderer = base->getComponent<MeshRenderer>();
  ASSERT_TRUE(renderer && renderer->materialFor(0));
  const Material& m = *renderer->materialFor(0);
  EXPECT_EQ(m.shader(), "phong");
  EXPECT_EQ(m.name(), "shiny");
  EXPECT_EQ(param<glm::vec3>(m, "diffuse"), srgb(0.5f, 0.25f, 1.0f));
  EXPECT_EQ(param<glm::vec3>(m, "specular"), glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(param<float>(m, "shininess"), 12.0f);

  const Light* light = scene.find("lamp")->getComponent<Light>();
  ASSERT_NE(light, nullptr);
  EXPECT_EQ(light->type, Light::Type::Point);
  EXPECT_EQ(light->diffuse, srgb(1, 0.5f, 0));
  EXPECT_EQ(light->specular, light->diffuse);  // "color" is the light's colour, highlights too
  EXPECT_EQ(light->ambient, glm::vec3(0.01f));
  EXPECT_EQ(light->intensity, 4.0f);
  EXPECT_EQ(light->range, 9.0f);
  EXPECT_EQ(scene.find("lamp")->transform().scale(), glm::vec3(0.5f));

  Camera* cam = scene.currentCamera();
  ASSERT_NE(cam, nullptr);
  EXPECT_EQ(&cam->owner(), scene.find("eye"));
  EXPECT_EQ(cam->fieldOfView(), 60.0f);
  EXPECT_EQ(cam->nearPlane(), 0.5f);
  EXPECT_EQ(cam->farPlane(), 50.0f);
  EXPECT_EQ(cam->renderPath, RenderPath::Deferred);
  EXPECT_EQ(cam->visMode, VisMode::Normals);
  const glm::vec3 forward = cam->owner().transform().forward();
  EXPECT_NEAR(forward.z, -1.0f, 1e-6f);

  GameObject* label = scene.find("label");
  EXPECT_FALSE(label->active());
  const GuiText* text = label->getComponent<GuiText>();
  ASSERT_NE(text, nullptr);
  EXPECT_EQ(text->text, "hello");
  EXPECT_EQ(text->position, glm::vec2(4, 5));
  EXPECT_EQ(text->size, 22.0f);
  EXPECT_EQ(text->color, glm::vec4(1, 0, 0, 0.5f));
}

TEST(SceneFile, EveryMaterialTypeAndGeneratedTexture) {
  Scene scene;
  const Loaded r = load(R"({"objects": [
    {"name": "b", "mesh": {"primitive": "cube"}, "material": {"type": "basic", "color": [1, 1, 1],
      "texture": {"checker": {"size": 16, "cells": 2, "colors": ["#d2d2c8", [0, 0, 1, 0.5]]}}}},
    {"name": "r", "mesh": {"primitive": "plane", "width": 2, "depth": 3},
     "material": {"type": "rim", "diffuse": "#000000", "rim_color": [0, 1, 0], "rim_power": 2}},
    {"name": "m", "mesh": {"primitive": "torus"},
     "material": {"type": "matcap", "matcap": {"matcap": "bronze"}}},
    {"name": "n", "mesh": {"primitive": "cylinder", "segments": 5},
     "material": {"type": "normal_mapped", "normal_map": {"normal_studs": {"size": 16, "cells": 2}},
                  "normal_scale": 0.5}},
    {"name": "d", "mesh": {"primitive": "cube", "size": 2}},
    {"name": "cam", "camera": {}}
  ]})",
                        scene);
  ASSERT_TRUE(r.ok) << r.error;
  auto material = [&](const char* name) {
    return scene.find(name)->getComponent<MeshRenderer>()->materialFor(0);
  };
  const Material* basic = material("b");
  EXPECT_EQ(basic->shader(), "basic");
  const auto& checker = param<std::shared_ptr<Texture>>(*basic, "diffuseMap");
  ASSERT_NE(checker, nullptr);
  EXPECT_EQ(checker->width(), 16);
  EXPECT_EQ(checker->colorSpace(), ColorSpace::Srgb);
  EXPECT_EQ(material("r")->shader(), "rim");
  EXPECT_EQ(param<float>(*material("r"), "rimPower"), 2.0f);
  EXPECT_EQ(param<glm::vec3>(*material("r"), "rimColor"), glm::vec3(0, 1, 0));
  EXPECT_EQ(param<std::shared_ptr<Texture>>(*material("m"), "matcap")->name(), "matcap-bronze");
  const Material* normal = material("n");
  EXPECT_EQ(normal->name(), "normal-mapped");
  EXPECT_EQ(param<std::shared_ptr<Texture>>(*normal, "normalMap")->colorSpace(),
            ColorSpace::Linear);
  EXPECT_EQ(param<float>(*normal, "normalScale"), 0.5f);
  // A mesh without a material draws with the renderer's default one.
  ASSERT_NE(scene.find("d")->getComponent<MeshRenderer>(), nullptr);
  EXPECT_EQ(scene.find("d")->getComponent<MeshRenderer>()->materialFor(0), nullptr);
}

TEST(SceneFile, TheAoEstimatorIsASetting) {
  Scene scene;
  const Loaded r = load(R"({"renderer": {"path": "ssao", "ssao": {"estimator": "horizon", "slices": 3, "steps": 6}},
                            "objects": [{"name": "cam", "camera": {}}]})",
                        scene);
  ASSERT_TRUE(r.ok) << r.error;
  EngineOptions options;
  applySceneFileSettings(r.settings, options);
  EXPECT_EQ(options.ssao.estimator, AoEstimator::Horizon);
  EXPECT_EQ(options.ssao.slices, 3);
  EXPECT_EQ(options.ssao.steps, 6);
  Scene other;
  const Loaded bad = load(R"({"renderer": {"ssao": {"estimator": "gtao"}}})", other);
  ASSERT_FALSE(bad.ok);
  EXPECT_NE(bad.error.find("renderer.ssao.estimator: expected hemisphere or horizon, found 'gtao'"), std::string::npos)
      << bad.error;
  const Loaded many = load(R"({"renderer": {"ssao": {"slices": 9}}})", other);
  ASSERT_FALSE(many.ok);
  EXPECT_NE(many.error.find("renderer.ssao.slices: expected 1 to 8, found 9"), std::string::npos) << many.error;
}

TEST(SceneFile, TheAoResolutionIsASetting) {
  Scene scene;
  const Loaded r = load(R"({"renderer": {"path": "ssao", "ssao": {"resolution": "full"}},
                            "objects": [{"name": "cam", "camera": {}}]})",
                        scene);
  ASSERT_TRUE(r.ok) << r.error;
  EngineOptions options;
  EXPECT_TRUE(options.ssao.halfResolution);  // the default
  applySceneFileSettings(r.settings, options);
  EXPECT_FALSE(options.ssao.halfResolution);
  Scene other;
  const Loaded bad = load(R"({"renderer": {"ssao": {"resolution": "quarter"}}})", other);
  ASSERT_FALSE(bad.ok);
  EXPECT_NE(bad.error.find("renderer.ssao.resolution: expected full or half"), std::string::npos)
      << bad.error;
}

TEST(SceneFile, RendererSettingsAreReturnedForTheCallerToApply) {
  Scene scene;
  const Loaded r = load(R"({"renderer": {"path": "ssao", "vis": "ao", "gbuffer": "compact",
                                        "occlusion": "off", "ssao": {"samples": 32, "radius": 1.5, "bias": 0.05,
                                                 "intensity": 0.8}},
                            "objects": [{"name": "cam", "camera": {}}]})",
                        scene);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.settings.renderPath(), RenderPath::DeferredSsao);
  EXPECT_EQ(r.settings.visMode(), VisMode::Ao);
  // Before the engine starts: exactly what the command-line flags would set.
  EngineOptions options;
  applySceneFileSettings(r.settings, options);
  EXPECT_EQ(options.renderPath, RenderPath::DeferredSsao);
  EXPECT_EQ(options.visMode, VisMode::Ao);
  EXPECT_EQ(options.gbufferLayout, GBufferLayout::Compact);
  EXPECT_EQ(options.occlusion, OcclusionMode::Off);
  EXPECT_EQ(options.ssao.samples, 32);
  EXPECT_EQ(options.ssao.radius, 1.5f);
  EXPECT_EQ(options.ssao.bias, 0.05f);
  EXPECT_EQ(options.ssao.intensity, 0.8f);
  // Once it runs: path and view through the camera; the rest is named as too late.
  const std::vector<std::string> late = applySceneFileSettings(r.settings, scene);
  EXPECT_EQ(scene.currentCamera()->renderPath, RenderPath::DeferredSsao);
  EXPECT_EQ(scene.currentCamera()->visMode, VisMode::Ao);
  EXPECT_EQ(late, (std::vector<std::string>{"renderer.gbuffer", "renderer.occlusion", "renderer.ssao.samples",
                                            "renderer.ssao.radius", "renderer.ssao.bias",
                                            "renderer.ssao.intensity"}));
  // A camera's own choice wins over the file's.
  Scene own;
  ASSERT_TRUE(load(R"({"renderer": {"path": "deferred", "vis": "albedo"}, "objects": [
                        {"camera": {"renderer": {"path": "forward"}}}]})",
                   own)
                  .ok);
  Loaded again = load(R"({"renderer": {"path": "deferred", "vis": "albedo"}})", own);
  applySceneFileSettings(again.settings, own);
  EXPECT_EQ(own.currentCamera()->renderPath, RenderPath::Forward);
  EXPECT_FALSE(own.currentCamera()->visMode.has_value());
}

// The renderer block's keys are the option table's rows: a setting added there (the post
// chain's, say) is a scene-file key with no code of its own, checked by the same row.
TEST(SceneFile, EveryRenderOptionIsASceneFileKey) {
  Scene scene;
  const Loaded r = load(R"({"renderer": {"exposure": 1.5, "tone_map": "aces", "aa": "on", "fxaa_threshold": 0.25,
                                        "hdr": "off", "srgb": "exact", "ssao": {"blur": false, "target": "r16f"},
                                        "shadows": {"distance": 40}}})",
                        scene);
  ASSERT_TRUE(r.ok) << r.error;
  for (const std::string& w : r.settings.warnings) EXPECT_EQ(w.find("unknown key"), std::string::npos) << w;
  EngineOptions options;
  applySceneFileSettings(r.settings, options);
  EXPECT_FLOAT_EQ(options.output.exposure, 1.5f);
  EXPECT_EQ(options.output.toneMap, ToneMap::Aces);
  EXPECT_EQ(options.output.aa, EffectMode::On);
  EXPECT_FLOAT_EQ(options.output.fxaaThreshold, 0.25f);
  EXPECT_EQ(options.output.hdr, EffectMode::Off);
  EXPECT_TRUE(options.exactSrgb);
  EXPECT_FALSE(options.ssao.blur);
  EXPECT_TRUE(options.ssao.halfFloatTarget);
  EXPECT_FLOAT_EQ(options.shadows.distance, 40.0f);
  // Every row is known, in its section or at the block's top level: none warns as unknown.
  std::string json = R"({"renderer": {)";
  std::string ssao, shadows, occlusion;
  for (const RenderOption& row : renderOptionTable()) {
    std::string name = row.name;
    std::replace(name.begin(), name.end(), '-', '_');
    std::string* section = name.rfind("ao_", 0) == 0 ? &ssao : name.rfind("shadow_", 0) == 0 ? &shadows
                           : name.rfind("occlusion_", 0) == 0 ? &occlusion : nullptr;
    if (name == "renderer" || name == "ao" || name == "shadows" || name == "occlusion") continue;
    if (section) *section += (section->empty() ? "" : ", ") + ("\"" + name.substr(name.find('_') + 1) + "\": 0");
    else json += "\"" + name + "\": 0, ";
  }
  json += R"("ssao": {)" + ssao + R"(}, "shadows": {)" + shadows + R"(}, "occlusion": {)" + occlusion + "}}}";
  Scene any;
  const Loaded all = load(json, any);  // values of 0 may be refused; keys must all be known
  for (const std::string& w : all.settings.warnings) EXPECT_EQ(w.find("unknown key"), std::string::npos) << w;
  // A value the row refuses is an error at its place, with the row's expectation.
  const Loaded bad = load(R"({"renderer": {"tone_map": "filmic"}})", any);
  ASSERT_FALSE(bad.ok);
  EXPECT_NE(bad.error.find("test.json:1:27: renderer.tone_map: expected none, neutral or aces, found 'filmic'"),
            std::string::npos)
      << bad.error;
  const Loaded wrongType = load(R"({"renderer": {"exposure": [1]}})", any);
  ASSERT_FALSE(wrongType.ok);
  EXPECT_NE(wrongType.error.find("renderer.exposure: expected a string or a number, found an array"), std::string::npos)
      << wrongType.error;
}

// Merging an overlay is all or nothing: a refused value leaves the options as they were.
TEST(SceneFile, ARefusedOverlayValueChangesNothing) {
  RenderOverlay overlay;
  overlay.set("exposure", "2", "renderer.exposure");
  overlay.set("shadow-cascades", "99", "renderer.shadows.cascades");
  EngineOptions options;
  std::string error;
  EXPECT_FALSE(applyRenderOverlay(overlay, options, error));
  EXPECT_EQ(error, "renderer.shadows.cascades: --shadow-cascades 99: expected 1 to " + std::to_string(kMaxShadowCascades));
  EXPECT_FLOAT_EQ(options.output.exposure, OutputSettings{}.exposure);
  RenderOverlay unknown;
  unknown.set("shadowz", "on", "");
  EXPECT_FALSE(applyRenderOverlay(unknown, options, error));
  EXPECT_EQ(error, "shadowz: 'shadowz' is not a render setting");
}

TEST(SceneFile, AnUnknownOcclusionModeIsAnErrorNamingIt) {
  Scene scene;
  const Loaded r = load(R"({"renderer": {"occlusion": "sometimes"}})", scene);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("renderer.occlusion"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("'sometimes'"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("auto, on or off"), std::string::npos) << r.error;
}

// The wide layout's first name, "thesis", is still read, by the scene file and the parser.
TEST(SceneFile, TheGBufferLayoutsOldNameStillReads) {
  Scene scene;
  const Loaded r = load(R"({"renderer": {"gbuffer": "thesis"}})", scene);
  ASSERT_TRUE(r.ok) << r.error;
  EngineOptions wide;
  wide.gbufferLayout = GBufferLayout::Compact;
  applySceneFileSettings(r.settings, wide);
  EXPECT_EQ(wide.gbufferLayout, GBufferLayout::Wide);
  GBufferLayout l = GBufferLayout::Compact;
  EXPECT_TRUE(parseGBufferLayout("wide", l));
  EXPECT_EQ(l, GBufferLayout::Wide);
  EXPECT_STREQ(gbufferLayoutName(GBufferLayout::Wide), "wide");
  const Loaded bad = load(R"({"renderer": {"gbuffer": "narrow"}})", scene);
  ASSERT_FALSE(bad.ok);
  EXPECT_NE(bad.error.find("expected wide or compact"), std::string::npos) << bad.error;
}

TEST(SceneFile, OcclusionTakesAModeOrAModeAndAutosThreshold) {
  Scene scene;
  const Loaded r = load(R"({"renderer": {"occlusion": {"mode": "auto", "auto_chunks": 12}}})", scene);
  ASSERT_TRUE(r.ok) << r.error;
  EngineOptions options;
  applySceneFileSettings(r.settings, options);
  EXPECT_EQ(options.occlusion, OcclusionMode::Auto);
  EXPECT_EQ(options.occlusionAutoChunks, 12);
  const Loaded shortForm = load(R"({"renderer": {"occlusion": "off"}})", scene);
  ASSERT_TRUE(shortForm.ok) << shortForm.error;
  EXPECT_EQ(*shortForm.settings.render.value("occlusion"), "off");
  EXPECT_EQ(shortForm.settings.render.value("occlusion-auto-chunks"), nullptr);
  const Loaded zero = load(R"({"renderer": {"occlusion": {"auto_chunks": 0}}})", scene);
  ASSERT_FALSE(zero.ok);
  EXPECT_NE(zero.error.find("renderer.occlusion.auto_chunks"), std::string::npos) << zero.error;
  const Loaded bad = load(R"({"renderer": {"occlusion": {"mode": "sometimes"}}})", scene);
  ASSERT_FALSE(bad.ok);
  EXPECT_NE(bad.error.find("auto, on or off"), std::string::npos) << bad.error;
}

TEST(SceneFile, ShadowsComeFromTheRendererTheLightAndEachObject) {
  Scene scene;
  const Loaded r = load(R"({"renderer": {"shadows": {"mode": "on", "cascades": 2, "resolution": 512,
                                                    "filter": 5, "distance": 80}},
                            "objects": [
                              {"name": "sun", "light": {"type": "directional", "shadows": true}},
                              {"name": "fill", "light": {"type": "directional"}},
                              {"name": "glass", "mesh": {"primitive": "cube"}, "cast_shadows": false},
                              {"name": "floor", "mesh": {"primitive": "plane"}, "receive_shadows": false},
                              {"name": "box", "mesh": {"primitive": "cube"}}]})",
                        scene);
  ASSERT_TRUE(r.ok) << r.error;
  EngineOptions options;
  applySceneFileSettings(r.settings, options);
  EXPECT_EQ(options.shadows.mode, ShadowMode::On);
  EXPECT_EQ(options.shadows.cascades, 2);
  EXPECT_EQ(options.shadows.resolution, 512);
  EXPECT_EQ(options.shadows.filter, 5);
  EXPECT_EQ(options.shadows.distance, 80.0f);
  EXPECT_TRUE(scene.find("sun")->getComponent<Light>()->castShadows);
  EXPECT_FALSE(scene.find("fill")->getComponent<Light>()->castShadows);
  const MeshRenderer* glass = scene.find("glass")->getComponent<MeshRenderer>();
  const MeshRenderer* floor = scene.find("floor")->getComponent<MeshRenderer>();
  const MeshRenderer* box = scene.find("box")->getComponent<MeshRenderer>();
  EXPECT_FALSE(glass->castShadows);
  EXPECT_TRUE(glass->receiveShadows);
  EXPECT_TRUE(floor->castShadows);
  EXPECT_FALSE(floor->receiveShadows);
  EXPECT_TRUE(box->castShadows && box->receiveShadows);
  // The short form, and a mode the engine does not have.
  Scene other;
  const Loaded shortForm = load(R"({"renderer": {"shadows": "off"}})", other);
  ASSERT_TRUE(shortForm.ok) << shortForm.error;
  EXPECT_EQ(*shortForm.settings.render.value("shadows"), "off");
  const Loaded bad = load(R"({"renderer": {"shadows": "soft"}})", other);
  ASSERT_FALSE(bad.ok);
  EXPECT_NE(bad.error.find("renderer.shadows"), std::string::npos) << bad.error;
  EXPECT_NE(bad.error.find("auto, on or off"), std::string::npos) << bad.error;
  const Loaded tooMany = load(R"({"renderer": {"shadows": {"cascades": 9}}})", other);
  EXPECT_FALSE(tooMany.ok);
  EXPECT_NE(tooMany.error.find("renderer.shadows.cascades"), std::string::npos) << tooMany.error;
}

TEST(SceneFile, ParseErrorsNameTheFileLineAndColumn) {
  Scene scene;
  const Loaded r =
      load("{\n  \"objects\": [\n    {\"name\": \"a\"}\n    {\"name\": \"b\"}\n  ]\n}", scene);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(errorIdOf(r.error), ErrorId::JsonSyntax) << r.error;
  EXPECT_EQ(r.error.rfind("test.json:4:5: ", 0), 0u) << r.error;
  EXPECT_TRUE(scene.objects().empty());
}

TEST(SceneFile, WrongTypesAreErrorsNamingThePathAndObject) {
  struct Case {
    const char* json;
    const char* message;
  };
  const Case cases[] = {
      {R"({"objects": [{}, {"name": "lamp", "light": {"type": "point", "intensity": "3"}}]})",
       "test.json:1:75: objects[1].light.intensity (object 'lamp'): expected a number, found a "
       "string"},
      {R"({"objects": [{"name": "x", "light": {"type": "spot"}}]})",
       "objects[0].light.type (object 'x'): spot lights are not in the engine yet"},
      {R"({"objects": [{"name": "x", "light": {"color": [1, 1, 1]}}]})", "a light needs \"type\""},
      {R"({"objects": [{"name": "x", "transform": {"position": [1, 2]}}]})",
       "objects[0].transform.position (object 'x'): expected an array of 3 numbers, found 2"},
      {R"({"objects": [{"name": "x", )"
       R"("transform": {"rotation": [0, 0, 0], "look_at": [1, 0, 0]}}]})",
       "give one of rotation, quaternion and look_at"},
      {R"({"objects": [{"name": "x", "mesh": {"primitive": "teapot"}}]})",
       "objects[0].mesh.primitive (object 'x'): unknown primitive 'teapot'"},
      {R"({"objects": [{"name": "x", "mesh": {"primitive": "sphere", "segments": 2.5}}]})",
       "objects[0].mesh.segments (object 'x'): expected an integer from 3 to 4096, found 2.5"},
      {R"({"objects": [{"name": "x", )"
       R"("mesh": {"primitive": "sphere", "segments": 4000, "rings": 4000}}]})",
       "too many segments"},
      {R"({"objects": [{"name": "x", "mesh": {"primitive": "cube"}, )"
       R"("material": {"type": "glass"}}]})",
       "objects[0].material.type (object 'x'): unknown material type 'glass'"},
      {R"({"objects": [{"name": "x", "mesh": {"primitive": "cube"}, )"
       R"("material": {"color": [2, 0, 0], "type": "basic"}}]})",
       "objects[0].material.color[0] (object 'x'): sRGB components are from 0 to 1"},
      {R"({"objects": [{"name": "x", "mesh": {"primitive": "cube"}, )"
       R"("material": {"type": "basic", "color": "red"}}]})",
       "expected a colour"},
      {R"({"objects": [{"name": "x", "mesh": {"primitive": "cube"}, )"
       R"("material": {"type": "matcap", "matcap": {"matcap": "gold"}}}]})",
       "expected one of the generated matcaps: clay, porcelain, bronze, toon"},
      {R"({"objects": [{"name": "x", "camera": {"near": 10, "far": 1}}]})",
       "must be less than far"},
      {R"({"objects": [{"name": "x", "camera": {"renderer": {"vis": "normals"}}}]})",
       "objects[0].camera.renderer.vis (object 'x'): 'normals' shows G-buffer channels"},
      {R"({"renderer": {"path": "deferred", "vis": "ao"}})",
       "test.json:1:42: renderer.vis: 'ao' needs path ssao"},
      {R"({"renderer": {"path": "raytraced"}})", "renderer.path: expected forward, deferred or ssao, found 'raytraced'"},
      {R"({"renderer": {"path": "ssao", "ssao": {"samples": 1000}}})",
       "renderer.ssao.samples: expected 1 to 256, found 1000"},
      {R"({"objects": [{"name": "x", "parent": "nobody"}]})",
       "objects[0].parent (object 'x'): no object in this file is named 'nobody'"},
      {R"({"objects": [{"name": "x", "parent": "x"}]})", "an object cannot parent itself"},
      {R"({"objects": [{"name": "a", "parent": "b"}, )"
       R"({"name": "b", "parent": "c"}, {"name": "c", "parent": "a"}]})",
       "the parents form a cycle: a -> b -> c -> a"},
      {R"({"objects": [{"name": "p"}, {"name": "p"}, {"name": "q", "parent": "p"}]})",
       "2 objects are named 'p'"},
      {R"({"objects": {"name": "x"}})",
       "test.json:1:13: objects: expected an array of objects, found an object"},
      {R"([1, 2])", "test.json:1:1: expected an object with \"objects\", found an array"},
      {R"({"version": 2})", "this engine reads version 1 scene files"},
      {R"({"objects": [{"name": "x", "scripts": {"type": "spin"}}]})",
       "expected an array of scripts"},
      {R"({"objects": [{"name": "x", "scripts": [{"type": "spin", "axis": [0, 0, 0]}]}]})",
       "objects[0].scripts[0] (object 'x') (script 'spin'): axis: must be a non-zero direction"},
      {R"({"objects": [{"name": "x", "gui_text": {"font": "no/such/font.ttf"}}]})",
       "font file not found: no/such/font.ttf"},
  };
  for (const Case& c : cases) {
    Scene scene;
    const Loaded r = load(c.json, scene);
    EXPECT_FALSE(r.ok) << c.json;
    EXPECT_NE(r.error.find(c.message), std::string::npos) << c.json << "\n  error: " << r.error;
    EXPECT_EQ(r.error.rfind("test.json:", 0), 0u) << r.error;
    // Checked before anything is built (script parameters aside: factories run last).
    if (std::strstr(c.json, "scripts") == nullptr) {
      EXPECT_TRUE(scene.objects().empty()) << c.json;
    }
  }
}

TEST(SceneFile, UnknownKeysAreWarningsAndTheSceneStillLoads) {
  Scene scene;
  const Loaded r = load(R"({"objects": [
    {"name": "lamp", "light": {"type": "point", "colour": [1, 0, 0]}, "tags": ["x"]},
    {"name": "sun", "light": {"type": "directional", "range": 5}}]})",
                        scene);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(hasWarning(r.settings,
                         "test.json:2:59: objects[0].light.colour (object 'lamp'): unknown key, "
                         "ignored (known here: type, color, diffuse"))
      << r.settings.warnings[0];
  EXPECT_TRUE(hasWarning(r.settings, "objects[0].tags (object 'lamp'): unknown key"));
  EXPECT_TRUE(hasWarning(r.settings, "directional lights have no range"));
  EXPECT_TRUE(hasWarning(r.settings, "no object has a camera"));
  EXPECT_EQ(scene.objects().size(), 2u);
}

TEST(SceneFile, UnknownScriptTypeIsAnErrorNamingTheFileAndObject) {
  Scene scene;
  const Loaded r = load(R"({"objects": [{"name": "player", "camera": {},
                                         "scripts": [{"type": "no_such_script"}]}]})",
                        scene);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("test.json:2:63: objects[0].scripts[0].type (object 'player'): unknown "
                         "script type 'no_such_script' (registered: "),
            std::string::npos)
      << r.error;
  EXPECT_NE(r.error.find("spin"), std::string::npos) << r.error;  // lists what is registered
  EXPECT_TRUE(scene.objects().empty());
  // Found before earlier objects load their models (which may take seconds).
  Scene other;
  const Loaded early = load(R"({"objects": [{"name": "town", "mesh": {"model": "missing.obj"}},
                                            {"name": "p", "scripts": [{"type": "nope"}]}]})",
                            other);
  EXPECT_NE(early.error.find("objects[1].scripts[0].type (object 'p'): unknown script type 'nope'"),
            std::string::npos)
      << early.error;
}

TEST(SceneFile, ScriptsComeFromTheRegistry) {
  const std::vector<std::string> types = sceneScriptTypes();
  EXPECT_TRUE(std::is_sorted(types.begin(), types.end()));
  EXPECT_TRUE(isSceneScriptRegistered("spin"));
  EXPECT_TRUE(isSceneScriptRegistered("frame_time"));

  // A registered factory receives its object and parameters; its errors name the place.
  std::vector<std::string> seen;
  registerSceneScript(
      "test_probe",
      [&seen](GameObject& o, const JsonValue& params, std::string& error) {
        if (!params.get("speed").isNumber()) {
          error = "speed: expected a number";
          return false;
        }
        seen.push_back(o.name() + ":" + std::to_string(params.get("speed").asInt()));
        return true;
      },
      {"speed"});
  Scene scene;
  Loaded r = load(
      R"({"objects": [{"name": "a", "scripts": [{"type": "test_probe", "speed": 3, "sped": 1}]},
                                  {"name": "b",
                                    "scripts": [{"type": "test_probe", "speed": 4}]}]})",
      scene);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(seen, (std::vector<std::string>{"a:3", "b:4"}));
  EXPECT_TRUE(hasWarning(r.settings, "objects[0].scripts[0].sped (object 'a'): unknown key"));
  Scene bad;
  r = load(R"({"objects": [{"name": "a", "scripts": [{"type": "test_probe"}]}]})", bad);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("test.json:1:40: objects[0].scripts[0] (object 'a') (script "
                         "'test_probe'): speed: expected a number"),
            std::string::npos)
      << r.error;
}

TEST(SceneFile, SpinTurnsItsObjectAboutTheAxis) {
  Scene scene;
  const Loaded r = load(R"({"objects": [
    {"name": "s", "scripts": [{"type": "spin", "axis": [0, 0, 2], "degrees_per_second": 90}]},
    {"name": "hud", "gui_text": {"size": 12}, "scripts": [{"type": "frame_time"}]}]})",
                        scene);
  ASSERT_TRUE(r.ok) << r.error;
  scene.updateScripts(0.5);
  const glm::quat q = scene.find("s")->transform().rotation();
  EXPECT_NEAR(glm::degrees(glm::angle(q)), 45.0f, 1e-3f);
  EXPECT_NEAR(glm::axis(q).z, 1.0f, 1e-5f);
  EXPECT_NE(scene.find("hud")->getComponent<FrameTimeOverlay>(), nullptr);
  EXPECT_EQ(scene.find("hud")->getComponent<GuiText>()->size, 12.0f);
}

TEST(SceneFile, ModelsLoadRelativeToTheFileWithTheirMtlMaterials) {
  const fs::path dir = tempDir("models");
  fs::create_directories(dir / "assets");
  fs::copy_file(kModels + "/cornell_box.obj", dir / "assets/cornell_box.obj");
  fs::copy_file(kModels + "/cornell_box.mtl", dir / "assets/cornell_box.mtl");
  writeFile(dir / "room.json", R"({"objects": [
    {"name": "room", "mesh": {"model": "assets/cornell_box.obj"}},
    {"name": "again", "mesh": {"model": "assets/cornell_box.obj"}},
    {"name": "grey", "mesh": {"model": "assets/cornell_box.obj", "compact": true},
     "material": {"type": "basic", "color": [0.5, 0.5, 0.5]}},
    {"name": "cam", "camera": {}}]})");
  Scene scene;
  SceneFileSettings settings;
  std::string error;
  ASSERT_TRUE(loadSceneFile((dir / "room.json").string(), scene, settings, error, noCache()))
      << error;
  const Mesh* room = scene.find("room")->getComponent<Mesh>();
  ASSERT_TRUE(room && room->data());
  const size_t shapes = room->data()->shapes.size();
  EXPECT_GT(shapes, 1u);
  // As --model shows it: one material per shape, from the MTL.
  const MeshRenderer* renderer = scene.find("room")->getComponent<MeshRenderer>();
  ASSERT_EQ(renderer->materials().size(), shapes);
  EXPECT_EQ(renderer->materials()[0]->name(), room->data()->materials[0].name);
  // One load per (file, encoding), shared by every object naming it.
  EXPECT_EQ(scene.find("again")->getComponent<Mesh>()->data(), room->data());
  const Mesh* grey = scene.find("grey")->getComponent<Mesh>();
  EXPECT_EQ(grey->data()->encoding, VertexEncoding::Compact);
  EXPECT_EQ(scene.find("grey")->getComponent<MeshRenderer>()->materials().size(), 1u);
  ASSERT_EQ(settings.models.size(), 2u);
  EXPECT_EQ(settings.models[1].encoding, "compact");
  fs::remove_all(dir);
}

TEST(SceneFile, AMissingModelIsAnErrorNamingIt) {
  const fs::path dir = tempDir("missing-model");
  writeFile(
      dir / "scene.json",
      "{\"objects\": [\n  {\"name\": \"town\", \"mesh\": {\"model\": \"city/city.obj\"}}\n]}");
  Scene scene;
  SceneFileSettings settings;
  std::string error;
  EXPECT_FALSE(loadSceneFile((dir / "scene.json").string(), scene, settings, error, noCache()));
  const std::string file = (dir / "scene.json").string();
  EXPECT_EQ(error.rfind(file + ":2:38: objects[0].mesh.model (object 'town'): " +
                            (dir / "city/city.obj").string(),
                        0),
            0u)
      << error;
  EXPECT_TRUE(scene.objects().empty());
  fs::remove_all(dir);
}

TEST(SceneFile, AMissingTextureShowsThePlaceholderWithAWarning) {
  const fs::path dir = tempDir("missing-texture");
  Scene scene;
  const Loaded r = load(R"({"objects": [{"name": "box", "mesh": {"primitive": "cube"},
    "material": {"type": "basic", "texture": "textures/wood.png"}}, {"camera": {}}]})",
                        scene, dir.string());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(hasWarning(r.settings, "objects[0].material.texture (object 'box'): "))
      << (r.settings.warnings.empty() ? "" : r.settings.warnings[0]);
  EXPECT_TRUE(hasWarning(r.settings, (dir / "textures/wood.png").string()));
  EXPECT_TRUE(hasWarning(r.settings, "showing the placeholder texture"));
  const Material* m = scene.find("box")->getComponent<MeshRenderer>()->materialFor(0);
  EXPECT_EQ(param<std::shared_ptr<Texture>>(*m, "diffuseMap")->name(), "placeholder");
  fs::remove_all(dir);
}

// scenes/primitives.json is the built-in "primitives" scene as data: the same objects, in the
// same order, with bit-identical transforms, meshes, materials and lights (the renders match
// exactly too: `teardrop compare` of both, see docs/scene-files.md).
TEST(SceneFile, PrimitivesJsonIsTheBuiltInScene) {
  Scene builtin, file;
  std::string error;
  ASSERT_TRUE(buildBuiltinScene("primitives", builtin, error)) << error;
  SceneFileSettings settings;
  ASSERT_TRUE(loadSceneFile(kScenes + "/primitives.json", file, settings, error)) << error;
  EXPECT_TRUE(settings.warnings.empty()) << settings.warnings[0];
  EXPECT_EQ(file.background, builtin.background);
  ASSERT_EQ(file.objects().size(), builtin.objects().size());
  for (int frame = 0; frame < 2; ++frame) {  // before and after the torus has spun
    for (size_t i = 0; i < builtin.objects().size(); ++i) {
      const GameObject& a = *builtin.objects()[i];
      const GameObject& b = *file.objects()[i];
      EXPECT_EQ(a.name(), b.name());
      expectSameMatrix(a.transform().worldMatrix(), b.transform().worldMatrix(), a.name());
      EXPECT_EQ(a.scripts().size(), b.scripts().size()) << a.name();
      const Mesh* ma = a.getComponent<Mesh>();
      const Mesh* mb = b.getComponent<Mesh>();
      ASSERT_EQ(ma == nullptr, mb == nullptr) << a.name();
      if (ma) {
        ASSERT_EQ(ma->data()->shapes.size(), 1u);
        const PackedShape& sa = ma->data()->shapes[0];
        const PackedShape& sb = mb->data()->shapes[0];
        ASSERT_EQ(sa.vertexCount, sb.vertexCount) << a.name();
        ASSERT_EQ(sa.format.stride, sb.format.stride) << a.name();
        EXPECT_EQ(std::memcmp(sa.vertices, sb.vertices, size_t(sa.vertexCount) * sa.format.stride),
                  0)
            << a.name();
        const Material& xa = *a.getComponent<MeshRenderer>()->materialFor(0);
        const Material& xb = *b.getComponent<MeshRenderer>()->materialFor(0);
        EXPECT_EQ(xa.shader(), xb.shader()) << a.name();
        ASSERT_EQ(xa.params().size(), xb.params().size()) << a.name();
        for (const auto& [name, value] : xa.params()) {
          const MaterialValue* other = xb.get(name);
          ASSERT_NE(other, nullptr) << a.name() << " " << name;
          if (const auto* t = std::get_if<std::shared_ptr<Texture>>(&value)) {
            const auto& u = std::get<std::shared_ptr<Texture>>(*other);
            EXPECT_EQ((*t)->name(), u->name());
            EXPECT_EQ((*t)->width(), u->width());
          } else {
            EXPECT_TRUE(value == *other) << a.name() << " " << name;
          }
        }
      }
      const Light* la = a.getComponent<Light>();
      const Light* lb = b.getComponent<Light>();
      ASSERT_EQ(la == nullptr, lb == nullptr) << a.name();
      if (la) {
        EXPECT_EQ(la->type, lb->type) << a.name();
        EXPECT_EQ(la->ambient, lb->ambient) << a.name();
        EXPECT_EQ(la->diffuse, lb->diffuse) << a.name();
        EXPECT_EQ(la->specular, lb->specular) << a.name();
        EXPECT_EQ(la->intensity, lb->intensity) << a.name();
        EXPECT_EQ(la->range, lb->range) << a.name();
      }
      EXPECT_EQ(a.getComponent<Camera>() == nullptr, b.getComponent<Camera>() == nullptr);
    }
    builtin.updateScripts(1.0 / 60.0);
    file.updateScripts(1.0 / 60.0);
  }
}

// scenes/city.json against a small generated town in the place the demo writes it.
TEST(SceneFile, CityJsonLoadsTheGeneratedCity) {
  const fs::path dir = tempDir("city");
  fs::copy_file(kScenes + "/city.json", dir / "city.json");
  std::string error;
  ASSERT_TRUE(generateCity({0.001, 1}, (dir / "city").string(), nullptr, error)) << error;
  // fps_controller reads the input of the engine running the scene; here, one of our own.
  Input input;
  Scene scene;
  scene.setInput(&input);
  SceneFileSettings settings;
  ASSERT_TRUE(loadSceneFile((dir / "city.json").string(), scene, settings, error, noCache()))
      << error;
  EXPECT_EQ(settings.renderPath(), RenderPath::DeferredSsao);
  ASSERT_EQ(settings.models.size(), 1u);
  EXPECT_EQ(settings.models[0].encoding, "compact");
  const Mesh* city = scene.find("city")->getComponent<Mesh>();
  ASSERT_TRUE(city && city->data());
  const GameObject* player = scene.find("player");
  ASSERT_TRUE(player);
  EXPECT_NE(player->getComponent<FPSController>(), nullptr);
  EXPECT_GT(city->data()->triangleCount(), 1000u);
  Camera* cam = scene.currentCamera();
  ASSERT_NE(cam, nullptr);
  EXPECT_EQ(cam->owner().name(), "player");
  EXPECT_LT(cam->owner().transform().position().y, 25.0f);  // street level, not a bird's view
  int directional = 0;
  for (const Light* l : scene.lights()) directional += l->type == Light::Type::Directional;
  EXPECT_EQ(directional, 2);  // sun and fill
  fs::remove_all(dir);
}

// The bounds on what a file can ask for (the fuzz target's findings stay fixed here).
TEST(SceneFileBounds, NestingAMillionDeepIsAnErrorNotAStackOverflow) {
  Scene scene;
  const std::string arrays(1000000, '[');
  const std::string error = load(arrays, scene).error;
  EXPECT_EQ(errorIdOf(error), ErrorId::JsonSyntax) << error;
  EXPECT_EQ(error.rfind("test.json:1:257: ", 0), 0u) << error;  // where the 257th level opens
  std::string objects;
  for (int i = 0; i < 1000000; ++i) objects += "{\"a\":";
  EXPECT_EQ(errorIdOf(load(objects, scene).error), ErrorId::JsonSyntax);
  EXPECT_TRUE(scene.objects().empty());
}

TEST(SceneFileBounds, GeneratedMeshesAndTexturesOverTheFilesBudgetAreRefusedNamingTheObject) {
  SceneFileLimits limits;
  limits.generatedVertices = 1000;
  limits.generatedTexels = 64 * 64 * 2;
  const auto error = [&](const std::string& json) {
    Scene scene;
    SceneFileSettings settings;
    std::string e;
    EXPECT_FALSE(loadSceneText(json, "test.json", "", scene, settings, e, noCache(), limits));
    EXPECT_TRUE(scene.objects().empty());  // refused before anything is built
    return e;
  };
  // 31 x 17 grid points = 527 vertices each: the second sphere would make 1054.
  const std::string sphere = R"({"mesh": {"primitive": "sphere", "segments": 30, "rings": 16}})";
  const std::string spheres = error(R"({"objects": [)" + sphere + ", " + sphere + "]}");
  EXPECT_EQ(errorIdOf(spheres), ErrorId::SceneOverBudget) << spheres;
  EXPECT_EQ(spheres.rfind("test.json:1:87: objects[1].mesh: ", 0), 0u) << spheres;
  EXPECT_NE(spheres.find("1054"), std::string::npos) << spheres;
  const std::string checker = R"({"mesh": {"primitive": "cube"}, "material": {"type": "basic",
      "texture": {"checker": {"size": 64}}}})";
  const std::string checkers = error(R"({"objects": [)" + checker + ", " + checker + ", " + checker + "]}");
  EXPECT_EQ(errorIdOf(checkers), ErrorId::SceneOverBudget) << checkers;
  EXPECT_NE(checkers.find("objects[2].material.texture.checker: "), std::string::npos) << checkers;
  EXPECT_NE(checkers.find("12288"), std::string::npos) << checkers;
  // Within the budget the same objects load.
  Scene scene;
  SceneFileSettings settings;
  std::string e;
  EXPECT_TRUE(loadSceneText(R"({"objects": [)" + sphere + ", " + checker + "]}", "test.json", "",
                            scene, settings, e, noCache(), limits))
      << e;
}

TEST(SceneFileBounds, ParentChainsDeeperThanTheLimitAreRefusedNamingTheObject) {
  const auto chain = [](int n) {
    std::string json = R"({"objects": [{"name": "o0"})";
    for (int i = 1; i < n; ++i)
      json += R"(, {"name": "o)" + std::to_string(i) + R"(", "parent": "o)" +
              std::to_string(i - 1) + "\"}";
    return json + "]}";
  };
  Scene scene;
  // 1025 objects: the last has 1024 ancestors, the most SceneFileLimits allows by default.
  const Loaded ok = load(chain(1025), scene);
  EXPECT_TRUE(ok.ok) << ok.error;
  Scene deeper;
  const Loaded r = load(chain(1026), deeper);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(errorIdOf(r.error), ErrorId::SceneParent) << r.error;
  EXPECT_NE(r.error.find("objects[1025].parent (object 'o1025'): "), std::string::npos) << r.error;
  EXPECT_TRUE(deeper.objects().empty());
}

}  // namespace
}  // namespace td
