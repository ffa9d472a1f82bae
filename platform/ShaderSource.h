#pragma once
#include <string>
#include <vector>

#include "Api.h"

namespace td::platform {

enum class ShaderStage { Vertex, Fragment };
const char* stageName(ShaderStage stage);  // "vertex", "fragment"

// Each shader has one GLSL ES 3.00 body in shaders_es/ without a #version line. The platform
// prepends what its flavour needs (#version 420 core, or #version 300 es with precisions),
// a TD_* define per feature ("NAME" as 1, "NAME=VALUE" with its value), then `#line 1` so
// driver logs point at lines of the body file.
std::string assembleShader(Api api, ShaderStage stage, const std::vector<std::string>& defines,
                           const std::string& body);

// Folder holding the shaders_es/ files: the source tree natively (TEARDROP_SHADER_DIR
// overrides it), the embedded virtual file system in the browser.
std::string shaderDirectory();

}  // namespace td::platform
