// Tests of the overlay's logic with synthetic input frames: widget results, focus, popups,
// panels and the draw lists they produce. No GL (the font comes from fonts-dejavu-core).
#include "ui/ui.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "ui/id.h"

namespace specula::ui {
namespace {

// Colours no default style uses, to find a widget's vertices in a draw list.
constexpr Color kMarkA = rgba(255, 0, 0);
constexpr Color kMarkB = rgba(0, 0, 255);
constexpr Color kMarkC = rgba(0, 255, 0);

class UiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Result<Ui> created = Ui::create();
    ASSERT_TRUE(created) << created.error().message;
    ui = std::make_unique<Ui>(std::move(created).value());
    input.displaySize = {800.0f, 600.0f};
    input.mousePos = {700.0f, 590.0f};  // over nothing
  }

  // One frame with the current input; afterwards the per-frame events (keys, text, wheel,
  // press events) are cleared, the held state stays.
  DrawList run(const std::function<void()>& body) {
    ui->beginFrame(input);
    body();
    DrawList list = ui->endFrame();
    input.keysPressed = {};
    input.text.clear();
    input.mousePressed = {};
    input.wheel = 0.0f;
    return list;
  }

  void moveTo(glm::vec2 p) { input.mousePos = p; }
  void press() { input.mouseDown[0] = true; }
  void release() { input.mouseDown[0] = false; }

  static std::vector<Vertex> verticesOf(const DrawList& list, Color color) {
    std::vector<Vertex> found;
    for (const Vertex& v : list.vertices()) {
      if (v.color == color) found.push_back(v);
    }
    return found;
  }
  // First position in the vertex array of a vertex with `color`, or -1.
  static long firstVertexOf(const DrawList& list, Color color) {
    const auto& v = list.vertices();
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (v[i].color == color) return static_cast<long>(i);
    }
    return -1;
  }

  std::unique_ptr<Ui> ui;
  Input input;
};

PanelDesc at(float x, float y) {
  PanelDesc desc;
  desc.position = {x, y};
  return desc;
}

// ---- Ids -----------------------------------------------------------------------------------

TEST(UiIdTest, SameLabelDiffersUnderDifferentIdStack) {
  EXPECT_NE(hashLabel("Apply", 0), hashLabel("Apply", hashLabel("a", 0)));
  EXPECT_NE(hashLabel("Apply", hashLabel("a", 0)), hashLabel("Apply", hashLabel("b", 0)));
  EXPECT_NE(hashLabel("Apply##1", 0), hashLabel("Apply##2", 0));
  EXPECT_EQ(hashLabel("FPS 60###fps", 0), hashLabel("FPS 30###fps", 0));
  EXPECT_NE(hashInt(0, 0), hashInt(1, 0));
  EXPECT_NE(hashLabel("", 0), 0u);
  EXPECT_EQ(displayText("Apply##1"), "Apply");
  EXPECT_EQ(displayText("##hidden"), "");
  EXPECT_EQ(displayText("Plain"), "Plain");
}

TEST_F(UiTest, MakeIdFollowsTheIdStack) {
  std::set<Id> ids;
  run([&] {
    ui->beginPanel("P");
    ids.insert(ui->makeId("x"));
    ui->pushId("a");
    ids.insert(ui->makeId("x"));
    ui->popId();
    ui->pushId(1);
    ids.insert(ui->makeId("x"));
    ui->pushId(2);
    ids.insert(ui->makeId("x"));
    ui->popId();
    ui->popId();
    EXPECT_EQ(ids.count(ui->makeId("x")), 1u);  // back at the panel's scope
    ui->endPanel();
    ui->beginPanel("Q");
    ids.insert(ui->makeId("x"));  // another panel is another scope
    ui->endPanel();
  });
  EXPECT_EQ(ids.size(), 5u);
}

// ---- Button and checkbox -------------------------------------------------------------------

TEST_F(UiTest, ButtonIsPressedExactlyOnTheReleaseFrameInside) {
  Rect rect;
  bool pressed = false;
  const auto frame = [&] {
    run([&] {
      ui->beginPanel("Panel", at(20, 20));
      pressed = ui->button("Go");
      rect = ui->lastItemRect();
      ui->endPanel();
    });
  };
  frame();
  EXPECT_FALSE(pressed);
  moveTo(rect.center());
  frame();  // hover
  EXPECT_FALSE(pressed);
  press();
  frame();
  EXPECT_FALSE(pressed);
  EXPECT_NE(ui->activeId(), 0u);
  frame();  // still held
  EXPECT_FALSE(pressed);
  release();
  frame();
  EXPECT_TRUE(pressed);
  frame();
  EXPECT_FALSE(pressed);

  // Pressed inside, released outside: no press.
  press();
  frame();
  moveTo(rect.max + glm::vec2(40.0f));
  frame();
  release();
  frame();
  EXPECT_FALSE(pressed);

  // Pressed outside, released inside: no press either.
  moveTo({700.0f, 590.0f});
  press();
  frame();
  moveTo(rect.center());
  frame();
  release();
  frame();
  EXPECT_FALSE(pressed);
}

TEST_F(UiTest, QuickClickBetweenFramesStillCounts) {
  Rect rect;
  int presses = 0;
  const auto frame = [&] {
    run([&] {
      ui->beginPanel("Panel", at(20, 20));
      presses += ui->button("Go") ? 1 : 0;
      rect = ui->lastItemRect();
      ui->endPanel();
    });
  };
  frame();
  moveTo(rect.center());
  frame();
  input.mousePressed[0] = true;  // pressed and released again before the frame
  frame();
  EXPECT_EQ(presses, 0);
  frame();
  EXPECT_EQ(presses, 1);
}

