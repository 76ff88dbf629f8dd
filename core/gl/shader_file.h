// Shader files embedded into the binary at build time (cmake/SpeculaShaders.cmake) and the
// source a program compiles from one: its #version line, then the variant's #defines, then a
// #line directive so that the driver's messages give the file's own line numbers. Free of GL
// headers.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace specula::gl {

struct ShaderFile {
  std::string_view name;  // e.g. "forward.frag.glsl"
  std::string_view text;  // the whole file; its first line is the #version directive
};

// The file named `name` in `files`. A missing name is a bug (the table is generated from the
// build's list of files): checked, aborts with the name.
const ShaderFile& findShaderFile(std::span<const ShaderFile> files, std::string_view name);

// The file's text with `defines` (whole lines, e.g. "#define LOOKUP 3\n") inserted after its
// first line and "#line 2" after them. Precondition: the first line is a #version directive.
std::string shaderSource(const ShaderFile& file, std::string_view defines);

// The same, with every line `#include "NAME"` replaced by the text of the file NAME of `files`
// (an include-only file: no #version line, no includes of its own) between #line directives,
// so that the driver's messages give the included file's lines as source string 1 and the
// includer's as string 0. An unknown name is a bug (checked, as in findShaderFile).
std::string shaderSource(std::span<const ShaderFile> files, const ShaderFile& file,
                         std::string_view defines);

}  // namespace specula::gl
