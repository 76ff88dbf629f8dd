// Bad values on the command line and in the files it names: each is exit 2 with one line
// naming the option or file (settings-file values out of the ranges the options have, a
// scene's radiance above the half-float maximum, a settings file that is a FIFO, a PNG header
// claiming 30000x30000, soak counts whose products overflow, --camera -1, empty --look-at,
// --diff-scale 0, a NaN mask), and a failed write to standard output is exit 1. No GL: every
// case fails first.
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/cli_common.h"
#include "core/image/image_io.h"
#include "tests/support/png_header.h"
#include "tests/support/process.h"
#include "tests/support/test_gltf.h"

namespace specula {
namespace {

namespace fs = std::filesystem;

// Runs specula under `timeout` (a regression blocks or loops instead of failing) and, where
// `memoryKiB` > 0 and the build allows it, an address-space limit (a regression allocates
// gigabytes instead of failing).
test::ProcessResult runGuarded(const std::vector<std::string>& args, long memoryKiB = 0) {
  std::string script = "exec timeout 120 \"$0\" \"$@\"";
#if !defined(__SANITIZE_ADDRESS__)  // ASan needs terabytes of address space
  if (memoryKiB > 0) script = "ulimit -v " + std::to_string(memoryKiB) + "; " + script;
#else
  (void)memoryKiB;
#endif
  std::vector<std::string> all = {"-c", script, SPECULA_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  return test::runProcess("/bin/sh", all);
}

// Exit 2, one line "specula: ..." holding every one of `expected`.
void expectBadInput(const test::ProcessResult& r, const std::vector<std::string>& expected,
                    const std::string& what) {
  EXPECT_EQ(r.exitCode, 2) << what << ": " << r.err;
  EXPECT_EQ(r.err.rfind("specula: ", 0), 0u) << what << ": " << r.err;
  ASSERT_FALSE(r.err.empty()) << what;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << what << ": one line expected:\n" << r.err;
  for (const std::string& text : expected)
    EXPECT_NE(r.err.find(text), std::string::npos) << what << ": '" << text << "' in " << r.err;
}

std::string writeQuad(const std::string& dir) {
  test::TestScene scene;
  scene.meshes = {test::quadFacingZ(1.0f, glm::vec4(1.0f))};
  return test::writeTestGltf(dir + "/quad.gltf", scene);
}

std::string animatedScene() {
  return std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/paper_d_animated.gltf";
}

TEST(CliValues, SettingsFileMustBeASmallRegularFile) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  ASSERT_EQ(::mkfifo((dir + "/fifo.json").c_str(), 0600), 0);
  fs::create_directory(dir + "/folder.json");
  std::ofstream(dir + "/big.json") << std::string(2 << 20, ' ');  // 2 MiB
  struct Case {
    std::string path;
    std::string expected;
  };
  const Case cases[] = {
      {dir + "/fifo.json", "fifo.json: is a FIFO (named pipe), not a regular file"},
      {dir + "/folder.json", "folder.json: is a directory"},
      {"/dev/urandom", "/dev/urandom: is a device, not a regular file"},
      {dir + "/big.json", "big.json: 2097152 bytes exceeds the 1048576-byte limit"},
  };
  for (const Case& c : cases) {
    expectBadInput(runGuarded({"render", scene, "--settings", c.path, "--out", dir + "/a.png"},
                              2000000),
                   {c.expected}, "render --settings " + c.path);
    // The viewer reads it before it opens a window.
    expectBadInput(runGuarded({"view", "--settings", c.path}, 2000000), {c.expected},
                   "view --settings " + c.path);
  }
  // The viewer's --script is read the same way.
  expectBadInput(runGuarded({"view", "--script", dir + "/fifo.json"}),
                 {"fifo.json: is a FIFO (named pipe), not a regular file"}, "view --script");
  EXPECT_FALSE(fs::exists(dir + "/a.png"));
}

// 30000x30000 RGBA would be 18 GB decoded: refused from the header, under a 2 GB limit.
TEST(CliValues, CompareRefusesAHugeHeaderBeforeAllocating) {
  const std::string dir = test::freshTestDir();
  const std::string bomb = test::writePngClaimingSize(dir + "/bomb.png", 30000, 30000);
  ASSERT_LT(fs::file_size(bomb), 1024u);  // a few hundred bytes
  const std::string small = test::writePngClaimingSize(dir + "/small.png", 2, 2);
  expectBadInput(runGuarded({"compare", bomb, small}, 2000000),
                 {"bomb.png: image is 30000x30000; at most 16384x16384 pixels are read"},
                 "compare bomb");
  expectBadInput(runGuarded({"compare", small, small, "--mask", bomb}, 2000000),
                 {"bomb.png: image is 30000x30000"}, "compare --mask bomb");
}

// Within the cap but more than memory allows: the error names the file, exit 2.
TEST(CliValues, OutOfMemoryReadingAnImageNamesTheFile) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "address-space limits do not work under AddressSanitizer";
#else
  const std::string dir = test::freshTestDir();
  const std::string claim = test::writePngClaimingSize(dir + "/claim.png", 16384, 16384);
  expectBadInput(runGuarded({"compare", claim, claim}, 1500000),
                 {"claim.png: out of memory reading a 16384x16384 image"}, "compare");
#endif
}

TEST(CliValues, SoakCountsAreRangedAndTheScheduleCheckedIn64Bits) {
  const std::string scene = animatedScene();
  struct Case {
    std::vector<std::string> args;
    std::string expected;
  };
  const Case cases[] = {
      // Once: 33 x 2147483647 wrapped, and the soak passed after one configuration.
      {{"--per-config", "2147483647"}, "--per-config: Value 2147483647 not in range 1 to 10000000"},
      // Once: "internal error: cannot create std::vector larger than max_size()".
      {{"--time-samples", "2000000000"}, "--time-samples"},
      {{"--time-samples", "-1"}, "--time-samples"},
      {{"--frames", "10000001"}, "--frames"},
      {{"--every", "2147483647"}, "--every"},
      {{"--warmup", "2147483647"}, "--warmup"},
      // Each in range, but the period lcm(33 x 100000, 3300001) is 1.1e13 frames.
      {{"--per-config", "100000", "--frames", "10000000"}, "too few"},
      {{"--time-samples", "9999999", "--frames", "10000000"}, "too few"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"soak", scene, "--size", "8x8", "--depths", "1,2,3"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    expectBadInput(runGuarded(args), {c.expected}, c.args[0] + " " + c.args[1]);
  }
}

TEST(CliValues, BadViewValuesAreRefusedInEveryCommand) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  const std::string out = dir + "/a.png";
  struct Case {
    std::vector<std::string> args;
    std::string expected;
  };
  const std::vector<Case> cases = {
      // -1 is the "not given" value inside: once it meant "the first camera".
      {{"render", scene, "--camera", "-1", "--out", out}, "--camera: expected a camera index"},
      {{"reference", scene, "--camera", "-1", "--out", dir + "/a.exr"}, "--camera"},
      {{"soak", scene, "--camera", "-1"}, "--camera"},
      {{"view", scene, "--camera", "-1"}, "--camera"},
      {{"render", scene, "--camera", "", "--out", out}, "--camera"},
      // Empty once meant "not given".
      {{"render", scene, "--look-at", "", "--out", out},
       "--look-at: expected 6 comma-separated numbers, got ''"},
      {{"reference", scene, "--look-at", "", "--out", dir + "/a.exr"}, "--look-at"},
      {{"render", scene, "--background", "", "--out", out}, "--background"},
      {{"render", scene, "--look-at", "0,0,1,0,0,nan", "--out", out}, "--look-at"},
      // The settings table's --depth: already refused; here in every command that has it.
      {{"render", scene, "--depth", "", "--out", out}, "--depth: expected scene or an integer"},
      {{"render", scene, "--depth", "-1", "--out", out}, "--depth"},
      {{"reference", scene, "--depth", "", "--out", dir + "/a.exr"}, "--depth"},
      {{"info", scene, "--depth", ""}, "--depth"},
      {{"info", scene, "--depth", "-1"}, "--depth"},
      {{"view", scene, "--depth", ""}, "--depth"},
  };
  for (const Case& c : cases) {
    std::string what;
    for (const std::string& arg : c.args) what += (what.empty() ? "" : " ") + arg;
    expectBadInput(runGuarded(c.args), {c.expected}, what);
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir + "/a.exr"));
}