TEST_F(UiTest, CheckboxToggles) {
  bool value = false;
  bool changed = false;
  Rect rect;
  const auto frame = [&] {
    run([&] {
      ui->beginPanel("Panel", at(20, 20));
      changed = ui->checkbox("Enabled", &value);
      rect = ui->lastItemRect();
      ui->endPanel();
    });
  };
  frame();
  moveTo(rect.min + glm::vec2(4.0f));
  frame();
  press();
  frame();
  EXPECT_FALSE(value);
  release();
  frame();
  EXPECT_TRUE(changed);
  EXPECT_TRUE(value);
  frame();
  EXPECT_FALSE(changed);
  press();
  frame();
  release();
  frame();
  EXPECT_TRUE(changed);
  EXPECT_FALSE(value);
}

// ---- Sliders -------------------------------------------------------------------------------

TEST_F(UiTest, DraggingASliderSetsTheValueProportionallyAndClamps) {
  float value = 0.0f;
  int count = 5;
  Rect floatRect;
  Rect intRect;
  const auto frame = [&] {
    run([&] {
      ui->beginPanel("Panel", at(20, 20));
      ui->sliderFloat("Roughness", &value, 0.0f, 2.0f);
      floatRect = ui->lastItemRect();
      ui->sliderInt("Depth", &count, 0, 10);
      intRect = ui->lastItemRect();
      ui->endPanel();
    });
  };
  frame();
  const float grab = ui->style().grabWidth;
  const auto xAt = [&](const Rect& r, float t) {
    return r.min.x + grab * 0.5f + t * (r.width() - grab);
  };
  // Click a quarter of the way along: the value jumps there.
  moveTo({xAt(floatRect, 0.25f), floatRect.center().y});
  frame();
  press();
  frame();
  EXPECT_NEAR(value, 0.5f, 0.01f);
  // Drag to three quarters.
  moveTo({xAt(floatRect, 0.75f), floatRect.center().y + 30.0f});  // leaving vertically is fine
  frame();
  EXPECT_NEAR(value, 1.5f, 0.01f);
  // Past either end: clamped.
  moveTo({floatRect.max.x + 200.0f, floatRect.center().y});
  frame();
  EXPECT_FLOAT_EQ(value, 2.0f);
  moveTo({floatRect.min.x - 200.0f, floatRect.center().y});
  frame();
  EXPECT_FLOAT_EQ(value, 0.0f);
  release();
  frame();
  EXPECT_EQ(ui->activeId(), 0u);

  // Integer slider: rounds to the nearest integer.
  moveTo({xAt(intRect, 0.62f), intRect.center().y});
  frame();
  press();
  frame();
  EXPECT_EQ(count, 6);
  release();
  frame();
  // Moving the mouse after release changes nothing.
  moveTo({xAt(intRect, 0.9f), intRect.center().y});
  frame();
  EXPECT_EQ(count, 6);
}

TEST_F(UiTest, TabMovesFocusAndArrowsStepTheFocusedSlider) {
  int a = 3;
  float b = 0.5f;
  Id idA = 0;
  Id idB = 0;
  bool changedA = false;
  bool changedB = false;
  bool unrelated = false;
  const auto frame = [&] {
    run([&] {
      ui->beginPanel("Panel", at(20, 20));
      idA = ui->makeId("A");
      changedA = ui->sliderInt("A", &a, 0, 10);
      ui->checkbox("not focusable", &unrelated);
      idB = ui->makeId("B");
      changedB = ui->sliderFloat("B", &b, 0.0f, 1.0f);
      ui->endPanel();
    });
  };
  frame();
  EXPECT_EQ(ui->focusedId(), 0u);
  EXPECT_FALSE(ui->wantsKeyboard());

  input.pressKey(Key::Tab);
  frame();
  EXPECT_EQ(ui->focusedId(), idA);
  EXPECT_TRUE(ui->wantsKeyboard());
  input.pressKey(Key::Right);
  frame();
  EXPECT_TRUE(changedA);
  EXPECT_EQ(a, 4);
  input.pressKey(Key::Down);
  input.shift = true;  // ten steps
  frame();
  input.shift = false;
  EXPECT_EQ(a, 0);  // 4 - 10, clamped
  EXPECT_EQ(b, 0.5f);

  input.pressKey(Key::Tab);
  frame();
  EXPECT_EQ(ui->focusedId(), idB);
  input.pressKey(Key::Up);
  frame();
  EXPECT_TRUE(changedB);
  EXPECT_NEAR(b, 0.51f, 1e-6f);
  EXPECT_EQ(a, 0);

  input.pressKey(Key::Tab);  // wraps around
  frame();
  EXPECT_EQ(ui->focusedId(), idA);
  input.pressKey(Key::Tab);
  input.shift = true;  // backwards
  frame();
  input.shift = false;
  EXPECT_EQ(ui->focusedId(), idB);

  input.pressKey(Key::Enter);  // leaves
  frame();
  EXPECT_EQ(ui->focusedId(), 0u);
  EXPECT_FALSE(ui->wantsKeyboard());
  input.pressKey(Key::Right);
  frame();
  EXPECT_FALSE(changedA || changedB);
}

TEST_F(UiTest, TypingIntoAFocusedSliderEntersAValue) {
  float value = 0.25f;
  Id id = 0;
  const auto frame = [&] {
    run([&] {
      ui->beginPanel("Panel", at(20, 20));
      id = ui->makeId("Exposure");
      ui->sliderFloat("Exposure", &value, -4.0f, 4.0f);
      ui->endPanel();
    });
  };
  frame();
  input.pressKey(Key::Tab);
  frame();
  ASSERT_EQ(ui->focusedId(), id);
  input.text = U"1.55";
  frame();
  EXPECT_FLOAT_EQ(value, 0.25f);  // nothing until Enter
  input.pressKey(Key::Backspace);
  frame();
  input.pressKey(Key::Enter);
  frame();
  EXPECT_FLOAT_EQ(value, 1.5f);
  EXPECT_EQ(ui->focusedId(), 0u);

  // Escape cancels; out-of-range values clamp.
  input.pressKey(Key::Tab);
  frame();
  input.text = U"3";
  frame();
  input.pressKey(Key::Escape);
  frame();
  EXPECT_FLOAT_EQ(value, 1.5f);
  input.pressKey(Key::Tab);
  frame();
  input.text = U"99";
  input.pressKey(Key::Enter);
  frame();
  EXPECT_FLOAT_EQ(value, 4.0f);
}

