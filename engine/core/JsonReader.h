#pragma once
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "InputLimits.h"

namespace td {

// One parsed JSON value (RFC 8259). Read-only once parsed: the typed accessors never throw and
// fall back to a default (or an empty value) on a type mismatch or a missing key, so callers
// check types where a mistake must be reported (isNumber() before asNumber()).
class JsonValue {
 public:
  enum class Type { Null, Bool, Number, String, Array, Object };
  using Member = std::pair<std::string, JsonValue>;

  Type type() const { return type_; }
  const char* typeName() const;  // "null", "a boolean", "a number", "a string", ...
  bool isNull() const { return type_ == Type::Null; }
  bool isBool() const { return type_ == Type::Bool; }
  bool isNumber() const { return type_ == Type::Number; }
  bool isString() const { return type_ == Type::String; }
  bool isArray() const { return type_ == Type::Array; }
  bool isObject() const { return type_ == Type::Object; }

  bool asBool(bool fallback = false) const { return isBool() ? bool_ : fallback; }
  double asNumber(double fallback = 0.0) const { return isNumber() ? number_ : fallback; }
  // True for numbers with no fractional part that fit an int (1e2 counts; 1.5 does not).
  bool isInt() const;
  int asInt(int fallback = 0) const { return isInt() ? int(number_) : fallback; }
  // The decoded UTF-8 text; empty for anything but a string.
  const std::string& asString() const;
  std::string asString(std::string_view fallback) const {
    return isString() ? string_ : std::string(fallback);
  }

  // Arrays: the elements; objects: the number of members. 0 for anything else.
  size_t size() const;
  const std::vector<JsonValue>& items() const;      // empty unless an array
  const JsonValue& operator[](size_t index) const;  // a null value when out of range

  // Objects, in file order (duplicate keys are a parse error, so each key appears once).
  // Lookups are linear: objects in scene files have a handful of members.
  const std::vector<Member>& members() const;         // empty unless an object
  const JsonValue* find(std::string_view key) const;  // null when absent
  const JsonValue& get(std::string_view key) const;   // a null value when absent
  bool has(std::string_view key) const { return find(key) != nullptr; }

  // Where the value starts in the text, 1-based; columns count UTF-8 characters, not bytes.
  // 0 for values not produced by the parser.
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  friend class JsonParser;
  Type type_ = Type::Null;
  bool bool_ = false;
  double number_ = 0.0;
  int line_ = 0, column_ = 0;
  std::string string_;
  std::vector<JsonValue> items_;
  std::vector<Member> members_;
};

struct JsonParseOptions {
  // Arrays and objects nested deeper than this are an error: the parser recurses, and a file
  // of 100000 '[' must fail with a message, not overflow the stack.
  int maxDepth = int(inputLimits().jsonDepth);  // json.depth
  // readJsonFile refuses longer files before reading them: a scene or view file is a few
  // kilobytes to a few megabytes, and the parsed tree costs several times the text.
  size_t maxFileBytes = size_t(inputLimits().sceneFileBytes);  // file.scene-bytes
};

// Parses exactly one JSON value (surrounding whitespace and a leading UTF-8 byte-order mark
// allowed). Strict: no comments, trailing commas, NaN, single quotes, duplicate keys, lone
// surrogates, control characters in strings or invalid UTF-8. On failure returns false and
// sets `error` to "NAME:LINE:COLUMN: what was expected, found what".
bool parseJson(std::string_view text, JsonValue& out, std::string& error,
               std::string_view nameForErrors = "<json>", const JsonParseOptions& options = {});

// Reads and parses a file; the path names it in errors. Devices and pipes (/dev/zero) and
// files over `options.maxFileBytes` are refused without reading them.
bool readJsonFile(const std::string& path, JsonValue& out, std::string& error,
                  const JsonParseOptions& options = {});

}  // namespace td
