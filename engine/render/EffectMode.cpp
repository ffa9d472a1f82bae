#include "EffectMode.h"

namespace td {

const char* effectModeName(EffectMode m) {
  switch (m) {
    case EffectMode::Auto: return "auto";
    case EffectMode::On: return "on";
    case EffectMode::Off: return "off";
  }
  return "auto";
}

bool parseEffectMode(const std::string& name, EffectMode& out) {
  for (EffectMode m : {EffectMode::Auto, EffectMode::On, EffectMode::Off})
    if (name == effectModeName(m)) {
      out = m;
      return true;
    }
  return false;
}

}  // namespace td
