#pragma once
#include <functional>
#include <string>

#include "Engine.h"
#include "core/Image.h"
#include "core/ImageCompare.h"

#include <gtest/gtest.h>

namespace td::test {

// The API and disabled extensions under test, from TEARDROP_API / TEARDROP_DISABLE_EXTENSIONS
// (CTest runs the GL suite once per API, and once with float targets disabled).
platform::ContextOptions contextUnderTest(int width, int height);
std::string apiUnderTest();  // "gl" or "gles"
bool disabledUnderTest(const std::string& extension);  // listed in TEARDROP_DISABLE_EXTENSIONS
// A float output (RGBA32F or RGBA16F) can exist: not both float colour extensions disabled.
bool floatOutputUnderTest();

struct Capture {
  int exitCode = -1;
  Image image;
  std::vector<float> floatPixels;  // RGBA, when the output is a float target
  RunStats stats;
  platform::Capabilities capabilities;  // what the context reported, typed (toJson() for messages)
  std::string error;                      // Engine::lastError()
  std::vector<std::string> shaderErrors;  // hot-reload reports
};

// The general form: any engine options, a scene builder, and a hook after each rendered frame
// (frame index from 0) that may inspect or change the engine.
Capture runHeadless(EngineOptions options, const std::function<void(Scene&)>& build,
                    const std::function<void(Engine&, int)>& afterFrame = {});
EngineOptions optionsUnderTest(int width, int height, int frames);

// Runs an engine headless for `frames` frames with a fixed 1/60 s step, the scene built by
// `build`, and captures the last frame and its statistics.
Capture renderHeadless(const std::function<void(Scene&)>& build, int width, int height,
                       int frames = 1, platform::ContextOptions* options = nullptr);

// Compares against goldens/NAME_API.png where the context has its own, else the shared
// goldens/NAME.png; with TEARDROP_BLESS=1 writes them instead (GlTestSupport.cpp has the rule).
// On mismatch the actual image and a diff go to the test output folder, named in the failure.
::testing::AssertionResult matchesGolden(const Image& actual, const std::string& name,
                                         const ImageTolerance& tolerance);

}  // namespace td::test
