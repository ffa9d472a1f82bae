#pragma once
#include <string>
#include <vector>

#include "Api.h"

namespace td::platform {

enum class Surface { Headless, Window };

// When the renderer calls glGetError(): Auto lets the capabilities decide (every frame
// natively, on resource changes in a browser); the others force it, to test either path.
enum class ErrorChecks { Auto, EveryFrame, OnChange };

struct ContextOptions {
  Api api = Api::GL;  // natively GL 4.2 core or GLES 3.0; the browser always gets WebGL2
  Surface surface = Surface::Headless;
  int width = 1280, height = 720;
  std::string title = "Teardrop";
  std::vector<std::string> disabledExtensions;  // treated as absent by Capabilities
  // Headless only: a float output (RGBA32F, or RGBA16F where only half floats render) for
  // linear HDR readback in tests and references; RGBA8 otherwise.
  bool floatOutput = false;
  ErrorChecks errorChecks = ErrorChecks::Auto;
};

// Applies TEARDROP_API, TEARDROP_DISABLE_EXTENSIONS and TEARDROP_GL_ERROR_CHECKS
// (auto|every-frame|on-change) from the environment, then the
// command-line flags --api and --disable-extensions (flags win). Consumed flags are removed
// from `args`. Returns false with `error` set on a bad value.
bool applyPlatformOptions(ContextOptions& options, std::vector<std::string>& args,
                          std::string& error);

std::vector<std::string> splitList(const std::string& commaSeparated);

}  // namespace td::platform