// The values beside the render settings have one range each (core/render/frame/settings_io.h):
// a settings file's error names the file and the key, the option's names the option.
TEST(CliValues, SettingsFileValuesAreRangedLikeTheOptions) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  const std::string out = dir + "/a.png";
  const auto file = [&](const std::string& name, const std::string& json) {
    std::ofstream(dir + "/" + name) << json;
    return dir + "/" + name;
  };
  const std::string eye = R"("camera": {"eye": [0, 0, 3], "target": [0, 0, 0])";
  struct Case {
    std::string name, json, expected;
  };
  const std::vector<Case> files = {
      {"time.json", R"({"time": 1e300})",
       "time.json: time: 1e+300 is out of range [-100000, 100000]"},
      {"eye.json", R"({"camera": {"eye": [1e300, 0, 3], "target": [0, 0, 0]}})",
       "eye.json: camera.eye[0]: 1e+300 is out of range [-1e+18, 1e+18]"},
      {"planes.json", "{" + eye + R"(, "znear": 10, "zfar": 1}})",
       "planes.json: camera.zfar: 1 must be greater than znear 10"},
      {"fov.json", "{" + eye + R"(, "yfov": 1e-46}})",
       "fov.json: camera.yfov: 1e-46 is out of range"},
      {"version.json", R"({"version": 4294967297})", "version.json: version: expected 1"},
  };
  for (const Case& c : files) {
    const std::string path = file(c.name, c.json);
    const auto r = runGuarded({"render", scene, "--settings", path, "--out", out});
    expectBadInput(r, {c.expected}, "render --settings " + c.name);
    EXPECT_EQ(r.err.find("--time"), std::string::npos) << r.err;
    expectBadInput(runGuarded({"view", "--settings", path}), {c.expected},
                   "view --settings " + c.name);
  }
  const std::vector<Case> options = {
      {"--time", "1e300", "--time: 1e+300 is out of range [-100000, 100000]"},
      {"--time", "nan", "--time: nan is out of range"},
      {"--look-at", "1e300,0,3,0,0,0", "--look-at: 1e+300 is out of range [-1e+18, 1e+18]"},
      {"--look-at", "1e30,0,3,0,0,0", "--look-at: 1e+30 is out of range"},
      // The half-float maximum: a larger background would be Inf in the render targets.
      {"--background", "1e6,0,0", "--background: 1e+06 is out of range [0, 65504]"},
      {"--background", "0,-1,0", "--background: -1 is out of range [0, 65504]"},
  };
  for (const Case& c : options) {
    expectBadInput(runGuarded({"render", scene, c.name, c.json, "--out", out}), {c.expected},
                   "render " + c.name + " " + c.json);
    expectBadInput(runGuarded({"reference", scene, c.name, c.json, "--out", dir + "/a.exr"}),
                   {c.expected}, "reference " + c.name + " " + c.json);
  }
  // Every command with --time.
  for (const std::string command : {"info", "view"})
    expectBadInput(runGuarded({command, scene, "--time", "1e300"}),
                   {"--time: 1e+300 is out of range"}, command + " --time 1e300");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir + "/a.exr"));
}

