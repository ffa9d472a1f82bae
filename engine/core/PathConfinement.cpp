#include "PathConfinement.h"

#include <algorithm>
#include <system_error>
#include <utility>

#include "ErrorId.h"
#include "QuotedText.h"

namespace td {

namespace fs = std::filesystem;

namespace {

// The real path: absolute, `.` and `..` resolved, every symbolic link of the part that exists
// followed. Empty when the file system refuses (a component that cannot be read).
fs::path realPath(const fs::path& p) {
  std::error_code ec;
  fs::path real = fs::weakly_canonical(fs::absolute(p, ec), ec);
  if (ec) return {};
  if (real.has_relative_path() && real.filename().empty()) real = real.parent_path();  // "dir/"
  return real;
}

}  // namespace

PathConfinement::PathConfinement(const std::string& folder, bool allowOutside, std::string whose)
    : root_(realPath(folder.empty() ? fs::path(".") : fs::path(folder))),
      allowOutside_(allowOutside),
      whose_(std::move(whose)) {}

bool PathConfinement::allows(const std::string& path, std::string& why) const {
  if (allowOutside_) return true;
  const fs::path real = realPath(path);
  // Component by component: "/models/a" is no prefix of "/models/ab/x.png".
  const bool inside = !real.empty() && !root_.empty() &&
                      std::mismatch(root_.begin(), root_.end(), real.begin(), real.end()).first ==
                          root_.end();
  if (inside) return true;
  why = withErrorId(ErrorId::PathOutside,
                    quotedText(path) + " is outside " + whose_ + " " + quotedText(root_.string()) +
                        (real.empty() ? std::string(" (it cannot be resolved)")
                                      : " (it resolves to " + quotedText(real.string()) + ")") +
                        "; refused (--allow-outside-paths allows it)");
  return false;
}

}  // namespace td
