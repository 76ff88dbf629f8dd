// The error-against-time chart (see chart.h).
#include "core/bench/chart.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <utility>

namespace specula::bench {
namespace {

// 3x5 glyphs, rows top to bottom, '#' = ink.
struct Glyph3x5 {
  char c;
  const char* rows[5];
};

constexpr Glyph3x5 kFont[] = {
    {'0', {"###", "#.#", "#.#", "#.#", "###"}}, {'1', {".#.", "##.", ".#.", ".#.", "###"}},
    {'2', {"###", "..#", "###", "#..", "###"}}, {'3', {"###", "..#", ".##", "..#", "###"}},
    {'4', {"#.#", "#.#", "###", "..#", "..#"}}, {'5', {"###", "#..", "###", "..#", "###"}},
    {'6', {"###", "#..", "###", "#.#", "###"}}, {'7', {"###", "..#", ".#.", ".#.", ".#."}},
    {'8', {"###", "#.#", "###", "#.#", "###"}}, {'9', {"###", "#.#", "###", "..#", "###"}},
    {'A', {".#.", "#.#", "###", "#.#", "#.#"}}, {'B', {"##.", "#.#", "##.", "#.#", "##."}},
    {'C', {".##", "#..", "#..", "#..", ".##"}}, {'D', {"##.", "#.#", "#.#", "#.#", "##."}},
    {'E', {"###", "#..", "##.", "#..", "###"}}, {'F', {"###", "#..", "##.", "#..", "#.."}},
    {'G', {".##", "#..", "#.#", "#.#", ".##"}}, {'H', {"#.#", "#.#", "###", "#.#", "#.#"}},
    {'I', {"###", ".#.", ".#.", ".#.", "###"}}, {'J', {"..#", "..#", "..#", "#.#", ".#."}},
    {'K', {"#.#", "#.#", "##.", "#.#", "#.#"}}, {'L', {"#..", "#..", "#..", "#..", "###"}},
    {'M', {"#.#", "###", "###", "#.#", "#.#"}}, {'N', {"##.", "#.#", "#.#", "#.#", "#.#"}},
    {'O', {".#.", "#.#", "#.#", "#.#", ".#."}}, {'P', {"##.", "#.#", "##.", "#..", "#.."}},
    {'Q', {".#.", "#.#", "#.#", "##.", ".##"}}, {'R', {"##.", "#.#", "##.", "#.#", "#.#"}},
    {'S', {".##", "#..", ".#.", "..#", "##."}}, {'T', {"###", ".#.", ".#.", ".#.", ".#."}},
    {'U', {"#.#", "#.#", "#.#", "#.#", "###"}}, {'V', {"#.#", "#.#", "#.#", "#.#", ".#."}},
    {'W', {"#.#", "#.#", "###", "###", "#.#"}}, {'X', {"#.#", "#.#", ".#.", "#.#", "#.#"}},
    {'Y', {"#.#", "#.#", ".#.", ".#.", ".#."}}, {'Z', {"###", "..#", ".#.", "#..", "###"}},
    {' ', {"...", "...", "...", "...", "..."}}, {'.', {"...", "...", "...", "...", ".#."}},
    {',', {"...", "...", "...", ".#.", "#.."}}, {'-', {"...", "...", "###", "...", "..."}},
    {'+', {"...", ".#.", "###", ".#.", "..."}}, {'=', {"...", "###", "...", "###", "..."}},
    {':', {"...", ".#.", "...", ".#.", "..."}}, {'/', {"..#", "..#", ".#.", "#..", "#.."}},
    {'(', {".#.", "#..", "#..", "#..", ".#."}}, {')', {".#.", "..#", "..#", "..#", ".#."}},
    {'_', {"...", "...", "...", "...", "###"}}, {'%', {"#.#", "..#", ".#.", "#..", "#.#"}},
    {'[', {"##.", "#..", "#..", "#..", "##."}}, {']', {".##", "..#", "..#", "..#", ".##"}},
    {'x', {"...", "#.#", ".#.", "#.#", "..."}}, {'^', {".#.", "#.#", "...", "...", "..."}},
    {'*', {"...", "#.#", ".#.", "#.#", "..."}}, {'>', {"#..", ".#.", "..#", ".#.", "#.."}},
    {'<', {"..#", ".#.", "#..", ".#.", "..#"}}, {'#', {"#.#", "###", "#.#", "###", "#.#"}},
};

const Glyph3x5* findGlyph(char c) {
  for (const Glyph3x5& g : kFont)
    if (g.c == c) return &g;
  if (c != 'x') {
    const char upper = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    for (const Glyph3x5& g : kFont)
      if (g.c == upper) return &g;
  }
  return nullptr;
}

void plot(Image& image, int x, int y, const glm::vec4& color) {
  if (x >= 0 && y >= 0 && x < image.width() && y < image.height()) image.at(x, y) = color;
}

void fillRect(Image& image, int x0, int y0, int x1, int y1, const glm::vec4& color) {
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) plot(image, x, y, color);
}

// Bresenham, `thickness` pixels square brush.
void drawLine(Image& image, glm::ivec2 a, glm::ivec2 b, const glm::vec4& color, int thickness = 1) {
  const int dx = std::abs(b.x - a.x), dy = -std::abs(b.y - a.y);
  const int sx = a.x < b.x ? 1 : -1, sy = a.y < b.y ? 1 : -1;
  int err = dx + dy;
  const int lo = -(thickness - 1) / 2, hi = thickness / 2;
  while (true) {
    fillRect(image, a.x + lo, a.y + lo, a.x + hi, a.y + hi, color);
    if (a == b) break;
    const int e2 = 2 * err;
    if (e2 >= dy) { err += dy; a.x += sx; }
    if (e2 <= dx) { err += dx; a.y += sy; }
  }
}

// Markers: a filled square (renderer), a diamond (baselines), a triangle (reference).
void drawMarker(Image& image, glm::ivec2 p, PointStyle style, bool pareto) {
  const glm::vec4 color = chartColor(style);
  const int r = 5;
  if (pareto) {  // a ring in the front's colour around the marker
    for (int y = -r - 3; y <= r + 3; ++y)
      for (int x = -r - 3; x <= r + 3; ++x) {
        const int d2 = x * x + y * y;
        if (d2 <= (r + 3) * (r + 3) && d2 >= (r + 1) * (r + 1)) plot(image, p.x + x, p.y + y, kChartFront);
      }
  }
  for (int y = -r; y <= r; ++y)
    for (int x = -r; x <= r; ++x) {
      bool inside = true;
      if (style == PointStyle::Baseline) inside = std::abs(x) + std::abs(y) <= r;
      if (style == PointStyle::Reference) inside = 2 * std::abs(x) <= y + r;
      if (inside) plot(image, p.x + x, p.y + y, color);
    }
}

std::string formatTick(double value) {
  char buffer[32];
  if (value >= 100 || value == std::floor(value)) std::snprintf(buffer, sizeof buffer, "%.0f", value);
  else if (value >= 1) std::snprintf(buffer, sizeof buffer, "%.1f", value);
  else std::snprintf(buffer, sizeof buffer, "%.2g", value);
  return buffer;
}

bool plottable(const ChartPoint& p) {
  return std::isfinite(p.timeMs) && p.timeMs > 0 && std::isfinite(p.psnr);
}

bool plottable(const ChartLine& line) { return std::isfinite(line.timeMs) && line.timeMs > 0; }

constexpr int kLegendLine = 14;  // pixels per legend line (scale 2 font: 10 px + spacing)

int legendColumns(int width) { return width >= 720 ? 2 : 1; }

}  // namespace

