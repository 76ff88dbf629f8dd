// Benchmark results (core/bench/results.h) and reference cache keys (reference_cache.h).
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/bench/reference_cache.h"
#include "core/bench/results.h"
#include "tests/support/process.h"

namespace specula::bench {
namespace {

TEST(BenchPareto, KeepsOnlyUndominatedPoints) {
  // (time, psnr): a fast/poor, b dominated by a (slower and worse), c slow/good, d equal to c
  // in time but worse, e non-finite.
  const std::vector<double> times = {1.0, 2.0, 5.0, 5.0, NAN, 10.0};
  const std::vector<double> psnrs = {20.0, 19.0, 30.0, 29.0, 50.0, 40.0};
  const std::vector<bool> front = paretoFront(times, psnrs);
  EXPECT_EQ(front, (std::vector<bool>{true, false, true, false, false, true}));
}

TEST(BenchPareto, TiesAreBothOnTheFront) {
  EXPECT_EQ(paretoFront({1.0, 1.0}, {20.0, 20.0}), (std::vector<bool>{true, true}));
}

TEST(BenchPareto, MarksPerScene) {
  std::vector<BenchRow> rows(3);
  rows[0].scene = "a", rows[0].cpuMs.median = 1.0, rows[0].psnr = 10.0;
  rows[1].scene = "a", rows[1].cpuMs.median = 2.0, rows[1].psnr = 5.0;
  rows[2].scene = "b", rows[2].cpuMs.median = 2.0, rows[2].psnr = 5.0;  // alone in its scene
  markPareto(rows);
  EXPECT_TRUE(rows[0].pareto);
  EXPECT_FALSE(rows[1].pareto);
  EXPECT_TRUE(rows[2].pareto);
}

TEST(BenchPareto, TheFrontIsOfConfigurationsEvenWhereTheTracerBeatsThemAll) {
  // The tracer at 1 ms and 200 dB dominates every configuration; the front is still theirs.
  std::vector<BenchRow> rows(4);
  for (BenchRow& r : rows) r.scene = "a";
  rows[0].kind = RowKind::Reference, rows[0].cpuMs.median = 1.0, rows[0].psnr = 200.0;
  rows[1].cpuMs.median = 5.0, rows[1].psnr = 20.0;
  rows[2].cpuMs.median = 9.0, rows[2].psnr = 30.0;
  rows[3].cpuMs.median = 9.5, rows[3].psnr = 25.0;  // slower and worse than rows[2]
  markPareto(rows);
  EXPECT_FALSE(rows[0].pareto);
  EXPECT_TRUE(rows[1].pareto);
  EXPECT_TRUE(rows[2].pareto);
  EXPECT_FALSE(rows[3].pareto);
}

TEST(BenchResults, SpreadMedianAndQuartiles) {
  const Spread s = spreadOf({5.0, 1.0, 3.0, 2.0, 4.0});
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
  EXPECT_DOUBLE_EQ(s.q1, 2.0);
  EXPECT_DOUBLE_EQ(s.q3, 4.0);
  EXPECT_DOUBLE_EQ(spreadOf({1.0, 2.0}).median, 1.5);
}

TEST(BenchResults, CsvAndJsonHaveEveryRow) {
  std::vector<BenchRow> rows(2);
  rows[0].scene = "s";
  rows[0].config = "method=stencil culling=off";
  rows[0].combination = {{"method", "stencil"}, {"culling", "off"}};
  rows[0].psnr = 31.5;
  rows[1].scene = "s";
  rows[1].config = "a,b";  // quoted in CSV
  rows[1].kind = RowKind::Reference;
  const std::string csv = formatCsv(rows);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_NE(csv.find("\"a,b\""), std::string::npos);
  EXPECT_NE(csv.find(",31.5,"), std::string::npos);
  const auto json = nlohmann::json::parse(formatJson(rows, "note"));
  ASSERT_EQ(json["rows"].size(), 2u);
  EXPECT_EQ(json["rows"][0]["sweep"]["method"], "stencil");
  EXPECT_DOUBLE_EQ(json["rows"][0]["psnr"].get<double>(), 31.5);
  EXPECT_EQ(json["rows"][1]["kind"], "reference");
}

TEST(BenchResults, RowsMeasuredAsAnotherNameItEverywhere) {
  std::vector<BenchRow> rows(2);
  rows[0].scene = rows[1].scene = "s";
  rows[0].config = "curved=auto distance-correction=auto";
  rows[1].config = "curved=auto distance-correction=off";
  rows[1].sameAs = rows[0].config;
  const std::string csv = formatCsv(rows);
  EXPECT_NE(csv.find(",curved_pixels,same_as,curved_r0\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",0,curved=auto distance-correction=auto,0\n"), std::string::npos) << csv;
  const auto json = nlohmann::json::parse(formatJson(rows, "note"));
  EXPECT_TRUE(json["rows"][0]["sameAs"].is_null());
  EXPECT_EQ(json["rows"][1]["sameAs"], rows[0].config);
  EXPECT_NE(formatMarkdownRows(rows).find(
                "| s | curved=auto distance-correction=off (same as curved=auto "
                "distance-correction=auto) |"),
            std::string::npos);
}

TEST(BenchResults, StencilRowsSayTheirReferenceHasCurvedRAtZero) {
  std::vector<BenchRow> rows(2);
  rows[0].scene = rows[1].scene = "s";
  rows[0].config = "method=stencil";
  rows[0].curvedR0 = true;
  rows[1].config = "method=traditional";
  const std::string csv = formatCsv(rows);
  EXPECT_NE(csv.find("\nrenderer,s,method=stencil,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",1\nrenderer,s,method=traditional,"), std::string::npos) << csv;
  EXPECT_EQ(csv.substr(csv.size() - 3), ",0\n");
  const auto json = nlohmann::json::parse(formatJson(rows, "note"));
  EXPECT_TRUE(json["rows"][0]["curvedR0"].get<bool>());
  EXPECT_FALSE(json["rows"][1]["curvedR0"].get<bool>());
  const std::string md = formatMarkdownRows(rows);
  EXPECT_NE(md.find("| s | method=stencil (PSNR against curved R = 0) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| s | method=traditional |"), std::string::npos) << md;
}

TEST(BenchResults, TexelEfficiencyIsAColumnEverywhere) {
  std::vector<BenchRow> rows(1);
  rows[0].scene = "s";
  rows[0].texels = 3000;
  rows[0].reflectedSamples = 2000;
  rows[0].texelEfficiency = 1.5;
  const std::string csv = formatCsv(rows);
  EXPECT_NE(csv.find("reflected_samples,texel_efficiency,x_plain,psnr_curved_db,curved_pixels,same_as,curved_r0\n"),
            std::string::npos);
  EXPECT_NE(csv.find(",2000,1.500,,,0,,0\n"), std::string::npos);  // no plain row: x_plain empty
  const auto json = nlohmann::json::parse(formatJson(rows, "note"));
  EXPECT_EQ(json["rows"][0]["reflectedSamples"], 2000);
  EXPECT_DOUBLE_EQ(json["rows"][0]["texelEfficiency"].get<double>(), 1.5);
  EXPECT_NE(formatMarkdownRows(rows).find("| 1.50 |"), std::string::npos);
}

// Scene "a" at 320x240: plain 2 ms, a configuration 6 ms, the reference 50 ms; "a" at 64x48
// (no plain row of that size) and scene "b" (none at all).
std::vector<BenchRow> rowsWithPlain() {
  std::vector<BenchRow> rows(5);
  for (BenchRow& r : rows) r.scene = "a", r.width = 320, r.height = 240, r.psnr = 30.0;
  rows[0].kind = RowKind::Plain, rows[0].config = "plain", rows[0].cpuMs.median = 2.0;
  rows[0].psnr = NAN, rows[0].rmse = NAN;
  rows[1].config = "default", rows[1].cpuMs.median = 6.0;
  rows[2].kind = RowKind::Reference, rows[2].cpuMs.median = 50.0, rows[2].psnr = 200.0;
  rows[3].config = "size=64x48", rows[3].width = 64, rows[3].height = 48, rows[3].cpuMs.median = 1.0;
  rows[4].scene = "b", rows[4].cpuMs.median = 3.0;
  return rows;
}

TEST(BenchPlain, RatiosAreTimeOverThePlainRowOfTheSameSceneAndSize) {
  std::vector<BenchRow> rows = rowsWithPlain();
  setPlainRatios(rows);
  EXPECT_EQ(rows[0].plainRatio, 1.0);
  for (std::size_t i : {1u, 2u})
    EXPECT_DOUBLE_EQ(rows[i].plainRatio, rows[i].cpuMs.median / rows[0].cpuMs.median) << i;
  EXPECT_DOUBLE_EQ(rows[1].plainRatio, 3.0);
  EXPECT_TRUE(std::isnan(rows[3].plainRatio));  // another size
  EXPECT_TRUE(std::isnan(rows[4].plainRatio));  // another scene
  EXPECT_EQ(plainRowFor(rows, rows[2]), &rows[0]);
  EXPECT_EQ(plainRowFor(rows, rows[4]), nullptr);

  // A plain row of no time gives no ratios.
  rows[0].cpuMs.median = 0.0;
  setPlainRatios(rows);
  EXPECT_TRUE(std::isnan(rows[0].plainRatio));
  EXPECT_TRUE(std::isnan(rows[1].plainRatio));
}

TEST(BenchPlain, PlainRowIsNeverOnTheParetoFront) {
  std::vector<BenchRow> rows = rowsWithPlain();
  rows[0].cpuMs.median = 0.5;  // faster and more accurate than every row, were it a configuration
  rows[0].psnr = 300.0;
  markPareto(rows);
  EXPECT_FALSE(rows[0].pareto);
  EXPECT_FALSE(rows[1].pareto);  // dominated by rows[3], not by the plain row
  EXPECT_FALSE(rows[2].pareto);  // the reference: not a configuration
  EXPECT_TRUE(rows[3].pareto);
  EXPECT_TRUE(rows[4].pareto);
}

TEST(BenchPlain, RatioIsAColumnInCsvJsonAndMarkdown) {
  std::vector<BenchRow> rows = rowsWithPlain();
  setPlainRatios(rows);
  const std::string csv = formatCsv(rows);
  EXPECT_NE(csv.find(",texel_efficiency,x_plain,psnr_curved_db,curved_pixels,same_as,curved_r0\n"),
            std::string::npos)
      << csv;
  std::vector<std::string> lines;
  for (std::size_t at = 0, next; (next = csv.find('\n', at)) != std::string::npos; at = next + 1)
    lines.push_back(csv.substr(at, next - at));
  ASSERT_EQ(lines.size(), 1 + rows.size());
  EXPECT_EQ(lines[1].substr(0, 14), "plain,a,plain,");
  // x_plain, then psnr_curved_db (empty: not compared), curved_pixels, same_as (empty) and
  // curved_r0.
  EXPECT_EQ(lines[1].substr(lines[1].size() - 8), ",1,,0,,0");
  EXPECT_EQ(lines[2].substr(lines[2].size() - 8), ",3,,0,,0");
  EXPECT_EQ(lines[3].substr(lines[3].size() - 9), ",25,,0,,0");
  EXPECT_EQ(lines[4].substr(lines[4].size() - 7), ",,,0,,0");  // no ratio: an empty field
  const auto header = std::count(lines[0].begin(), lines[0].end(), ',');
  for (const std::string& line : lines) EXPECT_EQ(std::count(line.begin(), line.end(), ','), header);

  const auto json = nlohmann::json::parse(formatJson(rows, "note"));
  EXPECT_EQ(json["version"], 3);
  EXPECT_EQ(json["rows"][0]["kind"], "plain");
  EXPECT_DOUBLE_EQ(json["rows"][0]["xPlain"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(json["rows"][1]["xPlain"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(json["rows"][2]["xPlain"].get<double>(), 25.0);
  EXPECT_TRUE(json["rows"][4]["xPlain"].is_null());
  EXPECT_TRUE(json["rows"][0]["psnr"].is_null());
  EXPECT_FALSE(json.contains("gl"));
  EXPECT_EQ(nlohmann::json::parse(formatJson(rows, "note", "llvmpipe, 4.5, EGL surfaceless"))["gl"],
            "llvmpipe, 4.5, EGL surfaceless");

  const std::string md = formatMarkdownRows(rows);
  EXPECT_NE(md.find("| frame ms median [min, max] | x plain |"), std::string::npos) << md;
  EXPECT_NE(md.find("| a | plain | 2.00 [0.00, 0.00] | 1.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| a | default | 6.00 [0.00, 0.00] | 3.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| a | size=64x48 | 1.00 [0.00, 0.00] | - |"), std::string::npos) << md;
}

TEST(BenchResults, PaperTableMatchesPaperScenesAtTheirDepth) {
  BenchRow vd;
  vd.scene = "paper_d";
  vd.depth = 3;
  vd.method = "reflection-tracing";
  vd.curved = "view-dependent";
  vd.reflections = 40;
  vd.cpuMs.median = 50.0;
  vd.config = "curved=view-dependent distance-correction=off";
  BenchRow shallow = vd;
  shallow.depth = 1;  // not the paper's depth: left out
  const std::string table = formatPaperTable({vd, shallow});
  EXPECT_NE(table.find("| paper_d | curved=view-dependent distance-correction=off | view-dependent | on | 40 (46) | 20.0 (13) |"), std::string::npos) << table;
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 3);
  EXPECT_TRUE(formatPaperTable({shallow}).empty());
}

TEST(BenchResults, PaperTableRowsOfOneMethodShowTheirSweptKeys) {
  BenchRow on;
  on.scene = "paper_b";
  on.depth = 2;
  on.method = "reflection-tracing";
  on.curved = "view-independent";
  on.config = "curved=view-independent distance-correction=auto";
  on.combination = {{"curved", "view-independent"}, {"distance-correction", "auto"}};
  BenchRow off = on;
  off.config = "curved=view-independent distance-correction=off";
  off.combination = {{"curved", "view-independent"}, {"distance-correction", "off"}};
  const std::string table = formatPaperTable({on, off});
  EXPECT_NE(table.find("| scene | config | method |"), std::string::npos) << table;
  EXPECT_NE(table.find("| paper_b | curved=view-independent distance-correction=auto | view-independent | on |"),
            std::string::npos) << table;
  EXPECT_NE(table.find("| paper_b | curved=view-independent distance-correction=off | view-independent | on |"),
            std::string::npos) << table;
}

TEST(BenchReferenceCache, KeyChangesWithEveryInput) {
  ReferenceKey base;
  base.sceneHash = 42;
  base.width = 48;
  base.height = 36;
  base.depth = 2;
  const std::string key = referenceCacheKey(base);
  EXPECT_EQ(key.size(), 16u);
  EXPECT_EQ(key, referenceCacheKey(base));  // deterministic
  std::vector<ReferenceKey> changed(7, base);
  changed[0].sceneHash = 43;
  changed[1].view.eye.x = 1e-6f;
  changed[2].view.viewMatrix[3][2] = -1.0f;
  changed[3].width = 49;
  changed[4].depth = 3;
  changed[5].glossSamples = 8;
  changed[6].view.camera.yfov = 0.7f;
  for (const ReferenceKey& k : changed) EXPECT_NE(referenceCacheKey(k), key);
}

TEST(BenchReferenceCache, SceneHashFollowsContentAndExternalFiles) {
  namespace fs = std::filesystem;
  const std::string dir = test::freshTestDir();
  const auto write = [](const fs::path& p, const std::string& text) { std::ofstream(p) << text; };
  write(fs::path(dir) / "a.bin", "1234");
  write(fs::path(dir) / "s.gltf", R"({"buffers": [{"uri": "a.bin"}, {"uri": "data:,x"}]})");
  auto h1 = sceneContentHash(dir + "/s.gltf");
  ASSERT_TRUE(h1) << h1.error().message;
  EXPECT_EQ(*h1, *sceneContentHash(dir + "/s.gltf"));
  write(fs::path(dir) / "a.bin", "1235");  // the buffer changed, the .gltf did not
  EXPECT_NE(*h1, *sceneContentHash(dir + "/s.gltf"));
  fs::remove(fs::path(dir) / "a.bin");
  EXPECT_FALSE(sceneContentHash(dir + "/s.gltf"));
  EXPECT_FALSE(sceneContentHash(dir + "/missing.gltf"));
}

}  // namespace
}  // namespace specula::bench
