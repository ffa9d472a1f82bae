// The thesis' shading set through the API under test: goldens per technique, material
// reflection errors, the per-frame uniform block, hot reload, NaN-free lighting, DDS.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/ErrorId.h"
#include "GlTestSupport.h"
#include "assets/Dds.h"
#include "assets/Primitives.h"
#include "assets/ProceduralTextures.h"
#include "platform/ShaderSource.h"
#include "scene/MeshRenderer.h"
#include "scene/Camera.h"
#include "scene/Light.h"
#include "scene/Mesh.h"
#include "builders/BuiltinScenes.h"

namespace td {
namespace {

namespace fs = std::filesystem;

// Same reasons as GoldenTest.cpp: 4/255 for last-bit differences, 0.3% for silhouette pixels.
const ImageTolerance kGoldenTolerance{4, 0.003};

GameObject& addObject(Scene& s, const char* name, MeshShape shape, std::shared_ptr<Material> m) {
  GameObject& o = s.createObject(name);
  o.addComponent<Mesh>()->setData(primitives::single(std::move(shape)));
  o.addComponent<MeshRenderer>()->setMaterial(std::move(m));
  return o;
}

void addStudioLights(Scene& s) {
  GameObject& sun = s.createObject("sun");
  sun.addComponent<Light>()->ambient = glm::vec3(0.05f);
  sun.transform().lookAt({-0.6f, -0.8f, -0.5f});
  GameObject& lamp = s.createObject("lamp");
  Light* l = lamp.addComponent<Light>();
  l->type = Light::Type::Point;
  l->diffuse = srgb(0.4f, 0.7f, 1.0f);
  l->intensity = 2.0f;
  l->range = 6.0f;
  l->ambient = glm::vec3(0.0f);
  lamp.transform().setPosition(1.5f, 0.5f, 2.0f);
}

void addCameraAt(Scene& s, const glm::vec3& eye) {
  s.createObject("camera").addComponent<Camera>();
  placeCamera(s, eye, {0, 0, 0});
}

struct ModelCase {
  const char* name;
  std::function<std::shared_ptr<Material>()> material;
  bool cube;
};

void PrintTo(const ModelCase& c, std::ostream* os) { *os << c.name; }

class ShadingModel : public ::testing::TestWithParam<ModelCase> {};

TEST_P(ShadingModel, MatchesItsGolden) {
  const ModelCase& c = GetParam();
  const test::Capture cap = test::renderHeadless(
      [&](Scene& s) {
        s.background = srgb(0.1f, 0.1f, 0.12f);
        GameObject& o = addObject(s, c.name, c.cube ? primitives::cube(1.3f) : primitives::uvSphere(1, 48, 24),
                                  c.material());
        if (c.cube) o.transform().rotate(20, 35, 0);
        addStudioLights(s);
        addCameraAt(s, {0, 0.4f, 3.6f});
      },
      160, 120);
  ASSERT_EQ(cap.exitCode, 0) << cap.error;
  EXPECT_EQ(cap.stats.lastFrame.drawCalls, 1);
  EXPECT_TRUE(test::matchesGolden(cap.image, std::string("model_") + c.name,
                                  kGoldenTolerance));
}

std::shared_ptr<Texture> testChecker() {
  return Texture::checker(64, 8, {240, 240, 230, 255}, {200, 60, 40, 255});
}

INSTANTIATE_TEST_SUITE_P(
    Materials, ShadingModel,
    ::testing::Values(
        ModelCase{"basic", [] { return Material::basic(srgb(0.9f, 0.6f, 0.2f)); }, false},
        ModelCase{"basic_textured", [] { return Material::basic(glm::vec3(1), testChecker()); }, false},
        ModelCase{"phong", [] { return Material::phong(srgb(0.8f, 0.2f, 0.25f), glm::vec3(0.8f), 48); }, false},
        ModelCase{"phong_textured",
                  [] { return Material::phong(glm::vec3(1), glm::vec3(0.4f), 32, testChecker()); }, false},
        ModelCase{"rim", [] { return Material::rim(srgb(0.1f, 0.1f, 0.2f), srgb(0.5f, 0.9f, 1.0f), 2.0f); }, false},
        ModelCase{"matcap", [] { return Material::matcap(procedural::matcap("bronze")); }, false},
        ModelCase{"normal_mapped",
                  [] { return Material::normalMapped(srgb(0.8f, 0.8f, 0.75f), procedural::studNormalMap(128, 3)); },
                  true}),
    [](const ::testing::TestParamInfo<ModelCase>& info) { return std::string(info.param.name); });

TEST(MaterialsScene, MatchesItsGolden) {
  const test::Capture cap = test::renderHeadless(
      [](Scene& s) {
        std::string error;
        ASSERT_TRUE(buildBuiltinScene("materials", s, error)) << error;
      },
      480, 270);
  ASSERT_EQ(cap.exitCode, 0) << cap.error;
  EXPECT_EQ(cap.stats.lastFrame.drawCalls, 11);
  EXPECT_TRUE(test::matchesGolden(cap.image, "materials", kGoldenTolerance));
}

// ---- reflection: a material that does not fit its shader is an error naming both ----

// A lit ball: validation is of the program that draws, and without a light that program has
// no light loop, so the lighting uniforms it would leave unset are not in it.
test::Capture renderWith(std::shared_ptr<Material> m) {
  return test::renderHeadless(
      [&](Scene& s) {
        addObject(s, "ball", primitives::uvSphere(1, 16, 8), m);
        s.createObject("sun").addComponent<Light>();
        addCameraAt(s, {0, 0, 4});
      },
      16, 16);
}

TEST(MaterialReflection, UnknownUniformIsAnErrorWithItsName) {
  auto m = Material::phong(glm::vec3(1));
  m->set("shinyness", 12.0f);  // a typo of "shininess"
  const test::Capture c = renderWith(m);
  EXPECT_EQ(c.exitCode, 1);
  EXPECT_EQ(errorIdOf(c.error), ErrorId::MaterialMismatch) << c.error;
  EXPECT_NE(c.error.find("material 'phong' (shader 'phong+"), std::string::npos) << c.error;
  EXPECT_NE(c.error.find("+TD_LIGHT_COUNT=1"), std::string::npos) << c.error;
  EXPECT_NE(c.error.find("'shinyness'"), std::string::npos) << c.error;
}

TEST(MaterialReflection, WrongTypeIsAnErrorWithBothTypes) {
  auto m = Material::phong(glm::vec3(1));
  m->set("diffuse", 0.5f);
  const test::Capture c = renderWith(m);
  EXPECT_EQ(c.exitCode, 1);
  EXPECT_EQ(errorIdOf(c.error), ErrorId::MaterialMismatch) << c.error;
  EXPECT_NE(c.error.find("'diffuse'"), std::string::npos) << c.error;
  EXPECT_NE(c.error.find("vec3"), std::string::npos) << c.error;   // what the shader declares
  EXPECT_NE(c.error.find("float"), std::string::npos) << c.error;  // what the material gives
}

TEST(MaterialReflection, UnsetUniformIsAnError) {
  auto m = std::make_shared<Material>("phong", "half-done");
  m->set("diffuse", glm::vec3(1));
  const test::Capture c = renderWith(m);
  EXPECT_EQ(c.exitCode, 1);
  EXPECT_EQ(errorIdOf(c.error), ErrorId::MaterialMismatch) << c.error;
  EXPECT_NE(c.error.find("material 'half-done'"), std::string::npos) << c.error;
}

TEST(MaterialReflection, MissingShaderFileNamesIt) {
  const test::Capture c = renderWith(std::make_shared<Material>("no-such-shader"));
  EXPECT_EQ(c.exitCode, 1);
  EXPECT_EQ(errorIdOf(c.error), ErrorId::FileNotFound) << c.error;
  EXPECT_NE(c.error.find("no-such-shader.vert"), std::string::npos) << c.error;
}

// ---- the per-frame block: camera and lights go up once per frame, for every program ----

TEST(FrameUniforms, SharedBlockIsUploadedOncePerFrameForAllPrograms) {
  const test::Capture c = test::renderHeadless(
      [](Scene& s) {
        std::string error;
        ASSERT_TRUE(buildBuiltinScene("materials", s, error)) << error;
      },
      64, 36, 3);
  ASSERT_EQ(c.exitCode, 0) << c.error;
  const FrameStats& f = c.stats.lastFrame;
  EXPECT_GE(f.programs.size(), 5u);  // basic, phong, rim, matcap and variants
  EXPECT_EQ(f.frameBlockUploads, 1);
  EXPECT_EQ(f.lights, 4);
  // Per draw only td_model, td_normalMatrix, the light list and the material's own values.
  EXPECT_LT(f.uniformCalls, f.drawCalls * 12);
}

TEST(FrameUniforms, LightsOutOfRangeAreSkipped) {
  const test::Capture c = test::renderHeadless(
      [](Scene& s) {
        addObject(s, "ball", primitives::uvSphere(1, 16, 8), Material::phong(glm::vec3(1)));
        GameObject& far = s.createObject("far-lamp");
        Light* l = far.addComponent<Light>();
        l->type = Light::Type::Point;
        l->range = 5.0f;
        far.transform().setPosition(100, 0, 0);
        GameObject& near = s.createObject("near-lamp");
        Light* n = near.addComponent<Light>();
        n->type = Light::Type::Point;
        n->range = 5.0f;
        near.transform().setPosition(2, 0, 0);
        addCameraAt(s, {0, 0, 4});
      },
      16, 16);
  ASSERT_EQ(c.exitCode, 0) << c.error;
  EXPECT_EQ(c.stats.lastFrame.lights, 2);
  EXPECT_EQ(c.stats.lastFrame.lightsSkipped, 1);
  EXPECT_EQ(c.stats.lastFrame.lightObjectPairsCulled, 1);
}

// Range culling against every light for every pixel (EngineOptions::lightRangeCulling off),
// on both paths: a lamp out of range adds exactly nothing through its diffuse and specular
// terms (the attenuation is 0 at the range), but its ambient term is not attenuated, so
// culling drops it: that is the whole of the approximation.
TEST(FrameUniforms, LightRangeCullingDropsOnlyTheAmbientOfLightsOutOfRange) {
  for (RenderPath path : {RenderPath::Forward, RenderPath::Deferred}) {
    SCOPED_TRACE(renderPathName(path));
    auto render = [&](bool culling, float farAmbient) {
      EngineOptions o = test::optionsUnderTest(32, 32, 1);
      o.renderPath = path;
      o.lightRangeCulling = culling;
      return test::runHeadless(o, [&](Scene& s) {
        addObject(s, "ball", primitives::uvSphere(1, 16, 8), Material::phong(glm::vec3(0.5f)));
        GameObject& sun = s.createObject("sun");
        sun.addComponent<Light>()->ambient = glm::vec3(0.0f);
        sun.transform().lookAt({-0.5f, -0.5f, -1.0f});
        GameObject& far = s.createObject("far-lamp");
        Light* l = far.addComponent<Light>();
        l->type = Light::Type::Point;
        l->range = 5.0f;
        l->ambient = glm::vec3(farAmbient);
        far.transform().setPosition(100, 0, 0);
        addCameraAt(s, {0, 0, 4});
      });
    };
    const test::Capture culled = render(true, 0.2f), all = render(false, 0.2f);
    const test::Capture culledDark = render(true, 0.0f), allDark = render(false, 0.0f);
    for (const test::Capture* c : {&culled, &all, &culledDark, &allDark}) ASSERT_EQ(c->exitCode, 0) << c->error;
    EXPECT_EQ(culled.stats.lastFrame.lightObjectPairsCulled, 1);
    EXPECT_EQ(culled.stats.lastFrame.lightsSkipped, 1);
    EXPECT_EQ(all.stats.lastFrame.lightObjectPairsCulled, 0);
    EXPECT_EQ(all.stats.lastFrame.lightsSkipped, 0);
    // The ball's centre: brighter by the far lamp's ambient (0.2 x albedo 0.5, linear: about
    // 16 sRGB steps over the sun's light there) when every light is evaluated.
    const auto centre = [](const Image& img) { return int(img.at(img.width / 2, img.height / 2)[1]); };
    EXPECT_GT(centre(all.image), centre(culled.image) + 8);
    // Without an ambient term the two agree exactly.
    const ImageTolerance exact{0, 0.0};
    const ImageComparison cmp = compareImages(allDark.image, culledDark.image, exact);
    EXPECT_TRUE(cmp.passes(exact)) << cmp.describe();
  }
}

// ---- hot reload ----

std::string copyShadersToTemp(const char* tag) {
  // The pid keeps parallel CTest runs (gles and gles-nofloat share a tag) apart.
  const fs::path dir = fs::temp_directory_path() /
                       (std::string("teardrop-shaders-") + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& e : fs::directory_iterator(platform::shaderDirectory()))
    fs::copy_file(e.path(), dir / e.path().filename());
  return dir.string();
}

void writeShader(const std::string& path, const std::string& text) {
  const auto before = fs::exists(path) ? fs::last_write_time(path) : fs::file_time_type::min();
  std::ofstream(path) << text;
  // Coarse file-system clocks could leave the time unchanged; make the change visible.
  if (fs::last_write_time(path) <= before) fs::last_write_time(path, before + std::chrono::seconds(1));
}

const uint8_t* centre(const Engine& e, std::vector<uint8_t>& pixels) {
  e.context()->readOutput(pixels);
  const int w = e.context()->width(), h = e.context()->height();
  return &pixels[(size_t(h / 2) * w + w / 2) * 4];
}

// Renders a red basic-material ball for `frames` frames from a private copy of the shaders,
// writing basic.frag's new text after the frames named in `edits`; returns the centre pixel of
// every frame.
struct ReloadRun {
  test::Capture capture;
  std::vector<glm::u8vec3> centres;
};

ReloadRun runWithBasicFragEdits(const std::string& tag, int frames,
                                const std::map<int, std::string>& edits) {
  const std::string dir = copyShadersToTemp(tag.c_str());
  EngineOptions o = test::optionsUnderTest(16, 16, frames);
  o.shaderDirectory = dir;
  o.shaderPollSeconds = 0.0;  // look every frame
  ReloadRun run;
  run.capture = test::runHeadless(
      o,
      [](Scene& s) {
        addObject(s, "ball", primitives::uvSphere(1, 16, 8), Material::basic({1, 0, 0}));
        addCameraAt(s, {0, 0, 3});
      },
      [&](Engine& e, int frame) {
        std::vector<uint8_t> px;
        const uint8_t* p = centre(e, px);
        run.centres.push_back({p[0], p[1], p[2]});
        if (auto it = edits.find(frame); it != edits.end()) writeShader(dir + "/basic.frag", it->second);
      });
  return run;
}

TEST(HotReload, EditedShaderIsUsedAndABrokenEditKeepsTheLastGoodProgram) {
  const ReloadRun r = runWithBasicFragEdits(
      test::apiUnderTest(), 4,
      {// green from now on (`color` declared but inactive)
       {0, "layout(location = 0) out vec4 o_color;\nuniform vec3 color;\n"
           "void main() { o_color = vec4(0.0, 1.0, 0.0, 1.0); }\n"},
       // a typo: must be reported, green must stay
       {1, "layout(location = 0) out vec4 o_color;\nuniform vec3 color;\n"
           "void main() {\n  o_color = vec4(colour, 1.0);\n}\n"}});
  const test::Capture& c = r.capture;
  ASSERT_EQ(c.exitCode, 0) << c.error;
  ASSERT_EQ(r.centres.size(), 4u);
  EXPECT_EQ(r.centres[0], glm::u8vec3(255, 0, 0));
  EXPECT_EQ(r.centres[1], glm::u8vec3(0, 255, 0));  // the edit took effect
  EXPECT_EQ(r.centres[2], glm::u8vec3(0, 255, 0));  // the broken edit kept the last good program
  EXPECT_EQ(r.centres[3], glm::u8vec3(0, 255, 0));
  ASSERT_EQ(c.shaderErrors.size(), 1u);  // reported once, not every frame
  const std::string& report = c.shaderErrors[0];
  // 'basic', or 'basic+TD_OUTPUT_DISPLAY_LINEAR' where the picture goes to FXAA as light.
  EXPECT_EQ(report.rfind("shader 'basic", 0), 0u) << report;
  EXPECT_NE(report.find("': fragment stage failed"), std::string::npos) << report;
  EXPECT_NE(report.find("colour"), std::string::npos) << report;
  EXPECT_NE(report.find(">   4 |   o_color = vec4(colour, 1.0);"), std::string::npos) << report;
  EXPECT_NE(report.find("keeping the last good program"), std::string::npos) << report;
}

TEST(HotReload, AnEditThatNoLongerFitsTheMaterialIsRevertedAndReported) {
  // Compiles, but the material's `color` is no longer declared.
  const ReloadRun r = runWithBasicFragEdits(
      test::apiUnderTest() + "-fit", 3,
      {{0, "layout(location = 0) out vec4 o_color;\n"
           "void main() { o_color = vec4(0.0, 0.0, 1.0, 1.0); }\n"}});
  const test::Capture& c = r.capture;
  ASSERT_EQ(c.exitCode, 0) << c.error;  // not fatal: the edit is rejected, the run goes on
  ASSERT_EQ(r.centres.size(), 3u);
  EXPECT_EQ(r.centres[1], glm::u8vec3(255, 0, 0));  // still the last good program
  EXPECT_EQ(r.centres[2], glm::u8vec3(255, 0, 0));
  ASSERT_EQ(c.shaderErrors.size(), 1u);
  EXPECT_NE(c.shaderErrors[0].find("the shader has no uniform 'color'"), std::string::npos)
      << c.shaderErrors[0];
  EXPECT_NE(c.shaderErrors[0].find("keeping the last good program"), std::string::npos);
}

// ---- hard cases: the lighting stays finite (float readback, no output guard) ----

size_t countNonFinite(const std::vector<float>& px) {
  size_t bad = 0;
  for (float v : px) bad += std::isfinite(v) ? 0 : 1;
  return bad;
}

TEST(LightingHardCases, ExtremeSpecularAndZeroDistanceLightsGiveNoNaNOrInf) {
  if (!test::floatOutputUnderTest())
    GTEST_SKIP() << "float and half-float colour targets are disabled here: no float readback (the other runs cover it)";
  EngineOptions o = test::optionsUnderTest(96, 64, 1);
  o.context.floatOutput = true;
  // Where the output is RGBA32F, the light as computed: neither NaN nor Inf is hidden by the
  // output's clamp (NumericHardCases.TheCheckerCatchesInjectedNaNAndInf shows the check sees
  // both there). A half-float output keeps the clamp, which stops its own overflow.
  const bool unclamped = !test::disabledUnderTest("EXT_color_buffer_float");
  o.unclampedLinearOutput = unclamped;
  const test::Capture c = test::runHeadless(o, [](Scene& s) {
    // Specular powers 0, 1 and 1e4 on spheres (every N.H from 1 at the highlight through 0 at
    // the terminator to negative behind it) and on a floor lit exactly edge-on (N.L = 0).
    const float powers[3] = {0.0f, 1.0f, 1e4f};
    for (int i = 0; i < 3; ++i) {
      GameObject& o = addObject(s, "ball", primitives::uvSphere(0.6f, 32, 16),
                                Material::phong({0.8f, 0.8f, 0.8f}, glm::vec3(1.0f), powers[i]));
      o.transform().setPosition(-1.4f + 1.4f * float(i), 0.0f, 0.0f);
    }
    addObject(s, "floor", primitives::plane(6, 6), Material::rim({0.5f, 0.5f, 0.5f}, {1, 1, 1}, 0.0f))
        .transform()
        .setPosition(0, -0.6f, 0);
    GameObject& grazing = s.createObject("grazing");
    grazing.addComponent<Light>();
    grazing.transform().lookAt({1, 0, 0});  // parallel to the floor
    GameObject& below = s.createObject("below");
    below.addComponent<Light>();
    below.transform().lookAt({0, 1, 0});  // from under the floor: N.L = -1
    // 62 point lights at distance -> 0 from the surfaces, each with intensity 1e6.
    for (int i = 0; i < 62; ++i) {
      GameObject& l = s.createObject("spark");
      Light* p = l.addComponent<Light>();
      p->type = Light::Type::Point;
      p->intensity = 1e6f;
      p->range = 1.0f;
      const float a = float(i) * 0.7f;
      const glm::vec3 centre{-1.4f + 1.4f * float(i % 3), 0, 0};
      l.transform().setPosition(centre + 0.6f * glm::normalize(glm::vec3(std::cos(a), std::sin(a), 0.5f)));
    }
    addCameraAt(s, {0, 1.0f, 3.5f});
  });
  ASSERT_EQ(c.exitCode, 0) << c.error;
  EXPECT_EQ(c.stats.lastFrame.lights, 64);
  ASSERT_EQ(c.floatPixels.size(), 96u * 64u * 4u);
  EXPECT_EQ(countNonFinite(c.floatPixels), 0u);
  // The extreme lights really are in the picture: values far above 1 exist.
  const float peak = *std::max_element(c.floatPixels.begin(), c.floatPixels.end());
  EXPECT_GT(peak, 1000.0f);
  if (!unclamped) EXPECT_LE(peak, 65504.0f);  // clamped to the largest half float: RGBA16F cannot overflow
}

// ---- textures from DDS files ----

std::string writeDds(const std::string& name, const DdsImage& img) {
  const fs::path p = fs::temp_directory_path() / (std::to_string(::getpid()) + "-" + name);
  const std::vector<uint8_t> bytes = encodeDds(img);
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  return p.string();
}

// A quad filling the view, textured with `tex` through the basic material.
test::Capture renderQuad(std::shared_ptr<Texture> tex, platform::ContextOptions* ctx = nullptr) {
  EngineOptions o = test::optionsUnderTest(32, 32, 1);
  if (ctx) o.context = *ctx;
  return test::runHeadless(o, [&](Scene& s) {
    MeshShape quad = primitives::plane(2, 2);
    GameObject& q = addObject(s, "quad", quad, Material::basic(glm::vec3(1), tex));
    q.transform().rotate(90, 0, 0);  // facing +Z, image top at +Y
    s.createObject("camera").addComponent<Camera>();
    placeCamera(s, {0, 0, 1.0f / std::tan(glm::radians(22.5f))}, {0, 0, 0});
  });
}

// A texture the user holds past its engine: the engine's renderer is gone, so the texture must
// neither touch it (it once decremented the freed renderer's memory counters) nor keep its GL
// name; a second engine draws it afresh, and dropping it afterwards is safe.
TEST(TextureLifetime, ATextureOutlivesItsEngineAndServesTheNext) {
  auto tex = std::make_shared<Texture>(Image{2, 2, {255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255}},
                                       "red.png", ColorSpace::Srgb);
  for (int engine = 0; engine < 2; ++engine) {
    SCOPED_TRACE(engine);
    const test::Capture c = renderQuad(tex);
    ASSERT_EQ(c.exitCode, 0) << c.error;
    EXPECT_GT(c.image.at(16, 16)[0], 200);  // red, not the black of a name from a dead context
    EXPECT_LT(c.image.at(16, 16)[2], 40);
    EXPECT_FALSE(tex->uploaded());  // its renderer is gone with the engine
  }
  tex.reset();  // after both engines: no GL call, no renderer touched
}

TEST(DdsTextures, UncompressedTopRowIsAtTheTop) {
  DdsImage img;
  img.format = DdsFormat::RGBA8;
  img.width = img.height = 2;
  img.levels.push_back({2, 2, {255, 0, 0, 255, 255, 0, 0, 255,     // top row red
                               0, 0, 255, 255, 0, 0, 255, 255}});  // bottom row blue
  auto tex = std::make_shared<Texture>(img, "two-rows.dds");
  const test::Capture c = renderQuad(tex);
  ASSERT_EQ(c.exitCode, 0) << c.error;
  // At the texel centres (v = 0.75 and 0.25): with REPEAT, the quad's edges blend both rows.
  const uint8_t* top = c.image.at(16, 8);
  const uint8_t* bottom = c.image.at(16, 23);
  EXPECT_GT(top[0], 200);
  EXPECT_LT(top[2], 60);
  EXPECT_GT(bottom[2], 200);
  EXPECT_LT(bottom[0], 60);
}

// One BC1 block per 4x4: colour0 = red (565 0xF800), colour1 = blue, all indices 0 (colour0)
// for the top block row, 1 (colour1) for the bottom one.
DdsImage bc1TwoBands() {
  DdsImage img;
  img.format = DdsFormat::BC1;
  img.width = img.height = 8;
  std::vector<uint8_t> data;
  for (int by = 0; by < 2; ++by)
    for (int bx = 0; bx < 2; ++bx) {
      const uint8_t idx = by == 0 ? 0x00 : 0x55;
      data.insert(data.end(), {0x00, 0xF8, 0x1F, 0x00, idx, idx, idx, idx});
    }
  img.levels.push_back({8, 8, data});
  return img;
}

TEST(DdsTextures, Bc1DecodesAndIsOrientedLikeOtherImages) {
  if (test::disabledUnderTest("EXT_texture_compression_s3tc"))
    GTEST_SKIP() << "S3TC is disabled here: Bc1WithoutS3tcIsAClearError covers this context";
  const std::string path = writeDds("teardrop-bc1-test.dds", bc1TwoBands());
  std::string error;
  auto tex = Texture::fromFile(path, error);
  ASSERT_NE(tex, nullptr) << error;
  platform::ContextOptions ctx = test::contextUnderTest(32, 32);
  const test::Capture c = renderQuad(tex, &ctx);
  ASSERT_EQ(c.exitCode, 0) << c.error;
  EXPECT_GT(c.image.at(16, 4)[0], 200);   // top band red
  EXPECT_GT(c.image.at(16, 28)[2], 200);  // bottom band blue
}

TEST(DdsTextures, Bc1WithoutS3tcIsAClearError) {
  const std::string path = writeDds("teardrop-bc1-nos3tc.dds", bc1TwoBands());
  std::string error;
  auto tex = Texture::fromFile(path, error);
  ASSERT_NE(tex, nullptr) << error;
  platform::ContextOptions ctx = test::contextUnderTest(32, 32);
  ctx.disabledExtensions.push_back("EXT_texture_compression_s3tc");
  const test::Capture c = renderQuad(tex, &ctx);
  EXPECT_EQ(c.exitCode, 1);
  EXPECT_NE(c.error.find(path), std::string::npos) << c.error;
  EXPECT_EQ(errorIdOf(c.error), ErrorId::DdsNeedsExtension) << c.error;
  EXPECT_NE(c.error.find("BC1"), std::string::npos) << c.error;
  EXPECT_NE(c.error.find("EXT_texture_compression_s3tc"), std::string::npos) << c.error;
}

}  // namespace
}  // namespace td
