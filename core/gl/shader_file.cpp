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

std::string shaderSource(std::span<const ShaderFile> files, const ShaderFile& file,
                         std::string_view defines) {
  const std::string source = shaderSource(file, defines);
  constexpr std::string_view kInclude = "#include \"";
  std::string out;
  out.reserve(source.size());
  int next = 0;  // the includer's line number of the next line, from its "#line 2" on
  std::size_t at = 0;
  while (at < source.size()) {
    std::size_t end = source.find('\n', at);
    if (end == std::string::npos) end = source.size();
    const std::string_view text(source.data() + at, end - at);
    const int line = next > 0 ? next++ : 0;
    if (text == "#line 2") next = 2;
    if (text.substr(0, kInclude.size()) == kInclude && text.back() == '"') {
      const std::string_view name = text.substr(kInclude.size(), text.size() - kInclude.size() - 1);
      const ShaderFile& included = findShaderFile(files, name);
      SPECULA_CHECK_MSG(included.text.substr(0, 8) != "#version",
                        ("shader include " + std::string(name) + " has a #version line").c_str());
      out += "#line 1 1\n";
      out += included.text;
      if (!included.text.empty() && included.text.back() != '\n') out += '\n';
      out += "#line " + std::to_string(line + 1) + " 0\n";
    } else {
      out.append(text);
      out += '\n';
    }
    at = end + 1;
  }
  return out;
}

}  // namespace specula::gl
