#include "JsonReader.h"
#include "ErrorId.h"
#include "MappedFile.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <climits>
#include <cstdio>
#include <cstring>
#include <unordered_set>

namespace td {

namespace {

const JsonValue& nullValue() {
  static const JsonValue v;
  return v;
}

bool isDigit(int c) { return c >= '0' && c <= '9'; }
bool isWordChar(int c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || isDigit(c) || c == '_';
}

int hexValue(int c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

void appendUtf8(std::string& out, uint32_t cp) {
  if (cp < 0x80) {
    out += char(cp);
  } else if (cp < 0x800) {
    out += char(0xC0 | (cp >> 6));
    out += char(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += char(0xE0 | (cp >> 12));
    out += char(0x80 | ((cp >> 6) & 0x3F));
    out += char(0x80 | (cp & 0x3F));
  } else {
    out += char(0xF0 | (cp >> 18));
    out += char(0x80 | ((cp >> 12) & 0x3F));
    out += char(0x80 | ((cp >> 6) & 0x3F));
    out += char(0x80 | (cp & 0x3F));
  }
}

// The length of the well-formed UTF-8 sequence at `s` (Unicode 15, table 3-7: no overlong
// forms, no encoded surrogates, nothing above U+10FFFF), or 0.
size_t utf8SequenceLength(std::string_view s) {
  const auto b = [&](size_t i) { return i < s.size() ? (unsigned char)s[i] : 0u; };
  const unsigned c0 = b(0);
  const auto cont = [&](size_t i, unsigned lo = 0x80, unsigned hi = 0xBF) {
    return b(i) >= lo && b(i) <= hi;
  };
  if (c0 < 0x80) return 1;
  if (c0 >= 0xC2 && c0 <= 0xDF) return cont(1) ? 2 : 0;
  if (c0 == 0xE0) return cont(1, 0xA0) && cont(2) ? 3 : 0;
  if (c0 == 0xED) return cont(1, 0x80, 0x9F) && cont(2) ? 3 : 0;  // not U+D800..DFFF
  if (c0 >= 0xE1 && c0 <= 0xEF) return cont(1) && cont(2) ? 3 : 0;
  if (c0 == 0xF0) return cont(1, 0x90) && cont(2) && cont(3) ? 4 : 0;
  if (c0 >= 0xF1 && c0 <= 0xF3) return cont(1) && cont(2) && cont(3) ? 4 : 0;
  if (c0 == 0xF4) return cont(1, 0x80, 0x8F) && cont(2) && cont(3) ? 4 : 0;
  return 0;
}

// strtod reports ERANGE for both 1e999 and 1e-999. The decimal exponent of the
// leading significant digit tells them apart: underflow becomes (signed) zero, as RFC 8259
// leaves to the implementation; overflow is an error, since no double can hold it.
bool overflows(std::string_view number) {
  size_t i = number[0] == '-' ? 1 : 0;
  long magnitude = 0;  // decimal exponent of the first significant digit, before 'e'
  bool significant = false;
  long leadingFractionZeros = 0;
  for (; i < number.size() && isDigit(number[i]); ++i) {
    if (number[i] != '0') significant = true;
    if (significant) ++magnitude;
  }
  if (i < number.size() && number[i] == '.') {
    for (++i; i < number.size() && isDigit(number[i]); ++i) {
      if (significant) continue;
      if (number[i] != '0')
        significant = true;
      else
        ++leadingFractionZeros;
    }
  }
  magnitude = magnitude > 0 ? magnitude - 1 : -leadingFractionZeros - 1;
  long exponent = 0;
  if (i < number.size() && (number[i] == 'e' || number[i] == 'E')) {
    ++i;
    const bool negative = number[i] == '-';
    if (number[i] == '-' || number[i] == '+') ++i;
    for (; i < number.size() && isDigit(number[i]); ++i)
      exponent = std::min(exponent * 10 + (number[i] - '0'), 100000000L);
    if (negative) exponent = -exponent;
  }
  return magnitude + exponent > 0;
}

}  // namespace

// Recursive descent over the text, tracking line and column as it consumes bytes.
class JsonParser {
 public:
  JsonParser(std::string_view text, std::string_view name, const JsonParseOptions& options)
      : text_(text), name_(name), options_(options) {}

  bool parse(JsonValue& out, std::string& error) {
    error_ = &error;
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // RFC 8259 8.1: may be ignored
    skipWhitespace();
    if (!value(out, 0, nullptr)) return false;
    skipWhitespace();
    if (pos_ < text_.size()) return fail("unexpected " + found() + " after the JSON value");
    return true;
  }

 private:
  int peek(size_t ahead = 0) const {
    return pos_ + ahead < text_.size() ? (unsigned char)text_[pos_ + ahead] : -1;
  }
  void advance() {
    const unsigned char c = (unsigned char)text_[pos_++];
    if (c == '\n') {
      ++line_;
      column_ = 1;
    } else if ((c & 0xC0) != 0x80) {  // continuation bytes belong to the previous character
      ++column_;
    }
  }
  void skipWhitespace() {
    for (int c = peek(); c == ' ' || c == '\t' || c == '\n' || c == '\r'; c = peek()) advance();
  }

  // What stands at the current position, for messages.
  std::string found() const {
    const int c = peek();
    if (c < 0) return "the end of the input";
    if (c >= 0x21 && c < 0x7F) {
      if (isWordChar(c)) {  // a whole word reads better: 'NaN', 'True', 'undefined'
        size_t end = pos_;
        while (end < text_.size() && end - pos_ < 32 && isWordChar((unsigned char)text_[end]))
          ++end;
        return "'" + std::string(text_.substr(pos_, end - pos_)) + "'";
      }
      std::string s = "'" + std::string(1, char(c)) + "'";
      if (c == '/') s += " (JSON has no comments)";
      if (c == '\'') s += " (JSON strings take double quotes)";
      return s;
    }
    char buf[32];
    if (c < 0x80) {
      std::snprintf(buf, sizeof buf, "character U+%04X", unsigned(c));
    } else if (const size_t n = utf8SequenceLength(text_.substr(pos_))) {
      return "'" + std::string(text_.substr(pos_, n)) + "'";
    } else {
      std::snprintf(buf, sizeof buf, "byte 0x%02X (not UTF-8)", unsigned(c));
    }
    return buf;
  }

  bool failAt(int line, int column, const std::string& message) {
    *error_ = withErrorId(ErrorId::JsonSyntax, std::string(name_) + ":" + std::to_string(line) +
                                                   ":" + std::to_string(column) + ": " + message);
    return false;
  }
  bool fail(const std::string& message) { return failAt(line_, column_, message); }

  // `after` names what came before, when a value was required there (a trailing comma).
  bool value(JsonValue& out, int depth, const char* after) {
    out.line_ = line_;
    out.column_ = column_;
    const int c = peek();
    switch (c) {
      case '{':
        return object(out, depth + 1);
      case '[':
        return array(out, depth + 1);
      case '"':
        out.type_ = JsonValue::Type::String;
        return string(out.string_);
      case 't':
        return literal(out, "true", JsonValue::Type::Bool, true);
      case 'f':
        return literal(out, "false", JsonValue::Type::Bool, false);
      case 'n':
        return literal(out, "null", JsonValue::Type::Null, false);
      default:
        if (c == '-' || isDigit(c)) return number(out);
    }
    std::string message = "expected a value";
    if (after) message += std::string(" after ") + after;
    message += ", found " + found();
    if (after && (c == ']' || c == '}')) message += " (JSON allows no trailing comma)";
    return fail(message);
  }

  bool literal(JsonValue& out, std::string_view word, JsonValue::Type type, bool b) {
    size_t end = pos_;
    while (end < text_.size() && isWordChar((unsigned char)text_[end])) ++end;
    if (text_.substr(pos_, end - pos_) != word) return fail("expected a value, found " + found());
    for (size_t i = 0; i < word.size(); ++i) advance();
    out.type_ = type;
    out.bool_ = b;
    return true;
  }

  bool number(JsonValue& out) {
    const size_t start = pos_;
    if (peek() == '-') advance();
    if (!isDigit(peek())) return fail("expected a digit after '-', found " + found());
    if (peek() == '0') {
      advance();
      if (isDigit(peek())) return fail("a number may not start with 0 (leading zeros)");
    }
    while (isDigit(peek())) advance();
    if (peek() == '.') {
      advance();
      if (!isDigit(peek())) return fail("expected a digit after '.', found " + found());
      while (isDigit(peek())) advance();
    }
    if (peek() == 'e' || peek() == 'E') {
      advance();
      if (peek() == '+' || peek() == '-') advance();
      if (!isDigit(peek())) return fail("expected a digit in the exponent, found " + found());
      while (isDigit(peek())) advance();
    }
    const std::string_view digits = text_.substr(start, pos_ - start);
    // strtod, not std::from_chars: Emscripten 3.1.6's libc++ has no floating-point
    // from_chars. The grammar above already fixed the syntax, and the engine never changes
    // the C locale, so '.' is the decimal point.
    const std::string copy(digits);
    char* end = nullptr;
    errno = 0;
    double v = std::strtod(copy.c_str(), &end);
    if (end != copy.c_str() + copy.size())
      return failAt(out.line_, out.column_, "malformed number");  // the grammar forbids it
    if (errno == ERANGE) {
      if (overflows(digits))
        return failAt(out.line_, out.column_,
                      "number " + std::string(digits.substr(0, 40)) + " is too large for a double");
      if (std::fpclassify(v) != FP_SUBNORMAL) v = digits[0] == '-' ? -0.0 : 0.0;
    }
    out.type_ = JsonValue::Type::Number;
    out.number_ = v;
    return true;
  }

  bool hex4(uint32_t& out) {
    out = 0;
    for (int i = 0; i < 4; ++i) {
      const int h = hexValue(peek());
      if (h < 0) return fail("expected 4 hex digits after \\u, found " + found());
      out = out * 16 + uint32_t(h);
      advance();
    }
    return true;
  }

  bool string(std::string& out) {
    const int startLine = line_, startColumn = column_;
    advance();  // the opening quote
    for (;;) {
      const int c = peek();
      if (c < 0)
        return fail("unterminated string (opened at " + std::to_string(startLine) + ":" +
                    std::to_string(startColumn) + ")");
      if (c == '"') {
        advance();
        return true;
      }
      if (c < 0x20) {
        char buf[96];
        std::snprintf(buf, sizeof buf,
                      "control character U+%04X in a string (write it as an escape, e.g. \\n)",
                      unsigned(c));
        return fail(buf);
      }
      if (c >= 0x80) {
        const size_t n = utf8SequenceLength(text_.substr(pos_));
        if (n == 0) return fail("invalid UTF-8 in a string: " + found());
        out.append(text_.substr(pos_, n));
        for (size_t i = 0; i < n; ++i) advance();
        continue;
      }
      if (c != '\\') {
        out += char(c);
        advance();
        continue;
      }
      const int escapeLine = line_, escapeColumn = column_;
      advance();
      const int e = peek();
      switch (e) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          advance();
          uint32_t cp = 0;
          if (!hex4(cp)) return false;
          if (cp >= 0xDC00 && cp <= 0xDFFF)
            return failAt(escapeLine, escapeColumn, "unpaired low surrogate in \\u escape");
          if (cp >= 0xD800 && cp <= 0xDBFF) {
            // UTF-16 pair: a high surrogate must be followed by an escaped low one.
            if (peek() != '\\' || peek(1) != 'u')
              return failAt(escapeLine, escapeColumn,
                            "unpaired high surrogate in \\u escape (expected a \\uDC00-\\uDFFF "
                            "escape after it)");
            advance();
            advance();
            uint32_t low = 0;
            if (!hex4(low)) return false;
            if (low < 0xDC00 || low > 0xDFFF)
              return failAt(escapeLine, escapeColumn,
                            "unpaired high surrogate in \\u escape (the next escape is not a "
                            "low surrogate)");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          }
          appendUtf8(out, cp);
          continue;  // hex4 consumed the digits
        }
        default:
          return fail("invalid escape \\" + (e < 0 ? std::string() : std::string(1, char(e))) +
                      " (expected one of \\\" \\\\ \\/ \\b \\f \\n \\r \\t \\uXXXX)");
      }
      advance();
    }
  }

