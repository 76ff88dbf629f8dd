// The stability report's logic (core/bench/stability.h): verdicts (failures, warnings, clean),
// the exit decision, the scene without curved reflections, the table forms, and the NaN/Inf pixel counter.
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/bench/stability.h"
#include "core/image/image.h"

namespace specula::bench {
namespace {

StabilityRow cleanRow() {
  StabilityRow r;
  r.scene = "stiff_corridor";
  r.method = "reflection-tracing";
  r.depth = 2;
  r.width = 16;
  r.height = 12;
  r.frames = 4;
  r.psnr = 45.0;
  r.reflectivePixels = 50;
  r.mapBytes = r.mapPlanBytes = 4096;
  r.medianMs = 1.5;
  return r;
}

TEST(StabilityVerdict, CleanRow) {
  const RowVerdict v = judgeRow(cleanRow(), 30.0);
  EXPECT_EQ(v.status, RowStatus::Clean);
  EXPECT_TRUE(v.reasons.empty());
  EXPECT_EQ(v.text(), "clean");
}

TEST(StabilityVerdict, NanGlErrorsAndFailedFramesAreFailures) {
  StabilityRow nan = cleanRow();
  nan.nonFinitePixels = 7;
  nan.nonFiniteFrames = 1;
  EXPECT_EQ(judgeRow(nan, 30.0).status, RowStatus::Failure);
  EXPECT_EQ(judgeRow(nan, 30.0).text(), "7 NaN/Inf pixels");

  StabilityRow earlier = cleanRow();  // a warm-up frame had NaN, the last one not
  earlier.nonFiniteFrames = 2;
  EXPECT_EQ(judgeRow(earlier, 30.0).status, RowStatus::Failure);
  EXPECT_EQ(judgeRow(earlier, 30.0).text(), "2 frames with NaN/Inf");

  StabilityRow gl = cleanRow();
  gl.glErrors = 3;
  gl.psnr = 10.0;  // the warning comes after the failure
  const RowVerdict v = judgeRow(gl, 30.0);
  EXPECT_EQ(v.status, RowStatus::Failure);
  ASSERT_EQ(v.reasons.size(), 2u);
  EXPECT_EQ(v.reasons[0], "3 GL errors");
  EXPECT_EQ(v.reasons[1], "PSNR 10.0 < 30 dB");

  StabilityRow failed = cleanRow();
  failed.error = "map too large";
  EXPECT_EQ(judgeRow(failed, 30.0).text(), "draw failed: map too large");

  EXPECT_FALSE(anyFailure({cleanRow(), cleanRow()}, 30.0));
  EXPECT_TRUE(anyFailure({cleanRow(), gl}, 30.0));
}

TEST(StabilityVerdict, LowPsnrAndMemoryOffThePlanAreWarnings) {
  StabilityRow low = cleanRow();
  low.psnr = 29.9;
  EXPECT_EQ(judgeRow(low, 30.0).status, RowStatus::Warning);
  EXPECT_EQ(judgeRow(low, 25.0).status, RowStatus::Clean);  // the floor is a parameter
  StabilityRow none = cleanRow();
  none.psnr.reset();  // no reflective pixel: nothing to judge
  EXPECT_EQ(judgeRow(none, 30.0).status, RowStatus::Clean);
  StabilityRow nanPsnr = cleanRow();
  nanPsnr.psnr = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(judgeRow(nanPsnr, 30.0).status, RowStatus::Warning);

  StabilityRow maps = cleanRow();
  maps.mapBytes = 8192;
  EXPECT_EQ(judgeRow(maps, 30.0).text(), "maps 8 KiB, planned 4 KiB");
  EXPECT_FALSE(anyFailure({maps, low}, 30.0));

  // Environment maps: the maps as planned, and the face target with the faces' planar maps
  // within the plan's bound on them, is clean; more than both, less than the maps, or any where
  // none is planned, is not.
  StabilityRow env = cleanRow();
  env.envBytes = 3 * 1024;
  env.envPlanBytes = 2 * 1024;
  env.envFacePlanBytes = 1024;
  EXPECT_EQ(judgeRow(env, 30.0).status, RowStatus::Clean);
  env.envBytes = 4 * 1024;
  EXPECT_EQ(judgeRow(env, 30.0).text(), "env maps 4 KiB, planned at most 3 KiB");
  env.envFacePlanBytes = 0;
  env.envBytes = 3 * 1024;
  EXPECT_EQ(judgeRow(env, 30.0).text(), "env maps 3 KiB, planned at most 2 KiB");
  env.envBytes = 1024;
  EXPECT_EQ(judgeRow(env, 30.0).text(), "env maps 1 KiB, planned 2 KiB");
  env.envPlanBytes = 0;
  EXPECT_EQ(judgeRow(env, 30.0).status, RowStatus::Warning);
  StabilityRow gloss = cleanRow();
  gloss.glossBytes = 2048;
  gloss.glossPlanBytes = 1024;
  EXPECT_EQ(judgeRow(gloss, 30.0).status, RowStatus::Warning);

  // Traced buffers: the plan's figure is an upper bound, so less is fine; more, or none where
  // it plans some, or some where it plans none, is not.
  StabilityRow trace = cleanRow();
  trace.traceBytes = 200 * 1024;
  trace.tracePlanBytes = 320 * 1024;
  EXPECT_EQ(judgeRow(trace, 30.0).status, RowStatus::Clean);
  trace.traceBytes = 400 * 1024;
  EXPECT_EQ(judgeRow(trace, 30.0).text(), "trace buffers 400 KiB, planned 320 KiB");
  trace.traceBytes = 0;
  EXPECT_EQ(judgeRow(trace, 30.0).text(), "trace buffers 0 KiB, planned 320 KiB");
  trace.traceBytes = 1024;
  trace.tracePlanBytes = 0;
  EXPECT_EQ(judgeRow(trace, 30.0).status, RowStatus::Warning);
  EXPECT_FALSE(anyFailure({trace}, 30.0));
}

TEST(StabilityMethods, EveryMethodOnceAndWhichRenderCurved) {
  const auto& methods = stabilityMethods();
  ASSERT_EQ(methods.size(), 11u);
  int curved = 0;
  std::set<std::string> names;
  for (const StabilityMethod& m : methods) {
    curved += m.rendersCurved();
    names.insert(m.name);
  }
  EXPECT_EQ(names.size(), methods.size());
  EXPECT_EQ(curved, 8);  // view-dependent, the two view-independent maps and traced, twice
  EXPECT_EQ(methods[4].name, "view-independent-cube");
  EXPECT_EQ(methods[5].envMap, EnvMap::Paraboloid);
  EXPECT_FALSE(methods[1].rendersCurved());  // stencil
  EXPECT_FALSE(methods[2].rendersCurved());  // traditional with curved none
  EXPECT_EQ(methods[6].name, "traced");
  EXPECT_EQ(methods[6].method, ReflectionMethod::ReflectionTracing);
  EXPECT_EQ(methods[6].curved, CurvedMethod::Traced);
  EXPECT_TRUE(methods[6].rendersCurved());
  EXPECT_EQ(methods[9].method, ReflectionMethod::Traditional);
  EXPECT_EQ(methods[9].envMap, EnvMap::Paraboloid);
  EXPECT_EQ(methods[10].name, "traditional-traced");
  EXPECT_EQ(methods[10].method, ReflectionMethod::Traditional);
  EXPECT_EQ(methods[10].curved, CurvedMethod::Traced);
  EXPECT_TRUE(methods[10].rendersCurved());
  const std::string list = stabilityMethodNames();
  EXPECT_EQ(list.rfind("reflection-tracing, stencil, ", 0), 0u) << list;
  EXPECT_NE(list.find(", traced, traditional-view-dependent, "), std::string::npos) << list;
  EXPECT_EQ(list.substr(list.size() - 20), ", traditional-traced") << list;
}

TEST(StabilityMethods, OnlyViewIndependentMapsWarmUpPerDepth) {
  for (const StabilityMethod& m : stabilityMethods()) {
    const bool maps = m.curved == CurvedMethod::ViewIndependent;
    EXPECT_EQ(m.warmupFrames(8), maps ? 8 : 1) << m.name;
    EXPECT_EQ(m.warmupFrames(0), 1) << m.name;  // one frame always: shaders, maps, the BVH
  }
}

TEST(StabilityScene, WithoutCurvedReflectionsZeroesOnlyCurvedTints) {
  Scene scene;
  scene.objects.resize(3);
  scene.objects[0].reflector = ReflectorClass::Planar;
  scene.objects[0].tint = glm::vec3(0.9f);
  scene.objects[1].reflector = ReflectorClass::Curved;
  scene.objects[1].tint = glm::vec3(0.5f, 0.6f, 0.7f);
  scene.objects[1].reflectivity = 0.8f;
  const Scene copy = withoutCurvedReflections(scene);
  ASSERT_EQ(copy.objects.size(), 3u);
  EXPECT_EQ(copy.objects[0].tint, glm::vec3(0.9f));
  EXPECT_EQ(copy.objects[1].tint, glm::vec3(0.0f));
  EXPECT_EQ(copy.objects[1].reflector, ReflectorClass::Curved);  // still in the mask
  EXPECT_EQ(copy.objects[1].reflectivity, 0.8f);  // base shading unchanged
  EXPECT_EQ(copy.objects[2].tint, glm::vec3(1.0f));
  EXPECT_EQ(scene.objects[1].tint, glm::vec3(0.5f, 0.6f, 0.7f));  // the original untouched
}

TEST(StabilityTables, TextCsvJsonAndMarkdownCarryEveryRow) {
  StabilityRow bad = cleanRow();
  bad.method = "stencil";
  bad.nonFinitePixels = 2;
  bad.nonFiniteFrames = 1;
  bad.curvedWithoutR = true;
  StabilityRow failed = cleanRow();
  failed.method = "traditional";
  failed.error = "out of memory, textures";
  failed.psnr.reset();
  const std::vector<StabilityRow> rows = {cleanRow(), bad, failed};

  const std::string text = formatStabilityText(rows, 30.0);
  EXPECT_NE(text.find("45.00 "), std::string::npos) << text;
  EXPECT_NE(text.find("45.00p"), std::string::npos) << text;  // against the reference without curved R
  EXPECT_NE(text.find("3 rows: 1 clean, 0 warnings, 2 failures"), std::string::npos) << text;
  // Aligned: every line of the table has the status column at the same offset.
  const std::size_t header = text.find("status");
  const std::size_t secondLine = text.find('\n') + 1;
  EXPECT_EQ(text.substr(secondLine + header, 5), "clean") << text;

  const std::string csv = formatStabilityCsv(rows, 30.0);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  EXPECT_NE(csv.find(",FAIL,2 NaN/Inf pixels,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\"draw failed: out of memory, textures\""), std::string::npos) << csv;

  const auto json = nlohmann::json::parse(formatStabilityJson(rows, 30.0, "a note"));
  EXPECT_EQ(json["note"], "a note");
  EXPECT_EQ(json["psnrFloor"], 30.0);
  ASSERT_EQ(json["rows"].size(), 3u);
  EXPECT_EQ(json["rows"][0]["status"], "clean");
  EXPECT_EQ(json["rows"][1]["reasons"][0], "2 NaN/Inf pixels");
  EXPECT_TRUE(json["rows"][2]["psnr"].is_null());
  EXPECT_EQ(json["rows"][2]["error"], "out of memory, textures");

  const std::string md = formatStabilityMarkdown(rows, 30.0);
  EXPECT_EQ(std::count(md.begin(), md.end(), '\n'), 5);
  EXPECT_NE(md.find("| FAIL: 2 NaN/Inf pixels |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 4/4 | 1.50 | clean |"), std::string::npos) << md;
}

TEST(StabilityTables, TracedRowsShowTheirBuffersAgainstThePlan) {
  StabilityRow traced = cleanRow();
  traced.method = "traced";
  traced.traceBytes = 200 * 1024;
  traced.tracePlanBytes = 320 * 1024;
  StabilityRow over = traced;
  over.depth = 4;
  over.traceBytes = 400 * 1024;
  const std::vector<StabilityRow> rows = {traced, over};
  const std::string text = formatStabilityText(rows, 30.0);
  EXPECT_NE(text.find("4/4 trace 200/320 "), std::string::npos) << text;
  const std::string csv = formatStabilityCsv(rows, 30.0);
  EXPECT_NE(csv.find(",traceBytes,tracePlanBytes,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",204800,327680,"), std::string::npos) << csv;
  const auto json = nlohmann::json::parse(formatStabilityJson(rows, 30.0, ""));
  EXPECT_EQ(json["rows"][0]["traceBytes"], 204800);
  EXPECT_EQ(json["rows"][0]["tracePlanBytes"], 327680);
  // Buffers over the plan's bound: memory not as planned, in both folded tables.
  const std::string summary = formatStabilitySummaryMarkdown(rows, 30.0);
  EXPECT_NE(summary.find("| 45.00 / 45.00 | no | "), std::string::npos) << summary;
  EXPECT_NE(summary.find("trace buffers 400 KiB, planned 320 KiB |"), std::string::npos) << summary;
  const std::string scenes = formatStabilitySceneMarkdown(rows, 30.0);
  EXPECT_NE(scenes.find(" | no | "), std::string::npos) << scenes;
  EXPECT_EQ(formatStabilitySceneMarkdown({traced}, 30.0).find(" | no | "), std::string::npos);
}

// Environment maps above the plan (its maps and its bound on the face target and the faces'
// planar maps together) are memory off the plan: "no" in both folded tables, whatever the
// planar maps do; at the bound they are as planned.
TEST(StabilityTables, EnvMapsOverThePlanAreNotAsPlanned) {
  StabilityRow atBound = cleanRow();
  atBound.method = "view-independent-cube";
  atBound.envPlanBytes = 384 * 1024;
  atBound.envFacePlanBytes = 48 * 1024;
  atBound.envBytes = atBound.envPlanBytes + atBound.envFacePlanBytes;
  StabilityRow over = atBound;
  over.depth = 4;
  over.envBytes = 480 * 1024;
  EXPECT_EQ(judgeRow(atBound, 30.0).status, RowStatus::Clean);
  EXPECT_EQ(judgeRow(over, 30.0).status, RowStatus::Warning);
  EXPECT_EQ(judgeRow(over, 30.0).text(), "env maps 480 KiB, planned at most 432 KiB");
  EXPECT_FALSE(anyFailure({atBound, over}, 30.0));  // a warning, not a failure

  const std::string summary = formatStabilitySummaryMarkdown({atBound, over}, 30.0);
  EXPECT_NE(summary.find("| 45.00 / 45.00 | no | "), std::string::npos) << summary;
  EXPECT_NE(summary.find("env maps 480 KiB, planned at most 432 KiB |"), std::string::npos)
      << summary;
  const std::string scenes = formatStabilitySceneMarkdown({atBound, over}, 30.0);
  EXPECT_NE(scenes.find(" | no | "), std::string::npos) << scenes;
  EXPECT_EQ(formatStabilitySceneMarkdown({atBound}, 30.0).find(" | no | "), std::string::npos);
  EXPECT_EQ(formatStabilitySummaryMarkdown({atBound}, 30.0).find(" | no | "), std::string::npos);

  // The tables show the maps and the bound apart; the CSV and JSON carry the bound.
  EXPECT_NE(formatStabilityText({over}, 30.0).find("4/4 env 480/384+48 "), std::string::npos);
  const std::string csv = formatStabilityCsv({over}, 30.0);
  EXPECT_NE(csv.find(",envBytes,envPlanBytes,envFacePlanBytes,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",491520,393216,49152,"), std::string::npos) << csv;
  const auto json = nlohmann::json::parse(formatStabilityJson({over}, 30.0, ""));
  EXPECT_EQ(json["rows"][0]["envFacePlanBytes"], 49152);
}

TEST(StabilityTables, SummaryFoldsTheDepthsOfASceneAndMethod) {
  StabilityRow d1 = cleanRow();
  d1.depth = 1;
  d1.levels = 1;
  StabilityRow d2 = cleanRow();
  d2.psnr = 20.0;
  d2.medianMs = 2.25;
  d2.levels = 2;
  StabilityRow d4 = cleanRow();
  d4.depth = 4;
  d4.levels = 3;
  d4.psnr = 21.0;
  d4.mapBytes = 8192;
  StabilityRow other = cleanRow();
  other.method = "stencil";
  const std::string md = formatStabilitySummaryMarkdown({d1, d2, other, d4}, 30.0);
  EXPECT_EQ(std::count(md.begin(), md.end(), '\n'), 4) << md;  // header, rule, two groups
  EXPECT_NE(md.find("| stiff_corridor | reflection-tracing | 1 / 2 / 4 | 1 / 2 / 3 | 0 | 0 | "
                    "45.00 / 20.00 / 21.00 | no | 1.5 / 2.2 / 1.5 | warning: PSNR < 30 dB; "
                    "maps 8 KiB, planned 4 KiB |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| stiff_corridor | stencil | 2 | 0 | 0 | 0 | 45.00 | yes | 1.5 | clean |"),
            std::string::npos)
      << md;
}

TEST(StabilityTables, SceneTableFoldsEveryMethodAndDepth) {
  StabilityRow planar = cleanRow();
  planar.curvedWithoutR = true;
  planar.psnr = 60.0;
  StabilityRow curved1 = cleanRow();
  curved1.psnr = 20.0;
  curved1.medianMs = 4.0;
  StabilityRow curved2 = cleanRow();
  curved2.psnr = 25.5;
  curved2.glErrors = 2;
  StabilityRow other = cleanRow();
  other.scene = "stiff_grazing";
  other.psnr.reset();
  const std::string md = formatStabilitySceneMarkdown({planar, curved1, other, curved2}, 30.0);
  EXPECT_EQ(std::count(md.begin(), md.end(), '\n'), 4) << md;
  EXPECT_NE(md.find("| stiff_corridor | 3 | 0 | 2 | 60.00 | 20.00 - 25.50 | yes | 4.0 | 1 / 1 / 1 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| stiff_grazing | 1 | 0 | 0 | n/a | n/a | yes | 1.5 | 1 / 0 / 0 |"),
            std::string::npos)
      << md;
}

TEST(StabilityNonFinite, CountsNanAndInfPixelsOnce) {
  Image image(4, 3, glm::vec4(0.5f));
  EXPECT_EQ(countNonFinitePixels(image), 0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  image.at(0, 0).r = nan;
  image.at(1, 0) = glm::vec4(nan);  // every channel: still one pixel
  image.at(2, 1).g = -inf;
  image.at(3, 2).a = inf;           // alpha counts too
  EXPECT_EQ(countNonFinitePixels(image), 4);
}

}  // namespace
}  // namespace specula::bench
