// The error-against-time chart of `specula bench` and of the viewer's bench panel: x = median
// frame time in ms on a log scale, y = reflective-pixel PSNR in dB, one marker per
// configuration, the Pareto front joined by a line, vertical lines at given times (the plain
// pass), a numbered legend. Laid out once (layoutChart: every shape and label in pixels, no two
// labels overlapping), then drawn into an Image (drawChart) or written as SVG (chartSvg). Text is
// a TrueType font drawn by core/image/text.h. No GL.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "core/base/font_path.h"
#include "core/base/result.h"
#include "core/image/image.h"
#include "core/image/text.h"

namespace specula::bench {

enum class PointStyle { Renderer, Baseline, Reference };

struct ChartPoint {
  double timeMs = 0.0;  // > 0
  double psnr = 0.0;    // dB
  std::string label;    // legend text (UTF-8)
  PointStyle style = PointStyle::Renderer;
  bool pareto = false;
};

// A vertical line across the plot at a time, e.g. the plain pass's median frame time.
struct ChartLine {
  double timeMs = 0.0;  // > 0; lines with a non-finite or non-positive time are not drawn
  std::string label;    // drawn beside the line's top end
};

// Where data coordinates land on the image, for drawing and for tests.
struct ChartLayout {
  int width = 0, height = 0;
  int left = 0, right = 0, top = 0, bottom = 0;  // the plot area in pixels (inclusive)
  double logMin = 0.0, logMax = 1.0;             // log10 of the x range
  double yMin = 0.0, yMax = 1.0;                 // dB
  int textSize = 12;                             // pixels per em of ticks, labels and legend
  glm::ivec2 toPixel(double timeMs, double psnr) const;
};

// The plot area and ranges for `points` and `lines` on a width x height image (legend below the
// plot): the time axis covers both. Needs no font: sizes follow from the image's.
ChartLayout chartLayout(const std::vector<ChartPoint>& points, int width, int height,
                        const std::vector<ChartLine>& lines = {});

// Colours (linear RGB, as Image holds them), exposed for tests.
glm::vec4 chartColor(PointStyle style);
inline const glm::vec4 kChartBackground{1.0f, 1.0f, 1.0f, 1.0f};
inline const glm::vec4 kChartFront{0.85f, 0.1f, 0.1f, 1.0f};
inline const glm::vec4 kChartLine{0.9f, 0.3f, 0.0f, 1.0f};  // ChartLine (orange), 2 pixels wide

// What a piece of text is for; the SVG names it as the text's class.
enum class ChartTextRole { Title, AxisTitle, Tick, LineLabel, PointNumber, Legend };
const char* chartTextRoleName(ChartTextRole role);  // "title", "axis-title", "tick", ...

struct ChartText {
  ChartTextRole role = ChartTextRole::Tick;
  std::string text;         // UTF-8; the PNG draws what is not ASCII as '?', the SVG keeps it
  int x = 0, baseline = 0;  // the pen
  int size = 12;            // pixels per em
  glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
  ImageRect box;            // where its ink lies (TextFace::measure moved to the pen)
  std::vector<int> points;  // PointNumber and Legend: the indices into the points it names
};

struct ChartSegment {
  glm::ivec2 a{0}, b{0};
  glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
  int thickness = 1;  // pixels, a square brush
};

struct ChartMarker {
  int point = 0;  // index into the points
  glm::ivec2 at{0};
  PointStyle style = PointStyle::Renderer;
  bool pareto = false;  // ringed in kChartFront
  bool legend = false;  // the legend's copy, not a data point
};

// Every shape and label of a chart, in pixels, in drawing order within each list.
struct ChartScene {
  ChartLayout layout;
  std::string title;
  std::string fontPath;
  std::vector<ChartSegment> grid;   // the ticks' grid lines, under everything
  std::vector<ChartSegment> lines;  // the ChartLines
  std::vector<ChartSegment> front;  // the Pareto staircase
  std::vector<ChartSegment> axes;
  std::vector<ChartMarker> markers;   // plotted points, then the legend's
  std::vector<ChartSegment> leaders;  // over the markers: from a marker's centre to its number
  std::vector<ChartText> texts;       // no two boxes overlap
};

// The radius in pixels of a marker's ring, so of the square a marker covers around `at`.
inline constexpr int kChartMarkerReach = 8;

// Lays the chart out. Points with a non-finite or non-positive time, or non-finite PSNR, are
// listed in the legend but not plotted. Each plotted point is numbered on the first free place
// nearest its marker: beside it, else further out with a leader line to it. Points whose
// markers cover each other (centres at most 4 pixels apart) share one number ("3,7", runs of
// three or more as "10-15"); a number that finds no free place is left to the legend. Tick
// labels that would touch another are left out; legend entries are cut with "..." to their
// column, and those that do not fit (the legend leaves the plot at least 45% of the height) are
// counted as "+N more". Fails only when the font cannot be opened.
Result<ChartScene> layoutChart(const std::vector<ChartPoint>& points, const std::string& title,
                               int width = 960, int height = 720,
                               const std::vector<ChartLine>& lines = {},
                               const std::string& fontPath = defaultFontPath());

// The scene drawn into an image of its size (antialiased text, square-pixel shapes).
Result<Image> renderChart(const ChartScene& scene);

// layoutChart then renderChart.
Result<Image> drawChart(const std::vector<ChartPoint>& points, const std::string& title,
                        int width = 960, int height = 720, const std::vector<ChartLine>& lines = {},
                        const std::string& fontPath = defaultFontPath());

// The scene as a standalone SVG 1.1 document (UTF-8, text escaped): the same shapes and labels
// at the same pixel coordinates, text in DejaVu Sans (or the viewer's sans-serif). Markers are
// <g class="marker" data-point="N"> (N counted from 1, as the labels), the legend's
// <g class="legend-marker" ...>, texts <text class="ROLE">.
std::string chartSvg(const ChartScene& scene);

}  // namespace specula::bench
