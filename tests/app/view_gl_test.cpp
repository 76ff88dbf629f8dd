// `specula view` end to end under Xvfb (xvfb-run starts a virtual display for each test): a
// script changes settings, takes screenshots and quits; the screenshots show the change, their
// JSON holds the settings and camera, and rendering that JSON headless gives the same image.
// Also: a failed open keeps the scene, timestamped names never overwrite, the reference runs in
// the background, --settings restores a view. Needs xvfb-run (scripts/install-deps.sh).
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "core/image/image_io.h"
#include "core/metrics/metrics.h"
#include "core/render/frame/settings_io.h"
#include "tests/support/process.h"
#include "tests/support/test_gltf.h"

namespace specula {
namespace {

namespace fs = std::filesystem;

constexpr const char* kXvfbRun = "/usr/bin/xvfb-run";

// Runs `specula view ARGS` on a fresh virtual display. Tests run in parallel (ctest -j): each
// process starts its search for a free display number at its own place, since two xvfb-run -a
// searching from the same number at once can pick the same display, and the loser waits for a
// server that never starts.
test::ProcessResult viewUnderXvfb(const std::vector<std::string>& args, const std::string& dir = "") {
  const std::string first = std::to_string(100 + static_cast<int>(::getpid() % 20000) * 3);
  std::vector<std::string> all = {"-a", "-n", first, "-s", "-screen 0 1280x720x24", SPECULA_BINARY,
                                  "view"};
  all.insert(all.end(), args.begin(), args.end());
  return test::runProcess(kXvfbRun, all, dir);
}

std::string writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

// A mirror facing the camera in the middle of the view and, behind the camera where only the
// mirror shows it, a red wall; blue background. Depth 0: the mirror is dark; depth >= 1: red.
std::string writeMirrorScene(const std::string& dir) {
  test::TestScene scene;
  test::TestMesh mirror = test::quadFacingZ(1.0f, glm::vec4(1.0f));
  mirror.name = "mirror";
  mirror.metallic = 1.0f;
  mirror.roughness = 0.0f;
  test::TestMesh wall = test::quadFacingZ(4.0f, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
  wall.name = "red wall";
  wall.indices = {0, 2, 1, 0, 3, 2};  // facing -Z, toward the mirror
  wall.normals.assign(4, glm::vec3(0, 0, -1));
  wall.translation = glm::vec3(0, 0, 5);
  scene.meshes = {mirror, wall};
  scene.cameraEye = glm::vec3(0, 0, 3);
  scene.sceneExtras = R"({"specula": {"background": [0.0, 0.0, 1.0], "ambient": 1.0}})";
  return test::writeTestGltf(dir + "/mirror.gltf", scene);
}

Image read(const std::string& path) {
  auto image = readImage(path);
  EXPECT_TRUE(image) << (image ? "" : image.error().message);
  return image ? std::move(image).value() : Image();
}

class ViewGl : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(kXvfbRun)) << kXvfbRun << " is missing: run scripts/install-deps.sh (xvfb, xauth)";
    dir = test::freshTestDir();
    scene = writeMirrorScene(dir);
  }
  std::string dir;
  std::string scene;
};

