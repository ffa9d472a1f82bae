#pragma once
#include <filesystem>
#include <string>

namespace td {

// Where a model's own files may come from: its folder and below. An MTL, texture (or glTF
// buffer) named by a model file resolves inside the model's folder after `..` and symbolic
// links are followed (std::filesystem::weakly_canonical), so `mtllib ../secret/a.mtl`,
// `map_Kd /etc/passwd` or a texture symlinked out of the folder are refused, by name, unless
// the user allowed it (--allow-outside-paths, a scene file's "allow_outside_paths").
class PathConfinement {
 public:
  // `folder`: the model's folder ("" = the working directory); `whose` names it in messages.
  PathConfinement(const std::string& folder, bool allowOutside,
                  std::string whose = "the model's folder");

  // True when `path` (as the loader would open it) may be read. Otherwise false with `why`:
  // "'PATH' is outside the model's folder 'ROOT' (it resolves to 'REAL'); refused (...)
  // [path.outside]".
  bool allows(const std::string& path, std::string& why) const;

  bool allowOutside() const { return allowOutside_; }
  const std::filesystem::path& root() const { return root_; }

 private:
  std::filesystem::path root_;
  bool allowOutside_;
  std::string whose_;
};

}  // namespace td
