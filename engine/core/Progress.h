#pragma once
#include <cstdint>
#include <functional>
#include <string>

namespace td {

// How far a long job (loading, converting, generating) has come. `done`/`total` count the
// stage's own unit (`unit`: "bytes", "faces", ...); total 0 means unknown.
struct ProgressEvent {
  const char* stage = "";
  const char* unit = "bytes";
  uint64_t done = 0, total = 0;
  double fraction() const { return total ? double(done) / double(total) : 0.0; }
};

// Called from the working thread, at most a few hundred times per job (callers throttle), so
// a page can update a bar and a terminal can redraw a line without slowing the work down.
using ProgressCallback = std::function<void(const ProgressEvent&)>;

// Calls `callback` only when the fraction moved by at least 1% or the stage changed, so hot
// loops can report every item cheaply.
class ProgressThrottle {
 public:
  explicit ProgressThrottle(ProgressCallback callback) : callback_(std::move(callback)) {}
  bool active() const { return bool(callback_); }
  void report(const char* stage, uint64_t done, uint64_t total, const char* unit = "bytes") {
    if (!callback_) return;
    const uint64_t step = total / 100 + 1;
    if (stage == lastStage_ && done < lastDone_ + step && done != total) return;
    lastStage_ = stage;
    lastDone_ = done;
    callback_(ProgressEvent{stage, unit, done, total});
  }

 private:
  ProgressCallback callback_;
  const char* lastStage_ = nullptr;
  uint64_t lastDone_ = 0;
};

// A one-line terminal bar on stderr ("load  parse  [#####.....]  45%  120/263 MB"), redrawn in
// place; prints nothing when stderr is not a terminal unless `force` is set.
ProgressCallback terminalProgressBar(bool force = false);

}  // namespace td
