// The soak's configurations and schedule (core/render/frame/soak.h), without GL: every method and
// curved variant per depth, the period after which (configuration, animation time) repeats,
// and the NaN/Inf pixel count.
#include "core/render/frame/soak.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

namespace specula {
namespace {

TEST(Soak, ConfigurationsCoverEveryMethodCurvedMethodEnvMapAndUpdatePerDepth) {
  RenderSettings base;
  base.width = 32;
  base.height = 24;
  base.envSize = 16;
  const std::vector<SoakConfiguration> list = soakConfigurations(base, {1, 3});
  ASSERT_EQ(list.size(), 22u);
  std::set<std::string> names;
  std::set<ReflectionMethod> methods;
  std::set<CurvedMethod> curved;
  std::set<std::pair<EnvMap, EnvUpdate>> env;
  for (const SoakConfiguration& c : list) {
    names.insert(c.name);
    methods.insert(c.settings.method);
    curved.insert(c.settings.curved);
    if (c.settings.curved == CurvedMethod::ViewIndependent)
      env.insert({c.settings.envMap, c.settings.envUpdate});
    EXPECT_EQ(c.settings.width, 32);
    EXPECT_EQ(c.settings.envSize, 16);
    EXPECT_TRUE(c.settings.maxDepth == 1 || c.settings.maxDepth == 3);
    // Curved methods only where the renderer applies them.
    if (c.settings.curved != CurvedMethod::None) {
      EXPECT_EQ(c.settings.method, ReflectionMethod::ReflectionTracing);
    }
  }
  EXPECT_EQ(names.size(), list.size());  // unique names
  EXPECT_EQ(methods.size(), 3u);
  EXPECT_EQ(curved.size(), 4u);  // none, view-dependent, view-independent, traced
  EXPECT_EQ(env.size(), 6u);
  EXPECT_EQ(list.front().settings.maxDepth, 1);
  EXPECT_EQ(list.back().settings.maxDepth, 3);
  EXPECT_NE(list.front().name.find("depth 1"), std::string::npos) << list.front().name;
  EXPECT_EQ(names.count("reflection-tracing traced, depth 1"), 1u);
  EXPECT_EQ(names.count("reflection-tracing traced, depth 3"), 1u);
}

TEST(Soak, ScheduleRepeatsAfterThePeriod) {
  // 10 configurations x 2 frames against 7 animation samples: lcm(20, 7) = 140.
  const int period = soakPeriod(10, 2, 7);
  EXPECT_EQ(period, 140);
  for (int f = 0; f < 3 * period; ++f) {
    EXPECT_EQ(soakConfigurationOf(f + period, 10, 2), soakConfigurationOf(f, 10, 2));
    EXPECT_EQ(soakTimeSampleOf(f + period, 7), soakTimeSampleOf(f, 7));
  }
  EXPECT_EQ(soakConfigurationOf(0, 10, 2), 0);
  EXPECT_EQ(soakConfigurationOf(1, 10, 2), 0);
  EXPECT_EQ(soakConfigurationOf(2, 10, 2), 1);
  EXPECT_EQ(soakConfigurationOf(20, 10, 2), 0);
  // Every (configuration, sample) pair occurs within one period when they are coprime.
  std::set<std::pair<int, int>> pairs;
  for (int f = 0; f < period; ++f)
    pairs.insert({soakConfigurationOf(f, 10, 2), soakTimeSampleOf(f, 7)});
  EXPECT_EQ(pairs.size(), 70u);
}

TEST(Soak, AutomaticTimeSamplesAreOneMoreThanACycle) {
  SoakOptions options;
  options.framesPerConfiguration = 2;
  EXPECT_EQ(soakTimeSamples(options, 10, 8.0f), 21);
  EXPECT_EQ(soakTimeSamples(options, 10, 0.0f), 1);  // static scene: one time
  options.timeSamples = 5;
  EXPECT_EQ(soakTimeSamples(options, 10, 8.0f), 5);
  EXPECT_EQ(soakTimeSamples(options, 10, 0.0f), 1);
}

TEST(Soak, CountsNonFinitePixels) {
  Image image(4, 3, glm::vec4(0.5f));
  EXPECT_EQ(countNonFinitePixels(image), 0);
  image.at(0, 0).r = std::numeric_limits<float>::quiet_NaN();
  image.at(1, 2).a = std::numeric_limits<float>::infinity();
  image.at(3, 1) = glm::vec4(-std::numeric_limits<float>::infinity());
  image.at(2, 2).g = std::numeric_limits<float>::max();  // large but finite
  EXPECT_EQ(countNonFinitePixels(image), 3);
}

TEST(Soak, ReportTableListsConfigurationsSnapshotsAndVerdict) {
  SoakReport report;
  report.frames = 40;
  report.period = 20;
  report.warmupFrames = 20;
  report.configurations.resize(2);
  report.configurations[0].name = "stencil, depth 1";
  report.configurations[1].name = "traditional, depth 1";
  report.configurations[0].frames = 20;
  report.configurations[1].frames = 20;
  report.configurations[1].nanFrames = 1;
  report.start.rss = 100 << 20;
  std::string table = formatSoakReport(report);
  EXPECT_NE(table.find("traditional, depth 1"), std::string::npos) << table;
  EXPECT_NE(table.find("after warm-up"), std::string::npos) << table;
  EXPECT_NE(table.find("100.0 MiB"), std::string::npos) << table;
  EXPECT_NE(table.find("PASS"), std::string::npos) << table;
  report.failures.push_back("traditional, depth 1: 1 of 2 frames read had non-finite pixels");
  table = formatSoakReport(report);
  EXPECT_EQ(table.find("PASS"), std::string::npos) << table;
  EXPECT_NE(table.find("FAIL traditional"), std::string::npos) << table;
  EXPECT_EQ(report.totalNanFrames(), 1);
}

}  // namespace
}  // namespace specula
