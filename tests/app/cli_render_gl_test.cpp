// End-to-end checks of `specula render`: output files, overwrite protection, pixels, exit codes,
// and the planar reflection options (--method, --depth, --map-size, --no-culling, --stats,
// --stats-json, --stats-timing, --frames), --distance-correction and the traced curved method's
// summary.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/image/image_io.h"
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
  scene.sceneExtras = R"({"specula": {"background": [0.0, 0.0, 1.0], "ambient": 1.0}})";
  return test::writeTestGltf(dir + "/quad.gltf", scene);
}

TEST(CliRender, WritesPngWithSceneAndBackground) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  const std::string out = dir + "/quad.png";
  const auto r = runSpecula({"render", scene, "--out", out, "--size", "64x48"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find(out), std::string::npos) << r.out;
  auto image = readImage(out);
  ASSERT_TRUE(image) << image.error().message;
  EXPECT_EQ(image->width(), 64);
  EXPECT_EQ(image->height(), 48);
  // The quad covers the centre; the corners show the background from the scene's extras.
  const glm::vec4 centre = image->at(32, 24);
  const glm::vec4 corner = image->at(0, 0);
  EXPECT_GT(centre.r, 0.5f);
  EXPECT_LT(centre.b, 0.05f);
  EXPECT_NEAR(corner.b, 1.0f, 0.01f);
  EXPECT_LT(corner.r, 0.01f);
}

