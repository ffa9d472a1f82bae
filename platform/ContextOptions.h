#pragma once
#include <string>
#include <vector>

#include "Api.h"

namespace td::platform {

enum class Surface { Headless, Window };

struct ContextOptions {
  Api api = Api::GL;  // natively GL 4.2 core or GLES 3.0; the browser always gets WebGL2
  Surface surface = Surface::Headless;
  int width = 1280, height = 720;
  std::string title = "Teardrop";
  std::vector<std::string> disabledExtensions;  // treated as absent by Capabilities
  // Headless only: a float output (RGBA32F, or RGBA16F where only half floats render) for
  // linear HDR readback in tests and references; RGBA8 otherwise.
  bool floatOutput = false;
};

// Applies TEARDROP_API and TEARDROP_DISABLE_EXTENSIONS from the environment, then the
// command-line flags --api and --disable-extensions (flags win). Consumed flags are removed
// from `args`. Returns false with `error` set on a bad value.
bool applyPlatformOptions(ContextOptions& options, std::vector<std::string>& args,
                          std::string& error);

std::vector<std::string> splitList(const std::string& commaSeparated);

}  // namespace td::platform
