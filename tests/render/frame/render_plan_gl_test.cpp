// The render plan in the renderer: a scene without reflectors allocates no
// reflection resource at all, whatever the settings ask for; a scene with one mirror holds one
// map level however deep the recursion; the renderer holds the levels the frame's tree uses,
// never more than the plan allows.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/gl/live_objects.h"
#include "core/render/frame/render_plan.h"
#include "core/render/scene_renderer.h"
#include "tests/support/gl_test_context.h"
#include "tests/support/scene_builder.h"

namespace specula {
namespace {

class RenderPlanGlTest : public test::GlTest {};

TEST_F(RenderPlanGlTest, NoReflectorsMeansNoReflectionResourcesAtAll) {
  const Scene scene = test::committedScene("stiff_no_reflectors");
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok());
  RenderSettings settings;
  settings.width = 64;
  settings.height = 48;
  settings.maxDepth = 8;
  // The first frame allocates the screen target; every later frame may allocate nothing more.
  ASSERT_TRUE((*renderer)->render(scene, scene.cameraView(0), settings).ok());
  const gl::LiveObjects before = gl::liveObjects();
  for (CurvedMethod curved : {CurvedMethod::None, CurvedMethod::ViewDependent,
                              CurvedMethod::ViewIndependent}) {
    for (ReflectionMethod method : {ReflectionMethod::ReflectionTracing,
                                    ReflectionMethod::Traditional}) {
      settings.curved = curved;
      settings.method = method;
      settings.gloss = true;
      ASSERT_TRUE((*renderer)->render(scene, scene.cameraView(0), settings).ok());
      const FrameStats& stats = (*renderer)->lastStats();
      EXPECT_EQ(stats.textureBytes, 0u);
      EXPECT_EQ(stats.cubeBytes, 0u);
      EXPECT_EQ(stats.glossBytes, 0u);
      EXPECT_EQ(stats.mapLevels, 0);
      EXPECT_EQ(stats.plannedLevels, 0);
      const gl::LiveObjects grown = gl::liveObjects() - before;
      EXPECT_EQ(grown.textureBytes(), 0) << toString(method) << " " << toString(curved);
      EXPECT_EQ(grown.countOf(gl::ObjectKind::Framebuffer), 0);
    }
  }
  EXPECT_EQ(newGlErrors(), 0u);
}

TEST_F(RenderPlanGlTest, TheRendererHoldsTheLevelsTheTreeUses) {
  for (const char* name : {"stiff_bent_0p1", "paper_b", "paper_a", "stiff_faceted_ball"}) {
    SCOPED_TRACE(name);
    const Scene scene = test::committedScene(name);
    auto renderer = SceneRenderer::create(scene);
    ASSERT_TRUE(renderer.ok());
    RenderSettings settings;
    settings.width = 64;
    settings.height = 48;
    settings.maxDepth = 4;
    ASSERT_TRUE((*renderer)->render(scene, scene.cameraView(0), settings).ok());
    const FrameStats& stats = (*renderer)->lastStats();
    const RenderPlan plan = planRender(scene, settings);
    int deepest = 0;
    for (const NodeStats& n : stats.nodes)
      if (n.status == NodeStatus::Rendered) deepest = std::max(deepest, n.level);
    EXPECT_EQ(stats.mapLevels, deepest);
    EXPECT_EQ(stats.textureBytes, stats.predictedTextureBytes);
    EXPECT_GE(plan.mapLevels, deepest);
    EXPECT_LE(stats.textureBytes, plan.mapBytes);
  }
  EXPECT_EQ(newGlErrors(), 0u);
}

// Two facing mirrors "reach" any depth, so the plan allows all 64 levels; the frame's tree stops
// after a few (culling narrows every level; the budget stops it sooner): the renderer holds one
// map per level the tree renders into, not 64.
TEST_F(RenderPlanGlTest, MapsFollowTheTreeNotTheDepthAskedFor) {
  const Scene scene = test::committedScene("stiff_corridor");
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok());
  RenderSettings settings;
  settings.width = 96;
  settings.height = 96;
  settings.maxDepth = 64;
  const std::size_t perLevel = 96u * 96u * 12u;  // RGBA16F colour + 32-bit float depth
  for (int budget : {4096, 4, 2}) {
    SCOPED_TRACE(budget);
    settings.maxReflections = budget;
    ASSERT_TRUE((*renderer)->render(scene, scene.cameraView(0), settings).ok());
    const FrameStats& stats = (*renderer)->lastStats();
    int deepest = 0;
    for (const NodeStats& n : stats.nodes)
      if (n.status == NodeStatus::Rendered) deepest = std::max(deepest, n.level);
    ASSERT_GT(deepest, 0);
    EXPECT_LE(deepest, std::min(budget, 63));
    EXPECT_EQ(stats.mapLevels, deepest);
    EXPECT_EQ(stats.textureBytes, static_cast<std::size_t>(deepest) * perLevel);
    EXPECT_EQ(stats.textureBytes, stats.predictedTextureBytes);
    EXPECT_EQ(stats.plannedLevels, std::min(budget, 64));
    const ReflectionMaps maps = (*renderer)->reflectionMaps();
    EXPECT_EQ(static_cast<int>(maps.planar.size()), deepest);
  }
  EXPECT_EQ(newGlErrors(), 0u);
}

}  // namespace
}  // namespace specula
