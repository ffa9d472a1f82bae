// A texture past the context's GL_MAX_TEXTURE_SIZE: scaled down at upload with a warning naming
// the file and both sizes, and the frame goes on. (The untrusted-files issue found a valid PNG
// of 20000 x 1 aborting the whole render with "frame: GL error 0x501", naming no file.)
#include <unistd.h>

#include <filesystem>

#include <gtest/gtest.h>

#include "GlTestSupport.h"
#include "assets/Primitives.h"
#include "core/InputLimits.h"
#include "render/Material.h"
#include "scene/MeshRenderer.h"
#include "render/Texture.h"
#include "scene/Camera.h"
#include "scene/Mesh.h"
#include "builders/BuiltinScenes.h"

namespace td {
namespace {

namespace fs = std::filesystem;

TEST(OversizedTexture, A20000By1PngLoadsWarnsAndRenders) {
  const fs::path dir =
      fs::temp_directory_path() / ("teardrop-oversized-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "wide.png").string();
  Image wide;
  wide.width = 20000;
  wide.height = 1;
  wide.pixels.reserve(size_t(20000) * 4);
  for (int x = 0; x < 20000; ++x)
    for (const uint8_t c : {uint8_t(230), uint8_t(40), uint8_t(30), uint8_t(255)}) wide.pixels.push_back(c);
  std::string error;
  ASSERT_TRUE(writePng(path, wide, error)) << error;
  // Past image.side (16384) the file is refused at load with the placeholder
  // (UntrustedInputTest); raised, it decodes, and the context's own limit decides.
  InputLimits wider = inputLimits();
  wider.imageSide = 32768;
  ScopedInputLimits scope(wider);

  testing::internal::CaptureStderr();
  const test::Capture c = test::renderHeadless(
      [&](Scene& s) {
        std::string loadError;
        std::shared_ptr<Texture> t = Texture::fromFile(path, loadError);
        ASSERT_NE(t, nullptr) << loadError;
        ASSERT_EQ(t->width(), 20000);
        GameObject& quad = s.createObject("quad");
        quad.addComponent<Mesh>()->setData(primitives::single(primitives::plane(2.0f, 2.0f, 1.0f)));
        quad.addComponent<MeshRenderer>()->setMaterial(Material::basic(glm::vec3(1.0f), t));
        s.createObject("camera").addComponent<Camera>();
        placeCamera(s, {0.0f, 3.0f, 0.01f}, {0.0f, 0.0f, 0.0f});
      },
      32, 32);
  const std::string log = testing::internal::GetCapturedStderr();
  ASSERT_EQ(c.exitCode, 0) << c.error << "\n" << log;
  EXPECT_TRUE(c.error.empty()) << c.error;
  const int most = c.capabilities.limits.maxTextureSize;
  ASSERT_GT(most, 0);
  if (most < 20000) {
    const std::string expected = path + ": 20000x1 pixels is past this context's maximum texture size of " +
                                 std::to_string(most) + " (GL_MAX_TEXTURE_SIZE); downscaled to " +
                                 std::to_string(most) + "x1";
    EXPECT_NE(log.find(expected), std::string::npos) << log;
  } else {
    EXPECT_EQ(log.find("GL_MAX_TEXTURE_SIZE"), std::string::npos) << "no scaling needed: " << log;
  }
  // The quad fills the middle of the view in the texture's colour (basic: unlit).
  ASSERT_EQ(c.image.width, 32);
  const uint8_t* p = c.image.at(16, 16);
  EXPECT_NEAR(p[0], 230, 6);
  EXPECT_NEAR(p[1], 40, 6);
  EXPECT_NEAR(p[2], 30, 6);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace td
