#include "ReportRender.h"

#include <algorithm>

namespace td::report {
namespace {

class JobApp final : public Engine {
 public:
  JobApp(EngineOptions o, RenderJob& job, RenderResult& out)
      : Engine(std::move(o)), job_(job), out_(out) {}

 protected:
  void setup() override {
    std::string error;
    if (!job_.build(*this, error)) fail(error);
  }
  void update() override {
    if (job_.beforeFrame) job_.beforeFrame(*this, int(frameCount()));
  }
  void frameRendered() override {
    if (job_.afterFrame) job_.afterFrame(*this, int(frameCount()));
  }
  void clean() override {
    platform::Context* c = context();
    if (!c) return;
    if (c->hasFloatOutput()) {
      c->readOutputFloat(out_.floats);
    } else {
      out_.picture.width = c->width();
      out_.picture.height = c->height();
      c->readOutput(out_.picture.pixels);
    }
  }

 private:
  RenderJob& job_;
  RenderResult& out_;
};

}  // namespace

bool renderJob(const RunSettings& run, RenderJob job, int frames, RenderResult& out,
               std::string& error) {
  EngineOptions o = job.options;
  o.context.surface = platform::Surface::Headless;
  o.context.api = run.api;
  o.context.width = job.width > 0 ? job.width : run.width;
  o.context.height = job.height > 0 ? job.height : run.height;
  o.maxFrames = frames + kWarmupFrames;
  o.fixedDeltaTime = 1.0 / 60.0;
  o.finishEachFrame = true;
  o.hotReloadShaders = false;
  out = RenderResult{};
  JobApp app(o, job, out);
  if (app.run() != 0) {
    error = app.lastError().empty() ? "the render failed" : app.lastError();
    return false;
  }
  const std::vector<double>& ms = app.stats().frameMs;
  out.frameMs.assign(ms.begin() + std::min<size_t>(ms.size(), kWarmupFrames), ms.end());
  out.last = app.stats().lastFrame;
  return true;
}

bool interleave(int rounds, size_t cases, const std::function<bool(size_t c, int round)>& measure) {
  for (int r = 0; r < rounds; ++r)
    for (size_t i = 0; i < cases; ++i)
      if (!measure((i + size_t(r)) % cases, r)) return false;
  return true;
}

double passMs(const std::vector<RenderResult>& runs, const std::string& pass) {
  std::vector<double> v;
  for (const RenderResult& r : runs)
    for (const PassTime& t : r.last.passTimes)
      if (t.pass == pass) v.push_back(t.ms);
  return v.empty() ? 0.0 : median(v);
}

double frameMs(const std::vector<RenderResult>& runs) {
  std::vector<double> v;
  for (const RenderResult& r : runs)
    if (!r.frameMs.empty()) v.push_back(median(r.frameMs));
  return v.empty() ? 0.0 : median(v);
}

}  // namespace td::report
