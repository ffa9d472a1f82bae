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
  const char* alias = nullptr;  // an older spelling still read ("renderer" for "path")
};

const std::vector<RenderOption>& renderOptionTable();
const RenderOption* findRenderOption(const std::string& name);  // name (or alias) without the dashes

// Applies the render setting `name` (without dashes). False with `error` ("--NAME VALUE:
// expected ...") for a bad value; false with `error` empty when `name` is not a render setting.
bool applyRenderOption(const std::string& name, const std::string& value, EngineOptions& o, std::string& error);

// Render settings from another source than the command line, such as a scene file's
// "renderer" block: table rows and their values, in the order given, each with where it came
// from for messages ("renderer.ssao.radius"). Unset rows keep what the caller chose.
struct RenderOverlay {
  struct Entry {
    std::string option;  // a table row's name: "ao-radius"
    std::string value;   // as on the command line: "1.5"
    std::string where;
  };
  std::vector<Entry> entries;
  bool empty() const { return entries.empty(); }
  // The last value given for `option`, or null.
  const std::string* value(const std::string& option) const;
  void set(const std::string& option, const std::string& value, const std::string& where);
};

// Merges an overlay into `o` through the table: the one place settings from a file meet the
// engine's. False with `error` ("WHERE: --NAME VALUE: expected ...") leaves `o` unchanged.
bool applyRenderOverlay(const RenderOverlay& overlay, EngineOptions& o, std::string& error);

}  // namespace td
