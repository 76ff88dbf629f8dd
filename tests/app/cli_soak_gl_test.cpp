// End-to-end checks of `specula soak`: a clean run exits 0 with the per-configuration table and
// PASS; a run that produces non-finite pixels exits 1 and says which configurations; bad input
// (missing scene, too few frames, bad options) exits 2 with a one-line error.
#include <gtest/gtest.h>

#include <string>

#include "tests/support/process.h"
#include "tests/support/test_gltf.h"

namespace specula {
namespace {

using test::runSpecula;

std::string asset(const char* name) {
  return std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/" + name + ".gltf";
}

// Exactly one line on stderr, starting "specula: ".
void expectOneLineError(const test::ProcessResult& r) {
  EXPECT_EQ(r.err.rfind("specula: ", 0), 0u) << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
}

TEST(CliSoak, CleanRunPassesWithTableAndProgress) {
  // 11 configurations at depth 1 against 3 animation samples: period 33; warm-up, reference
  // and compared periods: 99 frames.
  const auto r =
      runSpecula({"soak", asset("paper_d_animated"), "--frames", "99", "--size", "16x12",
                  "--depths", "1", "--time-samples", "3", "--every", "5", "--env-size", "8"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("reflection-tracing view-independent paraboloid time-sliced, depth 1"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("reflection-tracing traced, depth 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("after warm-up"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("after release"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("schedule period 33"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("PASS"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("FAIL"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("soak: frame 99/99"), std::string::npos) << r.err;
}

TEST(CliSoak, NonFinitePixelsFailWithExitCode1) {
  // A point light of intensity 3e38 half a unit from a lit quad: the irradiance overflows
  // float, so every frame has Inf pixels whatever the method. A static scene has one
  // animation sample: period 11, 33 frames.
  const std::string dir = test::freshTestDir();
  test::TestScene scene;
  scene.meshes = {test::quadFacingZ(1.0f, glm::vec4(0.8f, 0.8f, 0.8f, 1.0f))};
  scene.cameraEye = glm::vec3(0, 0, 3);
  scene.pointLight = glm::vec3(0, 0, 0.5f);
  scene.lightIntensity = 3e38f;
  const std::string path = test::writeTestGltf(dir + "/overflow.gltf", scene);
  const auto r = runSpecula({"soak", path, "--frames", "33", "--size", "8x8", "--depths", "1"});
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("FAIL stencil, depth 1: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("non-finite pixels"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("PASS"), std::string::npos) << r.out;
}

TEST(CliSoak, BadInputExitsWith2AndOneLine) {
  auto r = runSpecula({"soak", "/nonexistent/scene.gltf", "--frames", "60"});
  EXPECT_EQ(r.exitCode, 2);
  expectOneLineError(r);
  EXPECT_NE(r.err.find("/nonexistent/scene.gltf"), std::string::npos) << r.err;

  r = runSpecula({"soak", asset("paper_d_animated"), "--frames", "98", "--size", "8x8", "--depths",
                  "1", "--time-samples", "3"});
  EXPECT_EQ(r.exitCode, 2);
  expectOneLineError(r);
  EXPECT_NE(r.err.find("too few"), std::string::npos) << r.err;

  for (const std::vector<std::string>& bad : {std::vector<std::string>{"--depths", "1,x"},
                                              {"--depths", "65"},
                                              {"--every", "0"},
                                              {"--size", "0x4"},
                                              {"--env-size", "0"},
                                              {"--per-config", "0"},
                                              {"--heap-tolerance", "-1"}}) {
    std::vector<std::string> args = {"soak", asset("paper_d_animated"), "--frames", "60"};
    args.insert(args.end(), bad.begin(), bad.end());
    r = runSpecula(args);
    EXPECT_EQ(r.exitCode, 2) << bad[0] << " " << bad[1] << ": " << r.err;
    expectOneLineError(r);
    EXPECT_NE(r.err.find(bad[0]), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace specula
