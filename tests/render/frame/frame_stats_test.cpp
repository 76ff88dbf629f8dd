// FrameStats' figures and text for the traced curved method (core/render/frame/frame_stats.h)
// without GL: the memory every method's reflections hold, the rays by level, the viewer's summary
// lines and the --stats block.
#include "core/render/frame/frame_stats.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace specula {
namespace {

FrameStats tracedFrame() {
  FrameStats stats;
  stats.curved = CurvedMethod::Traced;
  stats.curvedReflectors = 2;
  stats.tracedRaysPerLevel = {218, 84};
  stats.tracedRays = 302;
  stats.traceInstances = 13;
  stats.traceTriangles = 3898;
  stats.traceTopNodes = 9;
  stats.traceMeshNodes = 2395;
  stats.traceBytes = 439676;
  stats.traceMs = 1.25;
  stats.passTiming = PassTiming::Fenced;
  return stats;
}

TEST(FrameStatsMemory, ReflectionBytesCountEveryMethodsHoldings) {
  FrameStats stats;
  stats.textureBytes = 1000;
  stats.cubeBytes = 200;
  stats.glossBytes = 30;
  EXPECT_EQ(reflectionBytes(stats), 1230u);
  stats.traceBytes = 4;  // the traced method's buffers
  EXPECT_EQ(reflectionBytes(stats), 1234u);
}

TEST(FrameStatsTraced, RaysByLevel) {
  EXPECT_EQ(tracedRaysText(tracedFrame()), "L1 218, L2 84");
  EXPECT_EQ(tracedRaysText(FrameStats{}), "none");
}

TEST(FrameStatsTraced, SummaryLinesSayThereAreNoMapsAndWhatWasTraced) {
  FrameStats stats = tracedFrame();
  const std::vector<std::string> expected = {
      "traced: no environment maps", "2 reflectors, 302 rays", "rays: L1 218, L2 84",
      "BVH 9 top nodes, 13 objects",  "2395 nodes over 3898 triangles", "buffers 429.4 KiB",
      "trace 1.250 ms fenced",
  };
  EXPECT_EQ(tracedSummaryLines(stats), expected);
  // Deeper levels: two a line.
  stats.tracedRaysPerLevel = {218, 84, 9};
  stats.tracedRays = 311;
  const std::vector<std::string> deeper = tracedSummaryLines(stats);
  ASSERT_EQ(deeper.size(), expected.size() + 1);
  EXPECT_EQ(deeper[2], "rays: L1 218, L2 84");
  EXPECT_EQ(deeper[3], "      L3 9");
  for (const std::string& line : deeper) EXPECT_LE(line.size(), 32u) << line;
  // The other curved methods have their own (maps) section.
  for (CurvedMethod other :
       {CurvedMethod::None, CurvedMethod::ViewDependent, CurvedMethod::ViewIndependent}) {
    FrameStats otherFrame = tracedFrame();
    otherFrame.curved = other;
    EXPECT_TRUE(tracedSummaryLines(otherFrame).empty()) << toString(other);
  }
}

TEST(FrameStatsTraced, StatsTextHasTheTracedBlock) {
  const std::string text = formatStatsText(tracedFrame());
  EXPECT_NE(text.find("curved      traced: 2 reflectors, 302 rays (L1 218, L2 84), 1.250 ms "
                      "fenced\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("            BVH 9 top nodes over 13 instances, 2395 mesh nodes over 3898 "
                      "triangles; buffers 439676 bytes (429.4 KiB)\n"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("maps ("), std::string::npos) << text;  // no env-map line
}

}  // namespace
}  // namespace specula
