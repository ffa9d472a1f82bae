#pragma once
#include <sstream>
#include <string>

namespace td::log {

enum class Level { Debug, Info, Warning, Error };

// Typed, stream-checked logging: td::log::info() << "x = " << x;  The message is emitted when
// the temporary ends, as one line, so lines from different sources never interleave mid-line.
class Line {
 public:
  explicit Line(Level level) : level_(level) {}
  Line(const Line&) = delete;
  ~Line();
  template <typename T>
  Line& operator<<(const T& v) {
    stream_ << v;
    return *this;
  }

 private:
  Level level_;
  std::ostringstream stream_;
};

inline Line debug() { return Line(Level::Debug); }
inline Line info() { return Line(Level::Info); }
inline Line warning() { return Line(Level::Warning); }
inline Line error() { return Line(Level::Error); }

// Messages below this level are dropped (TEARDROP_LOG=debug|info|warning|error sets it).
void setLevel(Level level);
Level level();

}  // namespace td::log
