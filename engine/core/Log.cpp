#include "Log.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace td::log {

namespace {
Level initialLevel() {
  const char* env = std::getenv("TEARDROP_LOG");
  if (!env) return Level::Info;
  if (!std::strcmp(env, "debug")) return Level::Debug;
  if (!std::strcmp(env, "warning")) return Level::Warning;
  if (!std::strcmp(env, "error")) return Level::Error;
  return Level::Info;
}
Level gLevel = initialLevel();
}  // namespace

void setLevel(Level l) { gLevel = l; }
Level level() { return gLevel; }

Line::~Line() {
  if (level_ < gLevel) return;
  static const char* prefix[] = {"debug: ", "", "warning: ", "error: "};
  const std::string text = prefix[static_cast<int>(level_)] + stream_.str() + "\n";
  // Diagnostics go to stderr so that stdout stays clean for machine-readable output.
  std::fwrite(text.data(), 1, text.size(), stderr);
}

}  // namespace td::log