TEST_F(UiTest, AWideSliderDragsOverItsSpanInStepsAndTypingReachesTheRest) {
  // The viewer's depth: -1 ("scene") to 16 by dragging, typing up to 64; map size in 64s.
  int depth = 2, mapSize = 512;
  Rect depthRect, mapRect;
  const auto frame = [&] {
    run([&] {
      ui->beginPanel("Panel", at(20, 20));
      ui->sliderInt("Depth", &depth, SliderLimits{-1, 16, -1, 64, 0});
      depthRect = ui->lastItemRect();
      ui->sliderInt("Map size", &mapSize, SliderLimits{0, 2048, 0, 16384, 64});
      mapRect = ui->lastItemRect();
      ui->endPanel();
    });
  };
  frame();
  // Dragging across the whole frame: each value is held over several pixels, none skipped.
  moveTo({depthRect.min.x, depthRect.center().y});
  frame();
  press();
  frame();
  EXPECT_EQ(depth, -1);
  std::vector<int> seen{depth};
  for (float x = depthRect.min.x; x <= depthRect.max.x + 20.0f; x += 1.0f) {
    moveTo({x, depthRect.center().y});
    frame();
    if (depth != seen.back()) seen.push_back(depth);
  }
  release();
  frame();
  ASSERT_EQ(seen.size(), 18u);  // -1 .. 16, one by one
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], static_cast<int>(i) - 1);
  EXPECT_GE((ui->style().itemWidth - ui->style().grabWidth) / 17.0f, 5.0f);  // pixels per value
  // Typed beyond the drag span: kept, up to the typed limit.
  moveTo(depthRect.center());
  frame();
  press();
  frame();
  release();
  frame();
  input.text = U"40";
  input.pressKey(Key::Enter);
  frame();
  EXPECT_EQ(depth, 40);
  // The stepped slider lands on multiples of its step.
  moveTo({mapRect.min.x + 0.3f * mapRect.width(), mapRect.center().y});
  frame();
  press();
  frame();
  release();
  frame();
  EXPECT_EQ(mapSize % 64, 0) << mapSize;
  EXPECT_GT(mapSize, 0);
}

TEST_F(UiTest, SliderShowsANamedValueInsteadOfItsNumber) {
  // The viewer's depth slider at the scene's depth: "scene (2)", not -1.
  int value = -1;
  const auto frame = [&](std::string_view valueText) {
    return run([&] {
      ui->beginPanel("Panel", at(20, 20));
      ui->sliderInt("Depth", &value, -1, 64, valueText);
      ui->endPanel();
    });
  };
  const std::size_t number = frame({}).vertices().size();
  const std::size_t named = frame("scene (2)").vertices().size();
  EXPECT_GE(named, number + 4 * 6);  // at least six more glyphs than "-1"
  EXPECT_EQ(value, -1);
}

TEST_F(UiTest, ClickingASliderFocusesItAndClickingElsewhereUnfocuses) {
  int value = 0;
  Rect rect;
  const auto frame = [&] {
    run([&] {
      ui->beginPanel("Panel", at(20, 20));
      ui->sliderInt("N", &value, 0, 100);
      rect = ui->lastItemRect();
      ui->endPanel();
    });
  };
  frame();
  moveTo(rect.center());
  frame();
  press();
  frame();
  release();
  frame();
  EXPECT_NE(ui->focusedId(), 0u);
  moveTo({700.0f, 590.0f});
  press();
  frame();
  release();
  frame();
  EXPECT_EQ(ui->focusedId(), 0u);
}

// ---- Combo ---------------------------------------------------------------------------------

TEST_F(UiTest, ComboOpensSelectsOnClickAndCloses) {
  int method = 1;
  bool changed = false;
  bool buttonUnderList = false;
  Rect comboRect;
  Rect buttonRect;
  const auto frame = [&] {
    run([&] {
      ui->beginPanel("Settings", at(20, 20));
      changed = ui->combo("Method", &method, {"planar", "cube map", "ray traced"});
      comboRect = ui->lastItemRect();
      buttonUnderList = ui->button("Under the list");
      buttonRect = ui->lastItemRect();
      ui->endPanel();
    });
  };
  frame();
  moveTo(comboRect.center());
  frame();
  press();
  frame();
  release();
  frame();
  ASSERT_TRUE(ui->popupOpen());
  EXPECT_TRUE(ui->wantsKeyboard());

  // Rows of the list start just below the box.
  const float rowHeight = ui->font().lineHeight() + ui->style().framePadding.y;
  const auto rowCenter = [&](int i) {
    return glm::vec2(comboRect.min.x + 20.0f,
                     comboRect.max.y + 2.0f + rowHeight * (static_cast<float>(i) + 0.5f));
  };
  // The button lies under the list's first row: the list takes the click.
  ASSERT_TRUE(buttonRect.contains(rowCenter(0)));
  moveTo(rowCenter(0));
  frame();
  press();
  frame();
  EXPECT_TRUE(changed);
  EXPECT_EQ(method, 0);
  EXPECT_FALSE(ui->popupOpen());
  release();
  frame();
  EXPECT_FALSE(buttonUnderList);
  EXPECT_FALSE(changed);

  // Opening again and clicking elsewhere closes it without a change.
  moveTo(comboRect.center());
  frame();
  press();
  frame();
  release();
  frame();
  ASSERT_TRUE(ui->popupOpen());
  moveTo({700.0f, 590.0f});
  press();
  frame();
  release();
  frame();
  EXPECT_FALSE(ui->popupOpen());
  EXPECT_EQ(method, 0);

  // Escape closes it too.
  moveTo(comboRect.center());
  frame();
  press();
  frame();
  release();
  frame();
  ASSERT_TRUE(ui->popupOpen());
  input.pressKey(Key::Escape);
  frame();
  EXPECT_FALSE(ui->popupOpen());
}

