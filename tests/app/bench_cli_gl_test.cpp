// End-to-end checks of `specula bench`: a tiny sweep on a paper scene writes CSV/JSON rows with
// finite PSNR, a plain row per scene and size (timed before and after the configurations, the
// lower median kept) whose median every row's x plain divides by, and
// a chart of the asked size with the plain pass's line (and with --chart-svg its SVG); a rerun
// reads the cached reference, existing outputs are kept without --force, a sweep over every curved method counts the traced
// method's buffers in the memory column, configurations with the same frame are measured once,
// the stencil baseline is scored against curved R = 0, and bad sweeps exit 2 with the settings
// table's message.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <OpenImageIO/detail/pugixml/pugixml.hpp>  // header-only pugixml, shipped with OpenImageIO

#include "core/bench/chart.h"
#include "core/image/image_io.h"
#include "tests/support/process.h"

namespace specula {
namespace {

namespace fs = std::filesystem;
using test::runSpecula;

const std::string kScene = std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/paper_c.gltf";

std::vector<std::string> tinyBench(const std::string& out) {
  return {"bench", kScene, "--sweep", "method=reflection-tracing,traditional", "--sweep",
          "curved=view-dependent", "--size", "48x36", "--frames", "2", "--warmup", "1", "--out-dir", out,
          "--chart-size", "400x300"};
}

TEST(CliBench, TinySweepWritesRowsChartAndCachesTheReference) {
  const std::string out = test::freshTestDir() + "/bench";
  const auto first = runSpecula(tinyBench(out));
  ASSERT_EQ(first.exitCode, 0) << first.err << first.out;
  EXPECT_NE(first.out.find("traced"), std::string::npos) << first.out;

  std::ifstream in(out + "/bench.json");
  const auto json = nlohmann::json::parse(in);
  int renderers = 0, references = 0, plains = 0;
  double plainMs = 0.0;
  for (const auto& row : json["rows"]) {
    if (row["kind"] == "plain") {
      ++plains;
      plainMs = row["cpuMs"]["median"].get<double>();
      EXPECT_GT(plainMs, 0.0);
      EXPECT_EQ(row["xPlain"], 1.0) << row.dump();
      EXPECT_EQ(row["depth"], 0);
      EXPECT_EQ(row["frames"], 2);
      EXPECT_EQ(row["width"], 48);
      EXPECT_EQ(row["height"], 36);
      EXPECT_FALSE(row["pareto"].get<bool>());
    }
  }
  ASSERT_EQ(plains, 1);  // one scene, one size
  // Timed before and after the configurations, the row keeps the lower median (2 decimals
  // printed).
  double firstMs = 0.0, againMs = 0.0;
  const std::size_t firstAt = first.out.find("plain 48x36: "), againAt = first.out.find("plain 48x36 again: ");
  ASSERT_NE(firstAt, std::string::npos) << first.out;
  ASSERT_NE(againAt, std::string::npos) << first.out;
  ASSERT_EQ(std::sscanf(first.out.c_str() + firstAt, "plain 48x36: %lf", &firstMs), 1);
  ASSERT_EQ(std::sscanf(first.out.c_str() + againAt, "plain 48x36 again: %lf", &againMs), 1);
  EXPECT_GT(againAt, first.out.find("method=traditional"));  // after the configurations
  EXPECT_NEAR(plainMs, std::min(firstMs, againMs), 0.0051) << first.out;
  EXPECT_TRUE(json["gl"].is_string() && !json["gl"].get<std::string>().empty()) << json["gl"];
  EXPECT_NE(first.out.find("gl          "), std::string::npos) << first.out;
  EXPECT_EQ(json["rows"][0]["kind"], "plain");  // measured before the configurations
  for (const auto& row : json["rows"]) {
    if (row["kind"] == "plain") continue;
    ASSERT_TRUE(row["xPlain"].is_number()) << row.dump();
    EXPECT_NEAR(row["xPlain"].get<double>(), row["cpuMs"]["median"].get<double>() / plainMs,
                1e-9 * row["xPlain"].get<double>())
        << row.dump();
    if (row["kind"] == "reference") {
      ++references;
      continue;
    }
    ++renderers;
    ASSERT_TRUE(row["psnr"].is_number()) << row.dump();
    EXPECT_TRUE(std::isfinite(row["psnr"].get<double>()));
    EXPECT_GT(row["psnr"].get<double>(), 10.0) << row.dump();
    EXPECT_GT(row["reflectivePixels"].get<long long>(), 0);
    EXPECT_EQ(row["frames"], 2);
    EXPECT_GT(row["cpuMs"]["median"].get<double>(), 0.0);
  }
  EXPECT_EQ(renderers, 2);
  EXPECT_EQ(references, 1);  // one size and depth: one reference for both
  std::ifstream csv(out + "/bench.csv");
  std::stringstream csvText;
  csvText << csv.rdbuf();
  const std::string text = csvText.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 4);
  EXPECT_NE(text.find("method=traditional curved=view-dependent"), std::string::npos) << text;
  EXPECT_NE(text.find(",x_plain,psnr_curved_db,curved_pixels,same_as,curved_r0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nplain,paper_c,plain,"), std::string::npos) << text;
  std::ifstream md(out + "/bench.md");
  std::stringstream mdText;
  mdText << md.rdbuf();
  EXPECT_NE(mdText.str().find("| x plain |"), std::string::npos) << mdText.str();
  EXPECT_NE(mdText.str().find("| paper_c | plain | "), std::string::npos) << mdText.str();
  EXPECT_NE(first.out.find("x plain"), std::string::npos) << first.out;

