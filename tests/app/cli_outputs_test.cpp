// End-to-end checks that a command's own outputs never share a file: the same path spelled
// differently, or one existing file reached through a symlink or a hard link, is refused
// before any work (exit 2, one line naming both options), and nothing is written.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "tests/support/process.h"
#include "tests/support/test_gltf.h"

namespace specula {
namespace {

namespace fs = std::filesystem;
using test::runSpecula;

std::string writeQuad(const std::string& dir) {
  test::TestScene scene;
  scene.meshes = {test::quadFacingZ(1.0f, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f))};
  scene.cameraEye = glm::vec3(0, 0, 3);
  return test::writeTestGltf(dir + "/quad.gltf", scene);
}

std::string contentsOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void expectRefused(const test::ProcessResult& r, const std::string& optionA,
                   const std::string& optionB, const std::string& path) {
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(r.err.rfind("specula: " + optionA + " and " + optionB + " are the same file", 0), 0u)
      << r.err;
  EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;  // refused before any work
}

TEST(CliOutputs, RenderRefusesStatsJsonOnTheImagesPath) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  fs::create_directories(dir + "/sub");
  const std::string absolute = dir + "/x.png";
  for (const auto& [out, stats] :
       {std::pair<std::string, std::string>{"x.png", "x.png"}, {"x.png", "./x.png"},
        {"sub/../x.png", "x.png"}, {"x.png", absolute}}) {
    const auto r = runSpecula(
        {"render", scene, "--size", "8x8", "--out", out, "--stats-json", stats, "--force"}, dir);
    expectRefused(r, "--out", "--stats-json", "x.png");
    EXPECT_FALSE(fs::exists(dir + "/x.png")) << out << " " << stats;
  }
  // Without --out the default name (quad.png) is the image's path too.
  expectRefused(runSpecula({"render", scene, "--size", "8x8", "--stats-json", "quad.png"}, dir),
                "--out", "--stats-json", "quad.png");
  EXPECT_TRUE(test::temporaryFilesIn(dir).empty());
}

TEST(CliOutputs, AnExistingFileThroughASymlinkOrHardLinkIsTheSameFile) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  std::ofstream(dir + "/x.png") << "the user's file";
  fs::create_symlink("x.png", dir + "/soft.png");
  fs::create_hard_link(dir + "/x.png", dir + "/hard.json");
  fs::create_directory_symlink(dir, dir + "/here");
  for (const char* other : {"soft.png", "hard.json", "here/x.png"}) {
    const auto r = runSpecula(
        {"render", scene, "--size", "8x8", "--out", "x.png", "--stats-json", other, "--force"}, dir);
    expectRefused(r, "--out", "--stats-json", other);
  }
  EXPECT_EQ(contentsOf(dir + "/x.png"), "the user's file");
}

TEST(CliOutputs, ReferenceRefusesTheMaskOnTheImagesPath) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  expectRefused(runSpecula({"reference", scene, "--size", "8x8", "--out", "x.exr", "--mask",
                            "./x.exr", "--force"},
                           dir),
                "--out", "--mask", "x.exr");
  EXPECT_FALSE(fs::exists(dir + "/x.exr"));
  // Two different files are still fine.
  const auto r = runSpecula(
      {"reference", scene, "--size", "8x8", "--out", "x.exr", "--mask", "m.exr"}, dir);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/x.exr") && fs::exists(dir + "/m.exr"));
}

TEST(CliOutputs, StabilityRefusesTwoTablesOnOnePath) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  expectRefused(runSpecula({"stability", scene, "--csv", "t.txt", "--markdown", "sub/../t.txt"},
                           dir),
                "--csv", "--markdown", "t.txt");
}

}  // namespace
}  // namespace specula
