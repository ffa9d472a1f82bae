#include "Shader.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <memory>
#include <regex>
#include <set>
#include <sstream>

#include "platform/ShaderSource.h"
#include "platform/gl.h"

namespace td {

namespace {

bool readFile(const std::string& path, std::string& out, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot open shader '" + path + "': " + std::strerror(errno);
    return false;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return true;
}

std::string infoLog(unsigned object, bool program) {
  GLint length = 0;
  if (program) glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
  if (program) glGetProgramInfoLog(object, length, nullptr, log.data());
  else glGetShaderInfoLog(object, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

}  // namespace

bool expandIncludes(const std::string& dir, const std::string& fileName, const std::string& body,
                    std::string& out, std::vector<std::string>& files, std::string& error,
                    int depth) {
  if (depth > 8) {
    error = fileName + ": #include nested too deeply (a cycle?)";
    return false;
  }
  const int fileIndex = static_cast<int>(files.size());
  files.push_back(fileName);
  std::istringstream in(body);
  std::string line;
  int lineNo = 0;
  static const std::regex includeRe(R"(^\s*#\s*include\s+\"([^\"]+)\"\s*$)");
  while (std::getline(in, line)) {
    ++lineNo;
    std::smatch m;
    if (!std::regex_match(line, m, includeRe)) {
      out += line + "\n";
      continue;
    }
    std::string included;
    std::string readError;
    if (!readFile(dir + "/" + m[1].str(), included, readError)) {
      error = fileName + ":" + std::to_string(lineNo) + ": " + readError;
      return false;
    }
    // GLSL's #line takes a source-string number; we use it as an index into `files`.
    out += "#line 1 " + std::to_string(files.size()) + "\n";
    if (!expandIncludes(dir, m[1].str(), included, out, files, error, depth + 1)) return false;
    out += "#line " + std::to_string(lineNo + 1) + " " + std::to_string(fileIndex) + "\n";
  }
  return true;
}

std::string formatShaderError(const std::string& program, const char* stage,
                              const std::string& log, const std::string& fullSource,
                              const std::vector<std::string>& files) {
  std::ostringstream o;
  o << "shader '" << program << "': " << stage << " stage failed\n" << log << "\n";
  // Rebuild the (file, line) of every line of the assembled source by replaying #line.
  std::istringstream in(fullSource);
  std::string line;
  struct Loc {
    int file, line;
  };
  std::vector<std::pair<Loc, std::string>> lines;
  int file = 0, cur = -1000000;  // prologue lines have no file line
  static const std::regex lineRe(R"(^#line\s+(\d+)(?:\s+(\d+))?\s*$)");
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, lineRe)) {
      cur = std::stoi(m[1].str());
      if (m[2].matched) file = std::stoi(m[2].str());
      continue;
    }
    lines.push_back({{file, cur}, line});
    ++cur;
  }
  // Drivers write "0:12(3): error" (Mesa) or "ERROR: 0:12: ..." (ANGLE, others).
  static const std::regex refRe(R"((\d+):(\d+)[(:])");
  std::set<std::pair<int, int>> faults;
  for (auto it = std::sregex_iterator(log.begin(), log.end(), refRe); it != std::sregex_iterator();
       ++it)
    faults.insert({std::stoi((*it)[1].str()), std::stoi((*it)[2].str())});
  for (size_t i = 0; i < lines.size(); ++i) {
    const Loc& loc = lines[i].first;
    if (!faults.count({loc.file, loc.line})) continue;
    const size_t from = i >= 2 ? i - 2 : 0, to = std::min(lines.size(), i + 3);
    const std::string fname = loc.file < int(files.size()) ? files[loc.file] : "?";
    o << "  in " << fname << ":\n";
    for (size_t k = from; k < to; ++k) {
      const Loc& l = lines[k].first;
      if (l.line < 0) continue;
      o << (k == i ? "  >" : "   ") << std::setw(4) << l.line << " | " << lines[k].second << "\n";
    }
  }
  std::string s = o.str();
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

Shader::~Shader() {
  if (program_) glDeleteProgram(program_);
}

std::unique_ptr<Shader> Shader::load(platform::Api api, const std::string& name,
                                     const std::vector<std::string>& defines, std::string& error) {
  const std::string dir = platform::shaderDirectory();
  std::string vs, fs;
  if (!readFile(dir + "/" + name + ".vert", vs, error)) return nullptr;
  if (!readFile(dir + "/" + name + ".frag", fs, error)) return nullptr;
  return fromSources(api, name, vs, fs, defines, error);
}

std::unique_ptr<Shader> Shader::fromSources(platform::Api api, const std::string& name,
                                            const std::string& vertexBody,
                                            const std::string& fragmentBody,
                                            const std::vector<std::string>& defines,
                                            std::string& error) {
  using platform::ShaderStage;
  const std::string dir = platform::shaderDirectory();
  std::string label = name;
  for (const auto& d : defines) label += "+" + d;

  unsigned stages[2] = {0, 0};
  auto cleanup = [&] {
    for (unsigned s : stages)
      if (s) glDeleteShader(s);
  };
  const std::pair<ShaderStage, const std::string*> sources[2] = {
      {ShaderStage::Vertex, &vertexBody}, {ShaderStage::Fragment, &fragmentBody}};
  for (int i = 0; i < 2; ++i) {
    const ShaderStage stage = sources[i].first;
    const char* ext = stage == ShaderStage::Vertex ? ".vert" : ".frag";
    std::string expanded;
    std::vector<std::string> files;
    if (!expandIncludes(dir, name + ext, *sources[i].second, expanded, files, error)) {
      cleanup();
      return nullptr;
    }
    const std::string full = platform::assembleShader(api, stage, defines, expanded);
    stages[i] = glCreateShader(stage == ShaderStage::Vertex ? GL_VERTEX_SHADER : GL_FRAGMENT_SHADER);
    const char* text = full.c_str();
    glShaderSource(stages[i], 1, &text, nullptr);
    glCompileShader(stages[i]);
    GLint ok = GL_FALSE;
    glGetShaderiv(stages[i], GL_COMPILE_STATUS, &ok);
    if (!ok) {
      error = formatShaderError(label, platform::stageName(stage), infoLog(stages[i], false), full,
                                files);
      cleanup();
      return nullptr;
    }
  }
  std::unique_ptr<Shader> shader(new Shader());
  shader->name_ = label;
  shader->program_ = glCreateProgram();
  glAttachShader(shader->program_, stages[0]);
  glAttachShader(shader->program_, stages[1]);
  // Fixed attribute locations shared by every mesh (see GpuMesh).
  glBindAttribLocation(shader->program_, 0, "a_position");
  glBindAttribLocation(shader->program_, 1, "a_normal");
  glBindAttribLocation(shader->program_, 2, "a_uv");
  glLinkProgram(shader->program_);
  cleanup();
  GLint linked = GL_FALSE;
  glGetProgramiv(shader->program_, GL_LINK_STATUS, &linked);
  if (!linked) {
    error = "shader '" + label + "': link failed\n" + infoLog(shader->program_, true);
    return nullptr;
  }
  return shader;
}

int Shader::uniform(const char* name) const {
  auto it = locations_.find(name);
  if (it != locations_.end()) return it->second;
  const int loc = glGetUniformLocation(program_, name);
  locations_.emplace(name, loc);
  return loc;
}

}  // namespace td
