#include "ShaderSource.h"

#include <cstdlib>

namespace td::platform {

const char* stageName(ShaderStage stage) {
  return stage == ShaderStage::Vertex ? "vertex" : "fragment";
}

std::string assembleShader(Api api, ShaderStage stage, const std::vector<std::string>& defines,
                           const std::string& body) {
  std::string s;
  if (api == Api::GL) {
    s = "#version 420 core\n#define TD_GL_CORE 1\n";
  } else {
    // highp everywhere: positions and depth-derived values break at mediump, and every GLES 3.0
    // fragment stage must support highp.
    s = "#version 300 es\nprecision highp float;\nprecision highp int;\n"
        "precision highp sampler2D;\nprecision highp usampler2D;\n#define TD_GLES 1\n";
  }
  s += stage == ShaderStage::Vertex ? "#define TD_VERTEX 1\n" : "#define TD_FRAGMENT 1\n";
  // "NAME" defines NAME as 1; "NAME=VALUE" gives it a value (a light count, a sample count).
  for (const auto& d : defines) {
    const size_t eq = d.find('=');
    s += eq == std::string::npos ? "#define " + d + " 1\n"
                                 : "#define " + d.substr(0, eq) + " " + d.substr(eq + 1) + "\n";
  }
  s += "#line 1\n";
  s += body;
  return s;
}

std::string shaderDirectory() {
  if (const char* env = std::getenv("TEARDROP_SHADER_DIR"); env && *env) return env;
  return TEARDROP_SHADER_DIR;
}

}  // namespace td::platform
