// Shader and Program objects. Compile and link failures are expected errors (a user-edited
// shader, a driver without a feature) and come back as Result carrying the driver's info log,
// one line per log line, each prefixed with the shader or program name. Free of GL headers.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "core/base/result.h"
#include "core/gl/shader_file.h"
#include "core/gl/types.h"

namespace specula::gl {

class Shader {
 public:
  Shader() = default;
  // `name` identifies the source in messages, e.g. "forward.frag". On failure the message is
  // "forward.frag: fragment shader failed to compile" followed by "\nforward.frag: <log line>"
  // for every line of the info log.
  static Result<Shader> compile(ShaderStage stage, std::string_view source, std::string name);

  bool valid() const { return mName.get() != 0; }
  std::uint32_t id() const { return mName.get(); }
  ShaderStage stage() const { return mStage; }
  const std::string& name() const { return mLabel; }

 private:
  detail::UniqueName<ObjectKind::Shader, detail::deleteShader> mName;
  ShaderStage mStage = ShaderStage::Vertex;
  std::string mLabel;
};

struct ShaderSource {
  ShaderStage stage;
  std::string_view source;
  std::string name;  // e.g. "forward.vert"
};

// One stage of a program made from an embedded shader file (core/gl/shader_file.h): the file's
// name and the variant's #define lines.
struct ShaderFileStage {
  ShaderStage stage;
  std::string_view file;  // e.g. "forward.frag.glsl"
  std::string defines;    // whole lines, e.g. "#define LOOKUP 3\n"; may be empty
};

class Program {
 public:
  Program() = default;
  // Links already compiled shaders. Failure: "<name>: link failed" then "\n<name>: <log line>".
  static Result<Program> link(std::string name, const std::vector<const Shader*>& shaders);
  // Compiles every source then links; the first failure is returned.
  static Result<Program> build(std::string name, const std::vector<ShaderSource>& sources);
  // The same from embedded files: each stage's file found in `files` (a missing name is a bug)
  // and given its defines (gl::shaderSource), so driver messages name the file and its line.
  static Result<Program> build(std::string name, std::span<const ShaderFile> files,
                               const std::vector<ShaderFileStage>& stages);

  // -1 when the program has no active uniform of that name (setters ignore -1).
  int uniformLocation(const char* uniform) const;

  // glProgramUniform*: no need to bind the program first.
  void set(int location, int value) const;
  void set(int location, float value) const;
  void set(int location, const glm::vec2& value) const;
  void set(int location, const glm::vec3& value) const;
  void set(int location, const glm::vec4& value) const;
  void set(int location, const glm::mat3& value) const;
  void set(int location, const glm::mat4& value) const;
  // An array uniform from `location` (its element 0) on: element i at location + i.
  void set(int location, std::span<const glm::vec4> values) const;

  bool valid() const { return mName.get() != 0; }
  std::uint32_t id() const { return mName.get(); }
  const std::string& name() const { return mLabel; }

 private:
  detail::UniqueName<ObjectKind::Program, detail::deleteProgram> mName;
  std::string mLabel;
};

}  // namespace specula::gl
