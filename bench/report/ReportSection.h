#pragma once
// One section of `teardrop report`: a knob's settings, each measured for its error against a
// reference and its cost. The measuring program (teardrop-report-bench) writes a section as
// JSON; tools/report/report.py draws it, finds the Pareto front and the knee, and writes the
// page. The JSON contract is documented in tools/report/README.md.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "platform/Api.h"

namespace td::report {

// How a run is sized: --quick is the test suite's (small pictures, few frames, few points);
// the full run writes docs/report/.
struct RunSettings {
  bool quick = false;
  platform::Api api = platform::Api::GL;
  int runs = 5;          // interleaved repetitions of every timed configuration
  int frames = 20;       // timed frames per run (after kWarmupFrames)
  int width = 640, height = 360;
  std::string dataDir;   // where generated inputs (the city) are kept between runs
};
inline constexpr int kWarmupFrames = 3;  // shader compiles and uploads; never timed

struct Point {
  std::string label;
  std::vector<std::pair<std::string, double>> params;
  std::vector<std::pair<std::string, std::string>> textParams;
  std::vector<std::pair<std::string, double>> error;  // metric name -> value
  double ms = 0;  // the cost: a median over runs, as stated by the section's cost text
};

// A line plot beside the main error-vs-cost plot (error against distance, a distribution).
struct Curve {
  std::string title, xLabel, yLabel;
  bool logX = false, logY = false;
  struct Series {
    std::string name;
    std::vector<double> x, y;
  };
  std::vector<Series> series;
};

// "Error must not grow with this parameter" among the points that share every other
// parameter: checked by the quick test (never on timings).
struct Check {
  std::string param, metric;
  double slack = 0;  // allowed growth, absolute (noise in what is measured)
};

struct Knee {
  std::string kind = "relative";  // "relative": within tolerance of the best; "absolute"
  double tolerance = 0.1, floor = 0, bound = 0;
  // Other metrics a knee must keep within these bounds (points over them are left out).
  std::vector<std::pair<std::string, double>> limits;
};

struct Section {
  std::string name, title, question;
  std::string workload;  // scenes, cameras, sizes
  std::string cost;      // what `ms` is and how it was timed
  std::string metric;    // the primary error metric: the plot's y and the knee's
  std::string metricText;
  Knee knee;
  std::string defaultLabel;   // the point the engine ships
  std::string defaultReason;  // why, where the default is not the knee on purpose
  std::vector<Point> points;
  std::vector<Curve> curves;
  std::vector<Check> checks;
  std::vector<std::string> notes;
  std::string skipped;  // non-empty: the section could not be measured here, and why
};

using SectionFunction = std::function<bool(const RunSettings&, Section&, std::string& error)>;

// Each section's file registers its function under its name at start-up:
//   static const bool registered = registerSection("srgb", measureSrgb);
// The report's order is kSectionOrder; a registered name missing from it is an error.
bool registerSection(const char* name, SectionFunction measure);
inline constexpr const char* kSectionOrder[] = {"ao",     "aoskip",    "gbuffer", "depth",     "mesh",
                                                "srgb",   "occlusion", "lights",  "filtering", "shadows", "aa"};

std::string sectionToJson(const Section& s, const RunSettings& run);

}  // namespace td::report
