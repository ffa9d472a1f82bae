#include "DepthMode.h"

#include "core/NameTable.h"

namespace td {

namespace {
const NamedValue<DepthMode> kNames[] = {
    {DepthMode::Auto, "auto"}, {DepthMode::Reversed, "reversed"}, {DepthMode::Standard, "standard"}};
}

const char* depthModeName(DepthMode m) { return nameIn(kNames, m); }
bool parseDepthMode(const std::string& name, DepthMode& out) { return parseIn(kNames, name, out); }

bool depthReversed(DepthMode setting, const platform::Capabilities& caps, std::string& reason) {
  if (setting == DepthMode::Standard) return reason = "standard (the setting)", false;
  const std::string how = setting == DepthMode::Auto ? "auto" : "reversed (the setting)";
  if (!caps.clipControl.available) return reason = how + ", but no clip control (" + caps.clipControl.reason + "): standard", false;
  reason = how + ": clip control (" + caps.clipControl.reason + ")";
  return true;
}

}  // namespace td
