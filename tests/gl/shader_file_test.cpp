// Shader sources from embedded files: the variant's defines after #version, and include-only
// files pasted where `#include "NAME"` stands, between #line directives that keep the driver's
// line numbers those of each file (string 0 the includer, string 1 the included file).
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "core/gl/shader_file.h"

namespace specula::gl {
namespace {

TEST(ShaderFile, DefinesFollowTheVersionLine) {
  const ShaderFile file{"a.frag.glsl", "#version 450 core\nvoid main() {}\n"};
  EXPECT_EQ(shaderSource(file, "#define X 1\n"),
            "#version 450 core\n#define X 1\n#line 2\nvoid main() {}\n");
}

TEST(ShaderFile, IncludesArePastedWithTheirOwnLineNumbers) {
  const std::array<ShaderFile, 2> files = {
      ShaderFile{"a.frag.glsl", "#version 450 core\nfloat a;\n#include \"b.glsl\"\nfloat c;\n"},
      ShaderFile{"b.glsl", "float b1;\nfloat b2;\n"}};
  const std::string source = shaderSource(files, files[0], "#define X 1\n");
  // Line 3 of a.frag.glsl is the directive: b.glsl is string 1 from its line 1, and a.frag.glsl
  // goes on at its line 4.
  EXPECT_EQ(source,
            "#version 450 core\n#define X 1\n#line 2\nfloat a;\n#line 1 1\nfloat b1;\nfloat b2;\n"
            "#line 4 0\nfloat c;\n");
}

TEST(ShaderFile, AFileWithoutIncludesIsUnchanged) {
  const std::array<ShaderFile, 1> files = {ShaderFile{"a.vert.glsl", "#version 450 core\nvoid main() {}\n"}};
  EXPECT_EQ(shaderSource(files, files[0], ""), shaderSource(files[0], ""));
}

}  // namespace
}  // namespace specula::gl