TEST_F(UiTest, ComboListIsDrawnOverEveryPanel) {
  int value = 0;
  Rect comboRect;
  const auto frame = [&] {
    return run([&] {
      ui->beginPanel("First", at(20, 20));
      ui->combo("Pick", &value, {"a", "b", "c", "d"});
      comboRect = ui->lastItemRect();
      ui->endPanel();
      ui->style().panelBackground = kMarkB;
      ui->beginPanel("Second", at(20, 100));  // submitted later, so in front of the first
      ui->text("in front");
      ui->endPanel();
      ui->style().panelBackground = Style{}.panelBackground;
    });
  };
  frame();
  moveTo(comboRect.center());
  frame();
  press();
  frame();
  release();
  ui->style().popupBackground = kMarkA;
  const DrawList list = frame();
  ASSERT_TRUE(ui->popupOpen());
  const long popup = firstVertexOf(list, kMarkA);
  const long second = firstVertexOf(list, kMarkB);
  ASSERT_GE(popup, 0);
  ASSERT_GE(second, 0);
  EXPECT_GT(popup, second);
}

// ---- Collapsing header ---------------------------------------------------------------------

TEST_F(UiTest, CollapsingHeaderTogglesAndHidesItsContent) {
  Rect header;
  bool open = false;
  bool hiddenPressed = false;
  ui->style().button = kMarkA;
  const auto frame = [&] {
    return run([&] {
      ui->beginPanel("Panel", at(20, 20));
      open = ui->collapsingHeader("Reflections");
      header = ui->lastItemRect();
      if (open) hiddenPressed = ui->button("Inside");
      ui->endPanel();
    });
  };
  DrawList list = frame();
  EXPECT_FALSE(open);
  EXPECT_TRUE(verticesOf(list, kMarkA).empty());
  moveTo(header.center());
  frame();
  press();
  frame();
  release();
  frame();
  list = frame();
  EXPECT_TRUE(open);
  EXPECT_EQ(verticesOf(list, kMarkA).size(), 4u);  // the button's background
  EXPECT_FALSE(hiddenPressed);
  // The state is remembered across frames, and a second click closes it.
  list = frame();
  EXPECT_TRUE(open);
  press();
  frame();
  release();
  frame();
  list = frame();
  EXPECT_FALSE(open);
  EXPECT_TRUE(verticesOf(list, kMarkA).empty());
}

// ---- Panels --------------------------------------------------------------------------------

TEST_F(UiTest, DraggingTheTitleBarMovesThePanelAndItPersists) {
  const auto frame = [&](glm::vec2 position) {
    run([&] {
      ui->beginPanel("Movable", at(position.x, position.y));
      ui->text("content");
      ui->endPanel();
    });
  };
  frame({100.0f, 100.0f});
  const Rect before = *ui->panelRect("Movable");
  EXPECT_EQ(before.min, glm::vec2(100.0f, 100.0f));
  const glm::vec2 grip = before.min + glm::vec2(before.width() * 0.6f, 6.0f);  // title bar
  moveTo(grip);
  frame({100.0f, 100.0f});
  press();
  frame({100.0f, 100.0f});
  EXPECT_TRUE(ui->wantsMouse());
  moveTo(grip + glm::vec2(30.0f, 20.0f));
  frame({100.0f, 100.0f});
  moveTo(grip + glm::vec2(55.0f, 45.0f));
  frame({100.0f, 100.0f});
  release();
  frame({100.0f, 100.0f});
  // The position asked for is only the first one; the dragged position stays.
  for (int i = 0; i < 3; ++i) frame({5.0f, 5.0f});
  const Rect after = *ui->panelRect("Movable");
  EXPECT_EQ(after.min, before.min + glm::vec2(55.0f, 45.0f));
  EXPECT_EQ(after.size(), before.size());
}

TEST_F(UiTest, DraggingContentDoesNotMoveThePanel) {
  const auto frame = [&] {
    run([&] {
      ui->beginPanel("Still", at(100, 100));
      ui->text("content");
      ui->endPanel();
    });
  };
  frame();
  const Rect before = *ui->panelRect("Still");
  moveTo(before.max - glm::vec2(4.0f));
  frame();
  press();
  frame();
  moveTo(before.max + glm::vec2(40.0f));
  frame();
  release();
  frame();
  EXPECT_EQ(ui->panelRect("Still")->min, before.min);
}

TEST_F(UiTest, CollapsedPanelEmitsOnlyItsTitleBar) {
  bool visible = true;
  int depth = 3;
  const auto frame = [&] {
    return run([&] {
      visible = ui->beginPanel("Collapsible", at(50, 50));
      if (visible) {
        ui->text("some text");
        ui->sliderInt("Depth", &depth, 0, 8);
        ui->button("A button");
      }
      ui->endPanel();
    });
  };
  DrawList list = frame();
  const Rect expanded = *ui->panelRect("Collapsible");
  const float titleHeight = ui->font().lineHeight() + 2.0f * ui->style().framePadding.y;
  EXPECT_GT(expanded.height(), titleHeight * 3.0f);
  const std::size_t expandedVertices = list.vertices().size();
  // The triangle at the title bar's left end collapses it.
  moveTo(expanded.min + glm::vec2(titleHeight * 0.5f));
  frame();
  press();
  frame();
  release();
  frame();
  list = frame();
  EXPECT_FALSE(visible);
  const Rect collapsed = *ui->panelRect("Collapsible");
  EXPECT_EQ(collapsed.min, expanded.min);
  EXPECT_FLOAT_EQ(collapsed.height(), titleHeight);
  EXPECT_LT(list.vertices().size(), expandedVertices);
  ASSERT_FALSE(list.vertices().empty());
  for (const Vertex& v : list.vertices()) {
    EXPECT_TRUE(collapsed.expand(0.01f).contains(v.pos)) << v.pos.x << ", " << v.pos.y;
  }
  // And back.
  press();
  frame();
  release();
  frame();
  frame();
  EXPECT_TRUE(visible);
  EXPECT_EQ(ui->panelRect("Collapsible")->size(), expanded.size());
}

