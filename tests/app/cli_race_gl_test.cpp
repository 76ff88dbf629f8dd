// End-to-end checks that concurrent and interrupted runs lose nothing: two renders to one --out
// (exactly one wins, the other exits 2 and leaves nothing), two renders picking one default
// name (two files), SIGTERM before publishing (no temporary, no output), and bench's outputs
// published as one set. The races are forced with the stop-before-publish hook
// (runSpeculaStopping), not by timing.
#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <thread>

#include <gtest/gtest.h>

#include "core/image/image_io.h"
#include "tests/support/process.h"
#include "tests/support/test_gltf.h"

namespace specula {
namespace {

namespace fs = std::filesystem;
using test::runSpecula;
using test::runSpeculaStopping;

std::string writeQuad(const std::string& dir) {
  test::TestScene scene;
  scene.meshes = {test::quadFacingZ(0.5f, glm::vec4(0.0f, 1.0f, 0.0f, 1.0f))};
  scene.cameraEye = glm::vec3(0, 0, 3);
  scene.sceneExtras = R"({"specula": {"ambient": 1.0}})";
  return test::writeTestGltf(dir + "/quad.gltf", scene);
}

std::vector<std::string> render(const std::string& scene, const char* background,
                                std::vector<std::string> more = {}) {
  std::vector<std::string> args = {"render", scene, "--size", "16x16", "--background", background};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The corner's background of a whole image at `path`: 'r' or 'b' (or '?').
char cornerColour(const std::string& path) {
  auto image = readImage(path);
  if (!image || image->width() != 16 || image->height() != 16) return '?';
  const glm::vec4 c = image->at(0, 0);
  if (c.r > 0.9f && c.b < 0.1f) return 'r';
  if (c.b > 0.9f && c.r < 0.1f) return 'b';
  return '?';
}

TEST(CliRace, SecondRenderToOneOutLosesWithExitTwoAndLeavesNothing) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  const std::string out = dir + "/r.png";
  test::ProcessResult other;
  // The first run has rendered and written its temporary; the second renders and publishes
  // before the first publishes.
  const auto first = runSpeculaStopping(render(scene, "1,0,0", {"--out", out}), [&](int) {
    other = runSpecula(render(scene, "0,0,1", {"--out", out}));
  });
  EXPECT_EQ(other.exitCode, 0) << other.err;
  EXPECT_EQ(first.exitCode, 2) << first.err;
  EXPECT_EQ(first.err.rfind("specula: " + out + ": file exists", 0), 0u) << first.err;
  EXPECT_NE(first.err.find("--force"), std::string::npos) << first.err;
  EXPECT_EQ(std::count(first.err.begin(), first.err.end(), '\n'), 1) << first.err;
  EXPECT_EQ(cornerColour(out), 'b');  // the winner's, whole
  EXPECT_TRUE(test::temporaryFilesIn(dir).empty());

  // With --force the later publish replaces, as asked.
  const auto forced = runSpeculaStopping(render(scene, "1,0,0", {"--out", out, "--force"}),
                                         [&](int) { runSpecula(render(scene, "0,0,1", {"--out", out, "--force"})); });
  EXPECT_EQ(forced.exitCode, 0) << forced.err;
  EXPECT_EQ(cornerColour(out), 'r');
}

// Really concurrent, several times: however the two interleave, exactly one wins and the file
// is its image, whole.
TEST(CliRace, ConcurrentRendersToOneOutExactlyOneSucceeds) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  for (int attempt = 0; attempt < 4; ++attempt) {
    const std::string out = dir + "/r" + std::to_string(attempt) + ".png";
    test::ProcessResult red, blue;
    std::thread a([&] { red = runSpecula(render(scene, "1,0,0", {"--out", out})); });
    std::thread b([&] { blue = runSpecula(render(scene, "0,0,1", {"--out", out})); });
    a.join();
    b.join();
    ASSERT_TRUE((red.exitCode == 0 && blue.exitCode == 2) || (red.exitCode == 2 && blue.exitCode == 0))
        << "red " << red.exitCode << ": " << red.err << "blue " << blue.exitCode << ": " << blue.err;
    const test::ProcessResult& loser = red.exitCode == 2 ? red : blue;
    EXPECT_NE(loser.err.find(out + ": file exists"), std::string::npos) << loser.err;
    EXPECT_EQ(cornerColour(out), red.exitCode == 0 ? 'r' : 'b');
  }
  EXPECT_TRUE(test::temporaryFilesIn(dir).empty());
}

TEST(CliRace, ConcurrentDefaultNamesGiveTwoFiles) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  test::ProcessResult other;
  // Both choose quad.png; the second publishes it first, the first then takes quad-1.png.
  const auto first = runSpeculaStopping(render(scene, "1,0,0"),
                                        [&](int) { other = runSpecula(render(scene, "0,0,1"), dir); },
                                        dir);
  ASSERT_EQ(other.exitCode, 0) << other.err;
  ASSERT_EQ(first.exitCode, 0) << first.err;
  EXPECT_NE(other.out.find("wrote       quad.png"), std::string::npos) << other.out;
  EXPECT_NE(first.out.find("wrote       quad-1.png"), std::string::npos) << first.out;
  EXPECT_EQ(cornerColour(dir + "/quad.png"), 'b');
  EXPECT_EQ(cornerColour(dir + "/quad-1.png"), 'r');
  EXPECT_TRUE(test::temporaryFilesIn(dir).empty());
}

