#pragma once
#include <string>
#include <vector>

namespace td {

struct EngineOptions;

// The render settings every front end offers, one row each: the native CLI reads them as
// `--NAME VALUE`, the web core as the same arguments, and the JS create() as the option
// `camelCase(NAME)` (web/teardrop.js turns aoSkipSteps into --ao-skip-steps). A setting added
// here is offered, validated and documented (`teardrop --help`, README) everywhere at once.
struct RenderOption {
  const char* name;      // "ao-skip-steps"
  std::string expected;  // what a value may be, for help and errors: "auto, on or off"
  const char* help;      // one line
  // Parses `value` into `o`; false when the value is not one `expected` allows.
  bool (*apply)(const std::string& value, EngineOptions& o);
};

const std::vector<RenderOption>& renderOptionTable();
const RenderOption* findRenderOption(const std::string& name);  // name without the dashes

// Applies the render setting `name` (without dashes). False with `error` ("--NAME VALUE:
// expected ...") for a bad value; false with `error` empty when `name` is not a render setting.
bool applyRenderOption(const std::string& name, const std::string& value, EngineOptions& o, std::string& error);

}  // namespace td