TEST_F(ViewGl, ScriptedScreenshotsShowTheDepthChangeAndTheirJsonReproducesThem) {
  const std::string script = writeFile(dir + "/script.txt",
                                       "# depth 0, then 2 through the key, then quit\n"
                                       "set depth 0\n"
                                       "wait 1\n"
                                       "screenshot d0.png\n"
                                       "key 2\n"
                                       "screenshot d2.png\n"
                                       "quit\n");
  const auto r = viewUnderXvfb({scene, "--size", "320x240", "--script", script, "--out-dir", dir});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* f : {"d0.png", "d0.json", "d2.png", "d2.json"}) {
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
    EXPECT_NE(r.out.find(f), std::string::npos) << r.out;
  }
  const Image d0 = read(dir + "/d0.png");
  const Image d2 = read(dir + "/d2.png");
  ASSERT_EQ(d0.width(), 320);
  ASSERT_EQ(d0.height(), 240);
  ASSERT_EQ(d2.width(), 320);
  // The mirror's pixels (the centre): dark without reflections, the red wall with them.
  EXPECT_LT(d0.at(160, 120).r, 0.1f);
  EXPECT_GT(d2.at(160, 120).r, 0.5f);
  EXPECT_LT(d2.at(160, 120).b, 0.1f);
  // Outside the mirror nothing changes: the blue background in the corners.
  for (const Image* image : {&d0, &d2}) {
    EXPECT_GT(image->at(2, 2).b, 0.9f);
    EXPECT_LT(image->at(2, 2).r, 0.05f);
  }

  auto settings = readSettingsFile(dir + "/d2.json");
  ASSERT_TRUE(settings) << settings.error().message;
  EXPECT_EQ(settings->settings.maxDepth, 2);
  EXPECT_EQ(settings->settings.width, 320);
  EXPECT_EQ(settings->settings.height, 240);
  EXPECT_EQ(settings->settings.method, ReflectionMethod::ReflectionTracing);
  ASSERT_TRUE(settings->scene);
  EXPECT_TRUE(fs::equivalent(*settings->scene, scene));
  ASSERT_TRUE(settings->view);
  EXPECT_NEAR(glm::distance(settings->view->eye, glm::vec3(0, 0, 3)), 0.0f, 1e-5f);
  auto d0Settings = readSettingsFile(dir + "/d0.json");
  ASSERT_TRUE(d0Settings) << d0Settings.error().message;
  EXPECT_EQ(d0Settings->settings.maxDepth, 0);

  // The same frame headless from the JSON alone (scene, size, camera, settings).
  const std::string again = dir + "/again.png";
  const auto render = test::runSpecula({"render", "--settings", dir + "/d2.json", "--out", again});
  ASSERT_EQ(render.exitCode, 0) << render.err;
  EXPECT_NE(render.out.find("depth 2"), std::string::npos) << render.out;
  auto same = compareImages(read(again), d2);
  ASSERT_TRUE(same) << same.error().message;
  EXPECT_EQ(same->all.max, 0.0) << "PSNR " << same->all.psnr;
  // An option on the command line wins over the file.
  const std::string depth0 = dir + "/depth0.png";
  const auto override = test::runSpecula({"render", "--settings", dir + "/d2.json", "--depth", "0", "--out", depth0});
  ASSERT_EQ(override.exitCode, 0) << override.err;
  auto zero = compareImages(read(depth0), d0);
  ASSERT_TRUE(zero) << zero.error().message;
  EXPECT_EQ(zero->all.max, 0.0) << "PSNR " << zero->all.psnr;
}

TEST_F(ViewGl, RenderOptionsStartTheViewerAndTheScenesDepthIsScene) {
  // The settings table's options on `view`, then `set depth scene`: the scene's depth (2 here,
  // the red wall in the mirror), written to the screenshot's JSON as "scene", never -1.
  const std::string script = writeFile(dir + "/script.txt",
                                       "screenshot given.png\n"
                                       "set depth scene\n"
                                       "wait 1\n"
                                       "screenshot scene.png\n"
                                       "quit\n");
  const auto r = viewUnderXvfb({scene, "--size", "160x120", "--depth", "0", "--curved", "none",
                                "--script", script, "--out-dir", dir});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto given = readSettingsFile(dir + "/given.json");
  ASSERT_TRUE(given) << given.error().message;
  EXPECT_EQ(given->settings.maxDepth, 0);
  EXPECT_EQ(given->settings.curved, CurvedMethod::None);
  EXPECT_LT(read(dir + "/given.png").at(80, 60).r, 0.1f);
  auto sceneDepth = readSettingsFile(dir + "/scene.json");
  ASSERT_TRUE(sceneDepth) << sceneDepth.error().message;
  EXPECT_EQ(sceneDepth->settings.maxDepth, RenderSettings::kSceneDepth);
  std::ifstream json(dir + "/scene.json");
  const std::string text((std::istreambuf_iterator<char>(json)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"maxDepth\": \"scene\""), std::string::npos) << text;
  EXPECT_GT(read(dir + "/scene.png").at(80, 60).r, 0.5f);
  // A bad value is refused before any window, naming the option.
  const auto bad = viewUnderXvfb({scene, "--depth", "-1"});
  EXPECT_EQ(bad.exitCode, 2) << bad.err;
  EXPECT_NE(bad.err.find("--depth: expected scene or an integer"), std::string::npos) << bad.err;
}

