#include "MainLoop.h"

namespace td::platform {

void runMainLoop(std::function<bool()> frame, std::function<void()> onExit) {
  while (frame()) {
  }
  onExit();
}

}  // namespace td::platform
