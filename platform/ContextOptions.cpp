#include "ContextOptions.h"

#include <cstdlib>

namespace td::platform {

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (c != ' ') {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

static bool setApi(ContextOptions& o, const std::string& value, const char* source,
                   std::string& error) {
  auto api = parseApi(value);
  if (!api || *api == Api::WebGL2) {
    error = std::string(source) + ": unknown API '" + value + "' (expected gl or gles)";
    return false;
  }
  o.api = *api;
  return true;
}

bool applyPlatformOptions(ContextOptions& o, std::vector<std::string>& args, std::string& error) {
  if (const char* env = std::getenv("TEARDROP_API"); env && *env) {
    if (!setApi(o, env, "TEARDROP_API", error)) return false;
  }
  if (const char* env = std::getenv("TEARDROP_DISABLE_EXTENSIONS"); env && *env) {
    o.disabledExtensions = splitList(env);
  }
  if (const char* env = std::getenv("TEARDROP_GL_ERROR_CHECKS"); env && *env) {
    const std::string v = env;
    if (v == "auto") o.errorChecks = ErrorChecks::Auto;
    else if (v == "every-frame") o.errorChecks = ErrorChecks::EveryFrame;
    else if (v == "on-change") o.errorChecks = ErrorChecks::OnChange;
    else {
      error = "TEARDROP_GL_ERROR_CHECKS: unknown value '" + v + "' (expected auto, every-frame or on-change)";
      return false;
    }
  }
  std::vector<std::string> rest;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* flag, std::string& out) -> bool {
      std::string f = flag;
      if (a == f) {
        if (i + 1 >= args.size()) {
          error = f + " needs a value";
          return false;
        }
        out = args[++i];
        return true;
      }
      if (a.rfind(f + "=", 0) == 0) {
        out = a.substr(f.size() + 1);
        return true;
      }
      return false;
    };
    std::string v;
    if (value("--api", v)) {
      if (!setApi(o, v, "--api", error)) return false;
    } else if (!error.empty()) {
      return false;
    } else if (value("--disable-extensions", v)) {
      o.disabledExtensions = splitList(v);
    } else if (!error.empty()) {
      return false;
    } else {
      rest.push_back(a);
    }
  }
  args = rest;
  return true;
}

}  // namespace td::platform
