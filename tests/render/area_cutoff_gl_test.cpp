// Area-scaled maps and the contribution cut-off in the renderer: a cut-off of 0 gives
// the very image of a frame without it, and area scaling renders fewer texels than screen-size
// maps (small planar maps refined, view-dependent sphere maps sized to their ball) at no more
// than 0.5 dB of reflective-pixel PSNR against the reference.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "core/render/scene_renderer.h"
#include "tests/support/curved_scenes.h"
#include "tests/support/gl_test_context.h"
#include "tests/support/scene_builder.h"

namespace specula {
namespace {

bool sameBits(const Image& a, const Image& b) {
  return a.width() == b.width() && a.height() == b.height() &&
         std::memcmp(a.data(), b.data(), a.pixelCount() * sizeof(glm::vec4)) == 0;
}

class AreaCutoffGlTest : public test::GlTest {};

TEST_F(AreaCutoffGlTest, CutoffZeroIsBitIdenticalAndAreaScalingCostsLittle) {
  const Scene scene = test::committedScene("paper_d");
  const View view = scene.cameraView(0);
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok());
  RenderSettings settings;
  settings.width = 160;
  settings.height = 120;
  // Planar reflections first, curved reflectors with R = 0 (view-independent maps would change
  // from frame to frame as they converge); the sphere maps further down.
  settings.curved = CurvedMethod::None;
  auto plain = (*renderer)->render(scene, view, settings);
  ASSERT_TRUE(plain.ok());
  const long long fullTexels = (*renderer)->lastStats().texelsRendered;
  const int fullReflections = (*renderer)->lastStats().reflections;

  // Cut-off 0 (the default, spelled out) is the frame without a cut-off, bit for bit; a high
  // one removes reflections.
  settings.cutoff = 0.0f;
  auto zero = (*renderer)->render(scene, view, settings);
  ASSERT_TRUE(zero.ok());
  EXPECT_TRUE(sameBits(*plain, *zero));
  settings.cutoff = 300.0f;  // paper (d) at 160x120: the dimmest level-2 and level-3 images
  ASSERT_TRUE((*renderer)->render(scene, view, settings).ok());
  EXPECT_LT((*renderer)->lastStats().reflections, fullReflections);
  int belowCutoff = 0;
  for (const NodeStats& n : (*renderer)->lastStats().nodes)
    belowCutoff += n.reason == CullReason::Contribution;
  EXPECT_GT(belowCutoff, 0);
  settings.cutoff = 0.0f;

  // Maps of half the screen, alone and with area scaling: fewer texels than screen-size maps;
  // with area scaling within 0.5 dB of them.
  settings.mapSize = 80;
  settings.areaScaling = false;
  auto small = (*renderer)->render(scene, view, settings);
  ASSERT_TRUE(small.ok());
  settings.areaScaling = true;
  auto scaled = (*renderer)->render(scene, view, settings);
  ASSERT_TRUE(scaled.ok());
  const FrameStats& stats = (*renderer)->lastStats();
  EXPECT_LT(stats.texelsRendered, fullTexels);
  int finer = 0;
  for (std::size_t i = 1; i < stats.nodes.size(); ++i) finer += stats.nodes[i].scaleStep >= 0;
  EXPECT_GT(finer, 0);
  const test::Reference ref = test::renderReference(scene, view, settings.width, settings.height,
                                                    settings.effectiveDepth(scene.defaultDepth));
  const double psnrFull = test::reflectivePsnr(*plain, ref, "area_full", 15.0);
  const double psnrSmall = test::reflectivePsnr(*small, ref, "area_small", 15.0);
  const double psnrScaled = test::reflectivePsnr(*scaled, ref, "area_scaled", 15.0);
  EXPECT_GE(psnrScaled, psnrFull - 0.5) << psnrFull;
  EXPECT_GT(psnrScaled, psnrSmall) << psnrSmall;

  // View-dependent sphere maps sized to their ball: far fewer texels, no more than 0.5 dB lost.
  settings.mapSize = 0;
  settings.curved = CurvedMethod::ViewDependent;
  settings.areaScaling = false;
  auto sphereWhole = (*renderer)->render(scene, view, settings);
  ASSERT_TRUE(sphereWhole.ok());
  const long long wholeTexels = (*renderer)->lastStats().texelsRendered;
  settings.areaScaling = true;
  auto sphereScaled = (*renderer)->render(scene, view, settings);
  ASSERT_TRUE(sphereScaled.ok());
  EXPECT_LT(2 * (*renderer)->lastStats().texelsRendered, wholeTexels);
  EXPECT_GE(test::reflectivePsnr(*sphereScaled, ref, "area_sphere_scaled", 15.0),
            test::reflectivePsnr(*sphereWhole, ref, "area_sphere_whole", 15.0) - 0.5);
  EXPECT_EQ(newGlErrors(), 0u);
}

}  // namespace
}  // namespace specula
