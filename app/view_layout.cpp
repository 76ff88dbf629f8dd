// The viewer's column layout (see view_layout.h).
#include "app/view_layout.h"

#include <algorithm>
#include <numeric>

namespace specula::app {

std::vector<float> stackHeights(std::span<const LayoutPanel> panels, float room, float gap,
                                float titleHeight) {
  std::vector<float> heights(panels.size(), 0.0f);
  if (panels.empty()) return heights;
  float left = room - gap * static_cast<float>(panels.size() - 1);
  std::vector<std::size_t> expanded;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    if (panels[i].collapsed) {
      heights[i] = titleHeight;
      left -= titleHeight;
    } else {
      heights[i] = panels[i].natural.y;
      expanded.push_back(i);
    }
  }
  const float need = std::accumulate(expanded.begin(), expanded.end(), 0.0f,
                                     [&](float sum, std::size_t i) { return sum + heights[i]; });
  if (need <= left) return heights;
  // Shared: the smallest needs first, each keeping its need while it is below an equal share.
  std::sort(expanded.begin(), expanded.end(),
            [&](std::size_t a, std::size_t b) { return heights[a] < heights[b]; });
  for (std::size_t k = 0; k < expanded.size(); ++k) {
    const float share = std::max(left, 0.0f) / static_cast<float>(expanded.size() - k);
    const std::size_t i = expanded[k];
    heights[i] = std::max(std::min(heights[i], share), titleHeight);
    left -= heights[i];
  }
  return heights;
}

namespace {

float columnWidth(std::span<const LayoutPanel> panels, LayoutColumn column, float cap) {
  float width = 0.0f;
  for (const LayoutPanel& p : panels)
    if (p.shown && p.column == column) width = std::max(width, p.natural.x);
  return std::max(0.0f, std::min(width, cap));
}

}  // namespace

std::vector<LayoutPlace> layoutPanels(const LayoutSpace& space, std::span<const LayoutPanel> panels) {
  const glm::vec2 display = space.display;
  const float gap = space.gap;
  const float leftWidth = columnWidth(panels, LayoutColumn::Left, display.x * space.leftShare - gap);
  const float rightWidth =
      columnWidth(panels, LayoutColumn::Right, display.x * space.rightShare - gap);
  const float leftX = gap;
  const float rightX = display.x - gap - rightWidth;
  const float middleX = leftWidth > 0.0f ? leftX + leftWidth + gap : gap;
  const float middleEnd = rightWidth > 0.0f ? rightX - gap : display.x - gap;
  const float room = std::max(0.0f, display.y - 2.0f * gap);

  std::vector<LayoutPlace> places(panels.size());
  for (LayoutColumn column : {LayoutColumn::Left, LayoutColumn::Middle, LayoutColumn::Right}) {
    std::vector<std::size_t> members;
    std::vector<LayoutPanel> stack;
    for (std::size_t i = 0; i < panels.size(); ++i) {
      if (!panels[i].shown || panels[i].column != column) continue;
      members.push_back(i);
      stack.push_back(panels[i]);
    }
    const std::vector<float> heights = stackHeights(stack, room, gap, space.titleHeight);
    float y = gap;
    for (std::size_t k = 0; k < members.size(); ++k) {
      const LayoutPanel& p = panels[members[k]];
      float x = leftX, width = leftWidth;
      if (column == LayoutColumn::Right) {
        x = rightX;
        width = rightWidth;
      } else if (column == LayoutColumn::Middle) {
        x = middleX;
        width = std::max(0.0f, std::min(p.natural.x, middleEnd - middleX));
      }
      // The sum of the shares can round a hair past the room.
      const float bottom = std::min(y + heights[k], std::max(y + space.titleHeight, display.y - gap));
      places[members[k]].rect = ui::Rect{{x, y}, {x + width, bottom}};
      places[members[k]].scrolls = !p.collapsed && heights[k] < p.natural.y;
      y += heights[k] + gap;
    }
  }
  return places;
}

}  // namespace specula::app
