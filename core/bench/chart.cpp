// The error-against-time chart (see chart.h).
//
//   sizes        chartLayout: the plot area and the text bands around it
//   placing      LabelPlacer: free places for labels, numbers beside markers or on leaders
//   layout       layoutChart: ticks, lines, front, markers, numbers, legend
//   raster       renderChart: the scene into an Image
//   svg          chartSvg
#include "core/bench/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

#include "core/base/message_text.h"
#include "core/base/utf8.h"

namespace specula::bench {
namespace {

const glm::vec4 kInk{0.02f, 0.02f, 0.02f, 1.0f};  // #272727 on the PNG
const glm::vec4 kGrid{0.85f, 0.85f, 0.85f, 1.0f};
const glm::vec4 kMuted{0.45f, 0.45f, 0.45f, 1.0f};  // unplotted legend entries, leaders
constexpr int kMarkerRadius = 5;                    // a marker's shape, the ring reaches 8
constexpr int kGap = 2;                             // pixels kept free around every label

bool plottable(const ChartPoint& p) {
  return std::isfinite(p.timeMs) && p.timeMs > 0 && std::isfinite(p.psnr);
}

bool plottable(const ChartLine& line) { return std::isfinite(line.timeMs) && line.timeMs > 0; }

std::string formatTick(double value) {
  char buffer[32];
  if (std::fabs(value) >= 100 || value == std::floor(value))
    std::snprintf(buffer, sizeof buffer, "%.0f", value);
  else if (std::fabs(value) >= 1)
    std::snprintf(buffer, sizeof buffer, "%.1f", value);
  else
    std::snprintf(buffer, sizeof buffer, "%.2g", value);
  return buffer;
}

int legendColumns(int width) { return std::clamp(width / 480, 1, 3); }

// ---- sizes ------------------------------------------------------------------------------------

// The bands of text around the plot, from the text size alone (so chartLayout needs no font):
// a size's ascent stays under 1 em and its descent under 0.3 em.
struct Bands {
  int titleSize, titleBaseline, axisTitleBaseline;       // above the plot
  int tickGap, xTitleOffset, legendOffset, legendPitch;  // below it, from layout.bottom
};

Bands bands(int s) {
  Bands b{};
  b.titleSize = s + 3;
  b.titleBaseline = 4 + b.titleSize;
  b.axisTitleBaseline = b.titleBaseline + b.titleSize / 3 + 6 + s;
  b.tickGap = 6;                                   // axis to the x ticks' top
  b.xTitleOffset = b.tickGap + s + s / 3 + 6 + s;  // axis to the x title's baseline
  b.legendOffset = b.xTitleOffset + s / 3 + 10;    // axis to the legend's first line box
  b.legendPitch = s + s / 3 + 4;
  return b;
}

// Pixels per em of the ticks, labels and legend: 13 on the default 960x720, never under 10.
int chartTextSize(int width, int height) {
  const double side = std::min(0.75 * width, static_cast<double>(height));
  return std::clamp(static_cast<int>(std::lround(side / 55.0)), 10, 16);
}

}  // namespace

glm::vec4 chartColor(PointStyle style) {
  switch (style) {
    case PointStyle::Renderer: return {0.1f, 0.3f, 0.85f, 1.0f};
    case PointStyle::Baseline: return {0.1f, 0.6f, 0.2f, 1.0f};
    case PointStyle::Reference: return {0.0f, 0.0f, 0.0f, 1.0f};
  }
  return {0.5f, 0.5f, 0.5f, 1.0f};
}

const char* chartTextRoleName(ChartTextRole role) {
  switch (role) {
    case ChartTextRole::Title: return "title";
    case ChartTextRole::AxisTitle: return "axis-title";
    case ChartTextRole::Tick: return "tick";
    case ChartTextRole::LineLabel: return "line-label";
    case ChartTextRole::PointNumber: return "point-number";
    case ChartTextRole::Legend: return "legend";
  }
  return "text";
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
  layout.textSize = chartTextSize(width, height);
  const int s = layout.textSize;
  const Bands b = bands(s);
  const int columns = legendColumns(width);
  const int legendRows = static_cast<int>((points.size() + columns - 1) / columns);
  layout.left = 3 * s + 14;  // room for "27.5" right-aligned beside the axis
  layout.right = width - 16;
  layout.top = b.axisTitleBaseline + s / 3 + s + 4;
  // The legend takes what it needs, but never the plot's 45% of the height (none at all on
  // the smallest charts).
  const int legendHeight = std::max(
      0, std::min({legendRows * b.legendPitch + 4, height / 2,
                   height - layout.top - b.legendOffset - static_cast<int>(0.45 * height)}));
  layout.bottom = std::max(layout.top + 20, height - legendHeight - b.legendOffset);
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

namespace {

// ---- placing ----------------------------------------------------------------------------------

ImageRect squareAround(glm::ivec2 p, int reach) {
  return {p.x - reach, p.y - reach, p.x + reach + 1, p.y + reach + 1};
}

// Where labels may go: nowhere near a placed label or an obstacle (markers, vertical lines).
class LabelPlacer {
 public:
  explicit LabelPlacer(std::vector<ChartText>& texts) : mTexts(texts) {}

  void addObstacle(const ImageRect& r) { mObstacles.push_back(r); }

  bool isFree(const ImageRect& box) const {
    if (box.empty()) return true;
    const ImageRect around = box.grown(kGap);
    for (const ChartText& t : mTexts)
      if (around.overlaps(t.box)) return false;
    for (const ImageRect& r : mObstacles)
      if (around.overlaps(r)) return false;
    return true;
  }

  // How many obstacles but `own` (its marker) the segment from a to b crosses, or -1 when it
  // crosses a label.
  int pathCost(glm::vec2 a, glm::vec2 b, const ImageRect& own) const {
    const int steps = std::max(1, static_cast<int>(glm::length(b - a) / 2.0f));
    std::vector<bool> crossed(mObstacles.size(), false);
    for (int i = 0; i <= steps; ++i) {
      const glm::vec2 q = glm::mix(a, b, static_cast<float>(i) / static_cast<float>(steps));
      const ImageRect pixel{static_cast<int>(q.x), static_cast<int>(q.y), static_cast<int>(q.x) + 1,
                            static_cast<int>(q.y) + 1};
      for (const ChartText& t : mTexts)
        if (pixel.overlaps(t.box.grown(1))) return -1;
      for (std::size_t k = 0; k < mObstacles.size(); ++k)
        if (pixel.overlaps(mObstacles[k]) && !pixel.overlaps(own)) crossed[k] = true;
    }
    return static_cast<int>(std::count(crossed.begin(), crossed.end(), true));
  }

  // Adds `text` at its pen when its box is free; returns whether it was.
  bool place(ChartText text) {
    if (!isFree(text.box)) return false;
    mTexts.push_back(std::move(text));
    return true;
  }

 private:
  std::vector<ChartText>& mTexts;
  std::vector<ImageRect> mObstacles;
};

ChartText makeText(const TextFace& face, ChartTextRole role, std::string text, int x, int baseline,
                   glm::vec4 color) {
  ChartText t;
  t.role = role;
  t.box = face.measure(text).moved(x, baseline);
  t.text = std::move(text);
  t.x = x;
  t.baseline = baseline;
  t.size = face.pixelSize();
  t.color = color;
  return t;
}

// The longest start of `text` (whole code points) that with "..." fits `maxWidth` pixels (ASCII
// dots: the text code draws ASCII only, core/image/text.h).
std::string fitText(const TextFace& face, const std::string& text, int maxWidth) {
  if (face.measure(text).x1 <= maxWidth) return text;
  std::vector<std::size_t> cuts;  // byte offsets of code point starts
  for (std::size_t pos = 0; pos < text.size();) {
    cuts.push_back(pos);
    decodeUtf8(text, &pos);
  }
  std::size_t lo = 0, hi = cuts.size();  // text[0, cuts[lo]) + "..." fits (lo = 0: just "...")
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    if (face.measure(text.substr(0, cuts[mid]) + "...").x1 <= maxWidth)
      lo = mid;
    else
      hi = mid;
  }
  return text.substr(0, cuts[lo]) + "...";
}

// Label places beside a marker at p reaching `reach`, for a w x h box (its ink box's origin
// `ink`): upper right first (where a reader looks), then around it.
std::vector<glm::ivec2> besidePens(glm::ivec2 p, int reach, const ImageRect& ink) {
  const int w = ink.width(), h = ink.height(), d = reach + kGap + 1;
  const glm::ivec2 tl[] = {{p.x + d, p.y - h},         {p.x + d, p.y - h / 2},
                           {p.x - d - w, p.y - h},     {p.x - d - w, p.y - h / 2},
                           {p.x - w / 2, p.y - d - h}, {p.x - w / 2, p.y + d},
                           {p.x + d, p.y + 1},         {p.x - d - w, p.y + 1}};
  std::vector<glm::ivec2> pens;
  for (glm::ivec2 corner : tl) pens.push_back(corner - glm::ivec2(ink.x0, ink.y0));
  return pens;
}

// The point of `box` nearest to p.
glm::vec2 nearestOn(const ImageRect& box, glm::vec2 p) {
  return {std::clamp(p.x, static_cast<float>(box.x0), static_cast<float>(box.x1 - 1)),
          std::clamp(p.y, static_cast<float>(box.y0), static_cast<float>(box.y1 - 1))};
}

// Places a marker's number: beside it, else on rings further out with a leader line from the
// marker's centre (drawn over the markers, so that it shows whose number it is), the first
// direction tried `outward` (radians, counter-clockwise from +x on the page). On each ring the
// leader that crosses the fewest other markers wins (in a cluster every way out crosses some);
// none crosses a label. Returns false when no place in the plot is free.
bool placeNumber(LabelPlacer& placer, ChartText text, glm::ivec2 p, int reach, float outward,
                 const ImageRect& plot, std::vector<ChartSegment>& leaders) {
  const ImageRect ink = text.box.moved(-text.x, -text.baseline);
  const ImageRect own = squareAround(p, reach);
  const auto inside = [&](const ImageRect& b) {
    return b.x0 >= plot.x0 && b.y0 >= plot.y0 && b.x1 <= plot.x1 && b.y1 <= plot.y1;
  };
  const auto at = [&](glm::ivec2 pen) {
    ChartText t = text;
    t.x = pen.x;
    t.baseline = pen.y;
    t.box = ink.moved(pen.x, pen.y);
    return t;
  };
  for (glm::ivec2 pen : besidePens(p, reach, ink)) {
    ChartText t = at(pen);
    if (inside(t.box) && placer.place(t)) return true;
  }
  constexpr int kRings = 16, kDirections = 24;
  for (int ring = 1; ring <= kRings; ++ring) {
    const float distance = static_cast<float>(reach + kGap + ring * (ink.height() + 3));
    int bestCost = -1;
    ChartText best;
    glm::vec2 bestEnd(0.0f);
    for (int k = 0; k < kDirections; ++k) {
      // From `outward`, alternate sides; on equal costs the first tried wins.
      const int step = (k + 1) / 2 * (k % 2 == 0 ? 1 : -1);
      const float angle = outward + static_cast<float>(step) * 6.283185f / kDirections;
      const glm::vec2 dir(std::cos(angle), -std::sin(angle));
      const glm::vec2 centre = glm::vec2(p) + distance * dir;
      const glm::ivec2 pen(
          static_cast<int>(std::lround(centre.x - 0.5f * static_cast<float>(ink.x0 + ink.x1))),
          static_cast<int>(std::lround(centre.y - 0.5f * static_cast<float>(ink.y0 + ink.y1))));
      ChartText t = at(pen);
      if (!inside(t.box) || !placer.isFree(t.box)) continue;
      const glm::vec2 end = nearestOn(t.box.grown(1), glm::vec2(p));
      const int cost =
          placer.pathCost(glm::vec2(p) + static_cast<float>(reach + 1) * dir, end, own);
      if (cost < 0 || (bestCost >= 0 && cost >= bestCost)) continue;
      bestCost = cost;
      best = std::move(t);
      bestEnd = end;
      if (cost == 0) break;
    }
    if (bestCost < 0) continue;
    placer.place(std::move(best));
    leaders.push_back({p, glm::ivec2(glm::round(bestEnd)), kMuted, 1});
    return true;
  }
  return false;
}

// ---- layout -----------------------------------------------------------------------------------

// The faces a scene uses, by size, opened once.
class Faces {
 public:
  explicit Faces(std::string path) : mPath(std::move(path)) {}
  Result<const TextFace*> at(int size) {
    auto found = mFaces.find(size);
    if (found == mFaces.end()) {
      auto face = TextFace::open(mPath, size);
      if (!face) return face.error();
      found = mFaces.emplace(size, std::move(face).value()).first;
    }
    return &found->second;
  }

 private:
  std::string mPath;
  std::map<int, TextFace> mFaces;
};

void layoutTicks(ChartScene& scene, LabelPlacer& placer, const TextFace& face) {
  const ChartLayout& L = scene.layout;
  // x: every decade and 2 and 5 within; the decades' labels first, the others where they fit.
  std::vector<std::pair<double, bool>> ticks;  // time, decade
  for (double decade = L.logMin; decade <= L.logMax + 1e-9; decade += 1.0)
    for (double m : {1.0, 2.0, 5.0}) {
      const double t = m * std::pow(10.0, decade);
      if (std::log10(t) <= L.logMax + 1e-9) ticks.push_back({t, m == 1.0});
    }
  for (const auto& [t, decade] : ticks) {
    const int x = L.toPixel(t, L.yMin).x;
    scene.grid.push_back({{x, L.top}, {x, L.bottom}, kGrid, 1});
  }
  const int tickBaseline = L.bottom + bands(L.textSize).tickGap + face.ascent();
  for (bool decades : {true, false})
    for (const auto& [t, decade] : ticks) {
      if (decade != decades) continue;
      const std::string label = formatTick(t);
      const ImageRect ink = face.measure(label);
      const int x = L.toPixel(t, L.yMin).x;
      const int pen = std::clamp(x - (ink.x0 + ink.x1) / 2, 1 - ink.x0, L.width - 1 - ink.x1);
      placer.place(makeText(face, ChartTextRole::Tick, label, pen, tickBaseline, kInk));
    }
  // y: the smallest 1-2-5 step whose labels stand two lines apart.
  const double pixelsPerDb = (L.bottom - L.top) / (L.yMax - L.yMin);
  double step = 1.0;
  for (double candidate : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0}) {
    step = candidate;
    if (candidate * pixelsPerDb >= 2.0 * L.textSize) break;
  }
  const int digitHalf = -face.measure("0").y0 / 2;
  for (double v = std::ceil(L.yMin / step) * step; v <= L.yMax + 1e-9; v += step) {
    const int y = L.toPixel(std::pow(10.0, L.logMin), v).y;
    scene.grid.push_back({{L.left, y}, {L.right, y}, kGrid, 1});
    const std::string label = formatTick(v);
    placer.place(makeText(face, ChartTextRole::Tick, label, L.left - 6 - face.measure(label).x1,
                          y + digitHalf, kInk));
  }
}

// The vertical lines and their labels at the top, right of the line or left where the label
// would leave the plot, further down where another label is in the way.
void layoutLines(ChartScene& scene, LabelPlacer& placer, const TextFace& face,
                 const std::vector<ChartLine>& lines) {
  const ChartLayout& L = scene.layout;
  const int pitch = face.ascent() + face.descent() + kGap + 1;
  for (const ChartLine& line : lines) {
    if (!plottable(line)) continue;
    const int x = L.toPixel(line.timeMs, L.yMin).x;
    scene.lines.push_back({{x, L.top}, {x, L.bottom}, kChartLine, 2});
  }
  // No label on another line: the lines are obstacles before any label is placed.
  for (const ChartSegment& s : scene.lines)
    placer.addObstacle({s.a.x, s.a.y, s.a.x + 2, s.b.y + 2});
  for (const ChartLine& line : lines) {
    if (!plottable(line)) continue;
    const int x = L.toPixel(line.timeMs, L.yMin).x;
    const std::string label = fitText(face, line.label, L.right - L.left - 8);
    const ImageRect ink = face.measure(label);
    const int right = x + 6 - ink.x0, left = x - 5 - ink.x1;
    for (int row = 0; row * pitch < L.bottom - L.top - pitch; ++row) {
      const int baseline = L.top + 4 + face.ascent() + row * pitch;
      bool placed = false;
      for (int pen : {right, left}) {
        if (pen + ink.x0 <= L.left || pen + ink.x1 > L.right) continue;
        if ((placed = placer.place(
                 makeText(face, ChartTextRole::LineLabel, label, pen, baseline, kChartLine))))
          break;
      }
      if (placed) break;
    }
  }
}

// The Pareto front: its points by time, joined as a staircase (each step holds its PSNR until
// the next faster-but-worse point's time).
void layoutFront(ChartScene& scene, const std::vector<ChartPoint>& points) {
  std::vector<const ChartPoint*> front;
  for (const ChartPoint& p : points)
    if (p.pareto && plottable(p)) front.push_back(&p);
  std::sort(front.begin(), front.end(), [](auto a, auto b) { return a->timeMs < b->timeMs; });
  for (std::size_t i = 1; i < front.size(); ++i) {
    const glm::ivec2 a = scene.layout.toPixel(front[i - 1]->timeMs, front[i - 1]->psnr);
    const glm::ivec2 b = scene.layout.toPixel(front[i]->timeMs, front[i]->psnr);
    scene.front.push_back({a, {b.x, a.y}, kChartFront, 2});
    scene.front.push_back({{b.x, a.y}, b, kChartFront, 2});
  }
}

// Markers that cover most of each other (centres within kShared pixels of the group's first)
// share one number label ("3,7"): apart, a reader could not tell which number is whose.
constexpr int kShared = 4;
struct MarkerGroup {
  glm::ivec2 at;
  int reach;
  std::vector<int> points;
};

// The plotted markers, each an obstacle to every label placed after it.
std::vector<MarkerGroup> layoutMarkers(ChartScene& scene, LabelPlacer& placer,
                                       const std::vector<ChartPoint>& points) {
  std::vector<MarkerGroup> groups;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const ChartPoint& p = points[i];
    if (!plottable(p)) continue;
    const glm::ivec2 at = scene.layout.toPixel(p.timeMs, p.psnr);
    scene.markers.push_back({static_cast<int>(i), at, p.style, p.pareto, false});
    const int reach = p.pareto ? kChartMarkerReach : kMarkerRadius + 1;
    placer.addObstacle(squareAround(at, reach));
    auto same = std::find_if(groups.begin(), groups.end(), [&](const MarkerGroup& g) {
      return std::abs(g.at.x - at.x) <= kShared && std::abs(g.at.y - at.y) <= kShared;
    });
    if (same == groups.end()) {
      groups.push_back({at, reach, {static_cast<int>(i)}});
    } else {
      same->reach = std::max(same->reach, reach);
      same->points.push_back(static_cast<int>(i));
    }
  }
  return groups;
}

