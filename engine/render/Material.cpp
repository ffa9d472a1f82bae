#include "Material.h"

#include <cmath>

namespace td {

const char* shadingModelName(ShadingModel m) {
  switch (m) {
    case ShadingModel::Basic: return "basic";
    case ShadingModel::Phong: return "phong";
  }
  return "basic";
}

std::shared_ptr<Material> Material::basic(const glm::vec3& color, std::shared_ptr<Texture> tex) {
  auto m = std::make_shared<Material>();
  m->name = "basic";
  m->model = ShadingModel::Basic;
  m->color = color;
  m->texture = std::move(tex);
  return m;
}

std::shared_ptr<Material> Material::phong(const glm::vec3& diffuse, const glm::vec3& specular,
                                          float power, std::shared_ptr<Texture> tex) {
  auto m = std::make_shared<Material>();
  m->name = "phong";
  m->model = ShadingModel::Phong;
  m->color = diffuse;
  m->specular = specular;
  m->specularPower = power;
  m->texture = std::move(tex);
  return m;
}

static float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

glm::vec3 srgb(float r, float g, float b) {
  return {srgbToLinear(r), srgbToLinear(g), srgbToLinear(b)};
}

}  // namespace td