glm::vec4 chartColor(PointStyle style) {
  switch (style) {
    case PointStyle::Renderer: return {0.1f, 0.3f, 0.85f, 1.0f};
    case PointStyle::Baseline: return {0.1f, 0.6f, 0.2f, 1.0f};
    case PointStyle::Reference: return {0.0f, 0.0f, 0.0f, 1.0f};
  }
  return {0.5f, 0.5f, 0.5f, 1.0f};
}

glm::ivec2 ChartLayout::toPixel(double timeMs, double psnr) const {
  const double fx = (std::log10(timeMs) - logMin) / (logMax - logMin);
  const double fy = (psnr - yMin) / (yMax - yMin);
  return {left + static_cast<int>(std::lround(fx * (right - left))),
          bottom - static_cast<int>(std::lround(fy * (bottom - top)))};
}

ChartLayout chartLayout(const std::vector<ChartPoint>& points, int width, int height,
                        const std::vector<ChartLine>& lines) {
  ChartLayout layout;
  layout.width = width;
  layout.height = height;
  const int columns = legendColumns(width);
  const int legendRows = static_cast<int>((points.size() + columns - 1) / columns);
  const int legendHeight = std::min(legendRows * kLegendLine + 8, height / 2);
  layout.left = 70;
  layout.right = width - 20;
  layout.top = 40;
  layout.bottom = std::max(layout.top + 20, height - 40 - legendHeight);
  double tMin = INFINITY, tMax = -INFINITY, pMin = INFINITY, pMax = -INFINITY;
  for (const ChartPoint& p : points) {
    if (!plottable(p)) continue;
    tMin = std::min(tMin, p.timeMs);
    tMax = std::max(tMax, p.timeMs);
    pMin = std::min(pMin, p.psnr);
    pMax = std::max(pMax, p.psnr);
  }
  if (!std::isfinite(pMin)) pMin = 0.0, pMax = 50.0;
  for (const ChartLine& line : lines) {
    if (!plottable(line)) continue;
    tMin = std::min(tMin, line.timeMs);
    tMax = std::max(tMax, line.timeMs);
  }
  if (!std::isfinite(tMin)) tMin = 1.0, tMax = 10.0;
  // Whole decades around the data, a little margin on the PSNR axis.
  layout.logMin = std::floor(std::log10(tMin) - 0.05);
  layout.logMax = std::ceil(std::log10(tMax) + 0.05);
  if (layout.logMax <= layout.logMin) layout.logMax = layout.logMin + 1.0;
  const double span = std::max(pMax - pMin, 1.0);
  layout.yMin = std::floor(pMin - 0.08 * span);
  layout.yMax = std::ceil(pMax + 0.08 * span);
  return layout;
}