void layoutNumbers(ChartScene& scene, LabelPlacer& placer, const TextFace& face,
                   const std::vector<MarkerGroup>& groups) {
  const ChartLayout& L = scene.layout;
  const ImageRect plot{L.left + 2, L.top, L.right + 1, L.bottom - 1};
  // The most crowded first, while there is room around them; a lone marker finds a place
  // beside itself whatever is left. Each looks first away from its nearest neighbours.
  struct Crowd {
    int count;
    float outward;
    const MarkerGroup* group;
  };
  std::vector<Crowd> order;
  for (const MarkerGroup& g : groups) {
    int count = 0;
    glm::vec2 away(0.0f);
    for (const MarkerGroup& o : groups) {
      const glm::ivec2 d = g.at - o.at;
      if (&o == &g || std::max(std::abs(d.x), std::abs(d.y)) > 4 * kChartMarkerReach) continue;
      ++count;
      away += glm::vec2(d) / std::max(1.0f, glm::dot(glm::vec2(d), glm::vec2(d)));
    }
    const float outward = glm::length(away) > 1e-6f ? std::atan2(-away.y, away.x) : 0.785398f;
    order.push_back({count, outward, &g});
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const Crowd& a, const Crowd& b) { return a.count > b.count; });
  for (const Crowd& crowd : order) {
    const MarkerGroup& g = *crowd.group;
    // "3", "3,7", and runs of three or more as "10-15".
    std::string number;
    for (std::size_t k = 0; k < g.points.size();) {
      std::size_t run = k;
      while (run + 1 < g.points.size() && g.points[run + 1] == g.points[run] + 1) ++run;
      number += (number.empty() ? "" : ",") + std::to_string(g.points[k] + 1);
      if (run >= k + 2) {
        number += "-" + std::to_string(g.points[run] + 1);
        k = run + 1;
      } else {
        ++k;
      }
    }
    ChartText text = makeText(face, ChartTextRole::PointNumber, number, 0, 0, kInk);
    text.points = g.points;
    placeNumber(placer, std::move(text), g.at, g.reach, crowd.outward, plot, scene.leaders);
  }
}

