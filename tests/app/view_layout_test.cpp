// The viewer's column layout (app/view_layout.h): at every window size from 800x600 up and with
// any mix of panel sizes, no two panels overlap and none leaves the window; panels that do not
// fit scroll; collapsed ones keep their title bar.
#include "app/view_layout.h"

#include <gtest/gtest.h>

#include <random>

namespace specula::app {
namespace {

// The viewer's eight panels: settings and graphs, reference, bench, keys and messages, maps and
// tree, with the given natural sizes.
std::vector<LayoutPanel> viewerPanels(std::mt19937& random) {
  const LayoutColumn columns[] = {LayoutColumn::Left,   LayoutColumn::Left,   LayoutColumn::Middle,
                                  LayoutColumn::Middle, LayoutColumn::Middle, LayoutColumn::Middle,
                                  LayoutColumn::Right,  LayoutColumn::Right};
  std::uniform_real_distribution<float> width(120.0f, 900.0f), height(20.0f, 1500.0f);
  std::bernoulli_distribution often(0.8), sometimes(0.3);
  std::vector<LayoutPanel> panels;
  for (LayoutColumn c : columns) {
    LayoutPanel p;
    p.column = c;
    p.natural = {width(random), height(random)};
    p.shown = often(random);
    p.collapsed = sometimes(random);
    if (p.collapsed) p.natural.y = 20.0f;
    panels.push_back(p);
  }
  return panels;
}

TEST(ViewLayout, PanelsNeverOverlapNorLeaveTheWindowFrom800x600Up) {
  std::mt19937 random(7);
  const glm::vec2 sizes[] = {{800, 600}, {1024, 768}, {1280, 720}, {1920, 1080}, {2560, 1440},
                             {800, 1400}, {3000, 600}};
  for (glm::vec2 display : sizes) {
    for (int trial = 0; trial < 200; ++trial) {
      const std::vector<LayoutPanel> panels = viewerPanels(random);
      LayoutSpace space;
      space.display = display;
      const std::vector<LayoutPlace> places = layoutPanels(space, panels);
      ASSERT_EQ(places.size(), panels.size());
      const ui::Rect window{{space.gap, space.gap}, display - space.gap};
      for (std::size_t i = 0; i < panels.size(); ++i) {
        if (!panels[i].shown) continue;
        const ui::Rect& r = places[i].rect;
        SCOPED_TRACE(::testing::Message() << display.x << "x" << display.y << " trial " << trial
                                          << " panel " << i);
        EXPECT_TRUE(window.contains(r)) << r.min.x << "," << r.min.y << " " << r.max.x << "," << r.max.y;
        EXPECT_GE(r.height(), space.titleHeight - 1e-3f);
        EXPECT_GT(r.width(), 0.0f);
        // Shorter than its content: it scrolls; never taller than its content.
        EXPECT_LE(r.height(), panels[i].natural.y + 1e-3f);
        if (r.height() < panels[i].natural.y - 0.01f) {
          EXPECT_TRUE(places[i].scrolls);
        }
        if (panels[i].collapsed) {
          EXPECT_FALSE(places[i].scrolls);
        }
        for (std::size_t j = i + 1; j < panels.size(); ++j) {
          if (panels[j].shown) {
            EXPECT_FALSE(r.overlaps(places[j].rect)) << "panels " << i << " and " << j;
          }
        }
      }
    }
  }
}

TEST(ViewLayout, AColumnSharesItsHeightAndASmallPanelKeepsItsNeed) {
  // 600 px of room, 10 between: a 100 px panel keeps 100, the two tall ones share the rest.
  std::vector<LayoutPanel> stack(3);
  stack[0].natural.y = 100.0f;
  stack[1].natural.y = 2000.0f;
  stack[2].natural.y = 900.0f;
  const std::vector<float> h = stackHeights(stack, 600.0f, 10.0f, 20.0f);
  EXPECT_FLOAT_EQ(h[0], 100.0f);
  EXPECT_FLOAT_EQ(h[1], 240.0f);
  EXPECT_FLOAT_EQ(h[2], 240.0f);
  // Everything fits: natural heights; a collapsed panel is its title bar.
  stack[1].natural.y = 200.0f;
  stack[2].collapsed = true;
  const std::vector<float> fit = stackHeights(stack, 600.0f, 10.0f, 20.0f);
  EXPECT_FLOAT_EQ(fit[0], 100.0f);
  EXPECT_FLOAT_EQ(fit[1], 200.0f);
  EXPECT_FLOAT_EQ(fit[2], 20.0f);
}

TEST(ViewLayout, SideColumnsAreOneWidthAndTheMiddleSitsBetween) {
  std::vector<LayoutPanel> panels(4);
  panels[0] = {LayoutColumn::Left, {300.0f, 200.0f}};
  panels[1] = {LayoutColumn::Left, {250.0f, 200.0f}};
  panels[2] = {LayoutColumn::Middle, {200.0f, 100.0f}};
  panels[3] = {LayoutColumn::Right, {260.0f, 300.0f}};
  LayoutSpace space;
  space.display = {1280.0f, 720.0f};
  const std::vector<LayoutPlace> places = layoutPanels(space, panels);
  EXPECT_FLOAT_EQ(places[0].rect.width(), 300.0f);
  EXPECT_FLOAT_EQ(places[1].rect.width(), 300.0f);
  EXPECT_FLOAT_EQ(places[1].rect.min.y, places[0].rect.max.y + space.gap);
  EXPECT_FLOAT_EQ(places[2].rect.min.x, places[0].rect.max.x + space.gap);
  EXPECT_FLOAT_EQ(places[3].rect.max.x, 1280.0f - space.gap);
  // A hidden side column leaves its room to the middle.
  panels[0].shown = panels[1].shown = false;
  EXPECT_FLOAT_EQ(layoutPanels(space, panels)[2].rect.min.x, space.gap);
}

}  // namespace
}  // namespace specula::app
