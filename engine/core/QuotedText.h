#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace td {

// How much of a string from a file a message quotes: a name or path is seldom longer, and a
// 50 MB key quoted whole into every warning made gigabytes of log.
constexpr size_t kQuotedChars = 200;

// `text` in single quotes for a message or log line: at most `maxChars` bytes of it (cut at a
// UTF-8 character boundary) and then "...' (N bytes)" with its full length; line breaks and
// other control characters become '?', so one message stays one line.
std::string quotedText(std::string_view text, size_t maxChars = kQuotedChars);

// For messages that show a string bare (a path, a list of names): as it is when it is at most
// `maxChars` long, else quotedText's cut form.
std::string cappedText(std::string_view text, size_t maxChars = kQuotedChars);

}  // namespace td
