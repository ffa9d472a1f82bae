#include "FrameTimeOverlay.h"

#include <cstdio>

#include "GameObject.h"
#include "GuiText.h"

namespace td {

void FrameTimeOverlay::setup() {
  if (!owner().getComponent<GuiText>()) owner().addComponent<GuiText>();
}

std::string FrameTimeOverlay::format(double seconds) {
  char buf[64];
  if (!(seconds > 0.0)) return "-- ms  -- fps";
  std::snprintf(buf, sizeof buf, "%.1f ms  %.0f fps", seconds * 1000.0, 1.0 / seconds);
  return buf;
}

void FrameTimeOverlay::update() {
  const double dt = deltaTime();
  if (dt > 0.0) {
    history_[next_] = dt;
    next_ = (next_ + 1) % history_.size();
    if (filled_ < history_.size()) ++filled_;
  }
  double sum = 0.0;
  for (size_t i = 0; i < filled_; ++i) sum += history_[i];
  if (GuiText* t = owner().getComponent<GuiText>()) t->text = format(filled_ ? sum / double(filled_) : 0.0);
}

}  // namespace td
