// The measurement loop (core/bench/measure.h) on paper scene (c): the plain pass and a
// configuration give one CPU and one GPU time per timed frame, the last frame's image at the
// asked size with no non-finite pixel and no GL error; the plain pass draws the scene (not only
// its background) and has no reflection statistics or comparison.
#include <gtest/gtest.h>

#include "core/bench/measure.h"
#include "core/render/passes/gpu_scene.h"
#include "core/render/passes/plain_pass.h"
#include "tests/support/gl_test_context.h"
#include "tests/support/scene_builder.h"

namespace specula::bench {
namespace {

class BenchMeasureGlTest : public test::GlTest {};

MeasureOptions fewFrames(int& calls) {
  MeasureOptions options;
  options.warmup = 2;
  options.frames = 3;
  options.context = test::glContext();
  options.onFrame = [&calls] { ++calls; };
  return options;
}

TEST_F(BenchMeasureGlTest, PlainPassIsTimedByTheSameLoop) {
  const Scene scene = test::committedScene("paper_c");
  auto gpu = GpuScene::create(scene);
  ASSERT_TRUE(gpu) << gpu.error().message;
  ASSERT_TRUE((*gpu)->checkMatches(scene));
  (*gpu)->updateLights(scene.placedLights());
  auto pass = PlainPass::create();
  ASSERT_TRUE(pass) << pass.error().message;

  int calls = 0;
  auto m = measurePlain(*pass, **gpu, scene, scene.cameraView(0), 64, 48, fewFrames(calls));
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_EQ(calls, 5);
  ASSERT_EQ(m->cpuMs.size(), 3u);
  ASSERT_EQ(m->gpuMs.size(), 3u);
  for (double ms : m->cpuMs) EXPECT_GT(ms, 0.0);
  for (double ms : m->gpuMs) EXPECT_GE(ms, 0.0);
  EXPECT_EQ(m->image.width(), 64);
  EXPECT_EQ(m->image.height(), 48);
  EXPECT_EQ(m->nonFinitePixels, 0);
  EXPECT_EQ(m->glErrors, 0u);
  EXPECT_EQ(m->stats.reflections, 0);
  EXPECT_FALSE(m->comparison);
  int drawn = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x)
      drawn += glm::any(glm::greaterThan(glm::abs(glm::vec3(m->image.at(x, y)) - scene.background),
                                         glm::vec3(1e-3f)));
  EXPECT_GT(drawn, 64 * 48 / 4);

  // A size the target cannot have is the draw's error.
  EXPECT_FALSE(measurePlain(*pass, **gpu, scene, scene.cameraView(0), 0, 48, fewFrames(calls)));
}

TEST_F(BenchMeasureGlTest, ConfigurationGivesATimePerTimedFrame) {
  const Scene scene = test::committedScene("paper_c");
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer) << renderer.error().message;
  RenderSettings settings;
  settings.width = 64;
  settings.height = 48;
  int calls = 0;
  auto m = measureConfiguration(**renderer, scene, scene.cameraView(0), settings, nullptr,
                                fewFrames(calls));
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_EQ(calls, 5);
  EXPECT_EQ(m->cpuMs.size(), 3u);
  EXPECT_EQ(m->gpuMs.size(), 3u);
  EXPECT_EQ(m->image.width(), 64);
  EXPECT_EQ(m->nonFinitePixels, 0);
  EXPECT_EQ(m->glErrors, 0u);
  EXPECT_GT(m->stats.reflections, 0);
  EXPECT_FALSE(m->comparison);
}

}  // namespace
}  // namespace specula::bench
