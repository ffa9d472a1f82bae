// The native `teardrop` program: headless rendering, an interactive window, context info.
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "RenderOptions.h"
#include "core/Image.h"
#include "core/Log.h"

namespace {

using namespace td;

// Renders N frames headless, then writes the last one as PNG and the statistics as JSON.
class RenderApp final : public Engine {
 public:
  explicit RenderApp(cli::RenderOptions o) : Engine(o.engine), opts_(std::move(o)) {
    options().context.surface = platform::Surface::Headless;
    // Deterministic time: frame N shows the same image on every machine and run.
    options().fixedDeltaTime = 1.0 / 60.0;
    options().finishEachFrame = true;
  }

 protected:
  void setup() override {
    std::string error;
    if (!cli::buildRequestedScene(opts_, scene(), loadJson_, error)) fail(error);
  }

  void clean() override {
    if (failed()) return;
    std::string error;
    Image image;
    image.width = context()->width();
    image.height = context()->height();
    if (!context()->readOutput(image.pixels)) return fail("reading the rendered image failed");
    if (image.width > 0 && image.height > 0) {
      if (!writePng(opts_.out, image, error)) return fail(error);
      log::info() << "wrote " << opts_.out << " (" << image.width << "x" << image.height << ")";
    } else {
      log::warning() << "the target is " << image.width << "x" << image.height
                     << ": nothing to write to " << opts_.out;
    }
    if (!opts_.stats.empty()) {
      RunStats s = stats();
      s.scene = opts_.model.empty() ? opts_.scene : opts_.model;
      std::string json = s.toJson();
      if (!loadJson_.empty()) json.insert(json.size() - 1, ",\"load\":" + loadJson_);
      if (!writeFileAtomic(opts_.stats, json + "\n", error)) return fail(error);
      log::info() << "wrote " << opts_.stats;
    }
  }

 private:
  cli::RenderOptions opts_;
  std::string loadJson_;
};

// The same scene in a GLFW window until Escape or close.
class ViewApp final : public Engine {
 public:
  explicit ViewApp(cli::RenderOptions o) : Engine(o.engine), opts_(std::move(o)) {
    options().context.surface = platform::Surface::Window;
    options().maxFrames = 0;
  }

 protected:
  void setup() override {
    std::string error, loadJson;
    if (!cli::buildRequestedScene(opts_, scene(), loadJson, error)) fail(error);
  }

 private:
  cli::RenderOptions opts_;
};

int usage(FILE* to) {
  std::fputs(
      "usage: teardrop COMMAND [options]\n"
      "  render   render headless to PNG (+ --stats JSON)\n"
      "  view     open the scene in a window (Escape quits)\n"
      "  info     print the context's capabilities as JSON\n"
      "options: --scene NAME|FILE.obj  --model FILE.obj  --camera ex,ey,ez,tx,ty,tz\n"
      "         --api gl|gles  --disable-extensions A,B  --renderer forward\n"
      "         --size WxH  --frames N  --out FILE.png  --stats FILE.json\n",
      to);
  return to == stdout ? 0 : 2;
}

// Prints the capabilities of a headless context.
class InfoApp final : public Engine {
 public:
  explicit InfoApp(EngineOptions o) : Engine(std::move(o)) {
    options().context.surface = platform::Surface::Headless;
    options().maxFrames = 1;
  }

 protected:
  void clean() override { std::printf("%s\n", context()->capabilities().toJson().c_str()); }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage(stderr);
  const std::string command = argv[1];
  if (command == "-h" || command == "--help" || command == "help") return usage(stdout);
  std::vector<std::string> args(argv + 2, argv + argc);
  cli::RenderOptions options;
  std::string error;
  if (command != "render" && command != "view" && command != "info") {
    log::error() << "unknown command '" << command << "'";
    return usage(stderr);
  }
  if (!cli::parseRenderOptions(args, options, error)) {
    log::error() << command << ": " << error;
    return 2;
  }
  if (command == "render") return RenderApp(options).run();
  if (command == "view") return ViewApp(options).run();
  return InfoApp(options.engine).run();
}