  bool tooDeep() {
    return fail("nesting deeper than " + std::to_string(options_.maxDepth) + " arrays and objects (json.depth)");
  }

  bool array(JsonValue& out, int depth) {
    if (depth > options_.maxDepth) return tooDeep();
    out.type_ = JsonValue::Type::Array;
    advance();  // '['
    skipWhitespace();
    if (peek() == ']') {
      advance();
      return true;
    }
    for (;;) {
      out.items_.emplace_back();
      if (!value(out.items_.back(), depth, out.items_.size() > 1 ? "','" : nullptr)) return false;
      skipWhitespace();
      if (peek() == ']') {
        advance();
        return true;
      }
      if (peek() != ',') return fail("expected ',' or ']', found " + found());
      advance();
      skipWhitespace();
    }
  }

  bool object(JsonValue& out, int depth) {
    if (depth > options_.maxDepth) return tooDeep();
    out.type_ = JsonValue::Type::Object;
    advance();  // '{'
    skipWhitespace();
    if (peek() == '}') {
      advance();
      return true;
    }
    // Duplicate keys: a linear scan for small objects, a set once an object grows large.
    std::unordered_set<std::string> keys;
    constexpr size_t kLinearScan = 16;
    for (;;) {
      if (peek() != '"') {
        std::string message = "expected a string key";
        if (!out.members_.empty()) message += " after ','";
        message += ", found " + found();
        if (!out.members_.empty() && peek() == '}') message += " (JSON allows no trailing comma)";
        return fail(message);
      }
      const int keyLine = line_, keyColumn = column_;
      std::string key;
      if (!string(key)) return false;
      bool duplicate = false;
      if (out.members_.size() < kLinearScan) {
        for (const auto& m : out.members_) duplicate = duplicate || m.first == key;
      } else {
        if (keys.empty())
          for (const auto& m : out.members_) keys.insert(m.first);
        duplicate = !keys.insert(key).second;
      }
      if (duplicate) return failAt(keyLine, keyColumn, "duplicate key \"" + key + "\"");
      skipWhitespace();
      if (peek() != ':')
        return fail("expected ':' after the key \"" + key + "\", found " + found());
      advance();
      skipWhitespace();
      out.members_.emplace_back(std::move(key), JsonValue());
      if (!value(out.members_.back().second, depth, "':'")) return false;
      skipWhitespace();
      if (peek() == '}') {
        advance();
        return true;
      }
      if (peek() != ',') return fail("expected ',' or '}', found " + found());
      advance();
      skipWhitespace();
    }
  }