// The legend below the x axis title: a marker and "N label" per point, in columns. The text
// starts clear of a ringed marker (kChartMarkerReach from the marker at 6).
constexpr int kLegendText = 6 + kChartMarkerReach + 1 + 2 * kGap;

void layoutLegend(ChartScene& scene, LabelPlacer& placer, const TextFace& face,
                  const std::vector<ChartPoint>& points) {
  const ChartLayout& L = scene.layout;
  const Bands b = bands(L.textSize);
  const int columns = legendColumns(L.width);
  const int columnWidth = (L.width - 20) / columns;
  const int top = L.bottom + b.legendOffset;
  const int rows = std::max(0, (L.height - top - 2) / b.legendPitch);
  const std::size_t slots = static_cast<std::size_t>(rows * columns);
  if (slots == 0) return;
  const bool overflow = points.size() > slots;
  const std::size_t shown = overflow ? slots - 1 : points.size();
  const auto slot = [&](std::size_t i, int* lx, int* baseline) {
    const int row = static_cast<int>(i) / columns, col = static_cast<int>(i) % columns;
    *lx = 10 + col * columnWidth;
    *baseline = top + row * b.legendPitch + face.ascent();
  };
  for (std::size_t i = 0; i < shown; ++i) {
    int lx = 0, baseline = 0;
    slot(i, &lx, &baseline);
    const ChartPoint& p = points[i];
    scene.markers.push_back(
        {static_cast<int>(i), {lx + 6, baseline - face.ascent() / 2}, p.style, p.pareto, true});
    const std::string text = fitText(
        face, std::to_string(i + 1) + "  " + p.label + (plottable(p) ? "" : " (not plotted)"),
        columnWidth - kLegendText - 8);
    ChartText t = makeText(face, ChartTextRole::Legend, text, lx + kLegendText, baseline,
                           plottable(p) ? kInk : kMuted);
    t.points = {static_cast<int>(i)};
    placer.place(std::move(t));
  }
  if (overflow) {  // the entries that did not fit, counted in the last slot
    int lx = 0, baseline = 0;
    slot(shown, &lx, &baseline);
    const std::string more = "+" + std::to_string(points.size() - shown) + " more";
    placer.place(makeText(face, ChartTextRole::Legend, more, lx + kLegendText, baseline, kMuted));
  }
}

}  // namespace

