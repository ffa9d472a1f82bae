#pragma once
#include <functional>

namespace td::platform {

// Runs `frame` until it returns false, then `onExit`. Natively a plain loop; in the browser
// each frame is a requestAnimationFrame callback, so this returns before the loop ends.
void runMainLoop(std::function<bool()> frame, std::function<void()> onExit);

}  // namespace td::platform
