#include "core/bench/neighbours.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/render/frame/settings_io.h"

namespace specula::bench {
namespace {

// How many fields of the table differ between two settings.
int fieldsChanged(const RenderSettings& a, const RenderSettings& b) {
  int changed = 0;
  for (const SettingField& field : settingFields())
    if (settingText(field, a) != settingText(field, b)) ++changed;
  return changed;
}

TEST(Neighbours, CurrentComesFirstAndEveryOtherChangesExactlyOneField) {
  RenderSettings current;
  current.maxDepth = 3;
  const auto combos = neighbourCombinations(current, 3, 512);
  ASSERT_GE(combos.size(), 6u);
  EXPECT_TRUE(combos.front().empty());
  for (std::size_t i = 1; i < combos.size(); ++i) {
    RenderSettings s = current;
    ASSERT_TRUE(applyCombination(combos[i], s)) << combinationLabel(combos[i]);
    EXPECT_EQ(fieldsChanged(current, s), 1) << combinationLabel(combos[i]);
  }
}

TEST(Neighbours, StepsDepthBothWaysFlipsCullingHalvesTheMapAndAddsTheBaselines) {
  RenderSettings current;
  current.culling = true;
  std::vector<std::string> labels;
  for (const auto& c : neighbourCombinations(current, 2, 512)) labels.push_back(combinationLabel(c));
  auto has = [&](const std::string& l) { return std::find(labels.begin(), labels.end(), l) != labels.end(); };
  EXPECT_TRUE(has("depth=1"));
  EXPECT_TRUE(has("depth=3"));
  EXPECT_TRUE(has("culling=off"));
  EXPECT_TRUE(has("map-size=256"));
  EXPECT_TRUE(has("method=stencil"));
  EXPECT_TRUE(has("method=traditional"));
  EXPECT_FALSE(has("method=reflection-tracing"));  // the current method is not a neighbour
}

TEST(Neighbours, StaysInsideTheRanges) {
  RenderSettings current;
  current.method = ReflectionMethod::Stencil;
  std::vector<std::string> labels;
  for (const auto& c : neighbourCombinations(current, 0, 20)) labels.push_back(combinationLabel(c));
  for (const std::string& l : labels) {
    EXPECT_NE(l, "depth=-1");
    EXPECT_EQ(l.find("map-size"), std::string::npos) << "20 texels halve below the smallest map";
  }
  EXPECT_NE(std::find(labels.begin(), labels.end(), "depth=1"), labels.end());
  EXPECT_NE(std::find(labels.begin(), labels.end(), "method=reflection-tracing"), labels.end());
  const auto deepest = neighbourCombinations(current, kMaxReflectionDepth, 512);
  for (const auto& c : deepest)
    EXPECT_NE(combinationLabel(c), "depth=" + std::to_string(kMaxReflectionDepth + 1));
}

}  // namespace
}  // namespace specula::bench
