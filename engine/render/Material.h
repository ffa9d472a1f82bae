#pragma once
#include <map>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include "Texture.h"

namespace td {

class Shader;
struct GpuMemory;

// mat3 last, so the older alternatives keep their indices.
using MaterialValue = std::variant<float, int, glm::vec2, glm::vec3, glm::vec4,
                                   std::shared_ptr<Texture>, glm::mat3>;
const char* materialValueTypeName(const MaterialValue& v);  // "float", "vec3", "sampler2D"...

// How a surface looks: a shader (a shaders_es/ program name) and its parameters, set by the
// uniform's name. Parameters are checked against the compiled program's reflection when the
// material is first drawn: an unknown name, a wrong type or a uniform left unset is an error
// naming the material, the uniform and both types, never a silently black surface.
// Texture parameters also select the shader variant: setting "normalMap" compiles the program
// with TD_NORMAL_MAP defined, so only the variants a scene uses exist.
// Colours are linear RGB (td::srgb() converts picker values).
class Material {
 public:
  // How the shader's alpha (glTF alphaMode) is used. Opaque ignores it; Mask discards the
  // fragments whose alpha is below the material's alphaCutoff (TD_ALPHA_MASK, in those variants
  // only); Blend draws after all opaque geometry, back to front, depth tested without writing
  // depth, with premultiplied alpha (TD_ALPHA_BLEND: the shader writes colour x alpha, alpha).
  // Only shaders that compute an alpha (pbr) read these defines; the others write alpha 1.
  enum class AlphaMode { Opaque, Mask, Blend };

  explicit Material(std::string shader, std::string name = "");

  Material& set(const std::string& uniform, MaterialValue value);
  const MaterialValue* get(const std::string& uniform) const;
  const std::string& shader() const { return shader_; }
  const std::string& name() const { return name_; }
  void setName(std::string n) { name_ = std::move(n); }
  const std::map<std::string, MaterialValue>& params() const { return params_; }
  uint64_t revision() const { return revision_; }  // bumps on every set()

  // Material-level state, not uniforms: the alpha mode and whether back faces are drawn
  // (double-sided: no back-face culling; the shaders flip the normal where !gl_FrontFacing).
  Material& setAlphaMode(AlphaMode mode);
  AlphaMode alphaMode() const { return alphaMode_; }
  Material& setDoubleSided(bool on);
  bool doubleSided() const { return doubleSided_; }

  // TD_<NAME> for each texture parameter (diffuseMap -> TD_DIFFUSE_MAP), then TD_ALPHA_MASK or
  // TD_ALPHA_BLEND for those alpha modes; sorted.
  std::vector<std::string> defines() const;

  // Checks every parameter against `program` and that every material uniform of the program
  // (all but the engine's td_* ones) is set. False with `error` explaining the first problem.
  bool validate(const Shader& program, std::string& error) const;
  // Drops the textures' GL objects; uploadTextures() makes them again.
  void releaseTextures() const;
  // Uploads the material's textures to the GPU (once). False with `error` naming the texture.
  bool uploadTextures(const platform::Capabilities& caps, const std::shared_ptr<GpuMemory>& memory,
                      std::string& error, float maxAnisotropy = 1.0f) const;
  // Sets the parameters (textures on units from `firstUnit` on). Returns the number of
  // glUniform calls made. Call validate() and uploadTextures() first.
  int apply(const Shader& program, unsigned firstUnit) const;

  // The built-in materials, with every parameter set to a sensible default.
  static std::shared_ptr<Material> basic(const glm::vec3& color,
                                         std::shared_ptr<Texture> diffuseMap = nullptr);
  static std::shared_ptr<Material> phong(const glm::vec3& diffuse,
                                         const glm::vec3& specular = glm::vec3(0.5f),
                                         float shininess = 32.0f,
                                         std::shared_ptr<Texture> diffuseMap = nullptr);
  // Phong plus a rim term: rimColor * (1 - N.V)^rimPower.
  static std::shared_ptr<Material> rim(const glm::vec3& diffuse, const glm::vec3& rimColor,
                                       float rimPower = 3.0f);
  // Spherical environment mapping with a matcap texture.
  static std::shared_ptr<Material> matcap(std::shared_ptr<Texture> matcap);
  // Phong with a tangent-space normal map; the map must be Linear.
  static std::shared_ptr<Material> normalMapped(const glm::vec3& diffuse,
                                                std::shared_ptr<Texture> normalMap,
                                                float normalScale = 1.0f,
                                                std::shared_ptr<Texture> diffuseMap = nullptr);
  // glTF 2.0's metallic-roughness model (shader "pbr"; docs/pbr.md): Cook-Torrance GGX with
  // height-correlated Smith visibility and Schlick Fresnel, Lambert diffuse, an analytic sky
  // for the ambient. Parameters, every one set here (linear colours):
  //   baseColorFactor (vec4 RGBA), metallicFactor, roughnessFactor (perceptual, clamped to
  //   0.045 in the shader), emissiveFactor (vec3, emissive_strength already multiplied in),
  //   normalScale, occlusionStrength, alphaCutoff (floats), uvTransform (mat3,
  //   KHR_texture_transform, identity; one uv set: the vertex format has one).
  // Optional textures, each a variant: baseColorMap (sRGB), metallicRoughnessMap (linear; G
  // roughness, B metallic), normalMap (linear, tangent space), occlusionMap (linear, R),
  // emissiveMap (sRGB).
  static std::shared_ptr<Material> pbr(const glm::vec4& baseColor = glm::vec4(1), float metallic = 1.0f,
                                       float roughness = 1.0f);

 private:
  std::string shader_, name_;
  std::map<std::string, MaterialValue> params_;
  uint64_t revision_ = 0;
  AlphaMode alphaMode_ = AlphaMode::Opaque;
  bool doubleSided_ = false;
};

glm::vec3 srgb(float r, float g, float b);  // sRGB-encoded 0..1 -> linear

}  // namespace td
