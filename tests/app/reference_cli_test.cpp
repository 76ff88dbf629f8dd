// End-to-end checks of `specula reference` and `specula compare` (no GL involved).
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/image/image_io.h"
#include "tests/support/process.h"
#include "tests/support/test_gltf.h"

namespace specula {
namespace {

namespace fs = std::filesystem;
using test::runSpecula;

std::string writeMirrorScene(const std::string& dir) {
  test::TestScene scene;
  test::TestMesh wall = test::quadFacingZ(1.0f, glm::vec4(0.9f, 0.2f, 0.1f, 1.0f));
  wall.name = "wall";
  test::TestMesh mirror = test::quadFacingZ(0.5f, glm::vec4(1.0f));
  mirror.name = "mirror";
  mirror.metallic = 1.0f;
  mirror.roughness = 0.0f;
  mirror.translation = {0, 0, 0.5f};
  scene.meshes = {wall, mirror};
  scene.cameraEye = glm::vec3(0, 0, 4);
  scene.sceneExtras = R"({"specula": {"background": [0.1, 0.2, 0.3]}})";
  return test::writeTestGltf(dir + "/mirror.gltf", scene);
}

TEST(CliReference, WritesImageAndMaskAndReportsRays) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeMirrorScene(dir);
  const auto r = runSpecula({"reference", scene, "--depth", "1", "--size", "32x32", "--out",
                             dir + "/ref.exr", "--mask", dir + "/mask.exr"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("Mrays/s"), std::string::npos) << r.out;
  auto image = readImage(dir + "/ref.exr");
  auto mask = readImage(dir + "/mask.exr");
  ASSERT_TRUE(image && mask);
  // The mirror covers the centre: reflective in the mask; the corners show the background.
  EXPECT_GT(mask->at(16, 16).b, 0.5f);
  EXPECT_LT(mask->at(0, 0).b, 0.5f);
  EXPECT_NEAR(image->at(0, 0).b, 0.3f, 1e-3f);
}

TEST(CliReference, RefusesToOverwriteAndRejectsBadDepth) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeMirrorScene(dir);
  const std::string out = dir + "/ref.exr";
  ASSERT_EQ(runSpecula({"reference", scene, "--size", "8x8", "--out", out}).exitCode, 0);
  auto r = runSpecula({"reference", scene, "--size", "8x8", "--out", out});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--force"), std::string::npos);
  r = runSpecula({"reference", scene, "--size", "8x8", "--depth", "99", "--out", dir + "/x.exr"});
  EXPECT_EQ(r.exitCode, 2);
}

// The reference traces in floats: a radiance above the half-float maximum would be Inf in its
// EXR, so nothing is written (exit 1).
TEST(CliReference, PixelsAnExrCannotHoldAreNeverWritten) {
  const std::string dir = test::freshTestDir();
  const std::string path = test::writeSaturatingQuad(dir + "/bright.gltf");
  const auto r = runSpecula({"reference", path, "--size", "16x16", "--out", dir + "/bright.exr"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("bright.exr: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("pixels are Inf or NaN or above the half-float maximum 65504"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir + "/bright.exr"));
}

TEST(CliCompare, JsonReportsWholeAndMaskedErrors) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeMirrorScene(dir);
  ASSERT_EQ(runSpecula({"reference", scene, "--depth", "1", "--size", "24x24", "--out",
                        dir + "/d1.exr", "--mask", dir + "/mask.exr"}).exitCode, 0);
  ASSERT_EQ(runSpecula({"reference", scene, "--depth", "0", "--size", "24x24", "--out",
                        dir + "/d0.exr"}).exitCode, 0);
  auto r = runSpecula({"compare", dir + "/d1.exr", dir + "/d1.exr", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rmse"].get<double>(), 0.0);

  r = runSpecula({"compare", dir + "/d0.exr", dir + "/d1.exr", "--mask", dir + "/mask.exr",
                  "--json", "--diff", dir + "/diff.png"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  // Depth 0 shows the mirror black; depth 1 shows the wall in it: the error sits on the mask.
  EXPECT_GT(j["rmse"].get<double>(), 0.0);
  ASSERT_TRUE(j.contains("mask"));
  EXPECT_GT(j["mask"]["rmse"].get<double>(), j["rmse"].get<double>());
  EXPECT_LT(j["mask"]["psnr"].get<double>(), j["psnr"].get<double>());
  EXPECT_TRUE(fs::exists(dir + "/diff.png"));

  const auto text = runSpecula({"compare", dir + "/d0.exr", dir + "/d1.exr"});
  EXPECT_EQ(text.exitCode, 0);
  EXPECT_NE(text.out.find("PSNR"), std::string::npos);
}

TEST(CliCompare, MissingOrMismatchedImagesAreExitTwo) {
  const std::string dir = test::freshTestDir();
  auto r = runSpecula({"compare", dir + "/nope.exr", dir + "/nope2.exr"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("nope.exr"), std::string::npos);
  ASSERT_TRUE(writeImage(dir + "/a.exr", Image(4, 4)).ok());
  ASSERT_TRUE(writeImage(dir + "/b.exr", Image(4, 5)).ok());
  r = runSpecula({"compare", dir + "/a.exr", dir + "/b.exr"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("size"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace specula
