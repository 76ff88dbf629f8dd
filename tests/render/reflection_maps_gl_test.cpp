// SceneRenderer::reflectionMaps(): after a frame of each method it lists exactly the textures
// that frame drew its reflections from, with what each holds, and agrees with the frame's
// statistics (levels, reflections, curved reflectors). Paper scene (a): planar mirrors and a
// curved ball; a lone sphere for the view-dependent method. Also the inspection a viewer asks
// for: the selected node's map kept as its reflection sampled it, the level maps holding only
// the frame's reflections and, without culling, the last one that shows on the screen.
#include <algorithm>
#include <memory>

#include <gtest/gtest.h>

#include "core/render/reflection_maps.h"
#include "core/render/scene_renderer.h"
#include "core/scene/scene.h"
#include "tests/support/curved_scenes.h"
#include "tests/support/gl_test_context.h"
#include "tests/support/scene_builder.h"
#include "core/gl/types.h"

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

std::vector<float> pixelsOf(const gl::Texture& texture) {
  std::vector<float> pixels(static_cast<std::size_t>(texture.width()) *
                            static_cast<std::size_t>(texture.height()) * 4);
  texture.download(0, gl::PixelType::RGBA32F, pixels.data(), pixels.size() * sizeof(float));
  return pixels;
}

// Whether every texel is the same colour (a map that holds nothing but its clear colour).
bool uniform(const std::vector<float>& pixels) {
  for (std::size_t i = 4; i < pixels.size(); ++i)
    if (pixels[i] != pixels[i % 4]) return false;
  return true;
}

// The reflectors from the main view to node `node` of `stats` (ReflectionTree::pathOf).
NodePath pathOf(const FrameStats& stats, int node) {
  NodePath path;
  for (int n = node; n > 0; n = stats.nodes[static_cast<std::size_t>(n)].parent)
    path.insert(path.begin(), stats.nodes[static_cast<std::size_t>(n)].reflector);
  return path;
}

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

TEST_F(ReflectionMapsGlTest, TheSelectedNodesMapIsKeptAsItsReflectionSampledIt) {
  ReflectionMaps maps = draw(ReflectionMethod::ReflectionTracing, CurvedMethod::ViewIndependent);
  const FrameStats stats = mRenderer->lastStats();
  ASSERT_FALSE(maps.planar.empty());
  const int last = maps.planar[0].node;  // drawn into the level map last
  int earlier = -1;                      // another level-1 reflection, overwritten after it
  for (std::size_t i = 1; i < stats.nodes.size(); ++i) {
    const NodeStats& n = stats.nodes[i];
    if (n.level == 1 && n.status == NodeStatus::Rendered && static_cast<int>(i) != last)
      earlier = static_cast<int>(i);
  }
  ASSERT_GT(last, 0);
  ASSERT_GT(earlier, 0);
  EXPECT_EQ(maps.selectedNode, -1);
  EXPECT_EQ(maps.selected.texture, nullptr);
  const std::vector<float> frame = pixelsOf(*maps.frameColor);

  // The last one: nothing writes the level map after it, so its copy is the map exactly.
  mRenderer->selectNode(pathOf(stats, last));
  maps = draw(ReflectionMethod::ReflectionTracing, CurvedMethod::ViewIndependent);
  ASSERT_EQ(maps.selectedNode, last);
  ASSERT_NE(maps.selected.texture, nullptr);
  EXPECT_EQ(maps.selected.node, last);
  EXPECT_EQ(maps.selected.level, 0);
  const std::vector<float> levelMap = pixelsOf(*maps.planar[0].texture);
  EXPECT_EQ(pixelsOf(*maps.selected.texture), levelMap);
  EXPECT_EQ(pixelsOf(*maps.frameColor), frame) << "keeping a map changed the frame";

  // An earlier one: its copy holds what the later reflections drew over in the level map.
  mRenderer->selectNode(pathOf(stats, earlier));
  maps = draw(ReflectionMethod::ReflectionTracing, CurvedMethod::ViewIndependent);
  ASSERT_EQ(maps.selectedNode, earlier);
  ASSERT_NE(maps.selected.texture, nullptr);
  const std::vector<float> kept = pixelsOf(*maps.selected.texture);
  EXPECT_FALSE(uniform(kept));
  EXPECT_NE(kept, levelMap);
  EXPECT_EQ(pixelsOf(*maps.frameColor), frame);

  // Traditional: the node's own texture; none selected: no copy.
  maps = draw(ReflectionMethod::Traditional, CurvedMethod::None);
  ASSERT_EQ(maps.selectedNode, earlier);
  ASSERT_NE(maps.selected.texture, nullptr);
  EXPECT_EQ(maps.selected.kind, ReflectionMapKind::Traditional);
  mRenderer->selectNode({});
  maps = draw(ReflectionMethod::ReflectionTracing, CurvedMethod::ViewIndependent);
  EXPECT_EQ(maps.selectedNode, -1);
  EXPECT_EQ(maps.selected.texture, nullptr);
}

