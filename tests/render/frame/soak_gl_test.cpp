// Soak (core/render/frame/soak.h) of the dynamic variants of the paper's scenes (a)-(d): 462 frames
// each, cycling through every reflection method, curved method (traced included: its top level
// is refit as the objects move), env map kind, update mode and two depths while the animation
// plays. No frame may have a NaN/Inf pixel, raise a GL error or
// fail; live GL objects must repeat exactly from one schedule period to the next and return to
// their starting values when the renderer is gone; resident memory must stay within the
// tolerance after the warm-up. Tiny frames keep the 1848 frames cheap on llvmpipe.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "core/gl/buffer.h"
#include "core/render/frame/soak.h"
#include "core/scene/gltf_loader.h"
#include "tests/support/gl_test_context.h"

namespace specula {
namespace {

class SoakGlTest : public test::GlTest, public ::testing::WithParamInterface<const char*> {};
using SoakOptionsGlTest = test::GlTest;

TEST_P(SoakGlTest, AnimatedSceneStaysFiniteErrorFreeAndFlat) {
  const std::string path =
      std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/" + GetParam() + "_animated.gltf";
  auto scene = loadScene(path);
  ASSERT_TRUE(scene) << scene.error().message;
  ASSERT_FALSE(scene->animations.empty());

  RenderSettings base;
  base.width = 32;
  base.height = 24;
  base.envSize = 16;
  const int depth = base.effectiveDepth(scene->defaultDepth);
  const std::vector<SoakConfiguration> configurations = soakConfigurations(base, {1, depth});
  ASSERT_EQ(configurations.size(), 22u);
  SoakOptions options;
  options.frames = 462;
  options.readEvery = 4;
  // 7 animation samples against a 22-frame configuration cycle: period lcm(22, 7) = 154, so
  // each configuration meets all 7 times per period; frames 308..461 are compared with the
  // frame 154 earlier.
  options.timeSamples = 7;
  // The default memory tolerances: 16 MiB on the RSS floor, 3 MiB on the heap floor
  // (docs/soak.md).

  auto report = runSoak(*scene, context(), configurations, options);
  ASSERT_TRUE(report) << report.error().message;
  EXPECT_TRUE(report->passed()) << formatSoakReport(*report);
  EXPECT_EQ(report->frames, 462);
  EXPECT_EQ(report->period, 154);
  EXPECT_EQ(report->objectFramesChecked, 462 - 308);
  EXPECT_EQ(report->objectMismatches, 0);
  EXPECT_EQ(report->totalNanFrames(), 0);
  EXPECT_EQ(report->totalGlErrors(), 0u);
  for (const SoakConfigurationResult& c : report->configurations) {
    EXPECT_EQ(c.frames, 21) << c.name;
    EXPECT_GE(c.framesRead, 6) << c.name;
    EXPECT_EQ(c.failedFrames, 0) << c.name << ": " << c.firstError;
  }
  EXPECT_EQ(report->released.objects, report->start.objects);
  EXPECT_GT(report->warm.objects.totalCount(), report->start.objects.totalCount());
  EXPECT_GT(report->rssFloorReference, 0);
  EXPECT_LE(report->rssFloorEnd - report->rssFloorReference, options.rssToleranceBytes)
      << formatSoakReport(*report);
  EXPECT_GT(report->heapFloorReference, 0);
  EXPECT_LE(report->heapFloorEnd - report->heapFloorReference, options.heapToleranceBytes)
      << formatSoakReport(*report);
  // The traced configurations really traced: their BVH's buffers were alive after their last
  // frame, beside those of curved none at the same depth (freed again by then).
  for (std::size_t first = 0; first < configurations.size(); first += 11) {
    const SoakConfigurationResult& none = report->configurations[first + 2];
    const SoakConfigurationResult& traced = report->configurations[first + 4];
    ASSERT_EQ(configurations[first + 4].settings.curved, CurvedMethod::Traced) << traced.name;
    EXPECT_GT(traced.lastObjects.bytesOf(gl::ObjectKind::Buffer),
              none.lastObjects.bytesOf(gl::ObjectKind::Buffer))
        << traced.name << " against " << none.name;
  }
  // The scene's time really moved: the last frame was at sample 461 % 7 = 6 of 7.
  EXPECT_NEAR(scene->time, report->duration * 6.0f / 7.0f, 1e-4f);
}

INSTANTIATE_TEST_SUITE_P(PaperScenes, SoakGlTest,
                         ::testing::Values("paper_a", "paper_b", "paper_c", "paper_d"));

// A progress callback that leaks on purpose after the warm-up: the checks must notice.
TEST_F(SoakOptionsGlTest, GrowingGlObjectsAndHeapFail) {
  auto scene = loadScene(std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/paper_d_animated.gltf");
  ASSERT_TRUE(scene) << scene.error().message;
  RenderSettings base;
  base.width = 8;
  base.height = 8;
  base.envSize = 4;
  SoakOptions options;
  options.timeSamples = 3;  // period 33: warm-up 33, reference 33..65, compared 66..98
  options.frames = 99;
  std::vector<gl::Buffer> leakedBuffers;
  std::vector<std::unique_ptr<char[]>> leakedHeap;
  const SoakProgress leak = [&](int frame, const SoakReport&) {
    if (frame < 35) return;
    if (frame % 10 == 0) {
      leakedBuffers.push_back(gl::Buffer::create(256, nullptr, gl::BufferUsage::Static, "leak"));
    }
    for (int i = 0; i < 256; ++i) leakedHeap.push_back(std::make_unique<char[]>(1024));
  };
  auto report =
      runSoak(*scene, context(), soakConfigurations(base, {1}), options, soakDefaultView, leak);
  ASSERT_TRUE(report) << report.error().message;
  EXPECT_FALSE(report->passed());
  EXPECT_GT(report->objectMismatches, 0);
  // 256 KiB of heap a frame from frame 35 on: the last period's floor (frame 66) is at least
  // 31 x 256 KiB = 7.75 MiB above the reference floor, over the 3 MiB allowed.
  EXPECT_GT(report->heapFloorEnd - report->heapFloorReference, options.heapToleranceBytes);
  const std::string table = formatSoakReport(*report);
  EXPECT_NE(table.find("FAIL frame 66 ("), std::string::npos) << table;
  EXPECT_NE(table.find("by buffer 3 (768 B)"), std::string::npos) << table;  // frames 40, 50, 60
  EXPECT_NE(table.find("FAIL heap in use grew"), std::string::npos) << table;
  // The leaked buffers are still alive when the renderer is gone.
  EXPECT_NE(table.find("FAIL live GL objects after the renderer was destroyed"), std::string::npos)
      << table;
  EXPECT_EQ(report->totalNanFrames(), 0);
}

TEST_F(SoakOptionsGlTest, RejectsTooFewFramesForTheObjectCheck) {
  auto scene = loadScene(std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/paper_d_animated.gltf");
  ASSERT_TRUE(scene) << scene.error().message;
  RenderSettings base;
  base.width = 8;
  base.height = 8;
  SoakOptions options;
  options.timeSamples = 3;
  options.frames = 98;  // 11 configurations against 3 samples: period 33, needs 3 x 33
  auto report = runSoak(*scene, context(), soakConfigurations(base, {1}), options);
  ASSERT_FALSE(report);
  EXPECT_NE(report.error().message.find("too few"), std::string::npos) << report.error().message;
  EXPECT_EQ(report.error().message.find('\n'), std::string::npos);
}

}  // namespace
}  // namespace specula