Result<ChartScene> layoutChart(const std::vector<ChartPoint>& points, const std::string& title,
                               int width, int height, const std::vector<ChartLine>& lines,
                               const std::string& fontPath) {
  ChartScene scene;
  scene.layout = chartLayout(points, width, height, lines);
  scene.title = title;
  scene.fontPath = fontPath;
  const ChartLayout& L = scene.layout;
  const Bands b = bands(L.textSize);
  Faces faces(fontPath);
  auto body = faces.at(L.textSize);
  if (!body) return body.error();
  auto heading = faces.at(b.titleSize);
  if (!heading) return heading.error();
  const TextFace& face = **body;

  LabelPlacer placer(scene.texts);
  placer.place(makeText(**heading, ChartTextRole::Title, fitText(**heading, title, width - 16), 8,
                        b.titleBaseline, kInk));
  placer.place(makeText(face, ChartTextRole::AxisTitle, "PSNR (dB)", 8, b.axisTitleBaseline, kInk));
  const std::string xTitle = "median frame time (ms, log scale)";
  const int xTitleWidth = face.measure(xTitle).x1;
  placer.place(makeText(face, ChartTextRole::AxisTitle, xTitle,
                        (L.left + L.right - xTitleWidth) / 2, L.bottom + b.xTitleOffset, kInk));
  layoutTicks(scene, placer, face);
  scene.axes.push_back({{L.left, L.top}, {L.left, L.bottom}, kInk, 1});
  scene.axes.push_back({{L.left, L.bottom}, {L.right, L.bottom}, kInk, 1});
  layoutFront(scene, points);
  const std::vector<MarkerGroup> groups = layoutMarkers(scene, placer, points);
  layoutLines(scene, placer, face, lines);
  layoutNumbers(scene, placer, face, groups);
  layoutLegend(scene, placer, face, points);
  return scene;
}

