// SceneRenderer::reflectionMaps(): after a frame of each method it lists exactly the textures
// that frame drew its reflections from, with what each holds, and agrees with the frame's
// statistics (levels, reflections, curved reflectors). Paper scene (a): planar mirrors and a
// curved ball; a lone sphere for the view-dependent method.
#include <algorithm>
#include <memory>

#include <gtest/gtest.h>

#include "core/render/reflection_maps.h"
#include "core/render/scene_renderer.h"
#include "core/scene/scene.h"
#include "tests/support/curved_scenes.h"
#include "tests/support/gl_test_context.h"
#include "tests/support/scene_builder.h"

namespace specula {
namespace {

class ReflectionMapsGlTest : public test::GlTest {
 protected:
  void SetUp() override {
    test::GlTest::SetUp();
    mScene = test::committedScene("paper_a");
    auto created = SceneRenderer::create(mScene);
    ASSERT_TRUE(created.ok()) << created.error().message;
    mRenderer = std::move(created).value();
  }

  // Draws one frame (settled for the environment maps) and returns its maps.
  ReflectionMaps draw(ReflectionMethod method, CurvedMethod curved) {
    RenderSettings settings;
    settings.width = 64;
    settings.height = 48;
    settings.maxDepth = 2;
    settings.method = method;
    settings.curved = curved;
    settings.envSize = 16;
    auto frames = mRenderer->drawSettled(mScene, mScene.cameraView(0), settings);
    EXPECT_TRUE(frames.ok()) << frames.error().message;
    return mRenderer->reflectionMaps();
  }

  Scene mScene;
  std::unique_ptr<SceneRenderer> mRenderer;
};

TEST_F(ReflectionMapsGlTest, EmptyBeforeTheFirstFrame) {
  const ReflectionMaps maps = mRenderer->reflectionMaps();
  EXPECT_EQ(maps.frameColor, nullptr);
  EXPECT_TRUE(maps.planar.empty());
  EXPECT_TRUE(maps.environment.empty());
}

TEST_F(ReflectionMapsGlTest, ReflectionTracingListsOneMapPerLevelAndBothEnvBuffers) {
  const ReflectionMaps maps = draw(ReflectionMethod::ReflectionTracing, CurvedMethod::ViewIndependent);
  const FrameStats& stats = mRenderer->lastStats();
  ASSERT_NE(maps.frameColor, nullptr);
  EXPECT_EQ(maps.frameColor->width(), 64);
  EXPECT_EQ(maps.frameColor->height(), 48);
  ASSERT_GT(stats.mapLevels, 0);
  ASSERT_EQ(static_cast<int>(maps.planar.size()), stats.mapLevels);
  for (int level = 0; level < stats.mapLevels; ++level) {
    const ReflectionMap& m = maps.planar[static_cast<std::size_t>(level)];
    EXPECT_EQ(m.kind, ReflectionMapKind::PlanarLevel);
    EXPECT_EQ(m.level, level);
    ASSERT_NE(m.texture, nullptr);
    EXPECT_TRUE(m.texture->valid());
    EXPECT_EQ(m.width, stats.mapWidth);
    EXPECT_EQ(m.height, stats.mapHeight);
    EXPECT_FALSE(m.sphereMap);  // view-independent: the ball has its own map
    if (m.node >= 0) {
      EXPECT_EQ(stats.nodes[static_cast<std::size_t>(m.node)].level, level + 1);
    }
  }
  ASSERT_GT(stats.curvedReflectors, 0);
  ASSERT_EQ(static_cast<int>(maps.environment.size()), 2 * stats.curvedReflectors);
  for (std::size_t i = 0; i < maps.environment.size(); ++i) {
    const ReflectionMap& m = maps.environment[i];
    EXPECT_EQ(m.kind, ReflectionMapKind::EnvCube);
    ASSERT_NE(m.cube, nullptr);
    EXPECT_EQ(m.width, 16);
    EXPECT_EQ(m.buffer, static_cast<int>(i % 2));
  }
  // Settled: exactly one buffer of each reflector is the one looked up.
  for (std::size_t i = 0; i + 1 < maps.environment.size(); i += 2) {
    EXPECT_EQ(maps.environment[i].object, maps.environment[i + 1].object);
    EXPECT_NE(maps.environment[i].looked, maps.environment[i + 1].looked);
  }
}

// A lone curved reflector: its view-dependent sphere map is the only view drawn into level 0's
// map, and that map says so.
TEST_F(ReflectionMapsGlTest, ViewDependentSphereMapsAreDrawnIntoTheLevelMaps) {
  mScene = test::farSphereScene();
  auto created = SceneRenderer::create(mScene);
  ASSERT_TRUE(created.ok()) << created.error().message;
  mRenderer = std::move(created).value();
  const ReflectionMaps maps = draw(ReflectionMethod::ReflectionTracing, CurvedMethod::ViewDependent);
  EXPECT_TRUE(maps.environment.empty());
  ASSERT_FALSE(maps.planar.empty());
  const ReflectionMap& level0 = maps.planar[0];
  ASSERT_GT(level0.node, 0);
  EXPECT_TRUE(level0.sphereMap);
  EXPECT_TRUE(mRenderer->lastStats().nodes[static_cast<std::size_t>(level0.node)].curved);
}

TEST_F(ReflectionMapsGlTest, TraditionalListsOneTexturePerReflectionWithItsNode) {
  const ReflectionMaps maps = draw(ReflectionMethod::Traditional, CurvedMethod::None);
  const FrameStats& stats = mRenderer->lastStats();
  ASSERT_EQ(static_cast<int>(maps.planar.size()), stats.reflections);
  for (const ReflectionMap& m : maps.planar) {
    EXPECT_EQ(m.kind, ReflectionMapKind::Traditional);
    ASSERT_NE(m.texture, nullptr);
    ASSERT_GT(m.node, 0);
    EXPECT_EQ(stats.nodes[static_cast<std::size_t>(m.node)].status, NodeStatus::Rendered);
  }
  EXPECT_TRUE(maps.environment.empty());
}

TEST_F(ReflectionMapsGlTest, StencilHasOnlyTheFrame) {
  const ReflectionMaps maps = draw(ReflectionMethod::Stencil, CurvedMethod::None);
  ASSERT_NE(maps.frameColor, nullptr);
  EXPECT_TRUE(maps.planar.empty());
  EXPECT_TRUE(maps.environment.empty());
}

}  // namespace
}  // namespace specula
