#pragma once
#include <string>
#include <vector>

#include "FrameStats.h"
#include "platform/Capabilities.h"

namespace td {

// Times each pass of a frame: with GL_TIME_ELAPSED queries where the context has them (the
// result of a frame arrives a frame or more later, so reading it never stalls the pipeline),
// with the CPU clock otherwise (submission time, which on a real GPU is not the GPU's time).
class PassTimer {
 public:
  explicit PassTimer(const platform::Capabilities& caps);
  ~PassTimer();
  PassTimer(const PassTimer&) = delete;
  PassTimer& operator=(const PassTimer&) = delete;

  void beginFrame();
  void begin(const std::string& pass);
  void end();
  // The most recent complete timings: the GPU's when available, else this frame's CPU times.
  std::vector<PassTime> latest();

 private:
  struct Query {
    std::string pass;
    unsigned id = 0;
    uint64_t frame = 0;
  };
  bool gpu_;
  bool hasDisjointFlag_;  // GL_GPU_DISJOINT_EXT exists (EXT_disjoint_timer_query, ES only)
  bool probed_ = false;   // the first query was checked for errors
  uint64_t frame_ = 0;
  std::vector<Query> pending_;
  std::vector<unsigned> free_;
  std::vector<PassTime> cpu_, gpuLatest_;
  uint64_t gpuLatestFrame_ = 0;
  std::string current_;
  int64_t startNs_ = 0;
  unsigned active_ = 0;
};

}  // namespace td