// ---- raster -----------------------------------------------------------------------------------

namespace {

void plot(Image& image, int x, int y, const glm::vec4& color) {
  if (x >= 0 && y >= 0 && x < image.width() && y < image.height()) image.at(x, y) = color;
}

void fillRect(Image& image, int x0, int y0, int x1, int y1, const glm::vec4& color) {
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) plot(image, x, y, color);
}

// Bresenham with a square brush `thickness` pixels wide: pixels lo..hi around each step.
void drawSegment(Image& image, const ChartSegment& s) {
  glm::ivec2 a = s.a;
  const glm::ivec2 b = s.b;
  const int dx = std::abs(b.x - a.x), dy = -std::abs(b.y - a.y);
  const int sx = a.x < b.x ? 1 : -1, sy = a.y < b.y ? 1 : -1;
  int err = dx + dy;
  const int lo = -(s.thickness - 1) / 2, hi = s.thickness / 2;
  while (true) {
    fillRect(image, a.x + lo, a.y + lo, a.x + hi, a.y + hi, s.color);
    if (a == b) break;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      a.x += sx;
    }
    if (e2 <= dx) {
      err += dx;
      a.y += sy;
    }
  }
}

// Markers: a filled square (renderer), a diamond (baselines), a triangle (reference); the
// Pareto front's ring around them.
void drawMarker(Image& image, const ChartMarker& m) {
  const int r = kMarkerRadius;
  if (m.pareto) {
    for (int y = -r - 3; y <= r + 3; ++y)
      for (int x = -r - 3; x <= r + 3; ++x) {
        const int d2 = x * x + y * y;
        if (d2 <= (r + 3) * (r + 3) && d2 >= (r + 1) * (r + 1))
          plot(image, m.at.x + x, m.at.y + y, kChartFront);
      }
  }
  const glm::vec4 color = chartColor(m.style);
  for (int y = -r; y <= r; ++y)
    for (int x = -r; x <= r; ++x) {
      bool inside = true;
      if (m.style == PointStyle::Baseline) inside = std::abs(x) + std::abs(y) <= r;
      if (m.style == PointStyle::Reference) inside = 2 * std::abs(x) <= y + r;
      if (inside) plot(image, m.at.x + x, m.at.y + y, color);
    }
}

}  // namespace