TEST_F(ViewGl, MethodKeyAndSettingsChangeTheNextFrame) {
  const std::string script = writeFile(dir + "/script.txt",
                                       "key M\n"
                                       "screenshot stencil.png\n"
                                       "set method traditional\n"
                                       "set culling off\n"
                                       "set map-size 64\n"
                                       "screenshot traditional.png\n"
                                       "quit\n");
  const auto r = viewUnderXvfb({scene, "--size", "160x120", "--script", script, "--out-dir", dir});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto stencil = readSettingsFile(dir + "/stencil.json");
  ASSERT_TRUE(stencil) << stencil.error().message;
  EXPECT_EQ(stencil->settings.method, ReflectionMethod::Stencil);
  auto traditional = readSettingsFile(dir + "/traditional.json");
  ASSERT_TRUE(traditional) << traditional.error().message;
  EXPECT_EQ(traditional->settings.method, ReflectionMethod::Traditional);
  EXPECT_FALSE(traditional->settings.culling);
  EXPECT_EQ(traditional->settings.mapSize, 64);
  // Both show the reflection of the red wall.
  EXPECT_GT(read(dir + "/stencil.png").at(80, 60).r, 0.5f);
  EXPECT_GT(read(dir + "/traditional.png").at(80, 60).r, 0.5f);
}

// The traced curved method from the settings table: its frames render (the maps panel shows its
// rays and buffers, and no environment maps left from the method before it), the screenshot's
// JSON says traced, and rendering that JSON headless gives the same image.
// The default curved method, auto, traces; a live view whose traced frames are over the frame
// budget swaps in view-independent maps, and its screenshot's settings say so, so that `render`
// reproduces the image. Without a budget it keeps tracing.
TEST_F(ViewGl, AutoOverTheFrameBudgetDrawsMapsAndItsScreenshotSaysSo) {
  const std::string ball =
      std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/stiff_ball_in_room.gltf";
  const std::string script = writeFile(dir + "/script.txt",
                                       "set frame-budget 0\n"
                                       "wait 6\n"
                                       "screenshot unbounded.png\n"
                                       "set frame-budget 0.001\n"
                                       "wait 12\n"
                                       "screenshot maps.png\n"
                                       "quit\n");
  const auto r = viewUnderXvfb({ball, "--size", "96x72", "--script", script, "--out-dir", dir});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto unbounded = readSettingsFile(dir + "/unbounded.json");
  ASSERT_TRUE(unbounded) << unbounded.error().message;
  EXPECT_EQ(unbounded->settings.curved, CurvedMethod::Auto);
  auto maps = readSettingsFile(dir + "/maps.json");
  ASSERT_TRUE(maps) << maps.error().message;
  EXPECT_EQ(maps->settings.curved, CurvedMethod::ViewIndependent);

  const std::string traced = dir + "/traced.png", cube = dir + "/cube.png";
  auto render = test::runSpecula({"render", "--settings", dir + "/unbounded.json", "--out", traced});
  ASSERT_EQ(render.exitCode, 0) << render.err;
  EXPECT_NE(render.out.find("curved      traced, "), std::string::npos) << render.out;
  render = test::runSpecula({"render", "--settings", dir + "/maps.json", "--out", cube});
  ASSERT_EQ(render.exitCode, 0) << render.err;
  EXPECT_NE(render.out.find("curved      view-independent, "), std::string::npos) << render.out;
  for (const auto& [shot, headless] : {std::pair{"unbounded.png", traced}, {"maps.png", cube}}) {
    auto same = compareImages(read(dir + "/" + shot), read(headless));
    ASSERT_TRUE(same) << same.error().message;
    EXPECT_EQ(same->all.max, 0.0) << shot << ": PSNR " << same->all.psnr;
  }
}