// Scene content whose radiance the render targets cannot hold is refused by the loader, the
// file and the element named, before any GL.
TEST(CliValues, RadiancesBeyondHalfFloatsInTheSceneAreRefused) {
  const std::string dir = test::freshTestDir();
  test::TestScene bright;
  bright.meshes = {test::quadFacingZ(1.0f, glm::vec4(1.0f))};
  bright.sceneExtras = R"({"specula": {"ambient": 1e38}})";
  const std::string ambient = test::writeTestGltf(dir + "/ambient.gltf", bright);
  expectBadInput(runGuarded({"render", ambient, "--out", dir + "/a.png"}),
                 {"ambient.gltf",
                  "scenes[0].extras.specula.ambient: expected a number from 0 to 65504"},
                 "render ambient 1e38");
  expectBadInput(runGuarded({"reference", ambient, "--out", dir + "/a.exr"}),
                 {"ambient.gltf", "extras.specula.ambient"}, "reference ambient 1e38");
  EXPECT_FALSE(fs::exists(dir + "/a.png"));
  EXPECT_FALSE(fs::exists(dir + "/a.exr"));
}

// render's and reference's last guard: a file never receives pixels it would hold as Inf.
TEST(CliValues, TheLastGuardRefusesPixelsAFileCannotHold) {
  Image image(4, 2, glm::vec4(0.5f));
  EXPECT_TRUE(app::checkFinitePixels(image, "a.png"));
  EXPECT_TRUE(app::checkFinitePixels(image, "a.exr"));
  image.at(1, 1).g = 1e6f;  // PNG clamps it; a half float cannot hold it
  EXPECT_TRUE(app::checkFinitePixels(image, "a.png"));
  const Status exr = app::checkFinitePixels(image, "a.exr");
  ASSERT_FALSE(exr);
  EXPECT_EQ(exr.error().message.rfind(
                "a.exr: 1 of 8 pixels are Inf or NaN or above the half-float maximum 65504", 0),
            0u)
      << exr.error().message;
  image.at(3, 0).a = std::numeric_limits<float>::quiet_NaN();
  image.at(0, 0).r = std::numeric_limits<float>::infinity();
  const Status png = app::checkFinitePixels(image, "a.png");
  ASSERT_FALSE(png);
  EXPECT_EQ(png.error().message.rfind("a.png: 2 of 8 pixels are Inf or NaN (", 0), 0u)
      << png.error().message;
}