int drawText(Image& image, int x, int y, const std::string& text, const glm::vec4& color, int scale) {
  int pen = x;
  for (char c : text) {
    const Glyph3x5* g = findGlyph(c);
    for (int row = 0; row < 5; ++row)
      for (int col = 0; col < 3; ++col) {
        const bool ink = g ? g->rows[row][col] == '#' : (row == 0 || row == 4 || col == 0 || col == 2);
        if (ink) fillRect(image, pen + col * scale, y + row * scale, pen + (col + 1) * scale - 1,
                          y + (row + 1) * scale - 1, color);
      }
    pen += 4 * scale;
  }
  return pen - x;
}

Image drawChart(const std::vector<ChartPoint>& points, const std::string& title, int width,
                int height, const std::vector<ChartLine>& lines) {
  Image image(width, height, kChartBackground);
  const ChartLayout L = chartLayout(points, width, height, lines);
  const glm::vec4 ink{0.1f, 0.1f, 0.1f, 1.0f}, grid{0.85f, 0.85f, 0.85f, 1.0f};

  // Grid and ticks: every decade (and 2, 5 within) on x, about 8 steps on y.
  for (double decade = L.logMin; decade <= L.logMax + 1e-9; decade += 1.0) {
    for (double m : {1.0, 2.0, 5.0}) {
      const double t = m * std::pow(10.0, decade);
      if (std::log10(t) > L.logMax + 1e-9) break;
      const int x = L.toPixel(t, L.yMin).x;
      drawLine(image, {x, L.top}, {x, L.bottom}, grid);
      const std::string tick = formatTick(t);
      drawText(image, x - static_cast<int>(tick.size()) * 4, L.bottom + 6, tick, ink);
    }
  }
  const double yStep = std::max(1.0, std::round((L.yMax - L.yMin) / 8.0));
  for (double v = std::ceil(L.yMin / yStep) * yStep; v <= L.yMax + 1e-9; v += yStep) {
    const int y = L.toPixel(std::pow(10.0, L.logMin), v).y;
    drawLine(image, {L.left, y}, {L.right, y}, grid);
    const std::string tick = formatTick(v);
    drawText(image, L.left - 8 - static_cast<int>(tick.size()) * 8, y - 5, tick, ink);
  }
  drawLine(image, {L.left, L.top}, {L.left, L.bottom}, ink);
  drawLine(image, {L.left, L.bottom}, {L.right, L.bottom}, ink);
  drawText(image, L.left, 12, title, ink);
  drawText(image, (L.left + L.right) / 2 - 100, L.bottom + 22, "median frame time ms (log)", ink);
  drawText(image, 4, L.top - 16, "PSNR dB", ink);

  // Vertical lines (the floor), their labels at the top beside them: right of the line, or left
  // where the label would leave the plot. Several are stacked a line apart.
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const ChartLine& line = lines[i];
    if (!plottable(line)) continue;
    const int x = L.toPixel(line.timeMs, L.yMin).x;
    drawLine(image, {x, L.top}, {x, L.bottom}, kChartLine, 2);
    const int textWidth = static_cast<int>(line.label.size()) * 8;
    const int tx = x + 6 + textWidth <= L.right ? x + 6 : x - 5 - textWidth;
    drawText(image, tx, L.top + 4 + static_cast<int>(i) * kLegendLine, line.label, kChartLine);
  }

  // The Pareto front: its points by time, joined as a staircase (each step holds its PSNR
  // until the next faster-but-worse point's time).
  std::vector<const ChartPoint*> front;
  for (const ChartPoint& p : points)
    if (p.pareto && plottable(p)) front.push_back(&p);
  std::sort(front.begin(), front.end(), [](auto a, auto b) { return a->timeMs < b->timeMs; });
  for (std::size_t i = 1; i < front.size(); ++i) {
    const glm::ivec2 a = L.toPixel(front[i - 1]->timeMs, front[i - 1]->psnr);
    const glm::ivec2 b = L.toPixel(front[i]->timeMs, front[i]->psnr);
    drawLine(image, a, {b.x, a.y}, kChartFront, 2);
    drawLine(image, {b.x, a.y}, b, kChartFront, 2);
  }

  // Markers with their legend numbers, then the legend.
  const int columns = legendColumns(width);
  const int columnWidth = (width - 20) / columns;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const ChartPoint& p = points[i];
    const std::string number = std::to_string(i + 1);
    if (plottable(p)) {
      const glm::ivec2 at = L.toPixel(p.timeMs, p.psnr);
      drawMarker(image, at, p.style, p.pareto);
      drawText(image, at.x + 9, at.y - 12, number, ink);
    }
    const int row = static_cast<int>(i) / columns, col = static_cast<int>(i) % columns;
    const int lx = 10 + col * columnWidth, ly = L.bottom + 40 + row * kLegendLine;
    if (ly + 10 > height) continue;
    drawMarker(image, {lx + 5, ly + 5}, p.style, false);
    std::string text = number + " " + p.label + (p.pareto ? " *" : "");
    const std::size_t maxChars = static_cast<std::size_t>((columnWidth - 24) / 8);
    if (text.size() > maxChars) text = text.substr(0, maxChars);
    drawText(image, lx + 16, ly, text, plottable(p) ? ink : grid);
  }
  return image;
}

}  // namespace specula::bench
