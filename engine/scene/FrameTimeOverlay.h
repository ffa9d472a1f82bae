#pragma once
#include <array>
#include <string>

#include "Script.h"

namespace td {

// Keeps its object's GuiText showing the frame time and rate, averaged over the last 30
// frames (a single frame is too noisy to read). Adds the GuiText if the object has none.
class FrameTimeOverlay final : public Script {
 public:
  using Script::Script;
  void setup() override;
  void update() override;
  // "16.7 ms  60 fps" for an average of `seconds` per frame.
  static std::string format(double seconds);

 private:
  std::array<double, 30> history_{};
  size_t filled_ = 0, next_ = 0;
};

}  // namespace td