TEST_F(ViewGl, TracedCurvedMethodRendersAndItsScreenshotSaysTraced) {
  const std::string ball =
      std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/stiff_ball_in_room.gltf";
  const std::string script = writeFile(dir + "/script.txt",
                                       "set curved traced\n"
                                       "wait 1\n"
                                       "screenshot traced.png\n"
                                       "screenshot-window window.png\n"
                                       "set curved view-independent\n"
                                       "wait 2\n"
                                       "set curved traced\n"
                                       "wait 1\n"
                                       "screenshot-window window2.png\n"
                                       "screenshot again.png\n"
                                       "quit\n");
  const auto r = viewUnderXvfb({ball, "--size", "96x72", "--script", script, "--out-dir", dir});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err.find("Render failed"), std::string::npos) << r.err;
  auto settings = readSettingsFile(dir + "/traced.json");
  ASSERT_TRUE(settings) << settings.error().message;
  EXPECT_EQ(settings->settings.curved, CurvedMethod::Traced);
  std::ifstream json(dir + "/traced.json");
  const std::string text((std::istreambuf_iterator<char>(json)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"curved\": \"traced\""), std::string::npos) << text;
  EXPECT_EQ(read(dir + "/window.png").width(), 96);
  EXPECT_EQ(read(dir + "/window2.png").width(), 96);

  // Back from view-independent maps: the same traced frame.
  const Image traced = read(dir + "/traced.png");
  auto again = compareImages(read(dir + "/again.png"), traced);
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ(again->all.max, 0.0) << "PSNR " << again->all.psnr;
  const std::string headless = dir + "/headless.png";
  const auto render =
      test::runSpecula({"render", "--settings", dir + "/traced.json", "--out", headless});
  ASSERT_EQ(render.exitCode, 0) << render.err;
  EXPECT_NE(render.out.find("curved      traced, 1 reflectors, "), std::string::npos) << render.out;
  auto same = compareImages(read(headless), traced);
  ASSERT_TRUE(same) << same.error().message;
  EXPECT_EQ(same->all.max, 0.0) << "PSNR " << same->all.psnr;
}

TEST_F(ViewGl, FailedOpenIsAMessageAndTheSceneStays) {
  const std::string script = writeFile(dir + "/script.txt",
                                       "screenshot before.png\n"
                                       "open " + dir + "/no such scene.gltf\n"
                                       "open " + dir + "/script.txt\n"
                                       "screenshot after.png\n"
                                       "screenshot-window window.png\n"
                                       "quit\n");
  const auto r = viewUnderXvfb({scene, "--size", "160x120", "--script", script, "--out-dir", dir});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("Could not open " + dir + "/no such scene.gltf"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not a glTF file"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the scene stays as it was"), std::string::npos) << r.err;
  auto same = compareImages(read(dir + "/before.png"), read(dir + "/after.png"));
  ASSERT_TRUE(same) << same.error().message;
  EXPECT_EQ(same->all.max, 0.0);
  const Image window = read(dir + "/window.png");
  EXPECT_EQ(window.width(), 160);
}

TEST_F(ViewGl, TimestampedScreenshotsNeverOverwrite) {
  const std::string script = writeFile(dir + "/script.txt", "key P\nscreenshot\nkey X\nkey P\nquit\n");
  const auto r = viewUnderXvfb({scene, "--size", "64x48", "--script", script, "--out-dir", dir});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  int png = 0, exr = 0, json = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("specula-", 0) != 0) continue;
    png += entry.path().extension() == ".png";
    exr += entry.path().extension() == ".exr";
    json += entry.path().extension() == ".json";
  }
  EXPECT_EQ(png, 3) << r.out;
  EXPECT_EQ(exr, 1) << r.out;  // X turned EXR on for the last one
  EXPECT_EQ(json, 3) << r.out;

  // An explicit name that exists is a script failure, and the file stays as it was.
  writeFile(dir + "/taken.png", "the user's file");
  const std::string clash = writeFile(dir + "/clash.txt", "screenshot taken.png\nquit\n");
  const auto c = viewUnderXvfb({scene, "--size", "64x48", "--script", clash, "--out-dir", dir});
  EXPECT_EQ(c.exitCode, 1);
  EXPECT_NE(c.err.find("clash.txt:1: " + dir + "/taken.png: file exists"), std::string::npos) << c.err;
  std::ifstream in(dir + "/taken.png");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "the user's file");
}

// A screenshot of pixels its file cannot hold (a light of 1e38 saturates the half floats) is
// refused as `render` refuses it: no file, the script fails with one line.
TEST_F(ViewGl, ScreenshotsOfPixelsAFileCannotHoldAreNeverWritten) {
  const std::string path = test::writeSaturatingQuad(dir + "/bright.gltf");
  const std::string script = writeFile(dir + "/script.txt", "screenshot bright.exr\nquit\n");
  const auto r = viewUnderXvfb({path, "--size", "32x32", "--script", script, "--out-dir", dir});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("script.txt:1: " + dir + "/bright.exr: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("above the half-float maximum 65504"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/bright.exr"));
  EXPECT_FALSE(fs::exists(dir + "/bright.json"));
}

