#include "Shader.h"
#include "core/ErrorId.h"

#include <cerrno>
#include <cstring>
#include <algorithm>
#include <fstream>
#include <iomanip>
#include <memory>
#include <regex>
#include <set>
#include <sstream>

#include "core/MappedFile.h"
#include "platform/ShaderSource.h"
#include "platform/gl.h"

namespace td {

namespace {

bool readFile(const std::string& path, std::string& out, std::string& error) {
  std::string cause;
  if (readTextFile(path, out, cause, &InputLimits::shaderFileBytes)) return true;
  if (cause.rfind(path + ": ", 0) == 0) cause.erase(0, path.size() + 2);
  error = "cannot open shader '" + path + "': " + cause;  // the cause ends with its id
  return false;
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
    error = withErrorId(ErrorId::ShaderCompile, fileName + ": #include nested too deeply (a cycle?)");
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
    // Include-once: a file pulled in twice in one stage (frame.glsl by two includes) would
    // redeclare its uniforms.
    if (std::find(files.begin(), files.end(), m[1].str()) != files.end()) {
      out += "\n";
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

std::unique_ptr<Shader> Shader::load(platform::Api api, const std::string& dir,
                                     const std::string& name,
                                     const std::vector<std::string>& defines, std::string& error,
                                     std::vector<std::string>* filesRead) {
  std::string vs, fs;
  if (!readFile(dir + "/" + name + ".vert", vs, error)) return nullptr;
  if (!readFile(dir + "/" + name + ".frag", fs, error)) return nullptr;
  return fromSources(api, name, vs, fs, defines, error, dir, filesRead);
}

std::unique_ptr<Shader> Shader::fromSources(platform::Api api, const std::string& name,
                                            const std::string& vertexBody,
                                            const std::string& fragmentBody,
                                            const std::vector<std::string>& defines,
                                            std::string& error, const std::string& includeDir,
                                            std::vector<std::string>* filesRead) {
  using platform::ShaderStage;
  const std::string dir = includeDir.empty() ? platform::shaderDirectory() : includeDir;
  if (filesRead) filesRead->clear();
  std::string label = name;
  for (const auto& d : defines) label += "+" + d;

  unsigned stages[2] = {0, 0};
  std::vector<std::string> declarations;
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
    if (filesRead) {
      filesRead->push_back(dir + "/" + name + ext);
      for (size_t f = 1; f < files.size(); ++f) filesRead->push_back(dir + "/" + files[f]);
    }
    const std::string full = platform::assembleShader(api, stage, defines, expanded);
    declarations.push_back(expanded);
    stages[i] = glCreateShader(stage == ShaderStage::Vertex ? GL_VERTEX_SHADER : GL_FRAGMENT_SHADER);
    const char* text = full.c_str();
    glShaderSource(stages[i], 1, &text, nullptr);
    glCompileShader(stages[i]);
    GLint ok = GL_FALSE;
    glGetShaderiv(stages[i], GL_COMPILE_STATUS, &ok);
    if (!ok) {
      error = withErrorId(ErrorId::ShaderCompile,
                          formatShaderError(label, platform::stageName(stage),
                                            infoLog(stages[i], false), full, files));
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
  glBindAttribLocation(shader->program_, 3, "a_tangent");
  glLinkProgram(shader->program_);
  cleanup();
  GLint linked = GL_FALSE;
  glGetProgramiv(shader->program_, GL_LINK_STATUS, &linked);
  if (!linked) {
    error = withErrorId(ErrorId::ShaderCompile,
                        "shader '" + label + "': link failed\n" + infoLog(shader->program_, true));
    return nullptr;
  }
  shader->reflect();
  // `uniform TYPE NAME;` or `uniform TYPE NAME[N];` (block members have no `uniform`).
  static const std::regex declRe(
      R"(\buniform\s+(?:(?:lowp|mediump|highp)\s+)?([A-Za-z_]\w*)\s+([A-Za-z_]\w*)\s*[;\[])");
  for (const std::string& text : declarations)
    for (auto it = std::sregex_iterator(text.begin(), text.end(), declRe);
         it != std::sregex_iterator(); ++it)
      shader->declared_[(*it)[2].str()] = (*it)[1].str();
  return shader;
}

std::string Shader::declaredType(std::string_view name) const {
  auto it = declared_.find(name);
  return it == declared_.end() ? std::string() : it->second;
}

const char* uniformTypeName(UniformType t) {
  switch (t) {
    case UniformType::Float: return "float";
    case UniformType::Vec2: return "vec2";
    case UniformType::Vec3: return "vec3";
    case UniformType::Vec4: return "vec4";
    case UniformType::Int: return "int";
    case UniformType::IVec4: return "ivec4";
    case UniformType::Mat3: return "mat3";
    case UniformType::Mat4: return "mat4";
    case UniformType::Sampler2D: return "sampler2D";
    case UniformType::Other: return "other";
  }
  return "other";
}

static UniformType fromGlType(GLenum t) {
  switch (t) {
    case GL_FLOAT: return UniformType::Float;
    case GL_FLOAT_VEC2: return UniformType::Vec2;
    case GL_FLOAT_VEC3: return UniformType::Vec3;
    case GL_FLOAT_VEC4: return UniformType::Vec4;
    case GL_INT: return UniformType::Int;
    case GL_INT_VEC4: return UniformType::IVec4;
    case GL_FLOAT_MAT3: return UniformType::Mat3;
    case GL_FLOAT_MAT4: return UniformType::Mat4;
    case GL_SAMPLER_2D: return UniformType::Sampler2D;
    default: return UniformType::Other;
  }
}

void Shader::reflect() {
  GLint count = 0, maxLength = 0;
  glGetProgramiv(program_, GL_ACTIVE_UNIFORMS, &count);
  glGetProgramiv(program_, GL_ACTIVE_UNIFORM_MAX_LENGTH, &maxLength);
  std::string buffer(static_cast<size_t>(std::max(maxLength, 1)), '\0');
  for (GLuint i = 0; i < GLuint(count); ++i) {
    GLint blockIndex = -1;
    glGetActiveUniformsiv(program_, 1, &i, GL_UNIFORM_BLOCK_INDEX, &blockIndex);
    if (blockIndex != -1) continue;  // block members are set through their buffer
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(program_, i, GLsizei(buffer.size()), &length, &size, &type, buffer.data());
    std::string name(buffer.data(), size_t(length));
    if (name.size() > 3 && name.compare(name.size() - 3, 3, "[0]") == 0) name.resize(name.size() - 3);
    UniformInfo info{name, glGetUniformLocation(program_, name.c_str()), fromGlType(type), size};
    byName_[name] = uniforms_.size();
    uniforms_.push_back(std::move(info));
  }
  GLint blocks = 0;
  glGetProgramiv(program_, GL_ACTIVE_UNIFORM_BLOCKS, &blocks);
  for (GLuint b = 0; b < GLuint(blocks); ++b) {
    char name[128] = {};
    GLsizei length = 0;
    glGetActiveUniformBlockName(program_, b, sizeof name, &length, name);
    blocks_.emplace_back(name, size_t(length));
    // GLSL ES 3.00 has no layout(binding = N): blocks are attached here, by name.
    if (blocks_.back() == kFrameBlockName) glUniformBlockBinding(program_, b, kFrameBlockBinding);
    if (blocks_.back() == kSsaoBlockName) glUniformBlockBinding(program_, b, kSsaoBlockBinding);
  }
}

const UniformInfo* Shader::find(std::string_view name) const {
  auto it = byName_.find(name);
  return it == byName_.end() ? nullptr : &uniforms_[it->second];
}

int Shader::uniform(std::string_view name) const {
  const UniformInfo* u = find(name);
  return u ? u->location : -1;
}

}  // namespace td