TEST_F(ReflectionMapsGlTest, InspectedLevelMapsHoldOnlyTheFramesReflections) {
  // Sphere maps drawn into the level maps, then the view-independent method: what the level
  // maps hold is what a renderer that never drew sphere maps holds.
  mRenderer->setMapsInspected(true);
  (void)draw(ReflectionMethod::ReflectionTracing, CurvedMethod::ViewDependent);
  const ReflectionMaps maps = draw(ReflectionMethod::ReflectionTracing, CurvedMethod::ViewIndependent);
  auto fresh = SceneRenderer::create(mScene);
  ASSERT_TRUE(fresh.ok()) << fresh.error().message;
  std::swap(mRenderer, fresh.value());
  mRenderer->setMapsInspected(true);
  const ReflectionMaps freshMaps =
      draw(ReflectionMethod::ReflectionTracing, CurvedMethod::ViewIndependent);
  std::swap(mRenderer, fresh.value());
  ASSERT_EQ(maps.planar.size(), freshMaps.planar.size());
  for (std::size_t level = 0; level < maps.planar.size(); ++level) {
    EXPECT_FALSE(maps.planar[level].sphereMap);
    EXPECT_EQ(pixelsOf(*maps.planar[level].texture), pixelsOf(*freshMaps.planar[level].texture))
        << "level " << level << " map holds an earlier frame's texels";
  }
}

TEST_F(ReflectionMapsGlTest, AfterACurvedMethodSwitchTheOldMethodsMapsAreGone) {
  ReflectionMaps maps = draw(ReflectionMethod::ReflectionTracing, CurvedMethod::ViewIndependent);
  ASSERT_FALSE(maps.environment.empty());
  maps = draw(ReflectionMethod::ReflectionTracing, CurvedMethod::ViewDependent);
  EXPECT_TRUE(maps.environment.empty());
  maps = draw(ReflectionMethod::ReflectionTracing, CurvedMethod::ViewIndependent);
  EXPECT_FALSE(maps.environment.empty());
  for (const ReflectionMap& m : maps.planar) EXPECT_FALSE(m.sphereMap);
}

TEST_F(ReflectionMapsGlTest, EnvironmentMapsSayWhetherTheFrameDrewThem) {
  RenderSettings settings;
  settings.width = 64;
  settings.height = 48;
  settings.curved = CurvedMethod::ViewIndependent;
  settings.envSize = 16;
  ASSERT_TRUE(mRenderer->draw(mScene, mScene.cameraView(0), settings).ok());
  ReflectionMaps maps = mRenderer->reflectionMaps();
  ASSERT_FALSE(maps.environment.empty());
  EXPECT_TRUE(std::any_of(maps.environment.begin(), maps.environment.end(),
                          [](const ReflectionMap& m) { return m.drawnThisFrame; }));
  ASSERT_TRUE(mRenderer->drawSettled(mScene, mScene.cameraView(0), settings).ok());
  ASSERT_TRUE(mRenderer->draw(mScene, mScene.cameraView(0), settings).ok());
  maps = mRenderer->reflectionMaps();  // on-change: settled maps are reused
  for (const ReflectionMap& m : maps.environment) EXPECT_FALSE(m.drawnThisFrame);
}

TEST_F(ReflectionMapsGlTest, WithoutCullingAnInspectedLevelMapShowsAReflectionOnTheScreen) {
  mRenderer->setMapsInspected(true);
  RenderSettings settings;
  settings.width = 64;
  settings.height = 48;
  settings.maxDepth = 2;
  settings.culling = false;
  settings.curved = CurvedMethod::None;
  ASSERT_TRUE(mRenderer->draw(mScene, mScene.cameraView(0), settings).ok());
  ReflectionMaps maps = mRenderer->reflectionMaps();
  ASSERT_FALSE(maps.planar.empty());
  for (const ReflectionMap& m : maps.planar) {
    EXPECT_GT(m.node, 0) << "level " << m.level;
    EXPECT_GT(m.lastNode, 0);
    EXPECT_FALSE(uniform(pixelsOf(*m.texture))) << "level " << m.level << " map is empty";
  }

  // Mirrors outside the view: every reflection is drawn, none shows; the maps say so.
  mScene = test::committedScene("stiff_reflectors_outside_view");
  auto created = SceneRenderer::create(mScene);
  ASSERT_TRUE(created.ok()) << created.error().message;
  mRenderer = std::move(created).value();
  mRenderer->setMapsInspected(true);
  ASSERT_TRUE(mRenderer->draw(mScene, mScene.cameraView(0), settings).ok());
  maps = mRenderer->reflectionMaps();
  ASSERT_FALSE(maps.planar.empty());
  for (const ReflectionMap& m : maps.planar) {
    EXPECT_EQ(m.node, -1);
    EXPECT_GT(m.lastNode, 0);
  }
}

}  // namespace
}  // namespace specula