TEST_F(UiTest, ClickingAPanelBringsItToFrontAndOnlyTheTopPanelTakesTheClick) {
  bool backPressed = false;
  bool frontPressed = false;
  Rect backButton;
  const auto frame = [&] {
    return run([&] {
      ui->style().panelBackground = kMarkA;
      ui->beginPanel("Back", at(20, 20));
      backPressed = ui->button("Back button", {200.0f, 60.0f});
      backButton = ui->lastItemRect();
      ui->endPanel();
      ui->style().panelBackground = kMarkB;
      ui->beginPanel("Front", at(60, 40));
      frontPressed = ui->button("Front button", {200.0f, 60.0f});
      ui->endPanel();
    });
  };
  DrawList list = frame();
  EXPECT_LT(firstVertexOf(list, kMarkA), firstVertexOf(list, kMarkB));  // Front drawn last
  // Where the panels overlap only the front one reacts.
  const Rect front = *ui->panelRect("Front");
  const glm::vec2 overlap = front.min + glm::vec2(30.0f, 40.0f);
  ASSERT_TRUE(backButton.contains(overlap));
  moveTo(overlap);
  frame();
  press();
  frame();
  release();
  frame();
  EXPECT_FALSE(backPressed);
  // A click on the visible part of the back panel brings it to the front.
  moveTo(backButton.min + glm::vec2(5.0f));
  frame();
  press();
  frame();
  release();
  list = frame();
  EXPECT_TRUE(backPressed);
  EXPECT_GT(firstVertexOf(list, kMarkA), firstVertexOf(list, kMarkB));
  // Now the overlap belongs to the back panel.
  moveTo(overlap);
  frame();
  press();
  frame();
  release();
  frame();
  EXPECT_TRUE(backPressed);
  EXPECT_FALSE(frontPressed);
}

TEST_F(UiTest, AutoSizedPanelFitsItsContentAndFixedSizeClips) {
  run([&] {
    ui->beginPanel("Auto", at(10, 10));
    ui->button("wide", {300.0f, 20.0f});
    ui->endPanel();
    PanelDesc fixed = at(400, 10);
    fixed.size = {120.0f, 80.0f};
    ui->beginPanel("Fixed", fixed);
    ui->button("wide", {300.0f, 200.0f});
    ui->endPanel();
  });
  const Rect autoRect = *ui->panelRect("Auto");
  EXPECT_FLOAT_EQ(autoRect.width(), 300.0f + 2.0f * ui->style().panelPadding.x);
  const Rect fixedRect = *ui->panelRect("Fixed");
  EXPECT_EQ(fixedRect.size(), glm::vec2(120.0f, 80.0f));
  ui->style().button = kMarkA;
  const DrawList list = run([&] {
    PanelDesc fixed = at(400, 10);
    fixed.size = {120.0f, 80.0f};
    ui->beginPanel("Fixed", fixed);
    ui->button("wide", {300.0f, 200.0f});
    ui->endPanel();
  });
  // The oversized button's commands are clipped to the panel.
  bool found = false;
  for (const DrawCommand& c : list.commands()) {
    for (std::uint32_t i = c.indexOffset; i < c.indexOffset + c.indexCount; ++i) {
      if (list.vertices()[list.indices()[i]].color == kMarkA) {
        found = true;
        EXPECT_TRUE(fixedRect.contains(c.clipRect));
      }
    }
  }
  EXPECT_TRUE(found);
}

TEST_F(UiTest, PanelsNotSubmittedAreNotDrawn) {
  run([&] {
    ui->beginPanel("Once", at(10, 10));
    ui->text("x");
    ui->endPanel();
  });
  const DrawList list = run([] {});
  EXPECT_TRUE(list.vertices().empty());
  EXPECT_TRUE(list.commands().empty());
  EXPECT_TRUE(ui->panelRect("Once").has_value());  // but remembered
}

TEST_F(UiTest, WantsMouseOverPanelsAndWhileDragging) {
  int value = 0;
  Rect slider;
  const auto frame = [&] {
    run([&] {
      ui->beginPanel("Panel", at(20, 20));
      ui->sliderInt("v", &value, 0, 10);
      slider = ui->lastItemRect();
      ui->endPanel();
    });
  };
  frame();
  EXPECT_FALSE(ui->wantsMouse());
  moveTo(slider.center());
  frame();
  EXPECT_TRUE(ui->wantsMouse());
  press();
  frame();
  moveTo({700.0f, 500.0f});  // dragging away from the panel keeps the mouse
  frame();
  EXPECT_TRUE(ui->wantsMouse());
  EXPECT_EQ(value, 10);
  release();
  frame();
  EXPECT_FALSE(ui->wantsMouse());
  // A press that starts outside the overlay belongs to the viewer, even over a panel.
  press();
  frame();
  moveTo(slider.center());
  frame();
  EXPECT_EQ(value, 10);
  release();
  frame();
}

TEST_F(UiTest, WheelScrollsAFixedHeightPanel) {
  Rect first;
  const auto frame = [&] {
    run([&] {
      PanelDesc desc = at(10, 10);
      desc.size = {200.0f, 100.0f};
      ui->beginPanel("Scroll", desc);
      for (int i = 0; i < 20; ++i) {
        ui->pushId(i);
        ui->button("row");
        if (i == 0) first = ui->lastItemRect();
        ui->popId();
      }
      ui->endPanel();
    });
  };
  frame();
  const float top = first.min.y;
  moveTo({50.0f, 60.0f});
  frame();
  input.wheel = -1.0f;
  frame();
  frame();
  EXPECT_LT(first.min.y, top);
  input.wheel = 100.0f;  // far past the top: clamped
  frame();
  frame();
  EXPECT_FLOAT_EQ(first.min.y, top);
}