Result<Image> renderChart(const ChartScene& scene) {
  Image image(scene.layout.width, scene.layout.height, kChartBackground);
  for (const auto* list : {&scene.grid, &scene.axes, &scene.lines, &scene.front})
    for (const ChartSegment& s : *list) drawSegment(image, s);
  for (const ChartMarker& m : scene.markers) drawMarker(image, m);
  for (const ChartSegment& s : scene.leaders) drawSegment(image, s);
  Faces faces(scene.fontPath);
  for (const ChartText& t : scene.texts) {
    auto face = faces.at(t.size);
    if (!face) return face.error();
    (*face)->draw(image, t.x, t.baseline, t.text, t.color);
  }
  return image;
}

Result<Image> drawChart(const std::vector<ChartPoint>& points, const std::string& title, int width,
                        int height, const std::vector<ChartLine>& lines,
                        const std::string& fontPath) {
  auto scene = layoutChart(points, title, width, height, lines, fontPath);
  if (!scene) return scene.error();
  return renderChart(*scene);
}

// ---- svg --------------------------------------------------------------------------------------

namespace {

// Character data and attribute values: valid UTF-8 with the five specials escaped and the
// control characters XML 1.0 forbids replaced.
std::string xmlEscape(const std::string& text) {
  std::string out;
  for (std::size_t pos = 0; pos < text.size();) {
    const char32_t c = decodeUtf8(text, &pos);
    switch (c) {
      case U'&': out += "&amp;"; break;
      case U'<': out += "&lt;"; break;
      case U'>': out += "&gt;"; break;
      case U'"': out += "&quot;"; break;
      case U'\'': out += "&apos;"; break;
      default:
        const bool allowed = c >= 0x20 || c == U'\t' || c == U'\n' || c == U'\r';
        appendUtf8(out, allowed && c != 0xFFFE && c != 0xFFFF ? c : U'\uFFFD');
    }
  }
  return out;
}

std::string svgColor(const glm::vec4& c) {
  char text[8];
  const auto byte = [](float v) { return static_cast<int>(std::lround(linearToSrgb(v) * 255.0f)); };
  std::snprintf(text, sizeof text, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return text;
}

std::string number(double v) { return numberText(v); }

// A raster segment's brush covers pixels lo..hi around each step: its centre line is there.
std::string svgLine(const ChartSegment& s) {
  const double c = 0.5 * (s.thickness / 2 - (s.thickness - 1) / 2) + 0.5;
  return "<line x1=\"" + number(s.a.x + c) + "\" y1=\"" + number(s.a.y + c) + "\" x2=\"" +
         number(s.b.x + c) + "\" y2=\"" + number(s.b.y + c) + "\" stroke=\"" + svgColor(s.color) +
         "\" stroke-width=\"" + std::to_string(s.thickness) + "\" stroke-linecap=\"square\"/>\n";
}

std::string svgMarker(const ChartMarker& m) {
  const double x = m.at.x + 0.5, y = m.at.y + 0.5, r = kMarkerRadius + 0.5;
  std::string out = std::string("<g class=\"") + (m.legend ? "legend-marker" : "marker") +
                    "\" data-point=\"" + std::to_string(m.point + 1) + "\">";
  if (m.pareto)
    out += "<circle cx=\"" + number(x) + "\" cy=\"" + number(y) + "\" r=\"" + number(r + 2) +
           "\" fill=\"none\" stroke=\"" + svgColor(kChartFront) + "\" stroke-width=\"2\"/>";
  const std::string fill = "\" fill=\"" + svgColor(chartColor(m.style)) + "\"/>";
  const auto point = [](double px, double py) { return number(px) + "," + number(py) + " "; };
  switch (m.style) {
    case PointStyle::Renderer:
      out += "<rect x=\"" + number(x - r) + "\" y=\"" + number(y - r) + "\" width=\"" +
             number(2 * r) + "\" height=\"" + number(2 * r) + fill;
      break;
    case PointStyle::Baseline:
      out += "<polygon points=\"" + point(x, y - r) + point(x + r, y) + point(x, y + r) +
             point(x - r, y) + fill;
      break;
    case PointStyle::Reference:
      out +=
          "<polygon points=\"" + point(x, y - r) + point(x + r, y + r) + point(x - r, y + r) + fill;
      break;
  }
  return out + "</g>\n";
}

}  // namespace

std::string chartSvg(const ChartScene& scene) {
  const ChartLayout& L = scene.layout;
  const std::string w = std::to_string(L.width), h = std::to_string(L.height);
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
      w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h +
      "\" font-family=\"DejaVu Sans, Verdana, sans-serif\">\n";
  out += "<title>" + xmlEscape(scene.title) + "</title>\n";
  out += "<rect width=\"" + w + "\" height=\"" + h + "\" fill=\"" + svgColor(kChartBackground) +
         "\"/>\n";
  const std::pair<const char*, const std::vector<ChartSegment>*> groups[] = {
      {"grid", &scene.grid},   {"axes", &scene.axes}, {"lines", &scene.lines},
      {"front", &scene.front}, {"markers", nullptr},  {"leaders", &scene.leaders}};
  for (const auto& [name, segments] : groups) {
    out += std::string("<g class=\"") + name + "\">\n";
    if (segments) {
      for (const ChartSegment& s : *segments) out += svgLine(s);
    } else {
      for (const ChartMarker& m : scene.markers) out += svgMarker(m);
    }
    out += "</g>\n";
  }
  out += "<g class=\"texts\">\n";
  for (const ChartText& t : scene.texts) {
    out += std::string("<text class=\"") + chartTextRoleName(t.role) + "\" x=\"" +
           std::to_string(t.x) + "\" y=\"" + std::to_string(t.baseline) + "\" font-size=\"" +
           std::to_string(t.size) + "\" fill=\"" + svgColor(t.color) + "\">" + xmlEscape(t.text) +
           "</text>\n";
  }
  return out + "</g>\n</svg>\n";
}

}  // namespace specula::bench