TEST(CliValues, CompareRefusesABadDiffScaleAndANonFiniteMask) {
  const std::string dir = test::freshTestDir();
  const std::string a = dir + "/a.png", b = dir + "/b.png", mask = dir + "/mask.exr";
  ASSERT_TRUE(writeImage(a, Image(4, 4, glm::vec4(0.2f, 0.2f, 0.2f, 1.0f))));
  ASSERT_TRUE(writeImage(b, Image(4, 4, glm::vec4(0.3f, 0.2f, 0.2f, 1.0f))));
  for (const char* scale : {"0", "-1", "nan", "inf", "", "x"})
    expectBadInput(runGuarded({"compare", a, b, "--diff-scale", scale, "--diff", dir + "/d.png"}),
                   {"--diff-scale: expected a finite number greater than 0"},
                   std::string("--diff-scale '") + scale + "'");
  EXPECT_FALSE(fs::exists(dir + "/d.png"));
  EXPECT_EQ(runGuarded({"compare", a, b, "--diff-scale", "0.05"}).exitCode, 0);

  // NaN > 0.5 is false: the NaN pixel would quietly have left the mask.
  Image selection(4, 4, glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
  selection.data()[5].b = std::numeric_limits<float>::quiet_NaN();
  ASSERT_TRUE(writeImage(mask, selection));
  expectBadInput(runGuarded({"compare", a, b, "--mask", mask}),
                 {"mask.exr: the mask has 1 pixels with NaN or Inf values"}, "NaN mask");
}

// `specula info SCENE > /dev/full` once exited 0 with nothing written.
TEST(CliValues, AFailedWriteToStandardOutputIsExitOne) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  const std::string a = dir + "/a.png";
  ASSERT_TRUE(writeImage(a, Image(4, 4, glm::vec4(0.2f))));
  struct Case {
    std::string redirect;
    std::vector<std::string> args;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {">/dev/full", {"info", scene}, "cannot write to standard output"},
      {">/dev/full", {"info", scene, "--json"}, "cannot write to standard output"},
      {">/dev/full", {"compare", a, a}, "cannot write to standard output"},
      {">/dev/full", {"--help"}, "cannot write to standard output"},
      {">&-", {"info", scene}, "cannot write to standard output: it is closed"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> all = {"-c", "exec \"$0\" \"$@\" " + c.redirect, SPECULA_BINARY};
    all.insert(all.end(), c.args.begin(), c.args.end());
    const auto r = test::runProcess("/bin/sh", all);
    EXPECT_EQ(r.exitCode, 1) << c.redirect << " " << c.args[0] << ": " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  }
  // Output that can be written is still exit 0.
  EXPECT_EQ(test::runProcess("/bin/sh", {"-c", "exec \"$0\" info \"$1\" >/dev/null",
                                         SPECULA_BINARY, scene})
                .exitCode,
            0);
}

}  // namespace
}  // namespace specula
