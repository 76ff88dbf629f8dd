// Memory follows what a frame uses, not what the scene or the settings could ask for
// (docs/reliability.md, "Memory"): what a reflection costs the renderer, measured through its
// own byte accounting and, generously bounded, through the process's resident memory.
#include <gtest/gtest.h>

#include <cstdint>

#include "core/base/memory.h"
#include "core/render/scene_renderer.h"
#include "tests/support/gl_test_context.h"
#include "tests/support/scene_builder.h"

namespace specula {
namespace {

class MemoryGlTest : public test::GlTest {};

// AddressSanitizer keeps freed memory resident (its quarantine, redzones and shadow), so the
// process's resident memory says nothing of the renderer's there: only its byte accounting is
// checked under it.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kResidentMemoryIsTheRenderers = false;
#else
constexpr bool kResidentMemoryIsTheRenderers = true;
#endif

// 2000 mirrors facing 2000 more: every traced reflection's view sees the 4000 reflectors. The
// tree, the statistics and the frame's bookkeeping must cost a few kilobytes per reflection,
// not one node (and one NodeStats, one timing mark) per reflector seen.
TEST_F(MemoryGlTest, AReflectionCostsKilobytesWhateverTheReflectorCount) {
  const Scene scene = test::wallsOfMirrors(2000);
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  RenderSettings settings;
  settings.width = 128;
  settings.height = 96;
  settings.maxDepth = 2;
  settings.maxReflections = 1000;
  const std::int64_t peakBefore = peakResidentBytes().value_or(0);
  ASSERT_TRUE((*renderer)->render(scene, scene.cameraView(0), settings).ok());
  const FrameStats& stats = (*renderer)->lastStats();
  ASSERT_EQ(stats.reflections, 1000);
  // The statistics list the rendered nodes and a bounded number of culled ones per view.
  EXPECT_LE(stats.nodes.size(),
            1001u * static_cast<std::size_t>(1 + TreeSettings::kListedCulledChildren));
  const double treePerReflection = static_cast<double>(stats.treeBytes) / stats.reflections;
  EXPECT_LT(treePerReflection, 12.0 * 1024.0 + 4.0 * static_cast<double>(scene.objects.size()))
      << stats.treeBytes << " bytes of tree";
  // Resident memory: with a node per culled child (4 million) this frame grew the peak by about
  // 1.2 GB (docs/memory.md); a generous bound leaves room for the driver's first-frame growth.
  if (const auto peakAfter = peakResidentBytes(); peakAfter && kResidentMemoryIsTheRenderers) {
    EXPECT_LT(*peakAfter - peakBefore, std::int64_t{256} << 20)
        << "peak RSS grew by " << (*peakAfter - peakBefore) << " bytes";
  }
  EXPECT_EQ(newGlErrors(), 0u);
}

}  // namespace
}  // namespace specula
