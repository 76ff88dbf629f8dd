// Shader and Program objects (see program.h).
#include "core/gl/program.h"

#include <sstream>

#include <epoxy/gl.h>
#include <glm/gtc/type_ptr.hpp>

#include "core/gl/gl_enums.h"

namespace specula::gl {

void detail::deleteShader(std::uint32_t name) { glDeleteShader(name); }
void detail::deleteProgram(std::uint32_t name) {
  // A deleted program that is still current lives on until it is replaced, and its name is
  // then invalid: code that saved GL_CURRENT_PROGRAM to restore it (the UI renderer) would
  // raise GL_INVALID_VALUE. So a program never stays current past its destruction.
  GLint current = 0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &current);
  if (static_cast<std::uint32_t>(current) == name) glUseProgram(0);
  glDeleteProgram(name);
}

namespace {

// "<headline>" then "\n<prefix>: <line>" for every non-empty line of the info log.
std::string formatLog(const std::string& headline, const std::string& prefix,
                      const std::string& log) {
  std::string message = headline;
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) message += "\n" + prefix + ": " + line;
  }
  return message;
}

std::string shaderLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) glGetShaderInfoLog(shader, length, nullptr, log.data());
  while (!log.empty() && log.back() == '\0') log.pop_back();
  return log;
}

std::string programLog(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) glGetProgramInfoLog(program, length, nullptr, log.data());
  while (!log.empty() && log.back() == '\0') log.pop_back();
  return log;
}

}  // namespace

Result<Shader> Shader::compile(ShaderStage stage, std::string_view source, std::string name) {
  Shader shader;
  shader.mName = detail::UniqueName<ObjectKind::Shader, detail::deleteShader>(glCreateShader(toGL(stage)));
  shader.mStage = stage;
  shader.mLabel = std::move(name);
  const GLuint id = shader.mName.get();
  const GLchar* text = source.data();
  const auto length = static_cast<GLint>(source.size());
  glShaderSource(id, 1, &text, &length);
  glCompileShader(id);
  GLint compiled = GL_FALSE;
  glGetShaderiv(id, GL_COMPILE_STATUS, &compiled);
  if (compiled != GL_TRUE) {
    return makeError(formatLog(
        shader.mLabel + ": " + toString(stage) + " shader failed to compile", shader.mLabel,
        shaderLog(id)));
  }
  glObjectLabel(GL_SHADER, id, static_cast<GLsizei>(shader.mLabel.size()), shader.mLabel.data());
  return shader;
}

Result<Program> Program::link(std::string name, const std::vector<const Shader*>& shaders) {
  Program program;
  program.mName = detail::UniqueName<ObjectKind::Program, detail::deleteProgram>(glCreateProgram());
  program.mLabel = std::move(name);
  const GLuint id = program.mName.get();
  for (const Shader* shader : shaders) glAttachShader(id, shader->id());
  glLinkProgram(id);
  for (const Shader* shader : shaders) glDetachShader(id, shader->id());
  GLint linked = GL_FALSE;
  glGetProgramiv(id, GL_LINK_STATUS, &linked);
  if (linked != GL_TRUE) {
    return makeError(formatLog(program.mLabel + ": link failed", program.mLabel, programLog(id)));
  }
  glObjectLabel(GL_PROGRAM, id, static_cast<GLsizei>(program.mLabel.size()),
                program.mLabel.data());
  return program;
}

Result<Program> Program::build(std::string name, const std::vector<ShaderSource>& sources) {
  std::vector<Shader> shaders;
  shaders.reserve(sources.size());
  for (const ShaderSource& source : sources) {
    Result<Shader> shader = Shader::compile(source.stage, source.source, source.name);
    if (!shader) return shader.error();
    shaders.push_back(std::move(shader).value());
  }
  std::vector<const Shader*> pointers;
  for (const Shader& shader : shaders) pointers.push_back(&shader);
  return link(std::move(name), pointers);
}

Result<Program> Program::build(std::string name, std::span<const ShaderFile> files,
                               const std::vector<ShaderFileStage>& stages) {
  std::vector<std::string> texts;
  texts.reserve(stages.size());
  std::vector<ShaderSource> sources;
  sources.reserve(stages.size());
  for (const ShaderFileStage& stage : stages) {
    texts.push_back(shaderSource(files, findShaderFile(files, stage.file), stage.defines));
    sources.push_back({stage.stage, texts.back(), std::string(stage.file)});
  }
  return build(std::move(name), sources);
}

int Program::uniformLocation(const char* uniform) const {
  return glGetUniformLocation(mName.get(), uniform);
}

void Program::set(int location, int value) const {
  if (location >= 0) glProgramUniform1i(mName.get(), location, value);
}
void Program::set(int location, float value) const {
  if (location >= 0) glProgramUniform1f(mName.get(), location, value);
}
void Program::set(int location, const glm::vec2& value) const {
  if (location >= 0) glProgramUniform2fv(mName.get(), location, 1, glm::value_ptr(value));
}
void Program::set(int location, const glm::vec3& value) const {
  if (location >= 0) glProgramUniform3fv(mName.get(), location, 1, glm::value_ptr(value));
}
void Program::set(int location, const glm::vec4& value) const {
  if (location >= 0) glProgramUniform4fv(mName.get(), location, 1, glm::value_ptr(value));
}
void Program::set(int location, const glm::mat3& value) const {
  if (location >= 0) {
    glProgramUniformMatrix3fv(mName.get(), location, 1, GL_FALSE, glm::value_ptr(value));
  }
}
void Program::set(int location, std::span<const glm::vec4> values) const {
  if (location >= 0 && !values.empty()) {
    glProgramUniform4fv(mName.get(), location, static_cast<GLsizei>(values.size()),
                        glm::value_ptr(values[0]));
  }
}

void Program::set(int location, const glm::mat4& value) const {
  if (location >= 0) {
    glProgramUniformMatrix4fv(mName.get(), location, 1, GL_FALSE, glm::value_ptr(value));
  }
}

}  // namespace specula::gl