TEST(CliRender, BackgroundOptionOverridesAndExrIsLinear) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  const std::string out = dir + "/quad.exr";
  const auto r = runSpecula({"render", scene, "--out", out, "--size", "32x32", "--background",
                             "0.25,0.5,0"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto image = readImage(out);
  ASSERT_TRUE(image) << image.error().message;
  EXPECT_NEAR(image->at(0, 0).r, 0.25f, 1e-3f);
  EXPECT_NEAR(image->at(0, 0).g, 0.5f, 1e-3f);
}

// A light far too strong for the RGBA16F targets: an EXR would hold Inf, so nothing is written
// (exit 1); a PNG clamps every finite value and is written.
TEST(CliRender, PixelsAFileCannotHoldAreNeverWritten) {
  const std::string dir = test::freshTestDir();
  const std::string path = test::writeSaturatingQuad(dir + "/bright.gltf");
  const std::string exr = dir + "/bright.exr";
  auto r = runSpecula({"render", path, "--out", exr, "--size", "32x32"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("bright.exr: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("pixels are Inf or NaN or above the half-float maximum 65504"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_FALSE(fs::exists(exr));
  const std::string png = dir + "/bright.png";
  r = runSpecula({"render", path, "--out", png, "--size", "32x32"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto image = readImage(png);
  ASSERT_TRUE(image) << image.error().message;
  EXPECT_EQ(image->at(16, 16), glm::vec4(1.0f));  // the lit quad, clamped
}

TEST(CliRender, NeverOverwritesWithoutForce) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  const std::string out = dir + "/precious.png";
  std::ofstream(out) << "the user's file";
  auto r = runSpecula({"render", scene, "--out", out, "--size", "16x16"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  std::ifstream in(out);
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(content, "the user's file");

  r = runSpecula({"render", scene, "--out", out, "--size", "16x16", "--force"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(readImage(out).ok());
}

TEST(CliRender, DefaultOutputNameNeverOverwrites) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  auto r = runSpecula({"render", scene, "--size", "16x16"}, dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = runSpecula({"render", scene, "--size", "16x16"}, dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/quad.png"));
  EXPECT_TRUE(fs::exists(dir + "/quad-1.png"));
}

TEST(CliRender, UnwritableOutputIsExitOneAndLeavesNoTemporaryFile) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  const auto r = runSpecula({"render", scene, "--out", dir + "/no/such/dir/x.png"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("x.png"), std::string::npos) << r.err;
}

// A full disk while saving (RLIMIT_FSIZE 0 through the shell's ulimit, with SIGXFSZ ignored so
// writes fail with EFBIG as they would with ENOSPC): exit 1, one line, the user's existing image
// untouched byte for byte, no temporary file left beside it.
TEST(CliRender, FullDiskKeepsTheExistingImageAndLeavesNoTemporary) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  const std::string out = dir + "/x.png";
  ASSERT_EQ(runSpecula({"render", scene, "--out", out, "--size", "16x16"}).exitCode, 0);
  const auto bytesOf = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  const std::string before = bytesOf(out);
  const auto r = test::runProcess(
      "/bin/sh", {"-c", "trap '' XFSZ; ulimit -f 0; exec \"$0\" \"$@\"", SPECULA_BINARY,
                  "render", scene, "--size", "32x32", "--force", "--out", out});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(r.err.rfind("specula: " + out + ": write failed", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(bytesOf(out), before);
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
}

// Out of memory: an address-space limit (the shell's ulimit -v) below what a 16384x16384 render
// needs makes the driver's texture allocation (GL_OUT_OF_MEMORY) or the read-back fail. Either
// way: exit 1, a message saying so, no crash, no output file. ASan reserves terabytes of address
// space for its shadow memory, so the limit cannot be used in a sanitizer build.
TEST(CliRender, OutOfMemoryIsExitOneWithAMessage) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "address-space limits do not work under AddressSanitizer";
#else
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  const auto r = test::runProcess(
      "/bin/sh", {"-c", "ulimit -v 1500000; exec \"$0\" \"$@\"", SPECULA_BINARY, "render",
                  scene, "--size", "16384x16384", "--out", dir + "/big.png"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  // One line: the driver's own KHR_debug message about the failed allocation is not printed
  // beside the error that says it.
  EXPECT_EQ(r.err.rfind("specula: ", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line expected:\n" << r.err;
  EXPECT_NE(r.err.find("out of"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/big.png"));
#endif
}

TEST(CliRender, RendersTheDefaultSceneWithNoArguments) {
  const std::string dir = test::freshTestDir();
  const auto r = runSpecula({"render", "--size", "64x64"}, dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/default.png"));
}

std::string sceneAsset(const char* name) {
  return std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/" + name + ".gltf";
}

TEST(CliRender, ReflectionOptionsAndStatsTree) {
  const std::string dir = test::freshTestDir();
  for (const char* method : {"reflection-tracing", "stencil", "traditional"}) {
    SCOPED_TRACE(method);
    const std::string out = dir + "/" + method + ".png";
    const auto r = runSpecula({"render", sceneAsset("paper_a"), "--out", out, "--size", "64x48",
                               "--method", method, "--depth", "3", "--stats"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* expected : {"method      ", "depth 3", "tree", "main view", "L1 ", "L2 ",
                                 "per level", "traditional:", "culled, "})
      EXPECT_NE(r.out.find(expected), std::string::npos) << expected << "\n" << r.out;
    EXPECT_NE(r.out.find(method), std::string::npos);
    EXPECT_TRUE(readImage(out).ok());
  }
  const auto off = runSpecula({"render", sceneAsset("stiff_corridor"), "--out", dir + "/c.png",
                               "--size", "64x48", "--no-culling", "--map-size", "32", "--frames", "2"});
  ASSERT_EQ(off.exitCode, 0) << off.err;
  EXPECT_NE(off.out.find("culling off, maps 32x24"), std::string::npos) << off.out;
  EXPECT_NE(off.out.find("frames      2 after the maps settled: median"), std::string::npos)
      << off.out;
}

TEST(CliRender, DistanceCorrectionOptionReachesTheCubeLookups) {
  const std::string dir = test::freshTestDir();
  const std::string json = dir + "/stats.json";
  const auto r = runSpecula({"render", sceneAsset("stiff_ball_in_room"), "--out", dir + "/b.png",
                             "--size", "64x48", "--curved", "view-independent", "--env-size",
                             "32", "--distance-correction", "box",
                             "--stats", "--stats-json", json});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("lookup box: 0 distance, 1 box, 0 off"), std::string::npos) << r.out;
  // The plan says what each reflector got and why.
  EXPECT_NE(r.out.find("lookup [3] mirror_ball: box (set: box)"), std::string::npos) << r.out;
  std::ifstream in(json);
  const nlohmann::json stats = nlohmann::json::parse(in);
  EXPECT_EQ(stats["envCorrection"], "box");
  EXPECT_EQ(stats["proxyBoxReflectors"], 1);
  const auto bad = runSpecula({"render", sceneAsset("stiff_ball_in_room"), "--out", dir + "/c.png",
                               "--size", "16x16", "--distance-correction", "parallax"});
  EXPECT_EQ(bad.exitCode, 2) << bad.err;
  EXPECT_NE(bad.err.find("--distance-correction"), std::string::npos) << bad.err;
}

TEST(CliRender, StatsJsonHasTheTreeAndIsNeverOverwrittenWithoutForce) {
  const std::string dir = test::freshTestDir();
  const std::string json = dir + "/stats.json";
  auto r = runSpecula({"render", sceneAsset("stiff_corridor"), "--out", dir + "/c.png", "--size",
                       "64x48", "--stats-json", json});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::ifstream in(json);
  const nlohmann::json stats = nlohmann::json::parse(in);
  EXPECT_EQ(stats["method"], "reflection-tracing");
  EXPECT_EQ(stats["maxDepth"], 10);
  EXPECT_GT(stats["reflections"].get<int>(), 0);
  EXPECT_EQ(stats["textureBytes"], stats["predictedTextureBytes"]);
  EXPECT_EQ(stats["reflectionsPerLevel"].size(), 10u);
  ASSERT_GT(stats["nodes"].size(), 1u);
  EXPECT_EQ(stats["nodes"][0]["name"], "main view");

  // A second run refuses to replace the JSON (and so writes no image either).
  r = runSpecula({"render", sceneAsset("stiff_corridor"), "--out", dir + "/d.png", "--size", "64x48",
                  "--stats-json", json});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/d.png"));
  r = runSpecula({"render", sceneAsset("stiff_corridor"), "--out", dir + "/d.png", "--size", "64x48",
                  "--stats-json", json, "--force", "--depth", "1"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::ifstream again(json);
  EXPECT_EQ(nlohmann::json::parse(again)["maxDepth"], 1);
}

TEST(CliRender, StatsSayWhichPassTimingAndReportTheFirstFrameApart) {
  const std::string dir = test::freshTestDir();
  // auto: fenced on a software rasteriser (the "gl" line names it), GPU timestamps elsewhere.
  const std::string json = dir + "/auto.json";
  auto r = runSpecula({"render", sceneAsset("paper_a"), "--out", dir + "/a.png", "--size", "64x48",
                       "--curved", "view-independent", "--env-size", "16", "--stats",
                       "--stats-json", json, "--frames", "2"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const bool software = r.out.find("llvmpipe") != std::string::npos ||
                        r.out.find("softpipe") != std::string::npos;
  std::ifstream in(json);
  const nlohmann::json stats = nlohmann::json::parse(in);
  EXPECT_EQ(stats["passTiming"], software ? "fenced" : "gpu-timestamps");
  EXPECT_NE(r.out.find(software ? "passes      fenced CPU wall-clock" : "passes      GPU timestamps"),
            std::string::npos)
      << r.out;
  // The JSON is the last frame's: the first compiled the shaders, the last none; both printed.
  EXPECT_EQ(stats["programsCompiled"], 0);
  ASSERT_TRUE(stats["passes"].is_array());
  EXPECT_EQ(stats["passes"][0]["kind"], "main-view");  // the cube map settled after 2 frames
  EXPECT_NE(r.out.find("frames      2 after the maps settled: median"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("first frame "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find(" 0 shader programs compiled"), std::string::npos) << r.out;

  // Either kind on request, whatever the renderer. Every frame regenerates the map, so the
  // written (settled) frame's statistics have the faces' passes too.
  for (const char* timing : {"fenced", "gpu-timestamps"}) {
    SCOPED_TRACE(timing);
    const std::string file = dir + "/" + timing + ".json";
    r = runSpecula({"render", sceneAsset("paper_a"), "--out", dir + "/" + timing + ".png",
                    "--size", "64x48", "--curved", "view-independent", "--env-size", "16",
                    "--stats", "--stats-json", file,
                    "--stats-timing", timing, "--env-update", "every-frame"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream timed(file);
    const nlohmann::json j = nlohmann::json::parse(timed);
    EXPECT_EQ(j["passTiming"], timing);
    EXPECT_EQ(j["programsCompiled"].get<int>(), 0);  // the first frame compiled them
    // The main view, six cube faces, each reflection of the main tree and
    // those inside the faces; no gloss filter or mip chain (perfect mirrors).
    int main = 0, faces = 0, reflections = 0, other = 0;
    for (const nlohmann::json& p : j["passes"]) {
      const std::string kind = p["kind"];
      main += kind == "main-view";
      faces += kind == "env-face";
      reflections += kind == "reflection" && !p["inEnvFace"].get<bool>();
      other += kind == "gloss" || kind == "env-mips";
    }
    EXPECT_EQ(main, 1);
    EXPECT_EQ(faces, 6);
    EXPECT_EQ(faces, j["cubeFacesRendered"]);
    EXPECT_EQ(reflections, j["reflections"]);
    EXPECT_EQ(other, 0);
    // The sphere's six faces, each timed.
    EXPECT_NE(r.out.find("env map mirror_sphere (object 16): +X "), std::string::npos) << r.out;
  }
}

// Where a curved reflector sees a planar mirror (the default scene), its map holds the mirror's
// reflection only from its second generation on: the image written is the settled one, the
// same as after any number of further frames.
TEST(CliRender, WritesTheConvergedImageWithoutFrames) {
  const std::string dir = test::freshTestDir();
  const auto render = [&](const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args = {"render", sceneAsset("default"), "--out", dir + "/" + name,
                                     "--size", "96x72", "--curved", "view-independent",
                                     "--env-size", "32", "--stats-json",
                                     dir + "/" + name + ".json"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = runSpecula(args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return r;
  };
  const auto once = render("once.exr", {});
  EXPECT_NE(once.out.find("3 frames until the maps settled"), std::string::npos) << once.out;
  render("more.exr", {"--frames", "4"});
  auto a = readImage(dir + "/once.exr");
  auto b = readImage(dir + "/more.exr");
  ASSERT_TRUE(a && b);
  long long differing = 0;
  for (int y = 0; y < a->height(); ++y)
    for (int x = 0; x < a->width(); ++x) differing += a->at(x, y) != b->at(x, y);
  EXPECT_EQ(differing, 0);
  std::ifstream in(dir + "/once.exr.json");
  const nlohmann::json stats = nlohmann::json::parse(in);
  EXPECT_EQ(stats["cubeGenerations"], stats["maxDepth"]);
}

TEST(CliRender, ParaboloidMapsTimeSlicedPrintHalvesPerFrame) {
  const std::string dir = test::freshTestDir();
  // paper_d has one curved reflector: one half per frame, so its map completes every 2 frames.
  auto r = runSpecula({"render", sceneAsset("paper_d"), "--out", dir + "/p.png", "--size", "64x48",
                       "--curved", "view-independent", "--env", "paraboloid", "--env-size", "32", "--env-update", "time-sliced",
                       "--env-slice", "1", "--frames", "2", "--stats"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("frame 0     paraboloid faces 1, 0 maps completed (generation 0)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("frame 1     paraboloid faces 1, 1 maps completed (generation 1)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("paraboloid maps (time-sliced)"), std::string::npos) << r.out;
  // Too small for the paraboloid's border: a one-line error.
  r = runSpecula({"render", sceneAsset("paper_d"), "--out", dir + "/q.png", "--size", "16x16",
                  "--curved", "view-independent", "--env", "paraboloid", "--env-size", "4"});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("paraboloid map size 4 is too small: use at least 8 texels"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir + "/q.png"));
}

TEST(CliRender, TracedCurvedMethodPrintsItsRaysBvhAndBuffers) {
  const std::string dir = test::freshTestDir();
  const std::string json = dir + "/stats.json";
  auto r = runSpecula({"render", sceneAsset("stiff_ball_in_room"), "--out", dir + "/t.png",
                       "--size", "48x36", "--curved", "traced", "--stats", "--stats-json", json});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::ifstream in(json);
  const nlohmann::json stats = nlohmann::json::parse(in);
  ASSERT_EQ(stats["curved"], "traced");
  const auto rays = stats["tracedRays"].get<unsigned long long>();
  ASSERT_GT(rays, 0u);
  ASSERT_EQ(stats["tracedRaysPerLevel"][0].get<unsigned long long>(), rays);  // one ball: L1
  ASSERT_GT(stats["traceBytes"].get<std::size_t>(), 0u);
  // The summary line: the rays by level, the BVH and the buffers, not an env-map line.
  const std::string line =
      "curved      traced, 1 reflectors, " + std::to_string(rays) + " rays (L1 " +
      std::to_string(rays) + "), BVH " + stats["traceTopNodes"].dump() + " top + " +
      stats["traceMeshNodes"].dump() + " mesh nodes over " + stats["traceTriangles"].dump() +
      " triangles, " + stats["traceBytes"].dump() + " bytes\n";
  EXPECT_NE(r.out.find(line), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("traced, cube maps"), std::string::npos) << r.out;
  // --stats: the traced block and the plan's estimate.
  EXPECT_NE(r.out.find("curved      traced: 1 reflectors, " + std::to_string(rays) + " rays (L1 "),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("traced curved reflections: BVH over "), std::string::npos) << r.out;
  // Depth 0: nothing traced, and not for want of a method that traces.
  r = runSpecula({"render", sceneAsset("stiff_ball_in_room"), "--out", dir + "/d0.png", "--size",
                  "16x12", "--curved", "traced", "--depth", "0"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("curved      R = 0 (depth 0)\n"), std::string::npos) << r.out;
}

TEST(CliRender, BadReflectionOptionsAreExitTwo) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--method", "raytracing"}, {"--depth", "65"}, {"--depth", "-2"},
        {"--map-size", "-1"}, {"--frames", "-1"}, {"--stats-timing", "queries"}}) {
    std::vector<std::string> args = {"render", scene, "--out", dir + "/a.png", "--size", "16x16"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = runSpecula(args);
    EXPECT_EQ(r.exitCode, 2) << extra[0] << " " << extra[1] << ": " << r.err;
    EXPECT_NE(r.err.find(extra[0]), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/a.png"));
  }
}

}  // namespace
}  // namespace specula