TEST(CliRace, SigtermBeforePublishingLeavesNoTemporaryAndNoOutput) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  std::vector<std::string> seen;
  const auto r = runSpeculaStopping(
      render(scene, "1,0,0", {"--out", dir + "/x.png", "--stats-json", dir + "/x.json"}),
      [&](int pid) {
        seen = test::temporaryFilesIn(dir);  // the image's and the statistics' temporaries
        kill(pid, SIGTERM);
      });
  EXPECT_EQ(seen.size(), 2u);
  EXPECT_EQ(r.exitCode, 128 + SIGTERM) << r.err;
  EXPECT_TRUE(test::temporaryFilesIn(dir).empty());
  EXPECT_FALSE(fs::exists(dir + "/x.png"));
  EXPECT_FALSE(fs::exists(dir + "/x.json"));
}

const std::string kScene = std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/paper_c.gltf";

std::vector<std::string> tinyBench(const std::string& out, const char* chartSize) {
  return {"bench", kScene, "--sweep", "method=traditional", "--size", "24x18", "--frames", "1",
          "--warmup", "0", "--out-dir", out, "--chart-size", chartSize, "--no-baselines"};
}

const char* const kBenchFiles[] = {"bench.csv", "bench.json", "bench.md", "chart-paper_c.png"};

std::map<std::string, std::string> benchSet(const std::string& out) {
  std::map<std::string, std::string> files;
  for (const char* name : kBenchFiles)
    if (fs::exists(out + "/" + name)) files[name] = bytesOf(out + "/" + name);
  return files;
}

// A TERM while bench writes its outputs leaves the earlier set whole, not new tables beside
// old charts.
TEST(CliRace, BenchInterruptedBeforePublishingKeepsTheEarlierSet) {
  const std::string out = test::freshTestDir() + "/bench";
  ASSERT_EQ(runSpecula(tinyBench(out, "400x300")).exitCode, 0);
  const auto before = benchSet(out);
  ASSERT_EQ(before.size(), 4u);
  std::size_t temporaries = 0;
  std::vector<std::string> args = tinyBench(out, "420x320");
  args.push_back("--force");
  const auto r = runSpeculaStopping(args, [&](int pid) {
    temporaries = test::temporaryFilesIn(out).size();
    kill(pid, SIGTERM);
  });
  EXPECT_EQ(temporaries, 4u);
  EXPECT_EQ(r.exitCode, 128 + SIGTERM) << r.err;
  EXPECT_TRUE(benchSet(out) == before);
  EXPECT_TRUE(test::temporaryFilesIn(out).empty());
}

// One file of the set taken meanwhile by another run: none of this run's files is published.
TEST(CliRace, BenchPublishesAllOrNone) {
  const std::string out = test::freshTestDir() + "/bench";
  const std::string chart = out + "/chart-paper_c.png";
  const auto r = runSpeculaStopping(tinyBench(out, "400x300"),
                                    [&](int) { std::ofstream(chart) << "another run's chart"; });
  EXPECT_EQ(r.exitCode, 2) << r.err;
  // The error is a line of its own (a slow run, e.g. under AddressSanitizer, prints its
  // progress bar before it).
  const std::size_t at = r.err.find("specula: " + chart + ": file exists");
  ASSERT_NE(at, std::string::npos) << r.err;
  EXPECT_TRUE(at == 0 || r.err[at - 1] == '\n') << r.err;
  const auto left = benchSet(out);
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left.begin()->second, "another run's chart");
  EXPECT_TRUE(test::temporaryFilesIn(out).empty());
}

}  // namespace
}  // namespace specula
