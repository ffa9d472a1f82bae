#include "GenCityCommand.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "citygen/CityGenerator.h"

namespace td::cli {

namespace {

int usageError(const std::string& message) {
  std::fprintf(stderr,
               "teardrop gen-city: %s\n"
               "usage: teardrop gen-city --out DIR [--scale S] [--seed N] [--quiet]\n"
               "  --scale S  the town's area relative to Rungholt (default 1, at most %g)\n"
               "  --seed N   an unsigned 32-bit seed (default 1)\n"
               "  --quiet    no progress bar\n",
               message.c_str(), kMaxCityScale);
  return 2;
}

// Whole-string parses: "1.5x" or "" are errors, not 1.5 and 0.
bool parseNumber(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text.c_str(), &end);
  return errno == 0 && end == text.c_str() + text.size();
}

bool parseSeed(const std::string& text, uint32_t& out) {
  if (text.empty() || text[0] < '0' || text[0] > '9') return false;
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (errno != 0 || end != text.c_str() + text.size() || v > 0xFFFFFFFFull) return false;
  out = uint32_t(v);
  return true;
}

}  // namespace

int genCityCommand(const std::vector<std::string>& args) {
  CityOptions options;
  std::string out;
  bool quiet = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool hasValue = i + 1 < args.size();
    if (a == "-h" || a == "--help") {
      std::printf("usage: teardrop gen-city --out DIR [--scale S] [--seed N] [--quiet]\n");
      return 0;
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a == "--scale") {
      if (!hasValue) return usageError("--scale needs a value");
      const std::string& v = args[++i];
      if (!parseNumber(v, options.scale) || !std::isfinite(options.scale) || options.scale <= 0.0 ||
          options.scale > kMaxCityScale)
        return usageError("--scale wants a positive number up to " +
                          std::to_string(int(kMaxCityScale)) + ", not '" + v + "'");
    } else if (a == "--seed") {
      if (!hasValue) return usageError("--seed needs a value");
      const std::string& v = args[++i];
      if (!parseSeed(v, options.seed))
        return usageError("--seed wants an integer in [0, 4294967295], not '" + v + "'");
    } else if (a == "--out") {
      if (!hasValue) return usageError("--out needs a directory");
      out = args[++i];
      if (out.empty()) return usageError("--out needs a directory");
    } else {
      return usageError("unknown argument '" + a + "'");
    }
  }
  if (out.empty()) return usageError("--out DIR is required");

  CityStats stats;
  std::string error;
  if (!generateCity(options, out, &stats, error,
                    quiet ? ProgressCallback{} : terminalProgressBar())) {
    std::fprintf(stderr, "teardrop gen-city: %s\n", error.c_str());
    return 1;
  }
  const std::string obj = (std::filesystem::path(out) / "city.obj").string();
  std::printf("%s: %llu positions, %llu triangles (%llu quads), %.1f MB, %d x %d blocks, %.0f ms\n",
              obj.c_str(), (unsigned long long)stats.positions, (unsigned long long)stats.triangles,
              (unsigned long long)stats.faces, double(stats.objBytes) / 1e6, stats.widthBlocks,
              stats.depthBlocks, stats.milliseconds);
  return 0;
}

}  // namespace td::cli
