#include <emscripten.h>

#include "MainLoop.h"

namespace td::platform {

namespace {
struct Loop {
  std::function<bool()> frame;
  std::function<void()> onExit;
};
Loop* current = nullptr;

void tick() {
  if (!current->frame()) {
    emscripten_cancel_main_loop();
    Loop* done = current;
    current = nullptr;
    done->onExit();
    delete done;
  }
}
}  // namespace

void runMainLoop(std::function<bool()> frame, std::function<void()> onExit) {
  current = new Loop{std::move(frame), std::move(onExit)};
  // fps 0 = requestAnimationFrame; no simulated infinite loop, so the caller's stack unwinds
  // normally and objects it owns must outlive the loop (the engine is heap-allocated on web).
  emscripten_set_main_loop(tick, 0, 0);
}

}  // namespace td::platform
