#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "platform/Api.h"

namespace td {

// A linked program built from one shaders_es/ source pair (NAME.vert, NAME.frag) plus feature
// defines. The GLSL body is the same on every platform; the platform adds the prologue.
// Sources may `#include "file.glsl"` (from the same folder); logs name the file and line.
class Shader {
 public:
  ~Shader();
  Shader(const Shader&) = delete;
  Shader& operator=(const Shader&) = delete;

  // Compiles and links. On failure returns null and sets `error` to the full report: stage,
  // program name, the driver's log and the numbered source lines around the fault.
  static std::unique_ptr<Shader> load(platform::Api api, const std::string& name,
                                      const std::vector<std::string>& defines, std::string& error);
  static std::unique_ptr<Shader> fromSources(platform::Api api, const std::string& name,
                                             const std::string& vertexBody,
                                             const std::string& fragmentBody,
                                             const std::vector<std::string>& defines,
                                             std::string& error);

  unsigned program() const { return program_; }
  const std::string& name() const { return name_; }
  int uniform(const char* name) const;  // cached location; -1 when the program has none

 private:
  Shader() = default;
  std::string name_;
  unsigned program_ = 0;
  mutable std::map<std::string, int, std::less<>> locations_;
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
