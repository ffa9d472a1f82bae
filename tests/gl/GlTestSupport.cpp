#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "GlTestSupport.h"
#include "core/ImageCompare.h"

namespace td::test {

platform::ContextOptions contextUnderTest(int width, int height) {
  platform::ContextOptions o;
  std::vector<std::string> none;
  std::string error;
  EXPECT_TRUE(platform::applyPlatformOptions(o, none, error)) << error;
  o.surface = platform::Surface::Headless;
  o.width = width;
  o.height = height;
  return o;
}

std::string apiUnderTest() { return platform::apiName(contextUnderTest(1, 1).api); }

bool disabledUnderTest(const std::string& extension) {
  const auto d = contextUnderTest(1, 1).disabledExtensions;
  return std::find(d.begin(), d.end(), extension) != d.end();
}

bool floatOutputUnderTest() {
  return !(disabledUnderTest("EXT_color_buffer_float") && disabledUnderTest("EXT_color_buffer_half_float"));
}

namespace {
class CaptureApp final : public Engine {
 public:
  CaptureApp(EngineOptions o, const std::function<void(Scene&)>& build,
             const std::function<void(Engine&, int)>& afterFrame, Capture& out)
      : Engine(std::move(o)), build_(build), afterFrame_(afterFrame), out_(out) {}

 protected:
  void setup() override { build_(scene()); }
  void frameRendered() override {
    if (afterFrame_) afterFrame_(*this, int(frameCount()));
  }
  void clean() override {
    out_.image.width = context()->width();
    out_.image.height = context()->height();
    EXPECT_TRUE(context()->readOutput(out_.image.pixels));
    if (context()->hasFloatOutput()) EXPECT_TRUE(context()->readOutputFloat(out_.floatPixels));
    out_.stats = stats();
    out_.capabilitiesJson = context()->capabilities().toJson();
  }

 private:
  const std::function<void(Scene&)>& build_;
  const std::function<void(Engine&, int)>& afterFrame_;
  Capture& out_;
};
}  // namespace

EngineOptions optionsUnderTest(int width, int height, int frames) {
  EngineOptions o;
  o.context = contextUnderTest(width, height);
  o.maxFrames = frames;
  o.fixedDeltaTime = 1.0 / 60.0;
  return o;
}

Capture runHeadless(EngineOptions options, const std::function<void(Scene&)>& build,
                    const std::function<void(Engine&, int)>& afterFrame) {
  Capture capture;
  CaptureApp app(std::move(options), build, afterFrame, capture);
  capture.exitCode = app.run();
  capture.error = app.lastError();
  capture.shaderErrors = app.shaderErrors();
  return capture;
}

Capture renderHeadless(const std::function<void(Scene&)>& build, int width, int height,
                       int frames, platform::ContextOptions* options) {
  EngineOptions o = optionsUnderTest(width, height, frames);
  if (options) o.context = *options;
  return runHeadless(o, build);
}

::testing::AssertionResult matchesGolden(const Image& actual, const std::string& name,
                                         const ImageTolerance& tolerance) {
  namespace fs = std::filesystem;
  const std::string golden = std::string(TEARDROP_GOLDEN_DIR) + "/" + name + ".png";
  std::string error;
  if (const char* bless = std::getenv("TEARDROP_BLESS"); bless && std::string(bless) == "1") {
    if (!writePng(golden, actual, error)) return ::testing::AssertionFailure() << error;
    std::printf("blessed %s\n", golden.c_str());
    return ::testing::AssertionSuccess();
  }
  Image expected;
  if (!loadImage(golden, expected, error))
    return ::testing::AssertionFailure()
           << error << " (bless it on purpose with tools/bless-goldens.sh)";
  const ImageComparison cmp = compareImages(actual, expected, tolerance);
  if (cmp.passes(tolerance)) return ::testing::AssertionSuccess();
  const fs::path outDir = TEARDROP_TEST_OUTPUT_DIR;
  fs::create_directories(outDir);
  const std::string actualPath = (outDir / (name + ".actual.png")).string();
  const std::string diffPath = (outDir / (name + ".diff.png")).string();
  writePng(actualPath, actual, error);
  writePng(diffPath, diffImage(actual, expected, tolerance), error);
  return ::testing::AssertionFailure()
         << name << " differs from its golden: " << cmp.describe() << " (allowed "
         << tolerance.maxDifferingFraction * 100 << "% over " << tolerance.maxChannelDifference
         << "); actual " << actualPath << ", diff " << diffPath;
}

}  // namespace td::test
