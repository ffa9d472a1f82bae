#include "QuotedText.h"

namespace td {

std::string quotedText(std::string_view text, size_t maxChars) {
  size_t keep = text.size();
  if (keep > maxChars) {
    keep = maxChars;
    // Back to the start of a character: continuation bytes are 10xxxxxx.
    while (keep > 0 && (static_cast<unsigned char>(text[keep]) & 0xC0) == 0x80) --keep;
  }
  std::string out;
  out.reserve(keep + 32);
  out += '\'';
  for (size_t i = 0; i < keep; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    out += c < 0x20 || c == 0x7F ? '?' : char(c);
  }
  if (keep < text.size()) {
    out += "...' (";
    out += std::to_string(text.size());
    out += " bytes)";
  } else {
    out += '\'';
  }
  return out;
}

std::string cappedText(std::string_view text, size_t maxChars) {
  return text.size() > maxChars ? quotedText(text, maxChars) : std::string(text);
}

}  // namespace td
