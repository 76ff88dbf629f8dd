# Writes OUTPUT, a C++ file that defines `std::span<const gl::ShaderFile> FUNCTION()` over the
# texts of FILES (cmake -P; see SpeculaShaders.cmake). Each text is a raw string literal.
set(entries "")
foreach(path IN LISTS FILES)
  file(READ "${path}" text)
  get_filename_component(name "${path}" NAME)
  if(text MATCHES "\\)specula_glsl\"")
    message(FATAL_ERROR "${path}: contains the literal's delimiter )specula_glsl\"")
  endif()
  string(APPEND entries "    {\"${name}\", R\"specula_glsl(${text})specula_glsl\"},\n")
endforeach()
set(content "// Generated from the shader files by cmake/EmbedShaders.cmake: edit those instead.
#include <span>

#include \"core/gl/shader_file.h\"

namespace specula {

std::span<const gl::ShaderFile> ${FUNCTION}() {
  static constexpr gl::ShaderFile kFiles[] = {
${entries}  };
  return kFiles;
}

}  // namespace specula
")
file(WRITE "${OUTPUT}" "${content}")