TEST_F(ViewGl, ReferenceRunsInTheBackgroundAndReportsPsnr) {
  const std::string script = writeFile(dir + "/script.txt",
                                       "key R\n"
                                       "wait-reference\n"
                                       "set reference-view difference\n"
                                       "screenshot-window difference.png\n"
                                       "quit\n");
  const auto r = viewUnderXvfb({scene, "--size", "96x72", "--script", script, "--out-dir", dir});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("Reference done in"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("reflective pixels"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/difference.png"));
}

TEST_F(ViewGl, LiveBenchMeasuresTheViewAndItsNeighboursAgainstItsReference) {
  const std::string script = writeFile(dir + "/script.txt",
                                       "set depth 2\n"
                                       "bench rows.csv\n"
                                       "wait-bench\n"
                                       "screenshot-window bench.png\n"
                                       "bench rows.csv\n"
                                       "wait-bench\n"
                                       "quit\n");
  const auto r = viewUnderXvfb({scene, "--size", "96x72", "--script", script, "--out-dir", dir});
  // The second bench finds rows.csv from the first and refuses to overwrite it.
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("script.txt:5: " + dir + "/rows.csv: file exists"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Bench done"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/bench.png"));

  std::ifstream in(dir + "/rows.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  // Header, the current settings, depth 1 and 3, culling off, half the map, two baselines.
  ASSERT_GE(lines.size(), 8u);
  EXPECT_NE(lines[1].find("current"), std::string::npos) << lines[1];
  auto has = [&](const std::string& what) {
    return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(what) != std::string::npos; });
  };
  EXPECT_TRUE(has("depth=1"));
  EXPECT_TRUE(has("depth=3"));
  EXPECT_TRUE(has("culling=off"));
  EXPECT_TRUE(has("method=stencil"));
  EXPECT_TRUE(has("method=traditional"));
  EXPECT_FALSE(has("nan")) << "every configuration measured";
}

TEST_F(ViewGl, ABenchTracesItsOwnReferenceAndLeavesTheUsersAlone) {
  // The user's reference at depth 1; the bench's is one bounce deeper (depth 2), traced beside
  // it, once: a second bench of the same view reuses it.
  const std::string script = writeFile(dir + "/script.txt",
                                       "set depth 1\n"
                                       "reference\n"
                                       "wait-reference\n"
                                       "bench\n"
                                       "wait-bench\n"
                                       "bench\n"
                                       "wait-bench\n"
                                       "quit\n");
  const auto r = viewUnderXvfb({scene, "--size", "64x48", "--script", script, "--out-dir", dir});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = r.err.find(what); at != std::string::npos; at = r.err.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("Tracing the reference of this view (64x48, depth 1)"), 1u) << r.err;
  EXPECT_EQ(count("Reference done"), 1u) << r.err;  // the user's, reported; never replaced
  EXPECT_EQ(count("Bench: tracing its reference of this view first (depth 2)"), 1u) << r.err;
  EXPECT_EQ(count("Bench done"), 2u) << r.err;
}

TEST_F(ViewGl, PanelsRememberWhetherTheyAreCollapsedInTheSettingsFile) {
  // Settings collapsed and Graphs open, as a settings file says; the screenshot's file says the
  // same, and opening that file restores it again.
  const std::string settings = writeFile(
      dir + "/start.json",
      R"({"format": "specula-settings", "version": 1,
          "panels": {"Settings": {"collapsed": true}, "Graphs": {"collapsed": false}}})");
  const std::string script = writeFile(dir + "/script.txt", "wait 2\nscreenshot one.png\nquit\n");
  auto r = viewUnderXvfb({scene, "--settings", settings, "--size", "320x240", "--script", script,
                          "--out-dir", dir});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto one = readSettingsFile(dir + "/one.json");
  ASSERT_TRUE(one) << one.error().message;
  EXPECT_TRUE(one->panelsCollapsed.at("Settings"));
  EXPECT_FALSE(one->panelsCollapsed.at("Graphs"));
  EXPECT_FALSE(one->panelsCollapsed.at("Reflection maps"));
  const std::string again = writeFile(dir + "/again.txt", "screenshot two.png\nquit\n");
  r = viewUnderXvfb({"--settings", dir + "/one.json", "--script", again, "--out-dir", dir});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto two = readSettingsFile(dir + "/two.json");
  ASSERT_TRUE(two) << two.error().message;
  EXPECT_EQ(two->panelsCollapsed, one->panelsCollapsed);
}

