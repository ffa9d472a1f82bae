// A glTF model's texture drawn through the engine (builders/GltfScene.h): glTF puts uv (0, 0)
// at the image's top-left, and its sampler chooses the filter. A 2x2 image (red, green over
// blue, white) on a quad that fills the view, unlit, embedded as PNG bytes like a GLB's image.
#include <stb/stb_image_write.h>

#include "GlTestSupport.h"
#include "builders/BuiltinScenes.h"
#include "builders/GltfScene.h"
#include "builders/ModelTextures.h"
#include "scene/Camera.h"

namespace td {
namespace {

std::vector<uint8_t> twoByTwoPng() {
  const uint8_t pixels[16] = {255, 0, 0, 255, 0, 255, 0, 255,  // top row: red, green
                              0, 0, 255, 255, 255, 255, 255, 255};  // bottom row: blue, white
  std::vector<uint8_t> png;
  stbi_write_png_to_func(
      [](void* out, void* data, int size) {
        auto* bytes = static_cast<uint8_t*>(data);
        static_cast<std::vector<uint8_t>*>(out)->insert(static_cast<std::vector<uint8_t>*>(out)->end(), bytes,
                                                         bytes + size);
      },
      &png, 2, 2, 4, pixels, 8);
  return png;
}

// The quad over [-1, 1]^2 at z = 0, its uvs glTF's way: (0, 0) at the top-left corner.
GltfModel texturedQuad(int magFilter) {
  GltfModel m;
  GltfImage image;
  image.name = "checks";
  image.bytes = twoByTwoPng();
  image.mimeType = "image/png";
  m.images.push_back(image);
  GltfSampler sampler;
  sampler.magFilter = magFilter;
  m.samplers.push_back(sampler);
  m.textures.push_back({0, 0});
  GltfMaterial material;
  material.unlit = true;
  material.baseColorTexture.texture = 0;
  m.materials.push_back(material);
  GltfPrimitive p;
  const glm::vec3 corners[4] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  const glm::vec2 uvs[4] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  for (int i = 0; i < 4; ++i) {
    Vertex v;
    v.position = corners[i];
    v.normal = {0, 0, 1};
    v.uv = uvs[i];
    p.shape.vertices.push_back(v);
    p.shape.bounds.expand(v.position);
  }
  p.shape.indices = {0, 1, 2, 0, 2, 3};
  p.shape.materialIndex = 0;
  m.meshes.push_back({"quad", {p}});
  GltfNode n;
  n.mesh = 0;
  m.nodes.push_back(n);
  m.sceneRoots = {0};
  return m;
}

test::Capture draw(int magFilter, RenderPath path) {
  EngineOptions o = test::optionsUnderTest(64, 64, 1);
  o.renderPath = path;
  return test::runHeadless(o, [magFilter](Scene& s) {
    s.background = glm::vec3(0.0f);
    Camera* c = s.createObject("camera").addComponent<Camera>();
    c->setFieldOfView(90.0f);
    ModelTextures textures;
    addGltfModel(texturedQuad(magFilter), "model", s, textures);
    placeCamera(s, {0, 0, 0.999f}, {0, 0, 0});  // the quad just fills the 90 degree view
    c->setClipPlanes(0.1f, 10.0f);
  });
}

glm::ivec3 pixel(const Image& image, int x, int y) {
  const uint8_t* p = &image.pixels[(size_t(y) * size_t(image.width) + size_t(x)) * 4];
  return {p[0], p[1], p[2]};
}

TEST(GltfTextures, UvZeroIsTheImagesTopLeftAndTheSamplerChoosesTheFilter) {
  for (RenderPath path : {RenderPath::Forward, RenderPath::Deferred}) {
    SCOPED_TRACE(renderPathName(path));
    const test::Capture nearest = draw(9728, path);  // NEAREST
    const test::Capture linear = draw(9729, path);   // LINEAR
    ASSERT_EQ(nearest.exitCode, 0) << nearest.error;
    ASSERT_EQ(linear.exitCode, 0) << linear.error;
    // Quadrant centres (image rows top first): red, green over blue, white, exactly with
    // nearest; linear lies half a pixel off the texel centres, where 1.6% of the neighbour's
    // linear light encodes to 34 in sRGB: its dominant channels must be the texel's.
    EXPECT_EQ(pixel(nearest.image, 16, 16), glm::ivec3(255, 0, 0));
    EXPECT_EQ(pixel(nearest.image, 47, 16), glm::ivec3(0, 255, 0));
    EXPECT_EQ(pixel(nearest.image, 16, 47), glm::ivec3(0, 0, 255));
    EXPECT_EQ(pixel(nearest.image, 47, 47), glm::ivec3(255, 255, 255));
    const glm::ivec3 r = pixel(linear.image, 16, 16), w = pixel(linear.image, 47, 47);
    EXPECT_TRUE(r.r > 240 && r.g < 60 && r.b < 60) << r.r << "," << r.g << "," << r.b;
    EXPECT_TRUE(w.r > 240 && w.g > 240 && w.b > 240) << w.r << "," << w.g << "," << w.b;
    // Beside the middle: nearest keeps the texel, linear blends red into green.
    EXPECT_EQ(pixel(nearest.image, 30, 16), glm::ivec3(255, 0, 0));
    const glm::ivec3 blend = pixel(linear.image, 30, 16);
    EXPECT_GT(blend.g, 40) << blend.r << "," << blend.g;
    EXPECT_LT(blend.r, 250);
  }
}

}  // namespace
}  // namespace td
