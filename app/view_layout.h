// The viewer's panel layout: three columns (settings and graphs on the left, the reference,
// bench, keys and messages in the middle, the maps and the tree on the right) in which panels
// stack and never overlap or leave the window; a panel taller than its share scrolls. Pure
// geometry: no UI state, no GL.
#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "ui/types.h"

namespace specula::app {

enum class LayoutColumn { Left, Middle, Right };

struct LayoutPanel {
  LayoutColumn column = LayoutColumn::Left;
  glm::vec2 natural{0.0f};  // outer size sized to its content (the title bar when collapsed)
  bool collapsed = false;
  bool shown = true;  // false: takes no room (and gets an empty rectangle)
};

struct LayoutSpace {
  glm::vec2 display{0.0f};   // the window, logical pixels
  float gap = 8.0f;          // between panels and to the window's edges
  float titleHeight = 20.0f; // a collapsed panel's height, and the least an expanded one gets
  float leftShare = 0.42f;   // the left column at most this share of the width
  float rightShare = 0.30f;  // the right column at most this share
};

struct LayoutPlace {
  ui::Rect rect;          // where the panel goes: its outer rectangle
  bool scrolls = false;   // shorter than its natural height: a fixed height that scrolls
};

// One place per panel, in the order given. Within a column panels keep their order top to
// bottom; when their natural heights do not fit, the expanded ones share what the collapsed
// ones leave (a panel needing less than an equal share keeps its need, the rest share what
// remains). The left and right columns are as wide as their widest panel up to their share of
// the window, every panel of them that wide; middle panels keep their natural width up to the
// room between. Nothing leaves [gap, display - gap] while a column has room for its title bars.
std::vector<LayoutPlace> layoutPanels(const LayoutSpace& space, std::span<const LayoutPanel> panels);

// The heights `panels` (one column, shown ones only) get in `room` pixels with `gap` between
// them: natural where all fit, else shared as layoutPanels says.
std::vector<float> stackHeights(std::span<const LayoutPanel> panels, float room, float gap,
                                float titleHeight);

}  // namespace specula::app
