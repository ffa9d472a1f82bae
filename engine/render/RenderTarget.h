#pragma once

namespace td {

// Where a frame (or a pass) draws: a framebuffer and its size.
struct RenderTarget {
  unsigned framebuffer = 0;
  int width = 0, height = 0;
};

}  // namespace td