  auto chart = readImage(out + "/chart-paper_c.png");
  ASSERT_TRUE(chart) << chart.error().message;
  EXPECT_EQ(chart->width(), 400);
  EXPECT_EQ(chart->height(), 300);
  // The plain pass's line: a column mostly of its colour (8-bit sRGB in the PNG: near it).
  int longestColumn = 0;
  for (int x = 0; x < chart->width(); ++x) {
    int count = 0;
    for (int y = 0; y < chart->height(); ++y)
      count += glm::all(glm::lessThan(glm::abs(chart->at(x, y) - bench::kChartLine), glm::vec4(0.02f)));
    longestColumn = std::max(longestColumn, count);
  }
  EXPECT_GT(longestColumn, chart->height() / 3);
  EXPECT_TRUE(fs::exists(out + "/bench.md"));
  EXPECT_FALSE(fs::exists(out + "/chart-paper_c.svg"));  // only with --chart-svg

  // Outputs exist: kept without --force, exit 2 before any work.
  const auto again = runSpecula(tinyBench(out));
  EXPECT_EQ(again.exitCode, 2);
  EXPECT_NE(again.err.find("file exists"), std::string::npos) << again.err;

  // With --force: the reference comes from the cache. With --chart-svg: the same chart as SVG
  // beside the PNG.
  auto forced = tinyBench(out);
  forced.push_back("--force");
  forced.push_back("--chart-svg");
  const auto second = runSpecula(forced);
  ASSERT_EQ(second.exitCode, 0) << second.err;
  EXPECT_NE(second.out.find("reference cached"), std::string::npos) << second.out;
  EXPECT_EQ(second.out.find("traced"), std::string::npos) << second.out;
  EXPECT_NE(second.out.find("chart-paper_c.svg"), std::string::npos) << second.out;
  pugi::xml_document svg;
  const pugi::xml_parse_result parsed = svg.load_file((out + "/chart-paper_c.svg").c_str());
  ASSERT_TRUE(parsed) << parsed.description();
  EXPECT_EQ(svg.child("svg").attribute("width").as_int(), 400);
  // Two configurations and the reference, each a marker; the plain pass a line and its label.
  EXPECT_EQ(svg.select_nodes("//g[@class='marker']").size(), 3u);
  EXPECT_EQ(svg.select_nodes("//g[@class='lines']/line").size(), 1u);
  const pugi::xpath_node label = svg.select_node("//text[@class='line-label']");
  ASSERT_TRUE(label);
  EXPECT_EQ(std::string(label.node().child_value()).rfind("plain pass ", 0), 0u);
}

TEST(CliBench, ChartSvgIsNotWrittenOverAnExistingFile) {
  const std::string out = test::freshTestDir() + "/bench";
  fs::create_directories(out);
  std::ofstream(out + "/chart-paper_c.svg") << "someone's svg";
  auto args = tinyBench(out);
  args.push_back("--chart-svg");
  const auto run = runSpecula(args);
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find("chart-paper_c.svg"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("file exists"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(out + "/bench.csv"));  // refused before any work
  std::ifstream kept(out + "/chart-paper_c.svg");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(kept), {}), "someone's svg");
}