  std::string_view text_, name_;
  JsonParseOptions options_;
  std::string* error_ = nullptr;
  size_t pos_ = 0;
  int line_ = 1, column_ = 1;
};

const char* JsonValue::typeName() const {
  switch (type_) {
    case Type::Null:
      return "null";
    case Type::Bool:
      return "a boolean";
    case Type::Number:
      return "a number";
    case Type::String:
      return "a string";
    case Type::Array:
      return "an array";
    case Type::Object:
      return "an object";
  }
  return "?";
}

bool JsonValue::isInt() const {
  return isNumber() && number_ >= double(INT_MIN) && number_ <= double(INT_MAX) &&
         number_ == double(int(number_));
}

const std::string& JsonValue::asString() const {
  static const std::string empty;
  return isString() ? string_ : empty;
}

size_t JsonValue::size() const {
  return isArray() ? items_.size() : isObject() ? members_.size() : 0;
}

const std::vector<JsonValue>& JsonValue::items() const { return items_; }

const JsonValue& JsonValue::operator[](size_t index) const {
  return index < items_.size() ? items_[index] : nullValue();
}

const std::vector<JsonValue::Member>& JsonValue::members() const { return members_; }

const JsonValue* JsonValue::find(std::string_view key) const {
  for (const auto& m : members_)
    if (m.first == key) return &m.second;
  return nullptr;
}

const JsonValue& JsonValue::get(std::string_view key) const {
  const JsonValue* v = find(key);
  return v ? *v : nullValue();
}

bool parseJson(std::string_view text, JsonValue& out, std::string& error,
               std::string_view nameForErrors, const JsonParseOptions& options) {
  JsonValue parsed;
  JsonParser parser(text, nameForErrors, options);
  if (!parser.parse(parsed, error)) return false;
  out = std::move(parsed);
  return true;
}

bool readJsonFile(const std::string& path, JsonValue& out, std::string& error,
                  const JsonParseOptions& options) {
  const std::shared_ptr<const MappedFile> file = MappedFile::open(path, error);
  if (!file) return false;
  if (file->size() > options.maxFileBytes) {
    error = withErrorId(ErrorId::InputLimit,
                        path + ": " + std::to_string(file->size()) + " bytes is " +
                            overLimit(&InputLimits::sceneFileBytes, int64_t(options.maxFileBytes)) +
                            " for a JSON file");
    return false;
  }
  const std::string_view text(reinterpret_cast<const char*>(file->data()), file->size());
  return parseJson(text, out, error, path, options);
}

}  // namespace td
