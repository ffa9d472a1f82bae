#include "ProceduralTextures.h"

#include <algorithm>
#include <cmath>

namespace td::procedural {

namespace {

struct MatcapLook {
  glm::vec3 base, highlight, rim;
  float shininess;
  int bands;  // 0 = smooth
};

MatcapLook look(const std::string& name) {
  if (name == "porcelain") return {{0.85f, 0.86f, 0.9f}, {1, 1, 1}, {0.2f, 0.25f, 0.35f}, 90, 0};
  if (name == "bronze") return {{0.55f, 0.32f, 0.12f}, {1.0f, 0.85f, 0.55f}, {0.05f, 0.03f, 0.02f}, 24, 0};
  if (name == "toon") return {{0.25f, 0.6f, 0.9f}, {0.9f, 0.97f, 1.0f}, {0.05f, 0.1f, 0.25f}, 40, 3};
  return {{0.72f, 0.5f, 0.38f}, {0.95f, 0.85f, 0.75f}, {0.25f, 0.15f, 0.12f}, 12, 0};  // clay
}

uint8_t toByte(float v) { return static_cast<uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

}  // namespace

std::vector<std::string> matcapNames() { return {"clay", "porcelain", "bronze", "toon"}; }

std::shared_ptr<Texture> matcap(const std::string& name, int size) {
  const MatcapLook m = look(name);
  Image img;
  img.width = img.height = size;
  img.pixels.resize(size_t(size) * size * 4);
  const glm::vec3 light = glm::normalize(glm::vec3(-0.4f, 0.6f, 0.7f));
  const glm::vec3 halfway = glm::normalize(light + glm::vec3(0, 0, 1));
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      // Pixel centre in [-1, 1], +y up (row 0 is the image's top, v = 1 in GL terms).
      const float px = (x + 0.5f) / size * 2 - 1, py = 1 - (y + 0.5f) / size * 2;
      const float r2 = std::min(px * px + py * py, 1.0f);
      const glm::vec3 n{px, py, std::sqrt(1 - r2)};  // the sphere seen from +z; outside: rim
      float diffuse = std::max(glm::dot(n, light), 0.0f);
      float spec = std::pow(std::max(glm::dot(n, halfway), 0.0f), m.shininess);
      if (m.bands > 0) {
        diffuse = std::floor(diffuse * m.bands + 0.5f) / m.bands;
        spec = spec > 0.5f ? 1.0f : 0.0f;
      }
      const float edge = std::pow(1 - n.z, 2.0f);
      const glm::vec3 c = m.base * (0.25f + 0.75f * diffuse) + m.highlight * spec * 0.8f +
                          (m.rim - m.base * 0.25f) * edge;
      uint8_t* p = &img.pixels[(size_t(y) * size + x) * 4];
      // Stored sRGB-encoded like any painted matcap: gamma 2.2 is close enough for a look.
      p[0] = toByte(std::pow(std::max(c.r, 0.0f), 1 / 2.2f));
      p[1] = toByte(std::pow(std::max(c.g, 0.0f), 1 / 2.2f));
      p[2] = toByte(std::pow(std::max(c.b, 0.0f), 1 / 2.2f));
      p[3] = 255;
    }
  return std::make_shared<Texture>(std::move(img), "matcap-" + name, ColorSpace::Srgb);
}

std::shared_ptr<Texture> studNormalMap(int size, int cells) {
  // Height: a smooth dome in the middle of every cell, flat plate around it.
  auto height = [&](float u, float v) {
    const float cu = u * cells - std::floor(u * cells) - 0.5f;
    const float cv = v * cells - std::floor(v * cells) - 0.5f;
    const float r = std::sqrt(cu * cu + cv * cv) / 0.38f;
    return r < 1 ? 0.5f * (1 + std::cos(r * 3.14159265f)) : 0.0f;
  };
  Image img;
  img.width = img.height = size;
  img.pixels.resize(size_t(size) * size * 4);
  const float texel = 1.0f / size, strength = 0.08f;  // dome height relative to the texture
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      // Image rows go down while v (GL) goes up: v = 1 - row.
      const float u = (x + 0.5f) * texel, v = 1 - (y + 0.5f) * texel;
      const float dhdu = (height(u + texel, v) - height(u - texel, v)) / (2 * texel);
      const float dhdv = (height(u, v + texel) - height(u, v - texel)) / (2 * texel);
      const glm::vec3 n = glm::normalize(glm::vec3(-dhdu * strength, -dhdv * strength, 1.0f));
      uint8_t* p = &img.pixels[(size_t(y) * size + x) * 4];
      p[0] = toByte(n.x * 0.5f + 0.5f);
      p[1] = toByte(n.y * 0.5f + 0.5f);
      p[2] = toByte(n.z * 0.5f + 0.5f);
      p[3] = 255;
    }
  return std::make_shared<Texture>(std::move(img), "stud-normal-map", ColorSpace::Linear);
}

}  // namespace td::procedural
