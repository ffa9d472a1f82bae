#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "platform/Api.h"

namespace td {

// What reflection found out about one active uniform of a linked program.
enum class UniformType { Float, Vec2, Vec3, Vec4, Int, IVec4, Mat3, Mat4, Sampler2D, Other };
const char* uniformTypeName(UniformType t);  // GLSL spelling: "float", "vec3", "sampler2D"...

struct UniformInfo {
  std::string name;  // without "[0]" for arrays
  int location = -1;
  UniformType type = UniformType::Other;
  int arraySize = 1;
};

// Uniform blocks shared by every program, with the binding point each is attached to.
constexpr unsigned kFrameBlockBinding = 0;
constexpr const char* kFrameBlockName = "TdFrame";
constexpr unsigned kSsaoBlockBinding = 1;
constexpr const char* kSsaoBlockName = "TdSsao";

// A linked program built from one shaders_es/ source pair (NAME.vert, NAME.frag) plus feature
// defines. The GLSL body is the same on every platform; the platform adds the prologue.
// Sources may `#include "file.glsl"` (from the same folder); logs name the file and line.
// After linking the program is reflected: its active uniforms (outside blocks) and uniform
// blocks are listed, and the shared blocks are attached to their binding points.
class Shader {
 public:
  ~Shader();
  Shader(const Shader&) = delete;
  Shader& operator=(const Shader&) = delete;

  // Compiles and links. On failure returns null and sets `error` to the full report: stage,
  // program name, the driver's log and the numbered source lines around the fault.
  // `filesRead` (optional) receives every file the program was built from, includes too.
  static std::unique_ptr<Shader> load(platform::Api api, const std::string& directory,
                                      const std::string& name,
                                      const std::vector<std::string>& defines, std::string& error,
                                      std::vector<std::string>* filesRead = nullptr);
  static std::unique_ptr<Shader> fromSources(platform::Api api, const std::string& name,
                                             const std::string& vertexBody,
                                             const std::string& fragmentBody,
                                             const std::vector<std::string>& defines,
                                             std::string& error,
                                             const std::string& includeDirectory = "",
                                             std::vector<std::string>* filesRead = nullptr);

  unsigned program() const { return program_; }
  const std::string& name() const { return name_; }
  // Active uniforms outside blocks, by name; null when the program has none of that name
  // (declared but unused uniforms are optimised away by the driver and are absent too).
  const UniformInfo* find(std::string_view name) const;
  int uniform(std::string_view name) const;  // its location, or -1
  const std::vector<UniformInfo>& uniforms() const { return uniforms_; }
  // The GLSL type a uniform is declared with in the source (outside blocks), active or not;
  // empty when the source declares no such uniform. Lets a material tell a typo from a
  // uniform the driver optimised away (e.g. while a shader is being edited).
  std::string declaredType(std::string_view name) const;
  const std::vector<std::string>& blocks() const { return blocks_; }

 private:
  Shader() = default;
  void reflect();
  std::string name_;
  unsigned program_ = 0;
  std::vector<UniformInfo> uniforms_;
  std::map<std::string, size_t, std::less<>> byName_;
  std::vector<std::string> blocks_;
  std::map<std::string, std::string, std::less<>> declared_;  // name -> GLSL type
};

// Expands `#include "x"` lines in `body` from `directory`, recording which file each source
// string number stands for (for error messages). Exposed for tests.
bool expandIncludes(const std::string& directory, const std::string& fileName,
                    const std::string& body, std::string& out, std::vector<std::string>& files,
                    std::string& error, int depth = 0);

// Formats a driver log with the offending source lines, numbered as in the files.
std::string formatShaderError(const std::string& program, const char* stage,
                              const std::string& log, const std::string& fullSource,
                              const std::vector<std::string>& files);

}  // namespace td
