// The measuring half of `teardrop report` (tools/report/report.py draws and writes the page):
//   build/native/bin/teardrop-report-bench --list
//   build/native/bin/teardrop-report-bench SECTION [--quick] [--api gl|gles] [--runs N]
//       [--frames N] [--size WxH] [--data DIR] --out FILE.json
// Each section measures one knob's settings for error against a reference and for cost, and
// names the engine's default among them (ReportSection.h; the contract: tools/report/README.md).
// Timed configurations run --runs times, interleaved, and report medians.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "ReportSection.h"
#include "core/Image.h"  // writeFileAtomic
#include "core/Log.h"

using namespace td;
using namespace td::report;

#include <map>

namespace td::report {

// Function-local: registrations run during static initialisation, in any file order.
std::map<std::string, SectionFunction>& registry() {
  static std::map<std::string, SectionFunction> sections;
  return sections;
}

bool registerSection(const char* name, SectionFunction measure) {
  registry()[name] = std::move(measure);
  return true;
}

}  // namespace td::report

namespace {

// The registered sections in report order.
std::vector<std::string> sectionNames() {
  std::vector<std::string> names;
  for (const char* n : kSectionOrder)
    if (registry().count(n)) names.push_back(n);
  return names;
}

int usage() {
  std::fprintf(stderr,
               "usage: teardrop-report-bench --list | SECTION [--quick] [--api gl|gles] [--runs N] "
               "[--frames N] [--size WxH] [--data DIR] --out FILE.json\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "--list") {
    for (const std::string& n : sectionNames()) std::printf("%s\n", n.c_str());
    return 0;
  }
  if (argc < 2) return usage();
  // Each section starts many contexts: their start-up banners would bury the warnings.
  if (!std::getenv("TEARDROP_LOG")) log::setLevel(log::Level::Warning);
  const std::string name = argv[1];
  RunSettings run;
  std::string out;
  bool runsGiven = false, framesGiven = false, sizeGiven = false;
  for (int i = 2; i < argc; ++i) {
    const std::string f = argv[i];
    const bool hasValue = i + 1 < argc;
    const std::string v = hasValue ? argv[i + 1] : "";
    if (f == "--quick") {
      run.quick = true;
      continue;
    }
    if (!hasValue) return usage();
    ++i;
    if (f == "--api") {
      const auto api = platform::parseApi(v);
      if (!api) return usage();
      run.api = *api;
    } else if (f == "--runs") run.runs = std::stoi(v), runsGiven = true;
    else if (f == "--frames") run.frames = std::stoi(v), framesGiven = true;
    else if (f == "--size") sizeGiven = std::sscanf(v.c_str(), "%dx%d", &run.width, &run.height) == 2;
    else if (f == "--data") run.dataDir = v;
    else if (f == "--out") out = v;
    else return usage();
  }
  if (out.empty()) return usage();
  if (run.quick) {
    if (!runsGiven) run.runs = 1;
    if (!framesGiven) run.frames = 3;
    if (!sizeGiven) run.width = 160, run.height = 90;
  }
  for (const std::string& known : sectionNames()) {
    if (name != known) continue;
    Section s;
    s.name = name;
    std::string error;
    if (!registry().at(name)(run, s, error)) {
      std::fprintf(stderr, "report section %s: %s\n", name.c_str(), error.c_str());
      return 1;
    }
    if (!writeFileAtomic(out, sectionToJson(s, run), error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
    return 0;
  }
  std::fprintf(stderr, "unknown section '%s' (--list names them)\n", name.c_str());
  return 2;
}
