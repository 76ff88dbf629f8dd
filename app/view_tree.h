// The reflection tree of a frame laid out for drawing as in the paper's Fig. 3: the eye at the
// top, one row per recursion level, each node under its parent, leaves side by side; and the
// screen rectangle where a node's reflection shows (for highlighting it). Pure layout on
// FrameStats; the viewer draws it. No GL, no window system.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/render/frame/frame_stats.h"

namespace specula::app {

struct TreeLayout {
  // Per FrameStats node: centre in the drawing's pixels (origin top-left, y down), or NaN when
  // the node is not drawn (a culled node while culled nodes are hidden).
  std::vector<glm::vec2> centers;
  std::vector<std::string> labels;  // per node: "eye", or a letter per reflector (A, B, ..., AA)
  glm::vec2 size{0.0f};             // the drawing's extent
  float radius = 6.0f;              // node radius
  int levels = 0;                   // rows - 1
};

// Leaves get consecutive slots of at most `maxSpacing` pixels, squeezed to fit `width`;
// parents sit over the middle of their children; rows are `rowHeight` apart.
TreeLayout layoutTree(const FrameStats& stats, bool showCulled, float width, float rowHeight,
                      float maxSpacing);

// The index of the drawn node nearest to `point` within its radius (plus `slack`), or -1.
int nodeAt(const TreeLayout& layout, glm::vec2 point, float slack = 2.0f);

// Where node `index`'s reflection shows on the screen: its bounds taken from the parent's grid
// to the screen's and clipped by every ancestor's. GL window pixels (y up). Empty for the root,
// culled nodes and nodes with no bounds.
PixelRect screenRectOf(const FrameStats& stats, int index);

}  // namespace specula::app
