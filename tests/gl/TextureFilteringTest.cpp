// Anisotropic filtering (EngineOptions::textureAnisotropy): the material textures the renderer
// creates carry the setting (clamped to the context's limit), off by default, and it changes
// what a ground plane at a grazing angle looks like.
#include <gtest/gtest.h>

#include <algorithm>

#include "GlTestSupport.h"
#include "assets/Primitives.h"
#include "platform/gl.h"
#include "scene/MeshRenderer.h"
#include "scene/Camera.h"
#include "scene/Mesh.h"
#include "builders/BuiltinScenes.h"

namespace td {
namespace {

// A fine checkerboard floor seen from just above it: most of it is far and at a grazing
// angle, where isotropic trilinear filtering blurs and anisotropic filtering does not.
void buildGrazingFloor(Scene& s, std::shared_ptr<Texture> checker) {
  GameObject& floor = s.createObject("floor");
  floor.addComponent<Mesh>()->setData(primitives::single(primitives::plane(200, 200, 25)));
  floor.addComponent<MeshRenderer>()->setMaterial(Material::basic(glm::vec3(1.0f), std::move(checker)));
  s.createObject("camera").addComponent<Camera>()->setClipPlanes(0.1f, 300.0f);
  placeCamera(s, {0.0f, 1.0f, 50.0f}, {0.0f, 0.5f, 0.0f});
}

struct AnisotropyRun {
  test::Capture capture;
  float queried = 0;       // GL_TEXTURE_MAX_ANISOTROPY of the uploaded texture
  float limit = 1;         // the context's maximum
  bool available = false;  // EXT_texture_filter_anisotropic
};

AnisotropyRun renderWithAnisotropy(float anisotropy) {
  AnisotropyRun run;
  auto checker = Texture::checker(256, 64, {240, 240, 240, 255}, {20, 20, 20, 255});
  EngineOptions o = test::optionsUnderTest(160, 90, 1);
  o.textureAnisotropy = anisotropy;
  run.capture = test::runHeadless(
      o, [&](Scene& s) { buildGrazingFloor(s, checker); },
      [&](Engine& e, int) {
        const platform::Capabilities& caps = e.context()->capabilities();
        run.available = caps.textureFilterAnisotropic.available;
        run.limit = caps.limits.maxTextureAnisotropy;
        if (!run.available || !checker->uploaded()) return;
        checker->bind(0);
        glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, &run.queried);
      });
  return run;
}

TEST(TextureFiltering, AnisotropyReachesTheUploadedTexture) {
  const AnisotropyRun run = renderWithAnisotropy(8.0f);
  ASSERT_EQ(run.capture.exitCode, 0) << run.capture.error;
  if (!run.available) GTEST_SKIP() << "EXT_texture_filter_anisotropic missing here";
  EXPECT_GE(run.limit, 2.0f) << "the extension promises at least 2";
  EXPECT_FLOAT_EQ(run.queried, std::min(8.0f, run.limit));
}

TEST(TextureFiltering, AnisotropyIsOffByDefault) {
  EXPECT_EQ(EngineOptions{}.textureAnisotropy, 1.0f);
  const AnisotropyRun run = renderWithAnisotropy(EngineOptions{}.textureAnisotropy);
  ASSERT_EQ(run.capture.exitCode, 0) << run.capture.error;
  if (!run.available) GTEST_SKIP() << "EXT_texture_filter_anisotropic missing here";
  EXPECT_FLOAT_EQ(run.queried, 1.0f);
}

TEST(TextureFiltering, AnisotropyChangesTheGrazingFloor) {
  const AnisotropyRun off = renderWithAnisotropy(1.0f), on = renderWithAnisotropy(16.0f);
  ASSERT_EQ(off.capture.exitCode, 0) << off.capture.error;
  ASSERT_EQ(on.capture.exitCode, 0) << on.capture.error;
  if (!on.available) GTEST_SKIP() << "EXT_texture_filter_anisotropic missing here";
  const std::vector<uint8_t>& a = off.capture.image.pixels;
  const std::vector<uint8_t>& b = on.capture.image.pixels;
  ASSERT_EQ(a.size(), b.size());
  // Trilinear filtering greys the far checks out (the mip level follows the footprint's long
  // axis); anisotropic filtering keeps their contrast. Channels moved by more than 16 of 255,
  // far beyond rounding: 5.9% of all channels (sky and alpha included) on llvmpipe, both APIs;
  // 2% leaves room for another rasteriser's sample placement.
  size_t moved = 0;
  for (size_t i = 0; i < a.size(); ++i) moved += std::abs(int(a[i]) - int(b[i])) > 16;
  EXPECT_GT(double(moved) / double(a.size()), 0.02)
      << "16x anisotropic filtering should change at least 2% of the grazing floor's channels";
}

}  // namespace
}  // namespace td
