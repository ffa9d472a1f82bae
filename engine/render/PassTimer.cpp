#include "PassTimer.h"

#include "core/Clock.h"

#include "core/Log.h"
#include "platform/gl.h"


namespace td {

PassTimer::PassTimer(const platform::Capabilities& caps)
    : gpu_(caps.gpuTimerQuery.available), hasDisjointFlag_(caps.isEs()) {}

PassTimer::~PassTimer() {
  for (const Query& q : pending_) glDeleteQueries(1, &q.id);
  if (!free_.empty()) glDeleteQueries(GLsizei(free_.size()), free_.data());
}

void PassTimer::beginFrame() {
  ++frame_;
  cpu_.clear();
}

void PassTimer::begin(const std::string& pass) {
  current_ = pass;
  startNs_ = monotonicNs();
  if (!gpu_) return;
  unsigned id = 0;
  if (free_.empty()) {
    glGenQueries(1, &id);
  } else {
    id = free_.back();
    free_.pop_back();
  }
  if (probed_) {
    glBeginQuery(GL_TIME_ELAPSED, id);
    active_ = id;
    return;
  }
  // The first query finds out whether the context really takes them; after that, no error
  // checks (each is a round trip to the GPU process in a browser).
  probed_ = true;
  while (glGetError() != GL_NO_ERROR) {
  }
  glBeginQuery(GL_TIME_ELAPSED, id);
  if (glGetError() != GL_NO_ERROR) {
    // Advertised but refused (a browser that did not enable the extension): CPU from now on.
    log::warning() << "GPU timer queries refused; timing passes on the CPU";
    glDeleteQueries(1, &id);
    gpu_ = false;
    return;
  }
  active_ = id;
}

void PassTimer::end() {
  cpu_.push_back({current_, double(monotonicNs() - startNs_) * 1e-6, false});
  if (!active_) return;
  glEndQuery(GL_TIME_ELAPSED);
  pending_.push_back({current_, active_, frame_});
  active_ = 0;
}

std::vector<PassTime> PassTimer::latest() {
  if (!gpu_) return cpu_;
  // Collect every frame whose queries have all completed, oldest first.
  GLint disjoint = 0;  // desktop GL has no disjoint flag; the ES/WebGL extensions do
  if (hasDisjointFlag_) glGetIntegerv(GL_GPU_DISJOINT_EXT, &disjoint);
  while (!pending_.empty()) {
    const uint64_t frame = pending_.front().frame;
    size_t n = 0;
    bool ready = true;
    while (n < pending_.size() && pending_[n].frame == frame) {
      GLuint available = 0;
      glGetQueryObjectuiv(pending_[n].id, GL_QUERY_RESULT_AVAILABLE, &available);
      ready = ready && available;
      ++n;
    }
    if (!ready) break;
    std::vector<PassTime> times;
    bool saturated = false;
    for (size_t i = 0; i < n; ++i) {
      // 32 bits of nanoseconds (GLES 3.0 has no 64-bit read): 4.29 s, far beyond any pass. The
      // read clamps a larger value to the maximum, and llvmpipe returns such values for some
      // passes (its shadow pass read 4294.97 ms in a 0.4 s frame): that frame's GPU times
      // are not kept, so they never reach the statistics as a figure.
      GLuint ns = 0;
      glGetQueryObjectuiv(pending_[i].id, GL_QUERY_RESULT, &ns);
      saturated = saturated || ns == 0xffffffffu;
      times.push_back({pending_[i].pass, double(ns) * 1e-6, true});
      free_.push_back(pending_[i].id);
    }
    pending_.erase(pending_.begin(), pending_.begin() + long(n));
    if (!disjoint && !saturated) {
      gpuLatest_ = std::move(times);
      gpuLatestFrame_ = frame;
    }
  }
  return gpuLatest_.empty() ? cpu_ : gpuLatest_;
}

}  // namespace td
