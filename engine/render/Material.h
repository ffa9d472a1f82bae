#pragma once
#include <memory>
#include <string>

#include <glm/glm.hpp>

#include "Texture.h"

namespace td {

// How a surface is shaded (thesis 4.2). Each model is one shaders_es/ program; a texture turns
// on its TD_TEXTURED variant.
enum class ShadingModel { Basic, Phong };
const char* shadingModelName(ShadingModel m);  // "basic", "phong": also the shader's file name

// Colours are linear RGB. Use srgb() to enter colours picked in an sRGB colour picker.
struct Material {
  std::string name = "material";
  ShadingModel model = ShadingModel::Phong;
  glm::vec3 color{0.8f};           // basic: flat colour; phong: diffuse albedo
  glm::vec3 ambient{1.0f};         // phong: multiplies the lights' ambient terms
  glm::vec3 specular{0.5f};        // phong: specular albedo
  float specularPower = 32.0f;     // phong: Blinn-Phong exponent
  std::shared_ptr<Texture> texture;  // modulates `color` when set

  static std::shared_ptr<Material> basic(const glm::vec3& color,
                                         std::shared_ptr<Texture> texture = nullptr);
  static std::shared_ptr<Material> phong(const glm::vec3& diffuse,
                                         const glm::vec3& specular = glm::vec3(0.5f),
                                         float specularPower = 32.0f,
                                         std::shared_ptr<Texture> texture = nullptr);
};

glm::vec3 srgb(float r, float g, float b);  // sRGB-encoded 0..1 -> linear

}  // namespace td
