// Deep recursion as the stability report's deep views see it: in stiff_corridor_axis and
// stiff_kaleidoscope every level stays in view, so depths 4, 8 and 16 render more levels, more
// reflections and different pixels; stiff_corridor's own camera, whose tree culling stops at 5
// levels, is the contrast. Counts and pixels only.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/render/scene_renderer.h"
#include "core/scene/gltf_loader.h"
#include "tests/support/gl_test_context.h"
#include "tests/support/gl_test_images.h"

namespace specula {
namespace {

// The stability report's size: what its rows measure.
constexpr int kWidth = 128;
constexpr int kHeight = 96;

Scene load(const std::string& name) {
  auto scene = loadScene(std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/" + name + ".gltf");
  EXPECT_TRUE(scene.ok()) << name << ": " << scene.error().message;
  return scene.ok() ? std::move(scene).value() : Scene();
}

struct Rendered {
  Image image;
  FrameStats stats;
  int levels = 0;  // the deepest level with a rendered reflection
};

// Pixels whose colour differs by more than 1/255 in some channel: a visible change.
int differingPixels(const Image& a, const Image& b) {
  EXPECT_EQ(a.width(), b.width());
  EXPECT_EQ(a.height(), b.height());
  int count = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const glm::vec4 d = glm::abs(a.at(x, y) - b.at(x, y));
      if (std::max(d.r, std::max(d.g, d.b)) > 1.0f / 255.0f) ++count;
    }
  return count;
}

class DeepRecursionGlTest : public test::GlTest {
 protected:
  // Reflection tracing at `depth` through the scene's first camera, planar reflections alone.
  Rendered render(const Scene& scene, int depth) {
    RenderSettings settings;
    settings.width = kWidth;
    settings.height = kHeight;
    settings.maxDepth = depth;
    settings.curved = CurvedMethod::None;
    auto renderer = SceneRenderer::create(scene);
    EXPECT_TRUE(renderer.ok()) << renderer.error().message;
    if (!renderer.ok()) return {};
    auto image = (*renderer)->render(scene, scene.cameraView(0), settings);
    EXPECT_TRUE(image.ok()) << image.error().message;
    if (!image.ok()) return {};
    Rendered r{std::move(image).value(), (*renderer)->lastStats(), 0};
    for (std::size_t level = 0; level < r.stats.reflectionsPerLevel.size(); ++level)
      if (r.stats.reflectionsPerLevel[level] > 0) r.levels = static_cast<int>(level) + 1;
    return r;
  }
};

TEST_F(DeepRecursionGlTest, DeepViewsRenderEveryLevelUpToDepthSixteen) {
  for (const char* name : {"stiff_corridor_axis", "stiff_kaleidoscope"}) {
    SCOPED_TRACE(name);
    const Scene scene = load(name);
    std::vector<Rendered> rendered;
    for (int depth : {4, 8, 16}) {
      rendered.push_back(render(scene, depth));
      const Rendered& r = rendered.back();
      std::printf("[ deep     ] %-20s depth %2d: %d levels, %d reflections\n", name, depth,
                  r.levels, r.stats.reflections);
      EXPECT_EQ(r.levels, depth);
      EXPECT_EQ(r.stats.textureBytes, r.stats.predictedTextureBytes) << depth;
    }
    for (std::size_t i = 1; i < rendered.size(); ++i) {
      const Rendered& shallow = rendered[i - 1];
      const Rendered& deep = rendered[i];
      EXPECT_GT(deep.stats.reflections, shallow.stats.reflections) << i;
      EXPECT_GT(deep.stats.nodes.size(), shallow.stats.nodes.size()) << i;
      // The deeper levels show inside the shallow tree's last mirrors: the images differ there.
      const int changed = differingPixels(deep.image, shallow.image);
      std::printf("[ deep     ] %-20s depth %2d vs %2d: %d pixels differ\n", name, deep.levels,
                  shallow.levels, changed);
      EXPECT_GE(changed, 100) << i;
      if (changed < 100) {
        test::writeTestImage(deep.image, std::string(name) + "_deep");
        test::writeTestImage(shallow.image, std::string(name) + "_shallow");
      }
    }
  }
}

// What the deep views are for: stiff_corridor's oblique camera sees each deeper image further to
// the side, so culling ends its tree at 5 levels (4 at depth 4); depths 8 and 16 render the same
// tree and the same image.
TEST_F(DeepRecursionGlTest, TheObliqueCorridorStopsAtFiveLevels) {
  const Scene scene = load("stiff_corridor");
  const Rendered four = render(scene, 4);
  const Rendered eight = render(scene, 8);
  const Rendered sixteen = render(scene, 16);
  std::printf("[ deep     ] stiff_corridor depth 8 vs 4: %d pixels differ\n",
              differingPixels(eight.image, four.image));
  EXPECT_EQ(four.levels, 4);
  EXPECT_EQ(eight.levels, 5);
  EXPECT_EQ(eight.stats.reflections, 5);
  EXPECT_EQ(sixteen.levels, 5);
  EXPECT_EQ(sixteen.stats.reflections, eight.stats.reflections);
  EXPECT_EQ(differingPixels(sixteen.image, eight.image), 0);
}

}  // namespace
}  // namespace specula