TEST_F(ViewGl, SettingsFileRestoresTheView) {
  const std::string first = writeFile(dir + "/first.txt", "set depth 1\norbit 40 -20\nscreenshot one.png\nquit\n");
  auto r = viewUnderXvfb({scene, "--size", "120x90", "--script", first, "--out-dir", dir});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string second = writeFile(dir + "/second.txt", "screenshot two.png\nquit\n");
  r = viewUnderXvfb({"--settings", dir + "/one.json", "--script", second, "--out-dir", dir});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto same = compareImages(read(dir + "/one.png"), read(dir + "/two.png"));
  ASSERT_TRUE(same) << same.error().message;
  EXPECT_EQ(same->all.max, 0.0) << "PSNR " << same->all.psnr;
  auto two = readSettingsFile(dir + "/two.json");
  ASSERT_TRUE(two) << two.error().message;
  EXPECT_EQ(two->settings.maxDepth, 1);
  EXPECT_EQ(two->settings.width, 120);
}

// Every pixel of `a` and `b` equal (same size); otherwise the PSNR says how far.
void expectSameImage(const Image& a, const Image& b, const std::string& what) {
  auto same = compareImages(a, b);
  ASSERT_TRUE(same) << what << ": " << same.error().message;
  EXPECT_EQ(same->all.max, 0.0) << what << ": PSNR " << same->all.psnr;
}

bool imagesDiffer(const Image& a, const Image& b) {
  auto same = compareImages(a, b);
  return !same || same->all.max > 0.0;
}

SettingsFile readSettings(const std::string& path) {
  auto file = readSettingsFile(path);
  EXPECT_TRUE(file) << (file ? "" : file.error().message);
  return file ? std::move(file).value() : SettingsFile{};
}

// The rotation part of a view matrix: the direction the camera looks and its roll.
glm::mat3 orientation(const SettingsFile& file) {
  return file.view ? glm::mat3(file.view->viewMatrix) : glm::mat3(0.0f);
}

// A setting that changes what the environment maps hold (LOD in their faces) regenerates them:
// the screenshot after it is the image `render` makes from its settings file, pixel for pixel.
TEST_F(ViewGl, LodPixelsRegenerateTheMapsAndTheScreenshotReproduces) {
  const std::string defaultScene = std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/default.gltf";
  const std::string script = writeFile(dir + "/script.txt",
                                       "set curved view-independent\n"
                                       "wait 8\n"
                                       "screenshot off.png\n"
                                       "set lod on\n"
                                       "set lod-pixels 50\n"
                                       "wait 8\n"
                                       "screenshot lod.png\n"
                                       "quit\n");
  const auto r = viewUnderXvfb({defaultScene, "--size", "160x120", "--script", script, "--out-dir", dir});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const SettingsFile lod = readSettings(dir + "/lod.json");
  EXPECT_TRUE(lod.settings.lod);
  EXPECT_EQ(lod.settings.lodPixels, 50.0f);
  EXPECT_TRUE(imagesDiffer(read(dir + "/off.png"), read(dir + "/lod.png")));
  for (const char* shot : {"off", "lod"}) {
    const std::string headless = dir + "/" + shot + "_render.png";
    const auto render = test::runSpecula(
        {"render", "--settings", dir + "/" + shot + ".json", "--out", headless});
    ASSERT_EQ(render.exitCode, 0) << render.err;
    expectSameImage(read(headless), read(dir + "/" + shot + ".png"), shot);
  }
}

