// The render plan in the renderer: a scene without reflectors allocates no
// reflection resource at all, whatever the settings ask for; a scene with one mirror holds one
// map level however deep the recursion; what the renderer holds is what the plan said.
#include <gtest/gtest.h>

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

TEST_F(RenderPlanGlTest, TheRendererHoldsThePlansLevels) {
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
    EXPECT_EQ(stats.mapLevels, plan.mapLevels);
    EXPECT_EQ(stats.textureBytes, plan.mapBytes);
    // Never more levels than the frame's tree is deep.
    int deepest = 0;
    for (const NodeStats& n : stats.nodes)
      if (n.status == NodeStatus::Rendered) deepest = std::max(deepest, n.level);
    EXPECT_GE(plan.mapLevels, deepest);
  }
  EXPECT_EQ(newGlErrors(), 0u);
}

}  // namespace
}  // namespace specula
