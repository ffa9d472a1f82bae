#include "InputLimits.h"

#include <charconv>

namespace td {

namespace {
InputLimits& current() {
  static InputLimits limits;
  return limits;
}
}  // namespace

const std::vector<InputLimitInfo>& allInputLimits() {
  static const std::vector<InputLimitInfo> infos = {
#define TEARDROP_INPUT_LIMIT_INFO(field, name, value, id, what) \
  {&InputLimits::field, name, value, ErrorId::id, what},
      TEARDROP_INPUT_LIMITS(TEARDROP_INPUT_LIMIT_INFO)
#undef TEARDROP_INPUT_LIMIT_INFO
  };
  return infos;
}

const InputLimitInfo& inputLimitInfo(InputLimitField field) {
  for (const InputLimitInfo& info : allInputLimits())
    if (info.field == field) return info;
  return allInputLimits().front();  // unreachable: every field is in the list
}

const InputLimits& inputLimits() { return current(); }
void setInputLimits(const InputLimits& limits) { current() = limits; }

bool parseInputLimit(std::string_view assignment, InputLimits& limits, std::string& error) {
  const auto refuse = [&](const std::string& why) {
    error = withErrorId(ErrorId::OptionInvalid,
                        "input limit '" + std::string(assignment) + "': " + why);
    return false;
  };
  const size_t eq = assignment.find('=');
  if (eq == std::string_view::npos) return refuse("expected NAME=VALUE");
  const std::string_view name = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  const InputLimitInfo* info = nullptr;
  for (const InputLimitInfo& i : allInputLimits())
    if (i.name == name) info = &i;
  if (!info) {
    std::string known;
    for (const InputLimitInfo& i : allInputLimits()) known += (known.empty() ? "" : ", ") + std::string(i.name);
    return refuse("no such limit (known: " + known + ")");
  }
  int64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  std::string_view suffix(end, size_t(text.data() + text.size() - end));
  int shift = 0;
  if (suffix == "K" || suffix == "k") shift = 10;
  else if (suffix == "M") shift = 20;
  else if (suffix == "G") shift = 30;
  else if (!suffix.empty()) shift = -1;
  if (ec != std::errc() || shift < 0 || value <= 0 || value > (INT64_MAX >> shift))
    return refuse("expected a positive integer, optionally with K, M or G");
  limits.*(info->field) = value << shift;
  return true;
}

std::string overLimit(InputLimitField field, int64_t limit) {
  return "over the limit of " + std::to_string(limit) + " (" +
         std::string(inputLimitInfo(field).name) + ")";
}

}  // namespace td