// `key W` is a press and release: one frame of flight (1/30 s); `hold W 5` five frames of it.
// `pan` moves eye and target across the view; `wheel` dollies toward the target, and back.
TEST_F(ViewGl, ScriptedKeysPanAndWheelMoveTheCameraAsAUsersDo) {
  const std::string script = writeFile(dir + "/script.txt",
                                       "screenshot start.png\n"
                                       "key W\n"
                                       "screenshot one.png\n"
                                       "hold W 5\n"
                                       "screenshot six.png\n"
                                       "pan 100 0\n"
                                       "screenshot pan.png\n"
                                       "wheel 3\n"
                                       "screenshot in.png\n"
                                       "wheel -3\n"
                                       "screenshot out.png\n"
                                       "quit\n");
  const auto r = viewUnderXvfb({scene, "--size", "160x120", "--script", script, "--out-dir", dir});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const SettingsFile start = readSettings(dir + "/start.json");
  const SettingsFile one = readSettings(dir + "/one.json");
  const SettingsFile six = readSettings(dir + "/six.json");
  const SettingsFile pan = readSettings(dir + "/pan.json");
  const SettingsFile in = readSettings(dir + "/in.json");
  const SettingsFile out = readSettings(dir + "/out.json");
  for (const SettingsFile* f : {&start, &one, &six, &pan, &in, &out}) ASSERT_TRUE(f->view);

  // Forward is -Z here (the camera at z = 3 looks at the mirror at the origin).
  const glm::vec3 step = one.view->eye - start.view->eye;
  EXPECT_LT(step.z, -1e-3f);
  EXPECT_NEAR(step.x, 0.0f, 1e-5f);
  EXPECT_NEAR(step.y, 0.0f, 1e-5f);
  const glm::vec3 steps = six.view->eye - start.view->eye;
  EXPECT_NEAR(steps.z, 6.0f * step.z, 1e-4f) << "hold W 5 flies five frames";
  EXPECT_TRUE(imagesDiffer(read(dir + "/start.png"), read(dir + "/one.png")));
  EXPECT_TRUE(imagesDiffer(read(dir + "/one.png"), read(dir + "/six.png")));

  // A pan to the right: the eye moves left (-X), the view turns not at all.
  const glm::vec3 across = pan.view->eye - six.view->eye;
  EXPECT_LT(across.x, -1e-3f);
  EXPECT_NEAR(across.y, 0.0f, 1e-5f);
  EXPECT_NEAR(across.z, 0.0f, 1e-5f);
  const glm::mat3 looking = orientation(six);
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(orientation(pan)[c][k], looking[c][k], 1e-5f);
  EXPECT_TRUE(imagesDiffer(read(dir + "/six.png"), read(dir + "/pan.png")));

  // Three notches toward the target shorten the orbit distance to 0.9^3 of it, three away
  // give it back.
  const glm::vec3 dolly = in.view->eye - pan.view->eye;
  EXPECT_LT(dolly.z, -1e-3f);
  EXPECT_NEAR(dolly.x, 0.0f, 1e-5f);
  EXPECT_NEAR(dolly.y, 0.0f, 1e-5f);
  EXPECT_NEAR(glm::distance(out.view->eye, pan.view->eye), 0.0f, 1e-4f);
  EXPECT_TRUE(imagesDiffer(read(dir + "/pan.png"), read(dir + "/in.png")));
}

// `resize` changes the window: the frame, its screenshot and settings, and the window shot
// follow, and `render` reproduces the resized frame from its settings file.
TEST_F(ViewGl, ResizeChangesTheFrameAndEverythingSizedToIt) {
  const std::string script = writeFile(dir + "/script.txt",
                                       "screenshot before.png\n"
                                       "resize 200 150\n"
                                       "screenshot after.png\n"
                                       "screenshot-window window.png\n"
                                       "quit\n");
  const auto r = viewUnderXvfb({scene, "--size", "160x120", "--script", script, "--out-dir", dir});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Image before = read(dir + "/before.png");
  const Image after = read(dir + "/after.png");
  EXPECT_EQ(before.width(), 160);
  EXPECT_EQ(before.height(), 120);
  EXPECT_EQ(after.width(), 200);
  EXPECT_EQ(after.height(), 150);
  const Image window = read(dir + "/window.png");
  EXPECT_EQ(window.width(), 200);
  EXPECT_EQ(window.height(), 150);
  const SettingsFile settings = readSettings(dir + "/after.json");
  EXPECT_EQ(settings.settings.width, 200);
  EXPECT_EQ(settings.settings.height, 150);
  // The mirror still fills the middle, showing the red wall.
  EXPECT_GT(after.at(100, 75).r, 0.5f);
  const std::string headless = dir + "/headless.png";
  const auto render = test::runSpecula({"render", "--settings", dir + "/after.json", "--out", headless});
  ASSERT_EQ(render.exitCode, 0) << render.err;
  expectSameImage(read(headless), after, "after resize");
}

