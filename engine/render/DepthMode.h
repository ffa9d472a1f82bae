#pragma once
// How the scene's depth is stored (docs/depth.md): reversed-Z (clip depth in [0, 1] through
// clip control, the near plane at 1 and the far plane at 0, a 32-bit float depth buffer cleared
// to 0 and tested with GL_GREATER), whose float exponent follows the 1/z of perspective depth so
// that precision stays nearly constant relative to distance; or GL's standard [-1, 1] depth
// tested with GL_LESS. Auto: reversed where the context has clip control.
#include <string>

#include "platform/Capabilities.h"

namespace td {

enum class DepthMode { Auto, Reversed, Standard };
const char* depthModeName(DepthMode m);  // "auto", "reversed", "standard"
bool parseDepthMode(const std::string& name, DepthMode& out);

// The frame's depth: reversed or standard, and why (stats "depth"). `setting` Reversed without
// clip control falls back to standard and says so.
bool depthReversed(DepthMode setting, const platform::Capabilities& caps, std::string& reason);

}  // namespace td
