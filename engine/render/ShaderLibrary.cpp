#include "ShaderLibrary.h"

#include <algorithm>
#include <fstream>
#include <iterator>

#include "core/Log.h"
#include "core/MappedFile.h"

namespace td {

namespace {
std::filesystem::file_time_type modified(const std::string& path) {
  std::error_code ec;
  const auto t = std::filesystem::last_write_time(path, ec);
  return ec ? std::filesystem::file_time_type::min() : t;
}
}  // namespace

ShaderLibrary::ShaderLibrary(platform::Api api, std::string directory)
    : api_(api), directory_(std::move(directory)) {}

std::string ShaderLibrary::keyOf(const std::string& name, const std::vector<std::string>& defines) {
  std::string key = name;
  for (const auto& d : defines) key += "+" + d;
  return key;
}

Shader* ShaderLibrary::get(const std::string& name, const std::vector<std::string>& defines,
                           std::string& error) {
  const std::string key = keyOf(name, defines);
  auto it = entries_.find(key);
  if (it != entries_.end()) return it->second.program.get();
  Entry e{name, defines, nullptr, {}};
  std::vector<std::string> files;
  e.program = Shader::load(api_, directory_, name, defines, error, &files);
  if (!e.program) return nullptr;
  for (const auto& f : files) e.files.push_back({f, modified(f)});
  return (entries_[key] = std::move(e)).program.get();
}

bool ShaderLibrary::rebuild(Entry& e, std::vector<std::string>& errors) {
  std::string error;
  std::vector<std::string> files;
  auto fresh = Shader::load(api_, directory_, e.name, e.defines, error, &files);
  if (!fresh) {
    // Keep the last good program; remember the new times so a broken file is reported once,
    // not every frame, and is retried when it changes again.
    for (auto& [path, time] : e.files) time = modified(path);
    errors.push_back(error + "\n(hot reload: keeping the last good program '" +
                     keyOf(e.name, e.defines) + "')");
    log::error() << errors.back();
    return false;
  }
  e.previous = std::move(e.program);
  e.program = std::move(fresh);
  e.files.clear();
  for (const auto& f : files) e.files.push_back({f, modified(f)});
  ++generation_;
  log::info() << "hot reload: rebuilt shader '" << keyOf(e.name, e.defines) << "'";
  return true;
}

bool ShaderLibrary::fragmentIncludes(const std::string& name, const std::string& file) {
  const std::string key = name + "|" + file;
  if (auto it = includes_.find(key); it != includes_.end()) return it->second;
  std::string body, expanded, error;
  const bool read = readTextFile(directory_ + "/" + name + ".frag", body, error,
                                 &InputLimits::shaderFileBytes);
  std::vector<std::string> files;
  // A file that cannot be read or expanded answers false; compiling it reports the error.
  const bool found = read && expandIncludes(directory_, name + ".frag", body, expanded, files, error) &&
                     std::find(files.begin(), files.end(), file) != files.end();
  includes_[key] = found;
  return found;
}

int ShaderLibrary::reloadChanged(std::vector<std::string>& errors) {
  includes_.clear();  // an edit may add or drop an include
  int replaced = 0;
  for (auto& [key, e] : entries_) {
    bool changed = false;
    for (const auto& [path, time] : e.files) changed = changed || modified(path) != time;
    if (changed && rebuild(e, errors)) ++replaced;
  }
  return replaced;
}

int ShaderLibrary::reloadAll(std::vector<std::string>& errors) {
  includes_.clear();
  int replaced = 0;
  for (auto& [key, e] : entries_)
    if (rebuild(e, errors)) ++replaced;
  return replaced;
}

bool ShaderLibrary::revert(const Shader* program) {
  for (auto& [key, e] : entries_) {
    if (e.program.get() != program || !e.previous) continue;
    e.program = std::move(e.previous);
    ++generation_;
    return true;
  }
  return false;
}

std::vector<std::string> ShaderLibrary::programNames() const {
  std::vector<std::string> names;
  for (const auto& [key, e] : entries_) names.push_back(key);
  return names;
}

}  // namespace td
