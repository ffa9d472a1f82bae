#include "Material.h"
#include "core/ErrorId.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "Shader.h"
#include "platform/gl.h"

namespace td {

namespace {

UniformType typeOf(const MaterialValue& v) {
  switch (v.index()) {
    case 0: return UniformType::Float;
    case 1: return UniformType::Int;
    case 2: return UniformType::Vec2;
    case 3: return UniformType::Vec3;
    case 4: return UniformType::Vec4;
    case 6: return UniformType::Mat3;
    default: return UniformType::Sampler2D;
  }
}

// diffuseMap -> TD_DIFFUSE_MAP
std::string defineFor(const std::string& name) {
  std::string d = "TD_";
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (std::isupper(static_cast<unsigned char>(c)) && i > 0) d += '_';
    d += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return d;
}

bool isEngineUniform(const std::string& name) { return name.rfind("td_", 0) == 0; }

}  // namespace

const char* materialValueTypeName(const MaterialValue& v) { return uniformTypeName(typeOf(v)); }

Material::Material(std::string shader, std::string name)
    : shader_(std::move(shader)), name_(name.empty() ? shader_ : std::move(name)) {}

Material& Material::set(const std::string& uniform, MaterialValue value) {
  params_[uniform] = std::move(value);
  ++revision_;
  return *this;
}

const MaterialValue* Material::get(const std::string& uniform) const {
  auto it = params_.find(uniform);
  return it == params_.end() ? nullptr : &it->second;
}

Material& Material::setAlphaMode(AlphaMode mode) {
  alphaMode_ = mode;
  ++revision_;  // another variant: validated again
  return *this;
}

Material& Material::setDoubleSided(bool on) {
  doubleSided_ = on;
  ++revision_;
  return *this;
}

std::vector<std::string> Material::defines() const {
  std::vector<std::string> out;
  for (const auto& [name, value] : params_)
    if (std::holds_alternative<std::shared_ptr<Texture>>(value) &&
        std::get<std::shared_ptr<Texture>>(value))
      out.push_back(defineFor(name));
  if (alphaMode_ == AlphaMode::Mask) out.push_back("TD_ALPHA_MASK");
  if (alphaMode_ == AlphaMode::Blend) out.push_back("TD_ALPHA_BLEND");
  std::sort(out.begin(), out.end());
  return out;
}

bool Material::validate(const Shader& program, std::string& error) const {
  const std::string who = "material '" + name_ + "' (shader '" + program.name() + "')";
  for (const auto& [name, value] : params_) {
    const UniformInfo* u = program.find(name);
    // Inactive (declared, optimised away) uniforms are checked against their declaration.
    const std::string type = u ? uniformTypeName(u->type) : program.declaredType(name);
    if (type.empty()) {
      error = withErrorId(ErrorId::MaterialMismatch, who + ": the shader has no uniform '" + name + "'");
      return false;
    }
    if (type != materialValueTypeName(value)) {
      error = withErrorId(ErrorId::MaterialMismatch, who + ": uniform '" + name + "' is " + type +
                                                         ", the material gives " +
                                                         materialValueTypeName(value));
      return false;
    }
    if (typeOf(value) == UniformType::Sampler2D && !std::get<std::shared_ptr<Texture>>(value)) {
      error = withErrorId(ErrorId::MaterialMismatch, who + ": texture '" + name + "' is null");
      return false;
    }
  }
  for (const UniformInfo& u : program.uniforms()) {
    if (isEngineUniform(u.name) || params_.count(u.name)) continue;
    error = withErrorId(ErrorId::MaterialMismatch, who + ": uniform '" + u.name + "' (" + uniformTypeName(u.type) + ") is not set");
    return false;
  }
  return true;
}

void Material::releaseTextures() const {
  for (const auto& [name, value] : params_)
    if (const auto* t = std::get_if<std::shared_ptr<Texture>>(&value); t && *t) (*t)->releaseGpu();
}

bool Material::uploadTextures(const platform::Capabilities& caps, const std::shared_ptr<GpuMemory>& memory,
                              std::string& error, float maxAnisotropy) const {
  for (const auto& [name, value] : params_) {
    if (const auto* t = std::get_if<std::shared_ptr<Texture>>(&value); t && *t) {
      if (!(*t)->upload(caps, memory, error, maxAnisotropy)) {
        error = "material '" + name_ + "', texture '" + name + "': " + error;
        return false;
      }
    }
  }
  return true;
}

int Material::apply(const Shader& program, unsigned firstUnit) const {
  int calls = 0;
  unsigned unit = firstUnit;
  for (const auto& [name, value] : params_) {
    const int loc = program.uniform(name);
    if (loc < 0) continue;
    ++calls;
    switch (value.index()) {
      case 0: glUniform1f(loc, std::get<float>(value)); break;
      case 1: glUniform1i(loc, std::get<int>(value)); break;
      case 2: glUniform2fv(loc, 1, glm::value_ptr(std::get<glm::vec2>(value))); break;
      case 3: glUniform3fv(loc, 1, glm::value_ptr(std::get<glm::vec3>(value))); break;
      case 4: glUniform4fv(loc, 1, glm::value_ptr(std::get<glm::vec4>(value))); break;
      case 6: glUniformMatrix3fv(loc, 1, GL_FALSE, glm::value_ptr(std::get<glm::mat3>(value))); break;
      default:
        std::get<std::shared_ptr<Texture>>(value)->bind(unit);
        glUniform1i(loc, int(unit++));
    }
  }
  return calls;
}

std::shared_ptr<Material> Material::basic(const glm::vec3& color,
                                          std::shared_ptr<Texture> diffuseMap) {
  auto m = std::make_shared<Material>("basic");
  m->set("color", color);
  if (diffuseMap) m->set("diffuseMap", std::move(diffuseMap));
  return m;
}

static void setPhong(Material& m, const glm::vec3& diffuse, const glm::vec3& specular,
                     float shininess) {
  m.set("diffuse", diffuse);
  m.set("ambient", glm::vec3(1.0f));
  m.set("specular", specular);
  m.set("shininess", shininess);
}

std::shared_ptr<Material> Material::phong(const glm::vec3& diffuse, const glm::vec3& specular,
                                          float shininess, std::shared_ptr<Texture> diffuseMap) {
  auto m = std::make_shared<Material>("phong");
  setPhong(*m, diffuse, specular, shininess);
  if (diffuseMap) m->set("diffuseMap", std::move(diffuseMap));
  return m;
}

std::shared_ptr<Material> Material::rim(const glm::vec3& diffuse, const glm::vec3& rimColor,
                                        float rimPower) {
  auto m = std::make_shared<Material>("rim");
  setPhong(*m, diffuse, glm::vec3(0.3f), 24.0f);
  m->set("rimColor", rimColor);
  m->set("rimPower", rimPower);
  return m;
}

std::shared_ptr<Material> Material::matcap(std::shared_ptr<Texture> matcap) {
  auto m = std::make_shared<Material>("matcap");
  m->set("matcap", std::move(matcap));
  return m;
}

std::shared_ptr<Material> Material::normalMapped(const glm::vec3& diffuse,
                                                 std::shared_ptr<Texture> normalMap,
                                                 float normalScale,
                                                 std::shared_ptr<Texture> diffuseMap) {
  auto m = std::make_shared<Material>("phong", "normal-mapped");
  setPhong(*m, diffuse, glm::vec3(0.4f), 48.0f);
  m->set("normalMap", std::move(normalMap));
  m->set("normalScale", normalScale);
  if (diffuseMap) m->set("diffuseMap", std::move(diffuseMap));
  return m;
}

std::shared_ptr<Material> Material::pbr(const glm::vec4& baseColor, float metallic, float roughness) {
  auto m = std::make_shared<Material>("pbr");
  m->set("baseColorFactor", baseColor);
  m->set("metallicFactor", metallic);
  m->set("roughnessFactor", roughness);
  m->set("emissiveFactor", glm::vec3(0.0f));
  m->set("normalScale", 1.0f);
  m->set("occlusionStrength", 1.0f);
  m->set("alphaCutoff", 0.5f);  // glTF's default
  m->set("uvTransform", glm::mat3(1.0f));
  return m;
}

static float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

glm::vec3 srgb(float r, float g, float b) {
  return {srgbToLinear(r), srgbToLinear(g), srgbToLinear(b)};
}

}  // namespace td