TEST_F(UiTest, ScrollRegionScrollsItsRowsAloneAndClipsThem) {
  // An auto-sized panel: a heading, a region 60 pixels tall holding 20 rows, a line below it.
  Rect heading, firstRow, lastRow, below, region;
  bool lastHovered = false;
  ui->style().button = kMarkA;
  const auto frame = [&] {
    return run([&] {
      ui->beginPanel("Rows", at(10, 10));
      ui->button("heading", {150.0f, 20.0f});
      heading = ui->lastItemRect();
      ui->beginScrollRegion("rows", {150.0f, 60.0f});
      for (int i = 0; i < 20; ++i) {
        ui->pushId(i);
        ui->button("row", {150.0f, 20.0f});
        if (i == 0) firstRow = ui->lastItemRect();
        if (i == 19) {
          lastRow = ui->lastItemRect();
          lastHovered = ui->itemHovered();
        }
        ui->popId();
      }
      ui->endScrollRegion();
      region = ui->lastItemRect();
      ui->text("below");
      below = ui->lastItemRect();
      ui->endPanel();
    });
  };
  frame();
  const Rect panel = *ui->panelRect("Rows");
  EXPECT_FLOAT_EQ(region.height(), 60.0f);
  EXPECT_EQ(firstRow.min, region.min);
  // The panel is as tall as the region, not its 20 rows.
  EXPECT_LT(panel.height(), 200.0f);
  EXPECT_GT(below.min.y, region.max.y);
  EXPECT_GT(lastRow.min.y, region.max.y);  // out of sight below
  moveTo(lastRow.center());
  frame();
  EXPECT_FALSE(lastHovered);  // clipped away: not under the mouse

  // The wheel over the region scrolls its rows, the heading and the line below stay.
  moveTo(region.center());
  frame();
  const Rect headingBefore = heading, belowBefore = below;
  input.wheel = -100.0f;  // far past the end: clamped to the last row
  frame();
  const DrawList list = frame();
  EXPECT_GT(ui->scrollRegionOffset("Rows", "rows"), 0.0f);
  EXPECT_EQ(heading.min, headingBefore.min);
  EXPECT_EQ(below.min, belowBefore.min);
  EXPECT_FLOAT_EQ(lastRow.max.y, region.max.y);
  EXPECT_LT(firstRow.max.y, region.min.y);
  // Every row's commands are clipped to the region.
  int rows = 0;
  for (const DrawCommand& c : list.commands())
    for (std::uint32_t i = c.indexOffset; i < c.indexOffset + c.indexCount; ++i)
      if (list.vertices()[list.indices()[i]].color == kMarkA &&
          list.vertices()[list.indices()[i]].pos.y > heading.max.y + 1.0f) {
        ++rows;
        EXPECT_TRUE(region.contains(c.clipRect));
      }
  EXPECT_GT(rows, 0);
  // The wheel elsewhere leaves it.
  const float offset = ui->scrollRegionOffset("Rows", "rows");
  moveTo(heading.center());
  input.wheel = 5.0f;
  frame();
  EXPECT_FLOAT_EQ(ui->scrollRegionOffset("Rows", "rows"), offset);
  moveTo(region.center());
  input.wheel = 100.0f;  // back to the top
  frame();
  frame();
  EXPECT_EQ(firstRow.min, region.min);
}

// ---- Tooltip -------------------------------------------------------------------------------

TEST_F(UiTest, TooltipAppearsAfterTheHoverDelayInFrames) {
  ui->style().tooltipDelayFrames = 5;
  ui->style().tooltipDelaySeconds = 1e9f;
  ui->style().tooltipBackground = kMarkA;
  ui->style().panelBackground = kMarkC;
  Rect rect;
  bool shown = false;
  const auto frame = [&] {
    return run([&] {
      ui->beginPanel("Panel", at(20, 20));
      ui->button("Hover me");
      rect = ui->lastItemRect();
      shown = ui->tooltip("Explains the button");
      ui->endPanel();
    });
  };
  frame();
  moveTo(rect.center());
  for (int i = 1; i < 5; ++i) {
    const DrawList list = frame();
    EXPECT_FALSE(shown) << "frame " << i;
    EXPECT_TRUE(verticesOf(list, kMarkA).empty());
  }
  DrawList list = frame();
  EXPECT_TRUE(shown);
  EXPECT_FALSE(verticesOf(list, kMarkA).empty());
  // Tooltips draw last, over everything.
  EXPECT_GT(firstVertexOf(list, kMarkA), firstVertexOf(list, kMarkC));
  // Leaving the item resets the delay.
  moveTo({700.0f, 590.0f});
  frame();
  moveTo(rect.center());
  frame();
  EXPECT_FALSE(shown);
}

TEST_F(UiTest, TooltipAppearsAfterTheHoverDelayInSeconds) {
  ui->style().tooltipDelayFrames = 1000;
  ui->style().tooltipDelaySeconds = 0.5f;
  input.deltaTime = 0.2f;
  Rect rect;
  bool shown = false;
  const auto frame = [&] {
    run([&] {
      ui->beginPanel("Panel", at(20, 20));
      ui->text("Hover this text");
      rect = ui->lastItemRect();
      shown = ui->tooltip("tip");
      ui->endPanel();
    });
  };
  frame();
  moveTo(rect.center());
  frame();  // 0 s
  EXPECT_FALSE(shown);
  frame();  // 0.2 s
  frame();  // 0.4 s
  EXPECT_FALSE(shown);
  frame();  // 0.6 s
  EXPECT_TRUE(shown);
}

// ---- Image and plot ------------------------------------------------------------------------

