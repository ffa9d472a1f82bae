#pragma once
#include <string>

#include "platform/Capabilities.h"

namespace td {

// The context's capabilities as one JSON object (frame statistics' "capabilities",
// `teardrop info`), written from platform's limit, feature and format tables.
std::string capabilitiesJson(const platform::Capabilities& caps);

}  // namespace td
