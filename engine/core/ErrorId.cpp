#include "ErrorId.h"

namespace td {

const std::vector<ErrorIdInfo>& allErrorIds() {
  static const std::vector<ErrorIdInfo> ids = {
#define TEARDROP_ERROR_INFO(name, id, when) {ErrorId::name, id, when},
      TEARDROP_ERROR_IDS(TEARDROP_ERROR_INFO)
#undef TEARDROP_ERROR_INFO
  };
  return ids;
}

std::string_view errorIdName(ErrorId id) {
  for (const ErrorIdInfo& info : allErrorIds())
    if (info.id == id) return info.name;
  return {};
}

std::string withErrorId(ErrorId id, std::string message) {
  const std::string_view name = errorIdName(id);
  if (name.empty()) return message;
  // Already tagged (an error passed up through a caller that tags too): the first id stands,
  // it names the cause.
  if (errorIdOf(message) != ErrorId::None) return message;
  message += " [";
  message += name;
  message += "]";
  return message;
}

ErrorId errorIdOf(std::string_view message) {
  // The last bracketed known id: a caller may append a note after an error it passes on (hot
  // reload adds "(keeping the last good program ...)"), and brackets that name no id, such
  // as "[1, 2]" in a quoted value, are skipped.
  for (size_t close = message.rfind(']'); close != std::string_view::npos && close > 0;
       close = message.rfind(']', close - 1)) {
    const size_t open = message.rfind('[', close);
    if (open == std::string_view::npos) break;
    const std::string_view name = message.substr(open + 1, close - open - 1);
    for (const ErrorIdInfo& info : allErrorIds())
      if (info.name == name) return info.id;
  }
  return ErrorId::None;
}

}  // namespace td
