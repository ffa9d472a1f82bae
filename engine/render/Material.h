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

using MaterialValue = std::variant<float, int, glm::vec2, glm::vec3, glm::vec4,
                                   std::shared_ptr<Texture>>;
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
  explicit Material(std::string shader, std::string name = "");

  Material& set(const std::string& uniform, MaterialValue value);
  const MaterialValue* get(const std::string& uniform) const;
  const std::string& shader() const { return shader_; }
  const std::string& name() const { return name_; }
  void setName(std::string n) { name_ = std::move(n); }
  const std::map<std::string, MaterialValue>& params() const { return params_; }
  uint64_t revision() const { return revision_; }  // bumps on every set()

  // TD_<NAME> for each texture parameter (diffuseMap -> TD_DIFFUSE_MAP), sorted.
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

 private:
  std::string shader_, name_;
  std::map<std::string, MaterialValue> params_;
  uint64_t revision_ = 0;
};

glm::vec3 srgb(float r, float g, float b);  // sRGB-encoded 0..1 -> linear

}  // namespace td
