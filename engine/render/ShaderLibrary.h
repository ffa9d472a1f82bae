#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "Shader.h"
#include "platform/Api.h"

namespace td {

// Every program the engine uses, compiled on first request (only the variants a scene asks
// for exist), and reloaded when their source files change (hot reload). A reload that fails
// keeps the last good program and reports the error in full; the first compile failing is
// fatal to the caller instead, since there is no good program to keep.
class ShaderLibrary {
 public:
  ShaderLibrary(platform::Api api, std::string directory);

  // The program NAME (NAME.vert + NAME.frag) with `defines`; null with `error` on failure.
  Shader* get(const std::string& name, const std::vector<std::string>& defines,
              std::string& error);

  // Recompiles programs whose files (includes too) changed on disk since they were built.
  // Returns how many were replaced; failures append their report to `errors`.
  int reloadChanged(std::vector<std::string>& errors);
  // Recompiles every program (the browser's reload call, after new sources were written).
  int reloadAll(std::vector<std::string>& errors);

  // Undoes the last reload of `program` (it compiled but does not fit a material that uses
  // it): the program it replaced comes back. False when there is nothing to go back to.
  bool revert(const Shader* program);

  // Whether NAME.frag includes `file` (directly or not), read from disk and cached until the
  // next reload: the renderer gives light-count variants only to shaders that include
  // lighting.glsl.
  bool fragmentIncludes(const std::string& name, const std::string& file);

  std::vector<std::string> programNames() const;  // "phong+TD_DIFFUSE_MAP", ...
  size_t programCount() const { return entries_.size(); }
  uint64_t generation() const { return generation_; }  // bumps whenever a program is replaced
  const std::string& directory() const { return directory_; }

 private:
  struct Entry {
    std::string name;
    std::vector<std::string> defines;
    std::unique_ptr<Shader> program;
    std::unique_ptr<Shader> previous;  // the program the last reload replaced
    std::vector<std::pair<std::string, std::filesystem::file_time_type>> files;
  };
  bool rebuild(Entry& e, std::vector<std::string>& errors);
  static std::string keyOf(const std::string& name, const std::vector<std::string>& defines);

  platform::Api api_;
  std::string directory_;
  std::map<std::string, Entry> entries_;
  std::map<std::string, bool> includes_;  // "name|file" -> fragmentIncludes()
  uint64_t generation_ = 0;
};

}  // namespace td
