// srgb: the output encode's fast curve (three square roots) against the exact pow() curve.
// Error: computed here in double precision from the same constants as td_outputColor
// (shaders_es/common.glsl), over a dense sweep of [0, 1] and per 8-bit output; and on the GPU,
// the share of 8-bit channels of a rendered scene that the two curves make differ.
// Cost: the materials scene's forward frame at the run's size, both curves interleaved.
#include <algorithm>
#include <cmath>

#include "ReportRender.h"
#include "builders/BuiltinScenes.h"

namespace td::report {
namespace {

double exactCurve(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055; }

// td_outputColor's default branch (shaders_es/common.glsl), constant for constant.
double fastCurve(double c) {
  if (c <= 0.0031308) return 12.92 * c;
  const double s1 = std::sqrt(c), s2 = std::sqrt(s1), s3 = std::sqrt(s2);
  return 0.662002687 * s1 + 0.684122060 * s2 - 0.323583601 * s3 - 0.0225411470 * c;
}

int to8(double v) { return int(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

bool measureSrgb(const RunSettings& run, Section& s, std::string& error) {
  s.title = "sRGB output encode";
  s.question = "How far is the default three-square-root curve from the exact sRGB curve, and what does it save?";
  s.workload = "error: 2,000,001 evenly spaced linear values in [0, 1] (double precision, the shader's "
               "constants); GPU check and cost: the materials scene, forward, " +
               std::to_string(run.width) + "x" + std::to_string(run.height);
  s.cost = "median frame time (glFinish each frame) over interleaved runs, ms";
  s.metric = "max";
  s.metricText = "largest |fast - exact| over [0, 1], in 8-bit steps (1/255)";
  // The fast curve is acceptable while it can never move a rounded 8-bit output by more than
  // one step: at most half a step from the exact curve.
  s.knee.kind = "absolute";
  s.knee.bound = 0.5;
  s.defaultLabel = "fast";
  s.defaultReason = "the fast curve is for fragment-bound browser frames: in SwiftShader pow() costs an "
                    "exp2 and a log2 per channel, which llvmpipe vectorises away; the materials scene "
                    "measured here (natively and in the webgl2 points) spends little of its frame on the "
                    "encode, the city's street view in the browser more (docs/srgb.md has that "
                    "measurement and its command)";

  const int samples = 2000000;
  double worst = 0;
  long differing = 0;
  int worst8 = 0;
  std::vector<double> perCodeWorst(256, 0.0), perCodeInputs(256, 0.0), perCodeDiffering(256, 0.0);
  Curve sweep{"fast - exact over the input range", "linear input", "fast - exact (8-bit steps)", true, false, {}};
  Curve::Series diff{"fast - exact", {}, {}};
  for (int i = 0; i <= samples; ++i) {
    const double c = double(i) / samples;
    const double e = exactCurve(c), f = fastCurve(c);
    const double d = (f - e) * 255.0;
    worst = std::max(worst, std::abs(d));
    const int a = to8(e), b = to8(f);
    differing += a != b;
    worst8 = std::max(worst8, std::abs(a - b));
    perCodeInputs[a] += 1;
    perCodeDiffering[a] += a != b;
    perCodeWorst[a] = std::max(perCodeWorst[a], std::abs(d));
    if (i % 2000 == 0 && c > 0) diff.x.push_back(c), diff.y.push_back(d);
  }
  sweep.series.push_back(diff);
  Curve codes{"per 8-bit output of the exact curve", "8-bit output", "share of its inputs the fast curve rounds elsewhere", false, false, {}};
  Curve::Series share{"share differing", {}, {}};
  for (int k = 0; k < 256; ++k)
    if (perCodeInputs[k] > 0) share.x.push_back(k), share.y.push_back(perCodeDiffering[k] / perCodeInputs[k]);
  codes.series.push_back(share);
  s.curves = {sweep, codes};

  // Both curves on the GPU, interleaved run by run (case 1 is the exact curve).
  std::vector<RenderResult> fast, exact;
  if (!interleave(run.runs, 2, [&](size_t c, int) {
        const bool isExact = c == 1;
        RenderJob job;
        job.options.renderPath = RenderPath::Forward;
        job.options.exactSrgb = isExact;
        job.build = [](Engine& e, std::string& err) { return buildBuiltinScene("materials", e.scene(), err); };
        RenderResult res;
        if (!renderJob(run, job, run.frames, res, error)) return false;
        (isExact ? exact : fast).push_back(std::move(res));
        return true;
      }))
    return false;
  const std::vector<uint8_t>& a = fast.back().picture.pixels;
  const std::vector<uint8_t>& b = exact.back().picture.pixels;
  long gpuDiffering = 0, channels = 0;
  int gpuWorst = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (i % 4 == 3) continue;  // alpha
    ++channels;
    gpuDiffering += a[i] != b[i];
    gpuWorst = std::max(gpuWorst, std::abs(int(a[i]) - int(b[i])));
  }
  Point pf{"fast", {}, {{"curve", "fast"}},
           {{"max", worst},
            {"differing_8bit", double(differing) / (samples + 1)},
            {"max_8bit", double(worst8)},
            {"gpu_differing", channels ? double(gpuDiffering) / channels : 0.0},
            {"gpu_max_8bit", double(gpuWorst)}},
           frameMs(fast)};
  Point pe{"exact", {}, {{"curve", "exact"}},
           {{"max", 0.0}, {"differing_8bit", 0.0}, {"max_8bit", 0.0}, {"gpu_differing", 0.0}, {"gpu_max_8bit", 0.0}},
           frameMs(exact)};
  s.points = {pf, pe};
  s.notes.push_back("llvmpipe evaluates pow() in vector code; in SwiftShader (the browser here) pow costs "
                    "exp2 and log2 per channel, which the fast curve avoids. This section times only the "
                    "native context.");
  return true;
}

const bool registered = registerSection("srgb", measureSrgb);

}  // namespace
}  // namespace td::report
