// The error-against-time chart (core/bench/chart.h), checked on pixels, on the label boxes of
// its layout (no two overlap, even crowded) and on its SVG parsed back as XML.
#include "core/bench/chart.h"

#include <gtest/gtest.h>

#include <OpenImageIO/detail/pugixml/pugixml.hpp>  // header-only pugixml, shipped with OpenImageIO
#include <algorithm>
#include <map>
#include <set>

namespace specula::bench {
namespace {

bool near(const glm::vec4& a, const glm::vec4& b, float tolerance = 1e-4f) {
  return glm::all(glm::lessThan(glm::abs(a - b), glm::vec4(tolerance)));
}

std::vector<ChartPoint> samplePoints() {
  return {{2.0, 25.0, "fast", PointStyle::Renderer, true},
          {20.0, 22.0, "slow and worse", PointStyle::Baseline, false},
          {50.0, 35.0, "accurate", PointStyle::Renderer, true},
          {900.0, 45.0, "reference", PointStyle::Reference, true}};
}

Image chartImage(const std::vector<ChartPoint>& points, int width, int height,
                 const std::vector<ChartLine>& lines = {}) {
  auto image = drawChart(points, "t", width, height, lines);
  EXPECT_TRUE(image) << image.error().message;
  return image ? std::move(image).value() : Image(width, height);
}

ChartScene chartScene(const std::vector<ChartPoint>& points, int width, int height,
                      const std::vector<ChartLine>& lines = {}) {
  auto scene =
      layoutChart(points, "scene: reflective-pixel PSNR against frame time", width, height, lines);
  EXPECT_TRUE(scene) << scene.error().message;
  return scene ? std::move(scene).value() : ChartScene{};
}

// Forty configurations in two tight clusters and a row of equal times: what a sweep of
// nearly-equal settings gives, and where numbers beside each marker used to pile up.
std::vector<ChartPoint> crowdedPoints() {
  std::vector<ChartPoint> points;
  for (int i = 0; i < 16; ++i)
    points.push_back({40.0 + 0.6 * i, 20.0 + 0.05 * (i % 4), "cluster a " + std::to_string(i),
                      i % 3 ? PointStyle::Renderer : PointStyle::Baseline, i == 0});
  for (int i = 0; i < 16; ++i)
    points.push_back({300.0 + 3.0 * i, 17.0 + 0.1 * (i % 5), "cluster b " + std::to_string(i),
                      PointStyle::Baseline, false});
  for (int i = 0; i < 6; ++i)  // the same frame twice: one marker, one shared number
    points.push_back(
        {120.0, 9.0 + 2.0 * (i / 2), "pair " + std::to_string(i), PointStyle::Renderer, false});
  points.push_back({15.0, 30.0, "reference ray tracer", PointStyle::Reference, false});
  points.push_back({NAN, NAN, "failed", PointStyle::Renderer, false});
  return points;
}

// Every text box against every other, and against every plotted marker's square.
void expectNoOverlaps(const ChartScene& scene) {
  for (std::size_t i = 0; i < scene.texts.size(); ++i) {
    const ChartText& a = scene.texts[i];
    EXPECT_FALSE(a.box.empty()) << a.text;
    EXPECT_GE(a.box.x0, 0) << a.text;
    EXPECT_GE(a.box.y0, 0) << a.text;
    EXPECT_LE(a.box.x1, scene.layout.width) << a.text;
    EXPECT_LE(a.box.y1, scene.layout.height) << a.text;
    for (std::size_t j = i + 1; j < scene.texts.size(); ++j)
      EXPECT_FALSE(a.box.overlaps(scene.texts[j].box))
          << "'" << a.text << "' and '" << scene.texts[j].text << "'";
    for (const ChartMarker& m : scene.markers) {
      if (m.legend) continue;
      const int reach = kChartMarkerReach;
      const ImageRect square{m.at.x - reach, m.at.y - reach, m.at.x + reach + 1,
                             m.at.y + reach + 1};
      if (a.role == ChartTextRole::PointNumber || a.role == ChartTextRole::LineLabel) {
        EXPECT_FALSE(a.box.overlaps(square)) << "'" << a.text << "' on point " << m.point + 1;
      }
    }
  }
}

TEST(BenchChart, SizeAndBackground) {
  const Image chart = chartImage(samplePoints(), 640, 480);
  EXPECT_EQ(chart.width(), 640);
  EXPECT_EQ(chart.height(), 480);
  EXPECT_TRUE(near(chart.at(639, 0), kChartBackground));
}

TEST(BenchChart, LayoutCoversPointsOnLogScale) {
  const ChartLayout layout = chartLayout(samplePoints(), 640, 480);
  EXPECT_LE(layout.logMin, std::log10(2.0));
  EXPECT_GE(layout.logMax, std::log10(900.0));
  EXPECT_LE(layout.yMin, 22.0);
  EXPECT_GE(layout.yMax, 45.0);
  // Log scale: a decade is the same width anywhere.
  const int d1 = layout.toPixel(10.0, 30).x - layout.toPixel(1.0, 30).x;
  const int d2 = layout.toPixel(100.0, 30).x - layout.toPixel(10.0, 30).x;
  EXPECT_NEAR(d1, d2, 1);
  EXPECT_LT(layout.toPixel(10.0, 40).y, layout.toPixel(10.0, 30).y);  // higher PSNR is higher up
  EXPECT_EQ(chartScene(samplePoints(), 640, 480).layout.bottom, layout.bottom);
}

TEST(BenchChart, MarkersInTheirColoursWhereTheLayoutPutsThem) {
  const std::vector<ChartPoint> points = samplePoints();
  const Image chart = chartImage(points, 640, 480);
  const ChartLayout layout = chartLayout(points, 640, 480);
  for (const ChartPoint& p : points) {
    const glm::ivec2 at = layout.toPixel(p.timeMs, p.psnr);
    EXPECT_TRUE(near(chart.at(at.x, at.y), chartColor(p.style))) << p.label;
  }
  // The Pareto front's line: the staircase from "fast" runs right at its PSNR towards
  // "accurate"'s time.
  const glm::ivec2 a = layout.toPixel(2.0, 25.0), c = layout.toPixel(50.0, 35.0);
  EXPECT_TRUE(near(chart.at((a.x + c.x) / 2, a.y), kChartFront));
  // The dominated point is not ringed: just outside its marker is background or grid.
  const glm::ivec2 b = layout.toPixel(20.0, 22.0);
  EXPECT_FALSE(near(chart.at(b.x + 7, b.y), kChartFront));
  EXPECT_TRUE(near(chart.at(a.x + 7, a.y + 1), kChartFront) ||
              near(chart.at(a.x, a.y + 7), kChartFront));
}

TEST(BenchChart, LinesAreVerticalInTheirColourAtTheirTime) {
  const std::vector<ChartPoint> points = samplePoints();
  // 0.3 ms: faster than every point, so the time axis must stretch to hold it.
  const std::vector<ChartLine> lines = {{0.3, "plain pass 0.3 ms"}};
  const Image chart = chartImage(points, 640, 480, lines);
  const ChartLayout layout = chartLayout(points, 640, 480, lines);
  EXPECT_LE(layout.logMin, std::log10(0.3));
  EXPECT_GT(chartLayout(points, 640, 480).logMin, std::log10(0.3));
  const int x = layout.toPixel(0.3, layout.yMin).x;
  int onLine = 0, besideLine = 0;
  for (int y = layout.top; y <= layout.bottom; ++y) {
    onLine += near(chart.at(x, y), kChartLine) && near(chart.at(x + 1, y), kChartLine);
    besideLine += y > layout.top + 24 && near(chart.at(x + 20, y), kChartLine, 0.2f);
  }
  EXPECT_EQ(onLine, layout.bottom - layout.top + 1);  // no marker or label lies on it
  EXPECT_EQ(besideLine, 0);
  // Its label: right of its top end, drawn in the line's colour.
  const ChartScene scene = chartScene(points, 640, 480, lines);
  const auto label = std::find_if(scene.texts.begin(), scene.texts.end(), [](const ChartText& t) {
    return t.role == ChartTextRole::LineLabel;
  });
  ASSERT_NE(label, scene.texts.end());
  EXPECT_EQ(label->text, "plain pass 0.3 ms");
  EXPECT_GT(label->box.x0, x + 1);
  EXPECT_LT(label->box.y1, layout.top + 3 * layout.textSize);
  int orange = 0;
  for (int y = label->box.y0; y < label->box.y1; ++y)
    for (int xx = label->box.x0; xx < label->box.x1; ++xx)
      orange += near(chart.at(xx, y), kChartLine, 0.05f);
  EXPECT_GT(orange, 30);
  // Without lines there is none of its colour.
  const Image plainless = chartImage(points, 640, 480);
  int none = 0;
  for (int y = 0; y < 480; ++y)
    for (int xx = 0; xx < 640; ++xx) none += near(plainless.at(xx, y), kChartLine, 0.05f);
  EXPECT_EQ(none, 0);
}

TEST(BenchChart, LineNearTheRightEdgeKeepsItsLabelInside) {
  // Times up to 800 ms: an axis to 1000 ms, the line 20 pixels from the plot's right edge.
  const std::vector<ChartLine> lines = {{800.0, "plain pass 800 ms"}};
  const std::vector<ChartPoint> points = {samplePoints()[0], samplePoints()[2]};
  const ChartScene scene = chartScene(points, 640, 480, lines);
  const int x = scene.layout.toPixel(800.0, scene.layout.yMin).x;
  ASSERT_GT(x + 100, scene.layout.right);
  const auto label = std::find_if(scene.texts.begin(), scene.texts.end(), [](const ChartText& t) {
    return t.role == ChartTextRole::LineLabel;
  });
  ASSERT_NE(label, scene.texts.end());
  EXPECT_LT(label->box.x1, x);
  EXPECT_GT(label->box.x0, scene.layout.left);
}

TEST(BenchChart, TextIsTheFontsInkNotBlocks) {
  // Antialiased glyphs: grey edge pixels between the ink and the paper, which the old pixel
  // font (whole pixels of one colour) never had.
  const ChartScene scene = chartScene(samplePoints(), 640, 480);
  const Image chart = renderChart(scene).value();
  const auto title = std::find_if(scene.texts.begin(), scene.texts.end(), [](const ChartText& t) {
    return t.role == ChartTextRole::Title;
  });
  ASSERT_NE(title, scene.texts.end());
  std::set<int> levels;
  for (int y = title->box.y0; y < title->box.y1; ++y)
    for (int x = title->box.x0; x < title->box.x1; ++x)
      levels.insert(static_cast<int>(linearToSrgb(chart.at(x, y).g) * 20.0f));
  EXPECT_GE(levels.size(), 8u);
  // Every text's ink lies inside its box: drawn alone, nothing outside the boxes is touched.
  ChartScene textsOnly = scene;
  for (auto* segments :
       {&textsOnly.grid, &textsOnly.lines, &textsOnly.front, &textsOnly.axes, &textsOnly.leaders})
    segments->clear();
  textsOnly.markers.clear();
  const Image texts = renderChart(textsOnly).value();
  int outside = 0, inside = 0;
  for (int y = 0; y < texts.height(); ++y)
    for (int x = 0; x < texts.width(); ++x) {
      if (near(texts.at(x, y), kChartBackground)) continue;
      const ImageRect pixel{x, y, x + 1, y + 1};
      const bool inBox = std::any_of(scene.texts.begin(), scene.texts.end(),
                                     [&](const ChartText& t) { return t.box.overlaps(pixel); });
      ++(inBox ? inside : outside);
    }
  EXPECT_EQ(outside, 0);
  EXPECT_GT(inside, 500);
}

TEST(BenchChartLabels, CrowdedChartHasNoOverlappingLabels) {
  const std::vector<ChartPoint> points = crowdedPoints();
  const std::vector<ChartLine> lines = {{35.0, "plain pass 35 ms"},
                                        {38.0, "plain pass 640x480 38 ms"}};
  for (const auto& [w, h] : {std::pair{960, 720}, std::pair{640, 480}, std::pair{400, 300}}) {
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    const ChartScene scene = chartScene(points, w, h, lines);
    expectNoOverlaps(scene);
    // Each plotted point is named by at most one number label, and the pairs on one pixel by
    // one label together.
    std::map<int, int> named;
    for (const ChartText& t : scene.texts)
      if (t.role == ChartTextRole::PointNumber)
        for (int p : t.points) ++named[p];
    for (const auto& [p, n] : named) EXPECT_EQ(n, 1) << "point " << p + 1;
    if (w == 960) {
      // At the default size every point's number finds a place, some on leader lines.
      EXPECT_EQ(named.size(), points.size() - 1);  // all but the unplotted one
      EXPECT_FALSE(scene.leaders.empty());
      EXPECT_TRUE(std::any_of(scene.texts.begin(), scene.texts.end(),
                              [](const ChartText& t) { return t.text == "33,34"; }));
      EXPECT_EQ(
          std::count_if(scene.texts.begin(), scene.texts.end(),
                        [](const ChartText& t) { return t.role == ChartTextRole::LineLabel; }),
          2);
    }
  }
}

TEST(BenchChartLabels, LeaderLinesJoinAMarkerToItsNumber) {
  const ChartScene scene = chartScene(crowdedPoints(), 960, 720);
  ASSERT_FALSE(scene.leaders.empty());
  for (const ChartSegment& leader : scene.leaders) {
    // One end on a marker's ring, the other at a number's box.
    const bool fromMarker =
        std::any_of(scene.markers.begin(), scene.markers.end(), [&](const ChartMarker& m) {
          return !m.legend && std::abs(m.at.x - leader.a.x) <= kChartMarkerReach + 1 &&
                 std::abs(m.at.y - leader.a.y) <= kChartMarkerReach + 1;
        });
    const bool toNumber =
        std::any_of(scene.texts.begin(), scene.texts.end(), [&](const ChartText& t) {
          return t.role == ChartTextRole::PointNumber &&
                 t.box.grown(2).overlaps({leader.b.x, leader.b.y, leader.b.x + 1, leader.b.y + 1});
        });
    EXPECT_TRUE(fromMarker && toNumber);
  }
}

TEST(BenchChartLabels, LegendCutsLongEntriesAndCountsTheRest) {
  std::vector<ChartPoint> points;
  for (int i = 0; i < 100; ++i)
    points.push_back({1.0 + i, 20.0 + 0.1 * i,
                      "method=reflection-tracing curved=view-dependent culling=on map-size=512 "
                      "gloss=filtered gloss-filter=mip env-size=256 trace-samples=8 #" +
                          std::to_string(i),
                      PointStyle::Renderer, false});
  const ChartScene scene = chartScene(points, 640, 480);
  expectNoOverlaps(scene);
  int entries = 0;
  std::string more;
  for (const ChartText& t : scene.texts) {
    if (t.role != ChartTextRole::Legend) continue;
    if (t.points.empty()) {
      more = t.text;
      continue;
    }
    ++entries;
    EXPECT_EQ(t.text.substr(t.text.size() - 3), "...") << t.text;  // cut
  }
  ASSERT_FALSE(more.empty());
  EXPECT_EQ(more, "+" + std::to_string(100 - entries) + " more");
  EXPECT_LT(scene.layout.bottom - scene.layout.top, 480);
  EXPECT_GT(scene.layout.bottom - scene.layout.top, 480 / 4);  // the legend takes half at most
}

TEST(BenchChartSvg, ParsesWithOneMarkerPerPointTheLabelsAndTheAxes) {
  std::vector<ChartPoint> points = samplePoints();
  points.push_back(
      {NAN, 10.0, "failed <run> & \"quoted\" 'it' \x01 \xff", PointStyle::Renderer, false});
  const std::vector<ChartLine> lines = {{0.3, "plain pass 0.3 ms"}};
  const ChartScene scene = chartScene(points, 800, 600, lines);
  const std::string svg = chartSvg(scene);
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(svg.data(), svg.size());
  ASSERT_TRUE(parsed) << parsed.description() << " at " << parsed.offset;
  const pugi::xml_node root = doc.child("svg");
  ASSERT_TRUE(root);
  EXPECT_STREQ(root.attribute("xmlns").value(), "http://www.w3.org/2000/svg");
  EXPECT_EQ(root.attribute("width").as_int(), 800);
  EXPECT_EQ(root.attribute("height").as_int(), 600);

  // One plotted marker per plottable configuration, numbered as on the PNG; one legend marker each.
  std::set<int> plotted, legend;
  for (const pugi::xpath_node& n : doc.select_nodes("//g[@class='marker']"))
    plotted.insert(n.node().attribute("data-point").as_int());
  for (const pugi::xpath_node& n : doc.select_nodes("//g[@class='legend-marker']"))
    legend.insert(n.node().attribute("data-point").as_int());
  EXPECT_EQ(plotted, (std::set<int>{1, 2, 3, 4}));
  EXPECT_EQ(legend, (std::set<int>{1, 2, 3, 4, 5}));
  EXPECT_EQ(doc.select_nodes("//g[@class='marker']").size(), 4u);

  // The texts: every one of the scene's, with its role, text unescaped back to what was given.
  std::multiset<std::string> texts;
  for (const pugi::xpath_node& n : doc.select_nodes("//text")) texts.insert(n.node().child_value());
  EXPECT_EQ(texts.size(), scene.texts.size());
  EXPECT_EQ(texts.count("PSNR (dB)"), 1u);
  EXPECT_EQ(texts.count("median frame time (ms, log scale)"), 1u);
  EXPECT_EQ(texts.count("plain pass 0.3 ms"), 1u);
  std::multiset<std::string> numbers;
  for (const pugi::xpath_node& n : doc.select_nodes("//text[@class='point-number']"))
    numbers.insert(n.node().child_value());
  EXPECT_EQ(numbers, (std::multiset<std::string>{"1", "2", "3", "4"}));
  EXPECT_EQ(texts.count("3  accurate"), 1u);
  const auto escaped = std::find_if(texts.begin(), texts.end(), [](const std::string& t) {
    return t.rfind("5  failed <run> & \"quoted\" 'it' ", 0) == 0;
  });
  ASSERT_NE(escaped, texts.end());
  EXPECT_EQ(escaped->find('\x01'), std::string::npos);  // control character replaced
  EXPECT_EQ(escaped->find('\xff'), std::string::npos);  // invalid UTF-8 replaced
  EXPECT_GE(doc.select_nodes("//text[@class='tick']").size(), 6u);
  EXPECT_EQ(doc.select_nodes("//text[@class='title']").size(), 1u);

  // The axes: a vertical and a horizontal line meeting at the plot's bottom-left corner.
  const pugi::xpath_node_set axes = doc.select_nodes("//g[@class='axes']/line");
  ASSERT_EQ(axes.size(), 2u);
  const double x0 = scene.layout.left + 0.5, y0 = scene.layout.bottom + 0.5;
  EXPECT_DOUBLE_EQ(axes[0].node().attribute("x2").as_double(), x0);
  EXPECT_DOUBLE_EQ(axes[0].node().attribute("y2").as_double(), y0);
  EXPECT_DOUBLE_EQ(axes[1].node().attribute("x1").as_double(), x0);
  EXPECT_DOUBLE_EQ(axes[1].node().attribute("y1").as_double(), y0);
  EXPECT_EQ(doc.select_nodes("//g[@class='lines']/line").size(), 1u);
  EXPECT_GE(doc.select_nodes("//g[@class='front']/line").size(), 2u);
}

TEST(BenchChart, MissingFontIsAnError) {
  auto chart = drawChart(samplePoints(), "t", 640, 480, {}, "/nonexistent/DejaVuSans.ttf");
  ASSERT_FALSE(chart);
  EXPECT_NE(chart.error().message.find("/nonexistent/DejaVuSans.ttf"), std::string::npos);
}

TEST(BenchChart, EmptyAndUnplottablePointsDoNotCrash) {
  EXPECT_EQ(chartImage({}, 300, 200).width(), 300);
  const Image chart = chartImage({{0.0, NAN, "bad", PointStyle::Renderer, false}}, 300, 200);
  EXPECT_EQ(chart.height(), 200);
  expectNoOverlaps(chartScene({{0.0, NAN, "bad", PointStyle::Renderer, false}}, 200, 150));
}

}  // namespace
}  // namespace specula::bench