TEST_F(UiTest, ImageCarriesTextureIdFaceAndUvs) {
  const TextureRef cubeFace{TextureId{7}, 4};
  Rect rect;
  const DrawList list = run([&] {
    ui->beginPanel("Maps", at(20, 20));
    ui->image(cubeFace, {64.0f, 48.0f}, {0.0f, 1.0f}, {1.0f, 0.0f});
    rect = ui->lastItemRect();
    ui->text("after");
    ui->endPanel();
  });
  EXPECT_EQ(rect.size(), glm::vec2(64.0f, 48.0f));
  int imageCommands = 0;
  for (const DrawCommand& c : list.commands()) {
    if (c.texture.id.value != 7) {
      EXPECT_EQ(c.texture.id, ui->fontAtlas().textureId);
      continue;
    }
    ++imageCommands;
    EXPECT_EQ(c.texture, cubeFace);
    ASSERT_EQ(c.indexCount, 6u);
    for (std::uint32_t i = c.indexOffset; i < c.indexOffset + 6; ++i) {
      const Vertex& v = list.vertices()[list.indices()[i]];
      if (v.pos == rect.min) {
        EXPECT_EQ(v.uv, glm::vec2(0.0f, 1.0f));
      }
      if (v.pos == rect.max) {
        EXPECT_EQ(v.uv, glm::vec2(1.0f, 0.0f));
      }
      EXPECT_TRUE(rect.expand(0.01f).contains(v.pos));
    }
  }
  EXPECT_EQ(imageCommands, 1);
}

TEST_F(UiTest, PlotEmitsVerticesInsideItsRect) {
  const std::vector<float> times = {16.0f, 17.5f, 40.0f, 15.0f, -3.0f, 16.2f, 16.6f};
  const std::vector<float> budget(times.size(), 16.7f);
  Rect rect;
  PlotDesc desc;
  desc.color = kMarkA;
  desc.color2 = kMarkB;
  desc.min = 0.0f;
  desc.max = 33.0f;  // 40 and -3 are clamped
  desc.second = budget;
  desc.overlay = "16.6 ms";
  const DrawList list = run([&] {
    ui->beginPanel("Timing", at(20, 20));
    ui->plotLines("frame ms", times, desc);
    rect = ui->lastItemRect();
    ui->endPanel();
  });
  const std::vector<Vertex> first = verticesOf(list, kMarkA);
  const std::vector<Vertex> second = verticesOf(list, kMarkB);
  EXPECT_EQ(first.size(), 4u * (times.size() - 1));
  EXPECT_EQ(second.size(), 4u * (budget.size() - 1));
  for (const std::vector<Vertex>* series : {&first, &second}) {
    for (const Vertex& v : *series) {
      EXPECT_TRUE(rect.contains(v.pos)) << v.pos.x << ", " << v.pos.y;
    }
  }
  // Auto range: the lines span the whole height.
  const DrawList autoList = run([&] {
    ui->beginPanel("Timing", at(20, 20));
    PlotDesc autoDesc;
    autoDesc.color = kMarkA;
    ui->plotLines("frame ms", times, autoDesc);
    rect = ui->lastItemRect();
    ui->endPanel();
  });
  float top = 1e9f;
  float bottom = -1e9f;
  for (const Vertex& v : verticesOf(autoList, kMarkA)) {
    top = std::min(top, v.pos.y);
    bottom = std::max(bottom, v.pos.y);
    EXPECT_TRUE(rect.contains(v.pos));
  }
  EXPECT_NEAR(top, rect.min.y + 2.0f, 1.0f);
  EXPECT_NEAR(bottom, rect.max.y - 2.0f, 1.0f);
}

// ---- Draw list -----------------------------------------------------------------------------

TEST_F(UiTest, DrawListCommandsHaveValidRangesAndClipRects) {
  bool check = true;
  int n = 2;
  float f = 0.3f;
  int choice = 1;
  const std::vector<float> values = {1, 3, 2, 5, 4};
  const auto frame = [&] {
    return run([&] {
      if (ui->beginPanel("Settings", at(10, 10))) {
        ui->text("Specula \u2192 debug");
        ui->textf("%d objects, %.1f ms", 12, 3.25);
        ui->button("Reset");
        ui->sameLine();
        ui->checkbox("Mirror", &check);
        ui->separator();
        ui->indent();
        ui->sliderInt("Depth", &n, 0, 6);
        ui->unindent();
        ui->sliderFloat("Gloss", &f, 0.0f, 1.0f, "%.2f");
        ui->combo("Method", &choice, {"a", "b"});
        if (ui->collapsingHeader("More", true)) {
          ui->image({TextureId{3}, 0}, {32.0f, 32.0f});
          ui->plotLines("plot", values);
        }
      }
      ui->endPanel();
      PanelDesc fixed = at(300, 10);
      fixed.size = {150.0f, 90.0f};
      if (ui->beginPanel("Fixed##2", fixed)) {
        for (int i = 0; i < 10; ++i) ui->textf("line %d", i);
      }
      ui->endPanel();
    });
  };
  frame();
  const DrawList list = frame();
  ASSERT_FALSE(list.commands().empty());
  EXPECT_EQ(list.displaySize, input.displaySize);
  EXPECT_EQ(list.fontAtlas, &ui->fontAtlas());
  std::uint32_t expectedOffset = 0;
  for (const DrawCommand& c : list.commands()) {
    EXPECT_GT(c.indexCount, 0u);
    EXPECT_EQ(c.indexCount % 3, 0u);
    EXPECT_EQ(c.indexOffset, expectedOffset);  // contiguous, in order
    expectedOffset = c.indexOffset + c.indexCount;
    EXPECT_LE(c.clipRect.min.x, c.clipRect.max.x);
    EXPECT_LE(c.clipRect.min.y, c.clipRect.max.y);
    EXPECT_TRUE((Rect{{0.0f, 0.0f}, input.displaySize}.contains(c.clipRect)));
  }
  EXPECT_EQ(expectedOffset, list.indices().size());
  for (std::uint32_t index : list.indices()) EXPECT_LT(index, list.vertices().size());
  for (const Vertex& v : list.vertices()) {
    EXPECT_TRUE(std::isfinite(v.pos.x) && std::isfinite(v.pos.y));
    EXPECT_GE(v.uv.x, 0.0f);
    EXPECT_LE(v.uv.x, 1.0f);
    EXPECT_GE(v.uv.y, 0.0f);
    EXPECT_LE(v.uv.y, 1.0f);
  }
}

