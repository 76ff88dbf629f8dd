// Embedded shader files and their variant sources (see shader_file.h).
#include "core/gl/shader_file.h"

#include "core/base/check.h"

namespace specula::gl {

const ShaderFile& findShaderFile(std::span<const ShaderFile> files, std::string_view name) {
  for (const ShaderFile& file : files) {
    if (file.name == name) return file;
  }
  SPECULA_CHECK_MSG(false, ("no embedded shader file named " + std::string(name)).c_str());
  return files.front();
}

std::string shaderSource(const ShaderFile& file, std::string_view defines) {
  const std::size_t end = file.text.find('\n');
  SPECULA_CHECK(end != std::string_view::npos && file.text.substr(0, 8) == "#version");
  std::string source;
  source.reserve(file.text.size() + defines.size() + 16);
  source.append(file.text.substr(0, end + 1));
  source.append(defines);
  source.append("#line 2\n");
  source.append(file.text.substr(end + 1));
  return source;
}

}  // namespace specula::gl
