#pragma once
#include "platform/TextureFormat.h"

namespace td {

// Where a frame (or a pass) draws: a framebuffer, its size and the format of its depth buffer
// (the depth mode's statistics name it).
struct RenderTarget {
  unsigned framebuffer = 0;
  int width = 0, height = 0;
  platform::TextureFormat depthFormat = platform::TextureFormat::Depth24;
};

}  // namespace td
