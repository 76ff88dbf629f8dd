// End-to-end checks of the command line that need no GL: help, option errors, `specula info`.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/process.h"
#include "tests/support/test_gltf.h"

namespace specula {
namespace {

using test::runSpecula;

TEST(Cli, HelpListsEverySubcommand) {
  const auto r = runSpecula({"--help"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.out.find("render"), std::string::npos);
  EXPECT_NE(r.out.find("info"), std::string::npos);
  EXPECT_NE(r.out.find("Exit codes"), std::string::npos);
}

TEST(Cli, SubcommandHelpIsComplete) {
  const auto r = runSpecula({"render", "--help"});
  EXPECT_EQ(r.exitCode, 0);
  for (const char* option : {"--out", "--size", "--camera", "--look-at", "--time", "--force",
                             "--background", "--method", "--depth", "--map-size", "--no-culling",
                             "--stats", "--stats-json", "--frames", "reflection-tracing",
                             "stencil", "traditional"})
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
  const auto info = runSpecula({"info", "--help"});
  EXPECT_EQ(info.exitCode, 0);
  EXPECT_NE(info.out.find("--json"), std::string::npos);
}

TEST(Cli, UnknownOptionsAndCommandsAreErrors) {
  auto r = runSpecula({"render", "--no-such-option"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--no-such-option"), std::string::npos) << r.err;
  r = runSpecula({"frobnicate"});
  EXPECT_EQ(r.exitCode, 2);
  r = runSpecula({});
  EXPECT_EQ(r.exitCode, 2);
}

TEST(Cli, MissingSceneIsOneLineAndExitTwo) {
  const std::string dir = test::freshTestDir();
  const auto r = runSpecula({"info", dir + "/missing.gltf"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("missing.gltf"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(Cli, BrokenJsonNamesTheFile) {
  const std::string dir = test::freshTestDir();
  const std::string path = dir + "/broken.gltf";
  std::ofstream(path) << "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [";
  const auto r = runSpecula({"info", path});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("broken.gltf"), std::string::npos) << r.err;
}

TEST(Cli, InfoJsonDescribesReflectors) {
  const std::string dir = test::freshTestDir();
  test::TestScene scene;
  test::TestMesh floor = test::quadFacingZ(1.0f, glm::vec4(0.8f, 0.8f, 0.8f, 1.0f));
  floor.name = "wall";
  test::TestMesh mirror = test::quadFacingZ(0.5f, glm::vec4(1.0f));
  mirror.name = "mirror";
  mirror.metallic = 1.0f;
  mirror.roughness = 0.0f;
  mirror.translation = {0, 0, 2};
  scene.meshes = {floor, mirror};
  scene.cameraEye = glm::vec3(0, 0, 5);
  const std::string path = test::writeTestGltf(dir + "/two.gltf", scene);

  const auto r = runSpecula({"info", path, "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["triangles"], 4);
  EXPECT_EQ(j["objects"], 2);
  EXPECT_EQ(j["cameras"].size(), 1u);
  EXPECT_EQ(j["planar_reflectors"], 1);
  EXPECT_EQ(j["curved_reflectors"], 0);
  ASSERT_EQ(j["reflectors"].size(), 1u);
  const auto& m = j["reflectors"][0];
  EXPECT_EQ(m["class"], "planar");
  EXPECT_DOUBLE_EQ(m["reflectivity"].get<double>(), 1.0);
  EXPECT_NEAR(m["plane"]["normal"][2].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(m["plane"]["distance"].get<double>(), 2.0, 1e-6);
  // A scene without lights reports the light Specula adds for it.
  ASSERT_EQ(j["lights"].size(), 1u);
  EXPECT_TRUE(j["lights"][0]["default"].get<bool>());

  const auto text = runSpecula({"info", path});
  ASSERT_EQ(text.exitCode, 0);
  EXPECT_NE(text.out.find("planar"), std::string::npos);
  EXPECT_NE(text.out.find("mirror"), std::string::npos);
}

TEST(Cli, BadOptionValuesAreExitTwo) {
  const std::string dir = test::freshTestDir();
  test::TestScene scene;
  scene.meshes = {test::quadFacingZ(1.0f, glm::vec4(1.0f))};
  const std::string path = test::writeTestGltf(dir + "/quad.gltf", scene);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"render", path, "--size", "0x10", "--out", dir + "/a.png"},
        {"render", path, "--size", "big", "--out", dir + "/a.png"},
        // Beyond the GL texture limit (16384 here): refused before any context or allocation.
        {"render", path, "--size", "100000x10", "--out", dir + "/a.png"},
        {"render", path, "--env-size", "100000", "--out", dir + "/a.png"},
        {"render", path, "--map-size", "65536", "--out", dir + "/a.png"},
        {"render", path, "--camera", "3", "--out", dir + "/a.png"},
        {"render", path, "--look-at", "1,2,3", "--out", dir + "/a.png"},
        {"render", path, "--background", "1,nan,0", "--out", dir + "/a.png"},
        {"render", path, "--out", dir + "/a.tiff"}}) {
    const auto r = runSpecula(args);
    EXPECT_EQ(r.exitCode, 2) << args[2] << ": " << r.err;
    EXPECT_FALSE(r.err.empty());
    EXPECT_FALSE(std::filesystem::exists(dir + "/a.png"));
  }
}

// A GL context that cannot be had (no EGL vendor library at all, or a platform that does not
// exist) is exit 1 with one line, and no output file appears.
TEST(Cli, UnobtainableContextIsOneLineAndExitOne) {
  const std::string dir = test::freshTestDir();
  test::TestScene scene;
  scene.meshes = {test::quadFacingZ(1.0f, glm::vec4(1.0f))};
  const std::string path = test::writeTestGltf(dir + "/quad.gltf", scene);
  for (const char* env : {"__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json",
                          "SPECULA_EGL_PLATFORM=wayland"}) {
    const auto r = test::runProcess(
        "/usr/bin/env", {env, SPECULA_BINARY, "render", path, "--out", dir + "/a.png", "--size", "8x8"});
    EXPECT_EQ(r.exitCode, 1) << env << ": " << r.err;
    EXPECT_EQ(r.err.rfind("specula: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/a.png")) << env;
  }
}

}  // namespace
}  // namespace specula

namespace specula {
namespace {

TEST(Cli, GeneratedScenesLoadWithoutWarnings) {
  // The stiff suite documents itself in extras.specula.checks, which the loader accepts.
  for (const char* name : {"stiff_corridor", "paper_a", "default"}) {
    const auto r = test::runSpecula(
        {"info", std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/" + name + ".gltf"});
    EXPECT_EQ(r.exitCode, 0) << name << ": " << r.err;
    EXPECT_EQ(r.err.find("warning"), std::string::npos) << name << ": " << r.err;
  }
}

}  // namespace
}  // namespace specula
