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
    out_.capabilities = context()->capabilities();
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

// One golden serves every context: goldens/NAME.png, rendered through GL 4.2 core. A context
// whose picture differs from it beyond the tolerance has its own, goldens/NAME_API.png, which
// bless writes only then (and removes when the pictures agree again). So each context is
// held to its tolerance against the shared picture, and GL and GLES cannot drift apart by
// more than twice it without a test failing or a second golden showing up in review.
::testing::AssertionResult matchesGolden(const Image& actual, const std::string& name,
                                         const ImageTolerance& tolerance) {
  namespace fs = std::filesystem;
  const std::string api = apiUnderTest();
  const std::string dir = TEARDROP_GOLDEN_DIR;
  const std::string shared = dir + "/" + name + ".png";
  const std::string own = dir + "/" + name + "_" + api + ".png";
  std::string error;
  if (const char* bless = std::getenv("TEARDROP_BLESS"); bless && std::string(bless) == "1") {
    std::error_code ignored;
    if (api == "gl") {  // the reference context writes the shared golden
      if (!writePng(shared, actual, error)) return ::testing::AssertionFailure() << error;
      fs::remove(own, ignored);
      std::printf("blessed %s\n", shared.c_str());
      return ::testing::AssertionSuccess();
    }
    Image reference;
    if (!loadImage(shared, reference, error))
      return ::testing::AssertionFailure()
             << error << " (bless renders the gl context first: ./teardrop bless)";
    if (compareImages(actual, reference, tolerance).passes(tolerance)) {
      fs::remove(own, ignored);
      return ::testing::AssertionSuccess();
    }
    if (!writePng(own, actual, error)) return ::testing::AssertionFailure() << error;
    std::printf("blessed %s (differs from %s beyond the tolerance)\n", own.c_str(), shared.c_str());
    return ::testing::AssertionSuccess();
  }
  const std::string golden = fs::exists(own) ? own : shared;
  Image expected;
  if (!loadImage(golden, expected, error))
    return ::testing::AssertionFailure()
           << error << " (bless it on purpose with ./teardrop bless)";
  const ImageComparison cmp = compareImages(actual, expected, tolerance);
  if (cmp.passes(tolerance)) return ::testing::AssertionSuccess();
  const fs::path outDir = TEARDROP_TEST_OUTPUT_DIR;
  fs::create_directories(outDir);
  const std::string tag = name + "_" + api;
  const std::string actualPath = (outDir / (tag + ".actual.png")).string();
  const std::string diffPath = (outDir / (tag + ".diff.png")).string();
  writePng(actualPath, actual, error);
  writePng(diffPath, diffImage(actual, expected, tolerance), error);
  return ::testing::AssertionFailure()
         << name << " (" << api << ") differs from " << golden << ": " << cmp.describe()
         << " (allowed " << tolerance.maxDifferingFraction * 100 << "% over "
         << tolerance.maxChannelDifference << "); actual " << actualPath << ", diff " << diffPath;
}

}  // namespace td::test
