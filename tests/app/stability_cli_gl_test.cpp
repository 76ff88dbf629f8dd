// End-to-end check of `specula stability` on two stiff scenes at one depth and a tiny size: it
// exits 0, prints and writes one row per scene and method, the rows are free of NaN/Inf and GL
// errors with a PSNR against the reference, and existing outputs are kept without --force; the
// traced methods give clean rows with their buffers within the plan.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/process.h"

namespace specula {
namespace {

namespace fs = std::filesystem;
using test::runSpecula;

const std::string kScenes = std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/";

TEST(CliStability, TwoStiffScenesOneDepthGiveCleanRows) {
  const std::string dir = test::freshTestDir();
  const std::vector<std::string> args = {
      "stability", kScenes + "stiff_corridor.gltf", kScenes + "stiff_camera_on_mirror.gltf",
      "--depths", "2", "--size", "48x36", "--frames", "1",
      "--methods", "reflection-tracing,traditional,view-independent-cube",
      "--cache", dir + "/cache", "--json", dir + "/stability.json", "--markdown", dir + "/stability.md"};
  const auto run = runSpecula(args);
  ASSERT_EQ(run.exitCode, 0) << run.err << run.out;
  EXPECT_NE(run.out.find("6 rows: "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("0 failures"), std::string::npos) << run.out;

  std::ifstream in(dir + "/stability.json");
  const auto json = nlohmann::json::parse(in);
  ASSERT_EQ(json["rows"].size(), 6u);
  for (const auto& row : json["rows"]) {
    EXPECT_EQ(row["depth"], 2);
    EXPECT_EQ(row["nonFinitePixels"], 0) << row.dump();
    EXPECT_EQ(row["nonFiniteFrames"], 0) << row.dump();
    EXPECT_EQ(row["glErrors"], 0) << row.dump();
    EXPECT_EQ(row["error"], "") << row.dump();
    EXPECT_NE(row["status"], "FAIL") << row.dump();
    if (row["scene"] == "stiff_corridor") {
      // Two facing mirrors fill most of the view: a PSNR on their pixels, the maps as planned.
      ASSERT_TRUE(row["psnr"].is_number()) << row.dump();
      EXPECT_GT(row["psnr"].get<double>(), 25.0) << row.dump();
      EXPECT_GT(row["reflections"].get<int>(), 0) << row.dump();
      EXPECT_EQ(row["levels"], 2) << row.dump();  // both levels of depth 2 render
      EXPECT_EQ(row["mapBytes"], row["mapPlanBytes"]) << row.dump();
    } else {
      // The eye in the mirror plane: the mirror covers no pixel, nothing is reflected.
      EXPECT_EQ(row["scene"], "stiff_camera_on_mirror");
      EXPECT_TRUE(row["psnr"].is_null()) << row.dump();
      EXPECT_EQ(row["reflections"], 0) << row.dump();
      EXPECT_EQ(row["levels"], 0) << row.dump();
    }
  }
  EXPECT_TRUE(fs::exists(dir + "/stability.md"));

  // The outputs exist: exit 2 before any work without --force; bad depths exit 2 too.
  const auto again = runSpecula(args);
  EXPECT_EQ(again.exitCode, 2);
  EXPECT_NE(again.err.find("file exists; use --force"), std::string::npos) << again.err;
  const auto depths = runSpecula({"stability", "--depths", "2,x"});
  EXPECT_EQ(depths.exitCode, 2);
  EXPECT_NE(depths.err.find("--depths: expected"), std::string::npos) << depths.err;
  const auto method = runSpecula({"stability", "--methods", "bogus"});
  EXPECT_EQ(method.exitCode, 2);
  EXPECT_NE(method.err.find("--methods: unknown method 'bogus'"), std::string::npos) << method.err;
}

// The traced method with both planar methods: clean rows on a curved reflector, no warm-up
// beyond one frame at any depth, and the BVH's buffers within the render plan's bound.
TEST(CliStability, TracedMethodsGiveCleanRowsWithTheirBuffers) {
  const std::string dir = test::freshTestDir();
  const auto run = runSpecula({"stability", kScenes + "stiff_ball_in_room.gltf", "--depths", "2",
                               "--size", "48x36", "--frames", "1", "--methods",
                               "traced,traditional-traced", "--cache", dir + "/cache", "--json",
                               dir + "/stability.json"});
  ASSERT_EQ(run.exitCode, 0) << run.err << run.out;
  EXPECT_NE(run.out.find("2 rows: "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("0 failures"), std::string::npos) << run.out;
  std::ifstream in(dir + "/stability.json");
  const auto json = nlohmann::json::parse(in);
  ASSERT_EQ(json["rows"].size(), 2u);
  EXPECT_EQ(json["rows"][0]["method"], "traced");
  EXPECT_EQ(json["rows"][1]["method"], "traditional-traced");
  for (const auto& row : json["rows"]) {
    EXPECT_EQ(row["error"], "") << row.dump();
    EXPECT_EQ(row["nonFiniteFrames"], 0) << row.dump();
    EXPECT_EQ(row["glErrors"], 0) << row.dump();
    EXPECT_EQ(row["status"], "clean") << row.dump();
    EXPECT_EQ(row["frames"], 2) << row.dump();  // one warm-up frame, whatever the depth
    EXPECT_FALSE(row["curvedWithoutR"].get<bool>()) << row.dump();
    ASSERT_TRUE(row["psnr"].is_number()) << row.dump();
    EXPECT_GT(row["psnr"].get<double>(), 25.0) << row.dump();
    EXPECT_EQ(row["envBytes"], 0) << row.dump();
    EXPECT_GT(row["traceBytes"].get<std::size_t>(), 0u) << row.dump();
    EXPECT_LE(row["traceBytes"].get<std::size_t>(), row["tracePlanBytes"].get<std::size_t>())
        << row.dump();
  }
  // The help lists them (from the table).
  const auto help = runSpecula({"stability", "--help"});
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("traced, traditional-view-dependent"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("traditional-traced"), std::string::npos) << help.out;
}

}  // namespace
}  // namespace specula
