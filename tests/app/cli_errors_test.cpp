// Every error is one line: a bad output path (a directory, a FIFO, a symlink loop, a name too
// long, an unsupported extension) is exit 2 before any work; control characters in echoed
// paths and values are escaped and long ones cut; libpng's own chatter about a broken PNG stays
// off stderr. No GL: SPECULA_EGL_PLATFORM names no platform, so a command that got as far as
// rendering would fail with exit 1 instead.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/image/image_io.h"
#include "tests/support/process.h"
#include "tests/support/test_gltf.h"

namespace specula {
namespace {

namespace fs = std::filesystem;

test::ProcessResult runWithoutGl(const std::vector<std::string>& args) {
  std::vector<std::string> all = {"SPECULA_EGL_PLATFORM=none-for-this-test", "timeout", "120",
                                  SPECULA_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  return test::runProcess("/usr/bin/env", all);
}

// Exit `code`, one line "specula: ..." holding `expected`.
void expectOneLine(const test::ProcessResult& r, int code, const std::string& expected) {
  EXPECT_EQ(r.exitCode, code) << expected << ": " << r.err;
  EXPECT_EQ(r.err.rfind("specula: ", 0), 0u) << r.err;
  ASSERT_FALSE(r.err.empty()) << expected;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line expected:\n" << r.err;
  EXPECT_NE(r.err.find(expected), std::string::npos) << "'" << expected << "' in " << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
}

std::string writeQuad(const std::string& dir) {
  test::TestScene scene;
  scene.meshes = {test::quadFacingZ(1.0f, glm::vec4(1.0f))};
  return test::writeTestGltf(dir + "/quad.gltf", scene);
}

std::string writePng(const std::string& path) {
  Image image(4, 4);
  EXPECT_TRUE(writeImage(path, image).ok());
  return path;
}

TEST(CliErrors, BadOutputPathsAreExitTwoBeforeAnyWork) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  const std::string png = writePng(dir + "/a.png");
  fs::create_directory(dir + "/folder.png");
  ASSERT_EQ(::mkfifo((dir + "/fifo.png").c_str(), 0600), 0);
  fs::create_symlink("loop", dir + "/loop");
  const std::string longName = dir + "/" + std::string(300, 'n') + ".png";
  struct Case {
    std::string out;
    std::string expected;
  };
  const Case cases[] = {
      {dir + "/folder.png", "folder.png: is a directory, not a file"},
      {dir + "/fifo.png", "fifo.png: is a FIFO (named pipe), not a file; refusing to replace it"},
      {dir + "/loop/x.png", "loop/x.png: Too many levels of symbolic links"},
      {longName, "...: File name too long"},
      {dir + "/a.png/x.png", "a.png/x.png: a part of the path before the name is not a folder"},
      {dir + "/x.bmp", "x.bmp: unsupported output format (use .png or .exr)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.out.substr(0, 120));
    expectOneLine(runWithoutGl({"render", scene, "--size", "16x16", "--out", c.out, "--force"}), 2,
                  c.expected);
    expectOneLine(runWithoutGl({"reference", scene, "--size", "16x16", "--out", c.out, "--force"}),
                  2, c.expected);
    expectOneLine(runWithoutGl({"compare", png, png, "--diff", c.out, "--force"}), 2, c.expected);
  }
  expectOneLine(runWithoutGl({"render", scene, "--size", "16x16", "--out", dir + "/o.png",
                              "--stats-json", dir + "/loop/s.json"}),
                2, "loop/s.json: Too many levels of symbolic links");
  expectOneLine(runWithoutGl({"bench", scene, "--out-dir", dir + "/loop"}), 2,
                "bench.csv: Too many levels of symbolic links");
  // An existing --diff without --force, and a text extension, before either image is read.
  expectOneLine(runWithoutGl({"compare", dir + "/missing.png", png, "--diff", png}), 2,
                "a.png: file exists; use --force to overwrite it");
  expectOneLine(runWithoutGl({"compare", png, png, "--diff", dir + "/d.txt"}), 2,
                "d.txt: unsupported output format");
  EXPECT_FALSE(fs::exists(dir + "/d.txt"));
  EXPECT_FALSE(fs::exists(dir + "/x.bmp"));
}

TEST(CliErrors, InputsThatAreNotFilesSaySo) {
  const std::string dir = test::freshTestDir();
  const std::string png = writePng(dir + "/a.png");
  fs::create_directory(dir + "/folder.png");
  ASSERT_EQ(::mkfifo((dir + "/fifo.png").c_str(), 0600), 0);
  fs::create_symlink("loop", dir + "/loop");
  expectOneLine(runWithoutGl({"compare", dir + "/folder.png", png}), 2,
                "folder.png: is a directory, not a file");
  expectOneLine(runWithoutGl({"compare", png, dir + "/fifo.png"}), 2,
                "fifo.png: is a FIFO (named pipe), not a file");
  expectOneLine(runWithoutGl({"compare", png, png, "--mask", dir + "/loop/m.png"}), 2,
                "loop/m.png: Too many levels of symbolic links");
}

// libpng prints "libpng error: ..." to stderr itself; that reason joins the one line instead.
TEST(CliErrors, BrokenPngIsOneLine) {
  const std::string dir = test::freshTestDir();
  const std::string png = writePng(dir + "/a.png");
  std::ifstream in(png, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 60u);
  std::ofstream(dir + "/cut.png", std::ios::binary) << bytes.substr(0, bytes.size() - 20);
  std::string badChunk = bytes;
  badChunk[37] = '\x01';  // the first chunk's type after IHDR: not a letter
  std::ofstream(dir + "/chunk.png", std::ios::binary) << badChunk;
  for (const char* name : {"cut.png", "chunk.png"}) {
    SCOPED_TRACE(name);
    const auto r = runWithoutGl({"compare", dir + "/" + name, png});
    expectOneLine(r, 2, std::string(name) + ": cannot ");
    EXPECT_EQ(r.err.find("libpng error"), std::string::npos) << r.err;
  }
}

TEST(CliErrors, EchoedTextIsEscapedAndCut) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  const std::string png = writePng(dir + "/a.png");
  auto r = runWithoutGl({"render", scene, "--size", "16x16", "--out", dir + "/a\nb\x1b[31m.bmp"});
  expectOneLine(r, 2, "a\\nb\\x1b[31m.bmp: unsupported output format");
  r = runWithoutGl({"info", dir + "/no\nsuch.gltf"});
  expectOneLine(r, 2, "no\\nsuch.gltf: file: no such file");
  r = runWithoutGl({"compare", png, dir + "/tab\there.png"});
  expectOneLine(r, 2, "tab\\there.png: no such file");
  // Values in the validators' messages and in CLI11's own.
  expectOneLine(runWithoutGl({"render", scene, "--camera", "1\n2"}), 2, "got '1\\n2'");
  expectOneLine(runWithoutGl({"render", scene, "--method", "x\ny"}), 2, "got 'x\\ny'");
  expectOneLine(runWithoutGl({"render", scene, "stray\x1b[2J"}), 2, "stray\\x1b[2J");
  const std::string longValue(5000, 'x');
  r = runWithoutGl({"render", scene, "--time", longValue});
  expectOneLine(r, 2, "--time");
  EXPECT_LT(r.err.size(), 1000u) << r.err;
  EXPECT_NE(r.err.find("..."), std::string::npos) << r.err;
}

}  // namespace
}  // namespace specula
