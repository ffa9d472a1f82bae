#include "Progress.h"

#include <unistd.h>

#include <cstdio>
#include <cstring>

namespace td {

ProgressCallback terminalProgressBar(bool force) {
  if (!force && !isatty(STDERR_FILENO)) return {};
  return [](const ProgressEvent& e) {
    constexpr int kWidth = 30;
    const double f = e.fraction();
    const int filled = int(f * kWidth + 0.5);
    char bar[kWidth + 1];
    for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
    bar[kWidth] = '\0';
    const bool bytes = std::strcmp(e.unit, "bytes") == 0;
    const double scale = bytes ? 1.0 / (1024.0 * 1024.0) : 1.0;
    std::fprintf(stderr, "\r%-10s [%s] %3d%%  %.0f/%.0f %s   ", e.stage, bar, int(f * 100.0 + 0.5),
                 double(e.done) * scale, double(e.total) * scale, bytes ? "MiB" : e.unit);
    if (e.total && e.done >= e.total) std::fputc('\n', stderr);
    std::fflush(stderr);
  };
}

}  // namespace td
