// The frame budget of curved: auto in the viewer (core/render/frame/curved_budget.h): traced
// frames over the budget switch a live view to view-independent maps, for those settings only.
#include "core/render/frame/curved_budget.h"

#include <gtest/gtest.h>

namespace specula {
namespace {

FrameStats frame(CurvedMethod curved, double ms) {
  FrameStats stats;
  stats.curved = curved;
  stats.cpuMs = ms;
  return stats;
}

// The first traced frame (compilation, the BVH) is not counted, then kMeasuredFrames are.
void observeTraced(CurvedBudget& budget, const RenderSettings& s, double ms) {
  for (int i = 0; i <= CurvedBudget::kMeasuredFrames; ++i)
    budget.observe(s, frame(CurvedMethod::Traced, i == 0 ? 10 * ms : ms));
}

TEST(CurvedBudget, TracedFramesOverTheBudgetSwitchToMaps) {
  RenderSettings s;
  s.frameBudget = 50.0f;
  CurvedBudget budget;
  EXPECT_EQ(budget.apply(s).curved, CurvedMethod::Auto);
  observeTraced(budget, s, 180.0);
  ASSERT_TRUE(budget.overBudget());
  EXPECT_EQ(budget.apply(s).curved, CurvedMethod::ViewIndependent);
  EXPECT_NE(budget.reason().find("180.0 ms"), std::string::npos) << budget.reason();
  EXPECT_NE(budget.reason().find("50 ms"), std::string::npos) << budget.reason();
  // The maps' frames do not undo it.
  budget.observe(s, frame(CurvedMethod::ViewIndependent, 20.0));
  EXPECT_EQ(budget.apply(s).curved, CurvedMethod::ViewIndependent);
}

TEST(CurvedBudget, FramesWithinTheBudgetKeepTracing) {
  RenderSettings s;
  s.frameBudget = 50.0f;
  CurvedBudget budget;
  observeTraced(budget, s, 30.0);
  EXPECT_FALSE(budget.overBudget());
  EXPECT_EQ(budget.apply(s).curved, CurvedMethod::Auto);
  // One slow frame among fast ones is not the median.
  budget.observe(s, frame(CurvedMethod::Traced, 30.0));
  budget.observe(s, frame(CurvedMethod::Traced, 500.0));
  budget.observe(s, frame(CurvedMethod::Traced, 30.0));
  EXPECT_FALSE(budget.overBudget());
}

TEST(CurvedBudget, OnlyAutoWithABudgetIsTimed) {
  RenderSettings traced;
  traced.curved = CurvedMethod::Traced;  // asked for: kept however slow
  CurvedBudget budget;
  observeTraced(budget, traced, 1000.0);
  EXPECT_FALSE(budget.overBudget());
  EXPECT_EQ(budget.apply(traced).curved, CurvedMethod::Traced);
  RenderSettings unbounded;
  unbounded.frameBudget = 0.0f;
  observeTraced(budget, unbounded, 1000.0);
  EXPECT_FALSE(budget.overBudget());
}

TEST(CurvedBudget, AnotherSettingOrASceneMeasuresAgain) {
  RenderSettings s;
  CurvedBudget budget;
  observeTraced(budget, s, 1000.0);
  ASSERT_TRUE(budget.overBudget());
  RenderSettings smaller = s;
  smaller.width = s.width / 2;
  EXPECT_EQ(budget.apply(smaller).curved, CurvedMethod::Auto);  // not measured at this size
  budget.observe(smaller, frame(CurvedMethod::Traced, 10.0));
  EXPECT_FALSE(budget.overBudget());
  observeTraced(budget, s, 1000.0);
  ASSERT_TRUE(budget.overBudget());
  budget.reset();
  EXPECT_EQ(budget.apply(s).curved, CurvedMethod::Auto);
}

}  // namespace
}  // namespace specula