// `click X Y` presses the left button there and releases it on the next frame, as a user's
// click: the settings panel's Culling checkbox toggles, and the screenshot's settings say so.
TEST_F(ViewGl, ClickOnACheckboxTogglesItsSetting) {
  // Where the Culling checkbox's box is in a 640x480 window (the settings panel at the top
  // left: the scene's summary, the method, depth and map-size rows, then Culling).
  const int x = 28, y = 219;
  const std::string click = "click " + std::to_string(x) + " " + std::to_string(y) + "\n";
  const std::string script = writeFile(dir + "/script.txt",
                                       "wait 1\n"
                                       "screenshot-window before.png\n"
                                       "screenshot on.png\n" +
                                       click +
                                       "screenshot off.png\n" +
                                       click +
                                       "screenshot again.png\n"
                                       "click 630 470\n"  // the scene: no widget, no drag
                                       "screenshot scene.png\n"
                                       "quit\n");
  const auto r = viewUnderXvfb({scene, "--size", "640x480", "--script", script, "--out-dir", dir});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // The check mark (the style's blue) at the click: the layout is still the one above.
  const glm::vec4 mark = read(dir + "/before.png").at(x, y);
  ASSERT_GT(mark.b, 0.3f) << "no checked box at (" << x << ", " << y << "): the panel's layout moved";
  ASSERT_GT(mark.b, 1.5f * mark.r);
  EXPECT_TRUE(readSettings(dir + "/on.json").settings.culling);
  EXPECT_FALSE(readSettings(dir + "/off.json").settings.culling);
  EXPECT_TRUE(readSettings(dir + "/again.json").settings.culling);
  const SettingsFile sceneClick = readSettings(dir + "/scene.json");
  EXPECT_TRUE(sceneClick.settings.culling);
  ASSERT_TRUE(sceneClick.view);
  const SettingsFile on = readSettings(dir + "/on.json");
  ASSERT_TRUE(on.view);
  EXPECT_EQ(sceneClick.view->viewMatrix, on.view->viewMatrix) << "a click is not a drag";
}

// Red texels (the wall the mirror reflects) in the right column of a 1280x720 window (the maps
// panel, above the tree panel, which has none), right of where the scene's wall shows.
int redInMapsPanel(const Image& window) {
  int red = 0;
  for (int y = 0; y < window.height(); ++y) {
    for (int x = 930; x < window.width(); ++x) {
      const glm::vec4 c = window.at(x, y);
      if (c.r > 0.5f && c.g < 0.2f && c.b < 0.2f) ++red;
    }
  }
  return red;
}

TEST_F(ViewGl, SelectNodeShowsItsMapAndEscapeDeselects) {
  const std::string script = writeFile(dir + "/script.txt",
                                       "set depth 1\n"
                                       "wait 1\n"
                                       "screenshot-window none.png\n"
                                       "select-node 1\n"
                                       "wait 1\n"
                                       "screenshot-window selected.png\n"
                                       "key Escape\n"  // deselects; does not quit
                                       "wait 1\n"
                                       "screenshot-window deselected.png\n"
                                       "select-node 9\n");  // eye, mirror, a culled child
  const auto r = viewUnderXvfb({scene, "--size", "1280x720", "--script", script, "--out-dir", dir});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("script.txt:10: select-node 9: the last frame's tree has 3 nodes"),
            std::string::npos)
      << r.err;
  const int none = redInMapsPanel(read(dir + "/none.png"));
  const int selected = redInMapsPanel(read(dir + "/selected.png"));
  const int deselected = redInMapsPanel(read(dir + "/deselected.png"));
  EXPECT_GT(none, 100) << "the level map's thumbnail shows no reflected wall";
  // The selected node's map comes on top of the level map's: twice the red.
  EXPECT_GT(selected, none + none / 2);
  EXPECT_EQ(deselected, none);
}

TEST_F(ViewGl, ClickOnATreeNodeSelectsItAndAClickBesideDeselects) {
  // In a 1280x720 window the tree panel's diagram (right column, under the maps) is centred at
  // x = 1083 with the eye on the row at y = 358 and the mirror's node on the next, 44 pixels
  // down.
  const std::string script = writeFile(dir + "/script.txt",
                                       "set depth 1\n"
                                       "wait 1\n"
                                       "screenshot-window none.png\n"
                                       "click 1083 402\n"
                                       "wait 1\n"
                                       "screenshot-window selected.png\n"
                                       "click 1200 560\n"  // the diagram, away from its nodes: lower now, under the taller maps
                                       "wait 1\n"
                                       "screenshot-window deselected.png\n"
                                       "quit\n");
  const auto r = viewUnderXvfb({scene, "--size", "1280x720", "--script", script, "--out-dir", dir});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const int none = redInMapsPanel(read(dir + "/none.png"));
  EXPECT_GT(none, 100);
  EXPECT_GT(redInMapsPanel(read(dir + "/selected.png")), none + none / 2)
      << "no selected map: the tree panel's layout moved?";
  EXPECT_EQ(redInMapsPanel(read(dir + "/deselected.png")), none);
}

}  // namespace
}  // namespace specula
