// Sweep parsing and expansion (core/bench/sweep.h): the cartesian product and its errors.
#include <gtest/gtest.h>

#include "core/base/limits.h"
#include "core/bench/sweep.h"

namespace specula::bench {
namespace {

TEST(BenchSweep, ParsesKeyAndValues) {
  auto axis = parseSweep("depth=1,2,3");
  ASSERT_TRUE(axis) << axis.error().message;
  EXPECT_EQ(axis->key, "depth");
  EXPECT_EQ(axis->values, (std::vector<std::string>{"1", "2", "3"}));
}

TEST(BenchSweep, TheScenesDepthIsSweptAsScene) {
  auto axis = parseSweep("depth=scene,1,2");
  ASSERT_TRUE(axis) << axis.error().message;
  EXPECT_EQ(axis->values, (std::vector<std::string>{"scene", "1", "2"}));
  RenderSettings s;
  s.maxDepth = 4;
  ASSERT_TRUE(applyCombination({{"depth", "scene"}}, s));
  EXPECT_EQ(s.maxDepth, RenderSettings::kSceneDepth);
  auto minusOne = parseSweep("depth=-1,2");
  ASSERT_FALSE(minusOne);
  EXPECT_EQ(minusOne.error().message,
            "--sweep depth: expected scene or an integer from 0 to 64, got '-1'");
}

TEST(BenchSweep, CartesianProductFirstAxisSlowest) {
  auto axes = parseSweeps({"method=reflection-tracing,traditional", "culling=on,off", "size=48x36"});
  ASSERT_TRUE(axes) << axes.error().message;
  const std::vector<Combination> all = expandSweeps(*axes);
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(combinationLabel(all[0]), "method=reflection-tracing culling=on size=48x36");
  EXPECT_EQ(combinationLabel(all[1]), "method=reflection-tracing culling=off size=48x36");
  EXPECT_EQ(combinationLabel(all[2]), "method=traditional culling=on size=48x36");
  EXPECT_EQ(combinationLabel(all[3]), "method=traditional culling=off size=48x36");
  EXPECT_EQ(shortLabel(all[3]), "traditional culling=off size=48x36");
}

TEST(BenchSweep, NoAxesIsOneDefaultCombination) {
  const std::vector<Combination> all = expandSweeps({});
  ASSERT_EQ(all.size(), 1u);
  EXPECT_TRUE(all[0].empty());
  EXPECT_EQ(combinationLabel(all[0]), "default");
}

TEST(BenchSweep, AppliesValuesToSettings) {
  RenderSettings s;
  ASSERT_TRUE(applyCombination({{"method", "stencil"}, {"culling", "off"}, {"size", "64x48"},
                                {"curved", "view-dependent"}, {"sphere-fov", "120"}},
                               s));
  EXPECT_EQ(s.method, ReflectionMethod::Stencil);
  EXPECT_FALSE(s.culling);
  EXPECT_EQ(s.width, 64);
  EXPECT_EQ(s.height, 48);
  EXPECT_EQ(s.curved, CurvedMethod::ViewDependent);
  EXPECT_FLOAT_EQ(s.sphereFov, 120.0f);
}

TEST(BenchSweep, Errors) {
  auto unknown = parseSweep("bogus=1,2");
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("--sweep: unknown key 'bogus'"), std::string::npos)
      << unknown.error().message;
  EXPECT_NE(unknown.error().message.find("distance-correction"), std::string::npos);
  // Values are checked by the settings table and its message is kept.
  auto range = parseSweep("depth=1,99");
  ASSERT_FALSE(range);
  EXPECT_EQ(range.error().message.rfind("--sweep depth: expected", 0), 0u) << range.error().message;
  EXPECT_NE(range.error().message.find("got '99'"), std::string::npos) << range.error().message;
  auto choice = parseSweep("method=raytrace");
  ASSERT_FALSE(choice);
  EXPECT_NE(choice.error().message.find("traditional"), std::string::npos) << choice.error().message;
  EXPECT_FALSE(parseSweep("depth"));
  EXPECT_FALSE(parseSweep("=1"));
  EXPECT_FALSE(parseSweep("depth=1,,2"));
  EXPECT_FALSE(parseSweep("depth=1,1"));
  EXPECT_FALSE(parseSweep("size=48"));
  EXPECT_FALSE(parseSweep("size=0x10"));
  EXPECT_FALSE(parseSweep("width=10"));  // sizes are swept as size=WxH
  EXPECT_FALSE(parseSweep("maxDepth=1"));  // the short names only, as on the command line
  auto twice = parseSweeps({"depth=1", "depth=2"});
  ASSERT_FALSE(twice);
  EXPECT_NE(twice.error().message.find("swept twice"), std::string::npos);
}

// "KEY=PREFIX1SUFFIX,PREFIX2SUFFIX,...", `count` values.
std::string manyValues(const std::string& key, int count, const std::string& suffix) {
  std::string text = key + "=";
  for (int i = 1; i <= count; ++i) text += (i > 1 ? "," : "") + std::to_string(i) + suffix;
  return text;
}

TEST(BenchSweep, AProductAboveTheLimitIsRefusedBeforeExpansion) {
  // 65 x 200 x 200 = 2,600,000 configurations: one error, nothing expanded.
  std::string depths = "depth=scene";
  for (int d = 0; d <= 63; ++d) depths += "," + std::to_string(d);
  auto huge = parseSweeps({depths, manyValues("size", 200, "x8"), manyValues("cutoff", 200, "")});
  ASSERT_FALSE(huge);
  EXPECT_EQ(huge.error().message,
            "--sweep: 2600000 configurations (65 x 200 x 200) exceed the limit of " +
                std::to_string(kMaxSweepConfigurations));
  EXPECT_EQ(huge.error().message.find('\n'), std::string::npos);
  // Exactly at the limit is accepted: 64 x 64 = 4096.
  static_assert(kMaxSweepConfigurations == 4096);
  auto atLimit = parseSweeps({manyValues("size", 64, "x8"), manyValues("cutoff", 64, "")});
  ASSERT_TRUE(atLimit) << atLimit.error().message;
  EXPECT_EQ(expandSweeps(*atLimit).size(), 4096u);
  auto above = parseSweeps({manyValues("size", 64, "x8"), manyValues("cutoff", 65, "")});
  ASSERT_FALSE(above);
  EXPECT_NE(above.error().message.find("4160 configurations (64 x 65)"), std::string::npos)
      << above.error().message;
}

}  // namespace
}  // namespace specula::bench

namespace specula::bench {
namespace {

TEST(BenchSweep, SavingsTurnsEverySavingOnOrOffTogether) {
  auto axis = parseSweep("savings=on,off");
  ASSERT_TRUE(axis) << axis.error().message;
  RenderSettings on, off;
  on.culling = false;  // the opposite of what "on" sets
  ASSERT_TRUE(applyCombination({{"savings", "on"}}, on));
  EXPECT_TRUE(on.culling);
  EXPECT_TRUE(on.areaScaling);
  EXPECT_TRUE(on.lod);
  EXPECT_EQ(on.cutoff, kSavingsCutoff);
  off = on;
  ASSERT_TRUE(applyCombination({{"savings", "off"}}, off));
  EXPECT_FALSE(off.culling);
  EXPECT_FALSE(off.areaScaling);
  EXPECT_FALSE(off.lod);
  EXPECT_EQ(off.cutoff, 0.0f);
  auto bad = parseSweep("savings=some");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("savings: expected on or off, got 'some'"), std::string::npos)
      << bad.error().message;
}

}  // namespace
}  // namespace specula::bench
