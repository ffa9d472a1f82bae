// The native `teardrop` program: headless rendering, an interactive window, context info.
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <filesystem>

#include "RenderOptionTable.h"
#include "render/CapabilitiesJson.h"
#include "ConvertCommand.h"
#include "GenCityCommand.h"
#include "RenderOptions.h"
#include "core/Image.h"
#include "core/ImageCompare.h"
#include "core/Log.h"
#include "scene/Camera.h"
#include "scene/FPSController.h"

namespace {

using namespace td;

void ensureParentDirectory(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ignored;  // a failure shows up, with its cause, when the file is written
  if (!parent.empty()) std::filesystem::create_directories(parent, ignored);
}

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
    if (!cli::buildRequestedScene(opts_, scene(), loadJson_, error, this)) fail(error);
  }

  void clean() override {
    if (failed()) return;
    std::string error;
    Image image;
    image.width = context()->width();
    image.height = context()->height();
    if (!context()->readOutput(image.pixels)) return fail("reading the rendered image failed");
    if (image.width > 0 && image.height > 0) {
      ensureParentDirectory(opts_.out);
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
      ensureParentDirectory(opts_.stats);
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
    // Until the window closes; --frames N stops after N (scripted checks, the Xvfb test).
    options().maxFrames = opts_.framesGiven ? opts_.frames : 0;
  }

 protected:
  void setup() override {
    std::string error, loadJson;
    if (!cli::buildRequestedScene(opts_, scene(), loadJson, error, this)) {
      fail(error);
      return;
    }
    // Walk the scene from where it was framed: the controller starts from the camera's view.
    if (Camera* camera = scene().currentCamera()) {
      camera->owner().addComponent<FPSController>(input());
      log::info() << "controls: click to look, WASD move, Space/C up/down, Shift run, "
                     "Esc release (Esc again quits)";
    }
  }
  void clean() override {
    if (failed() || opts_.stats.empty()) return;
    std::string error;
    RunStats s = stats();
    s.scene = opts_.model.empty() ? opts_.scene : opts_.model;
    ensureParentDirectory(opts_.stats);
    if (!writeFileAtomic(opts_.stats, s.toJson() + "\n", error)) return fail(error);
    log::info() << "wrote " << opts_.stats;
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
      "  compare  A.png B.png [--max-channel N] [--max-fraction F]: exit 0 when they match\n"
      "  convert  IN.obj OUT.tdmesh [--compact]: write the binary mesh cache\n"
      "  gen-city --scale S --out DIR [--seed N] [--quiet]: write the generated city (OBJ+MTL+PNG)\n"
      "options: --scene NAME|FILE.obj|FILE.gltf|FILE.glb|FILE.json  --model FILE.obj|FILE.tdmesh|FILE.gltf|FILE.glb  --camera ex,ey,ez,tx,ty,tz\n"
      "         --compact (quantised vertices)  --cache off|read|write (the .tdmesh beside an OBJ)\n"
      "         --allow-outside-paths (a model's files may lie outside its folder)\n"
      "         --input-limit NAME=VALUE (raise a bound on input files: docs/limits.md)\n"
      "         --api gl|gles  --disable-extensions A,B\n"
      "         --size WxH  --frames N  --out FILE.png  --stats FILE.json  --overlay\n"
      "render settings (in the browser, create()'s options of the same names in camelCase):\n",
      to);
  for (const RenderOption& r : renderOptionTable())
    std::fprintf(to, "  --%-22s %s: %s\n", r.name, r.expected.c_str(), r.help);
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
  void clean() override { std::printf("%s\n", capabilitiesJson(context()->capabilities()).c_str()); }
};

}  // namespace

// `compare A B`: the golden-image rule (ImageCompare) on two files, for scripts and CI.
int compareCommand(const std::vector<std::string>& args) {
  std::vector<std::string> files;
  ImageTolerance tolerance{0, 0.0};
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--max-channel" && i + 1 < args.size()) tolerance.maxChannelDifference = std::stoi(args[++i]);
    else if (args[i] == "--max-fraction" && i + 1 < args.size()) tolerance.maxDifferingFraction = std::stod(args[++i]);
    else files.push_back(args[i]);
  }
  if (files.size() != 2) {
    log::error() << "compare: expected two PNG files";
    return 2;
  }
  Image a, b;
  std::string error;
  if (!loadImage(files[0], a, error) || !loadImage(files[1], b, error)) {
    log::error() << "compare: " << error;
    return 2;
  }
  const ImageComparison cmp = compareImages(a, b, tolerance);
  std::printf("%s vs %s: %s\n", files[0].c_str(), files[1].c_str(), cmp.describe().c_str());
  return cmp.passes(tolerance) ? 0 : 1;
}

int main(int argc, char** argv) {
  if (argc < 2) return usage(stderr);
  const std::string command = argv[1];
  if (command == "-h" || command == "--help" || command == "help") return usage(stdout);
  if (command == "compare") return compareCommand({argv + 2, argv + argc});
  if (command == "gen-city") return cli::genCityCommand({argv + 2, argv + argc});
  if (command == "convert") return cli::convertCommand({argv + 2, argv + argc});
  std::vector<std::string> args(argv + 2, argv + argc);
  for (const auto& a : args)
    if (a == "-h" || a == "--help") return usage(stdout);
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