TEST(CliBench, SweptSizesEachGetTheirPlainRow) {
  const std::string out = test::freshTestDir() + "/bench";
  const auto run = runSpecula({"bench", kScene, "--sweep", "size=48x36,32x24", "--sweep",
                               "curved=view-dependent", "--no-baselines", "--frames", "1",
                               "--warmup", "0", "--out-dir", out, "--chart-size", "400x300"});
  ASSERT_EQ(run.exitCode, 0) << run.err << run.out;
  std::ifstream in(out + "/bench.json");
  const auto json = nlohmann::json::parse(in);
  std::map<int, double> plainMs;  // by width
  for (const auto& row : json["rows"])
    if (row["kind"] == "plain") plainMs[row["width"].get<int>()] = row["cpuMs"]["median"].get<double>();
  ASSERT_EQ(plainMs.size(), 2u);
  int renderers = 0;
  for (const auto& row : json["rows"]) {
    if (row["kind"] != "renderer") continue;
    ++renderers;
    const double plain = plainMs.at(row["width"].get<int>());
    EXPECT_NEAR(row["xPlain"].get<double>(), row["cpuMs"]["median"].get<double>() / plain,
                1e-9 * row["xPlain"].get<double>())
        << row.dump();
  }
  EXPECT_EQ(renderers, 2);
}

// Every curved method in one sweep; the memory column counts the traced method's buffers
// beside the maps (what `specula render --stats-json` reports for the same size).
TEST(CliBench, CurvedSweepWithTracedCountsItsBuffers) {
  const std::string dir = test::freshTestDir();
  const std::string out = dir + "/bench";
  const auto run = runSpecula({"bench", kScene, "--sweep",
                               "curved=view-dependent,view-independent,traced", "--no-baselines",
                               "--size", "48x36", "--frames", "1", "--warmup", "1", "--out-dir",
                               out, "--chart-size", "400x300"});
  ASSERT_EQ(run.exitCode, 0) << run.err << run.out;
  EXPECT_NE(run.out.find("curved=traced: "), std::string::npos) << run.out;
  std::ifstream in(out + "/bench.json");
  const auto json = nlohmann::json::parse(in);
  std::map<std::string, nlohmann::json> byCurved;
  for (const auto& row : json["rows"])
    if (row["kind"] == "renderer") byCurved[row["curved"].get<std::string>()] = row;
  ASSERT_EQ(byCurved.size(), 3u) << json.dump();
  for (const auto& [curved, row] : byCurved) {
    ASSERT_TRUE(row["psnr"].is_number()) << row.dump();
    EXPECT_GT(row["psnr"].get<double>(), 10.0) << row.dump();
  }
  const auto stats = runSpecula({"render", kScene, "--size", "48x36", "--curved", "traced",
                                 "--out", dir + "/t.png", "--stats-json", dir + "/t.json"});
  ASSERT_EQ(stats.exitCode, 0) << stats.err;
  std::ifstream statsIn(dir + "/t.json");
  const auto frame = nlohmann::json::parse(statsIn);
  ASSERT_GT(frame["traceBytes"].get<double>(), 0.0);
  EXPECT_EQ(byCurved.at("traced")["textureBytes"].get<double>(),
            frame["textureBytes"].get<double>() + frame["cubeBytes"].get<double>() +
                frame["glossBytes"].get<double>() + frame["traceBytes"].get<double>())
      << byCurved.at("traced").dump() << "\n" << frame.dump();
}

// With curved auto the plan traces, which reads no distance correction: of the sweep's four
// configurations two give the same frame, measured once.
TEST(CliBench, RedundantSweepMeasuresTheSameFrameOnce) {
  const std::string out = test::freshTestDir() + "/bench";
  const auto run = runSpecula({"bench", kScene, "--sweep", "curved=auto,view-independent",
                               "--sweep", "distance-correction=auto,off", "--no-baselines",
                               "--size", "48x36", "--frames", "1", "--warmup", "0", "--out-dir",
                               out, "--chart-size", "400x300"});
  ASSERT_EQ(run.exitCode, 0) << run.err << run.out;
  const std::string measuredAs = "curved=auto distance-correction=auto";
  EXPECT_NE(run.out.find("curved=auto distance-correction=off: the same frame as " + measuredAs +
                         ", not measured again"),
            std::string::npos)
      << run.out;
  EXPECT_EQ(run.out.find(measuredAs + ": "), run.out.rfind(measuredAs + ": ")) << run.out;
  std::ifstream in(out + "/bench.json");
  const auto json = nlohmann::json::parse(in);
  std::map<std::string, nlohmann::json> byConfig;
  for (const auto& row : json["rows"])
    if (row["kind"] == "renderer") byConfig[row["config"].get<std::string>()] = row;
  ASSERT_EQ(byConfig.size(), 4u) << json.dump();
  int same = 0;
  for (const auto& [config, row] : byConfig) {
    if (row["sameAs"].is_null()) continue;
    ++same;
    EXPECT_EQ(config, "curved=auto distance-correction=off");
    EXPECT_EQ(row["sameAs"], measuredAs);
    EXPECT_EQ(row["cpuMs"], byConfig.at(measuredAs)["cpuMs"]);  // the measurement, copied
    EXPECT_EQ(row["psnr"], byConfig.at(measuredAs)["psnr"]);
  }
  EXPECT_EQ(same, 1);
  std::ifstream md(out + "/bench.md");
  std::stringstream mdText;
  mdText << md.rdbuf();
  EXPECT_NE(mdText.str().find("| paper_c | curved=auto distance-correction=off (same as " +
                              measuredAs + ") |"),
            std::string::npos)
      << mdText.str();
}

