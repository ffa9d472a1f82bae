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
  for (const auto& d : defines) s += "#define " + d + " 1\n";
  s += "#line 1\n";
  s += body;
  return s;
}

std::string shaderDirectory() {
  if (const char* env = std::getenv("TEARDROP_SHADER_DIR"); env && *env) return env;
  return TEARDROP_SHADER_DIR;
}

}  // namespace td::platform
