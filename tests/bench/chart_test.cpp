// The error-against-time chart (core/bench/chart.h), checked on pixels.
#include <gtest/gtest.h>

#include "core/bench/chart.h"

namespace specula::bench {
namespace {

bool near(const glm::vec4& a, const glm::vec4& b) { return glm::all(glm::lessThan(glm::abs(a - b), glm::vec4(1e-4f))); }

std::vector<ChartPoint> samplePoints() {
  return {{2.0, 25.0, "fast", PointStyle::Renderer, true},
          {20.0, 22.0, "slow and worse", PointStyle::Baseline, false},
          {50.0, 35.0, "accurate", PointStyle::Renderer, true},
          {900.0, 45.0, "reference", PointStyle::Reference, true}};
}

TEST(BenchChart, SizeAndBackground) {
  const Image chart = drawChart(samplePoints(), "t", 640, 480);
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
}

TEST(BenchChart, MarkersInTheirColoursWhereTheLayoutPutsThem) {
  const std::vector<ChartPoint> points = samplePoints();
  const Image chart = drawChart(points, "t", 640, 480);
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
  EXPECT_TRUE(near(chart.at(a.x + 7, a.y + 1), kChartFront) || near(chart.at(a.x, a.y + 7), kChartFront));
}

TEST(BenchChart, LinesAreVerticalInTheirColourAtTheirTime) {
  const std::vector<ChartPoint> points = samplePoints();
  // 0.3 ms: faster than every point, so the time axis must stretch to hold it.
  const std::vector<ChartLine> lines = {{0.3, "plain pass 0.3 ms"}};
  const Image chart = drawChart(points, "t", 640, 480, lines);
  const ChartLayout layout = chartLayout(points, 640, 480, lines);
  EXPECT_LE(layout.logMin, std::log10(0.3));
  EXPECT_GT(chartLayout(points, 640, 480).logMin, std::log10(0.3));
  const int x = layout.toPixel(0.3, layout.yMin).x;
  int onLine = 0, besideLine = 0;
  for (int y = layout.top; y <= layout.bottom; ++y) {
    onLine += near(chart.at(x, y), kChartLine) && near(chart.at(x + 1, y), kChartLine);
    besideLine += y > layout.top + 20 && near(chart.at(x + 20, y), kChartLine);
  }
  EXPECT_EQ(onLine, layout.bottom - layout.top + 1);  // no marker lies on it
  EXPECT_EQ(besideLine, 0);
  // Its label: ink of the line's colour right of its top end.
  int label = 0;
  for (int y = layout.top; y < layout.top + 16; ++y)
    for (int xx = x + 4; xx < x + 160; ++xx) label += near(chart.at(xx, y), kChartLine);
  EXPECT_GT(label, 50);
  // Without lines there is none of its colour.
  const Image plainless = drawChart(points, "t", 640, 480);
  int none = 0;
  for (int y = 0; y < 480; ++y)
    for (int xx = 0; xx < 640; ++xx) none += near(plainless.at(xx, y), kChartLine);
  EXPECT_EQ(none, 0);
}

TEST(BenchChart, LineNearTheRightEdgeKeepsItsLabelInside) {
  // Times up to 800 ms: an axis to 1000 ms, the line 20 pixels from the plot's right edge.
  const std::vector<ChartLine> lines = {{800.0, "plain pass 800 ms"}};
  const std::vector<ChartPoint> points = {samplePoints()[0], samplePoints()[2]};
  const Image chart = drawChart(points, "t", 640, 480, lines);
  const ChartLayout layout = chartLayout(points, 640, 480, lines);
  const int x = layout.toPixel(800.0, layout.yMin).x;
  ASSERT_GT(x + 6 + 17 * 8, layout.right);
  int left = 0, right = 0;
  for (int y = layout.top; y < layout.top + 16; ++y)
    for (int xx = 0; xx < 640; ++xx)
      if (near(chart.at(xx, y), kChartLine) && (xx < x || xx > x + 1)) ++(xx < x ? left : right);
  EXPECT_GT(left, 50);
  EXPECT_EQ(right, 0);
}

TEST(BenchChart, TextDrawsInk) {
  Image image(40, 12, kChartBackground);
  const int width = drawText(image, 1, 1, "A1", glm::vec4(0, 0, 0, 1), 2);
  EXPECT_EQ(width, 16);
  int ink = 0;
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 40; ++x) ink += image.at(x, y).r < 0.5f;
  // 'A' has 10 inked cells and '1' 8 of the 15; each cell is 2x2 pixels.
  EXPECT_EQ(ink, (10 + 8) * 4);
}

TEST(BenchChart, EmptyAndUnplottablePointsDoNotCrash) {
  EXPECT_EQ(drawChart({}, "empty", 300, 200).width(), 300);
  const Image chart = drawChart({{0.0, NAN, "bad", PointStyle::Renderer, false}}, "bad", 300, 200);
  EXPECT_EQ(chart.height(), 200);
}

}  // namespace
}  // namespace specula::bench