// The stencil method has no curved path: scored against the reference with curved reflectors
// at R = 0, which is traced beside the other and adds no row.
TEST(CliBench, StencilIsScoredAgainstCurvedRAtZero) {
  const std::string out = test::freshTestDir() + "/bench";
  const auto run = runSpecula({"bench", kScene, "--sweep", "method=stencil,traditional",
                               "--size", "48x36", "--frames", "1", "--warmup", "0", "--out-dir",
                               out, "--chart-size", "400x300"});
  ASSERT_EQ(run.exitCode, 0) << run.err << run.out;
  EXPECT_NE(run.out.find("depth 2, curved R = 0: "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("(against curved R = 0)"), std::string::npos) << run.out;
  std::ifstream in(out + "/bench.json");
  const auto json = nlohmann::json::parse(in);
  int references = 0, renderers = 0;
  for (const auto& row : json["rows"]) {
    references += row["kind"] == "reference";
    if (row["kind"] != "renderer") continue;
    ++renderers;
    EXPECT_EQ(row["curvedR0"].get<bool>(), row["method"] == "stencil") << row.dump();
  }
  EXPECT_EQ(references, 1);
  EXPECT_EQ(renderers, 2);
  std::ifstream md(out + "/bench.md");
  std::stringstream mdText;
  mdText << md.rdbuf();
  EXPECT_NE(mdText.str().find("| paper_c | method=stencil (PSNR against curved R = 0) |"),
            std::string::npos)
      << mdText.str();
}

TEST(CliBench, BadSweepExitsTwoWithOneLine) {
  const std::string out = test::freshTestDir() + "/bench";
  const auto unknown = runSpecula({"bench", kScene, "--sweep", "bogus=1", "--out-dir", out});
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_NE(unknown.err.find("--sweep: unknown key 'bogus'"), std::string::npos) << unknown.err;
  EXPECT_EQ(std::count(unknown.err.begin(), unknown.err.end(), '\n'), 1) << unknown.err;
  const auto value = runSpecula({"bench", kScene, "--sweep", "depth=2,99", "--out-dir", out});
  EXPECT_EQ(value.exitCode, 2);
  EXPECT_NE(value.err.find("--sweep depth: expected scene or an integer from 0 to 64, got '99'"),
            std::string::npos)
      << value.err;
  const auto scene = runSpecula({"bench", "/nonexistent/scene.gltf", "--out-dir", out});
  EXPECT_EQ(scene.exitCode, 2);
  EXPECT_NE(scene.err.find("/nonexistent/scene.gltf"), std::string::npos) << scene.err;
  EXPECT_FALSE(fs::exists(out));  // bad input leaves no folder behind
}

TEST(CliBench, AHugeSweepIsRefusedUpFrontWithOneLine) {
  const std::string out = test::freshTestDir() + "/bench";
  std::string depths = "depth=scene", sizes = "size=1x1", cutoffs = "cutoff=1";
  for (int d = 0; d <= 63; ++d) depths += "," + std::to_string(d);
  for (int i = 2; i <= 200; ++i) {
    sizes += "," + std::to_string(i) + "x1";
    cutoffs += "," + std::to_string(i);
  }
  const auto run = runSpecula(
      {"bench", kScene, "--sweep", depths, "--sweep", sizes, "--sweep", cutoffs, "--out-dir", out});
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find("--sweep: 2600000 configurations (65 x 200 x 200) exceed the limit of"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace specula