TEST(DrawListTest, AppendRebasesIndicesAndMergesCommands) {
  DrawList a;
  a.addRectFilled({{0, 0}, {10, 10}}, rgba(1, 2, 3));
  DrawList b;
  b.addRectFilled({{5, 5}, {20, 20}}, rgba(4, 5, 6));
  b.setClipRect({{0, 0}, {8, 8}});
  b.addRectFilled({{1, 1}, {2, 2}}, rgba(7, 8, 9));
  b.addRectFilled({{50, 50}, {60, 60}}, rgba(7, 8, 9));  // outside the clip: dropped
  a.append(b);
  ASSERT_EQ(a.vertices().size(), 12u);
  ASSERT_EQ(a.commands().size(), 2u);  // same state merges, the clipped one does not
  EXPECT_EQ(a.commands()[0].indexCount, 12u);
  EXPECT_EQ(a.commands()[1].indexOffset, 12u);
  EXPECT_EQ(a.commands()[1].clipRect, (Rect{{0.0f, 0.0f}, {8.0f, 8.0f}}));
  EXPECT_EQ(a.indices()[6], 4u);
  EXPECT_EQ(a.vertices()[a.indices()[12]].color, rgba(7, 8, 9));
}

// ---- Font ----------------------------------------------------------------------------------

TEST(UiFontTest, MissingFontIsAClearError) {
  Result<Ui> ui = Ui::create(UiDesc{"/nonexistent/font.ttf"});
  ASSERT_FALSE(ui);
  EXPECT_NE(ui.error().message.find("/nonexistent/font.ttf"), std::string::npos);
  EXPECT_EQ(ui.error().message.find('\n'), std::string::npos);
  Result<Font> notAFont = Font::fromMemory({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13}, "junk", 15);
  ASSERT_FALSE(notAFont);
  EXPECT_NE(notAFont.error().message.find("junk"), std::string::npos);
}

TEST(UiFontTest, AtlasIsBakedAtTheFramebufferScale) {
  Result<Font> font1 = Font::load(defaultFontPath(), 15.0f, 1.0f);
  ASSERT_TRUE(font1) << font1.error().message;
  Result<Font> font2 = Font::load(defaultFontPath(), 15.0f, 2.0f);
  ASSERT_TRUE(font2) << font2.error().message;
  const Glyph& a1 = font1->glyph(U'A');
  const Glyph& a2 = font2->glyph(U'A');
  EXPECT_NEAR(static_cast<float>(a2.y1 - a2.y0), 2.0f * static_cast<float>(a1.y1 - a1.y0), 2.0f);
  // Logical metrics agree; the texels do not.
  EXPECT_NEAR(font1->lineHeight(), font2->lineHeight(), 0.5f);
  EXPECT_NEAR(font1->measure("Hello").x, font2->measure("Hello").x, 1.0f);
  EXPECT_GT(font2->atlas().height, font1->atlas().height);
  // Solid block, glyph coverage present.
  const FontAtlas& atlas = font1->atlas();
  const auto texel = [&](glm::vec2 uv) {
    const int x = static_cast<int>(uv.x * static_cast<float>(atlas.width));
    const int y = static_cast<int>(uv.y * static_cast<float>(atlas.height));
    return atlas.alpha[static_cast<std::size_t>(y * atlas.width + x)];
  };
  EXPECT_EQ(texel(atlas.whiteUv), 255);
  int covered = 0;
  for (int y = a1.y0; y < a1.y1; ++y) {
    for (int x = a1.x0; x < a1.x1; ++x) {
      const glm::vec2 uv =
          a1.uv0 +
          (glm::vec2(static_cast<float>(x - a1.x0), static_cast<float>(y - a1.y0)) + 0.5f) /
              glm::vec2(static_cast<float>(atlas.width), static_cast<float>(atlas.height));
      covered += texel(uv) > 128 ? 1 : 0;
    }
  }
  EXPECT_GT(covered, 10);
  // Symbols for the UI, and '?' for what is missing.
  EXPECT_TRUE(font1->hasGlyph(U'\u25B6'));
  EXPECT_TRUE(font1->hasGlyph(U'\u2713'));
  EXPECT_EQ(font1->glyph(U'\u4E2D').codepoint, U'?');
  // Rebaking on a scale change bumps the revision.
  const std::uint64_t revision = font1->atlas().revision;
  font1->setFramebufferScale(2.0f);
  EXPECT_GT(font1->atlas().revision, revision);
  EXPECT_EQ(font1->atlas().height, font2->atlas().height);
}

TEST(UiFontTest, DecodesUtf8) {
  const std::string_view text = "a\xC2\xB0\xE2\x86\x92\xF0\x9F\x98\x80\xFFz";
  std::size_t pos = 0;
  std::vector<char32_t> out;
  while (pos < text.size()) out.push_back(decodeUtf8(text, &pos));
  EXPECT_EQ(out, (std::vector<char32_t>{U'a', U'\u00B0', U'\u2192', U'\U0001F600', 0xFFFD, U'z'}));
}

TEST_F(UiTest, TextIsCrispAtTwiceTheScale) {
  input.framebufferScale = 2.0f;
  const DrawList list = run([&] {
    ui->beginPanel("HiDPI", at(10.25f, 10.0f));
    ui->text("Sharp");
    ui->endPanel();
  });
  EXPECT_EQ(list.framebufferScale, 2.0f);
  EXPECT_EQ(ui->font().framebufferScale(), 2.0f);
  // Every glyph corner lands on a whole framebuffer pixel.
  int glyphVertices = 0;
  for (const Vertex& v : list.vertices()) {
    if (v.color != ui->style().text || v.uv == ui->fontAtlas().whiteUv) continue;
    ++glyphVertices;
    EXPECT_FLOAT_EQ(v.pos.x * 2.0f, std::round(v.pos.x * 2.0f));
    EXPECT_FLOAT_EQ(v.pos.y * 2.0f, std::round(v.pos.y * 2.0f));
  }
  EXPECT_GT(glyphVertices, 4 * 5);
}

}  // namespace
}  // namespace specula::ui
