// The error-against-time chart of `specula bench`, drawn into an Image (no GL, no font files):
// x = median frame time in ms on a log scale, y = reflective-pixel PSNR in dB, one marker per
// configuration, the Pareto front joined by a line, a numbered legend, and vertical lines at
// given times (the plain pass, the floor of every configuration), labelled. Text uses a
// built-in 3x5 pixel font, scaled.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/image/image.h"

namespace specula::bench {

enum class PointStyle { Renderer, Baseline, Reference };

struct ChartPoint {
  double timeMs = 0.0;  // > 0
  double psnr = 0.0;    // dB
  std::string label;    // legend text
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
  glm::ivec2 toPixel(double timeMs, double psnr) const;
};

// The plot area and ranges for `points` and `lines` on a width x height image (legend below the
// plot): the time axis covers both.
ChartLayout chartLayout(const std::vector<ChartPoint>& points, int width, int height,
                        const std::vector<ChartLine>& lines = {});

// Colours, exposed for tests.
glm::vec4 chartColor(PointStyle style);
inline const glm::vec4 kChartBackground{1.0f, 1.0f, 1.0f, 1.0f};
inline const glm::vec4 kChartFront{0.85f, 0.1f, 0.1f, 1.0f};
inline const glm::vec4 kChartLine{0.9f, 0.3f, 0.0f, 1.0f};  // ChartLine (orange), 2 pixels wide

// Draws the chart. Points with a non-finite or non-positive time, or non-finite PSNR, are
// listed in the legend but not plotted. `lines` are drawn from the plot's top to its bottom
// (x = layout.toPixel(timeMs, ...).x and the pixel right of it) under the markers.
Image drawChart(const std::vector<ChartPoint>& points, const std::string& title, int width = 960,
                int height = 720, const std::vector<ChartLine>& lines = {});

// Text in the built-in font at (x, y) = top-left, `scale` pixels per font pixel; returns the
// width drawn. Unknown characters draw as a box; lowercase draws as uppercase.
int drawText(Image& image, int x, int y, const std::string& text, const glm::vec4& color, int scale = 2);

}  // namespace specula::bench
