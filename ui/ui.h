// Ui: Specula's immediate-mode debug overlay, in the manner of Dear ImGui. Each frame the
// caller describes panels and widgets; widgets edit the caller's variables through pointers and
// return "pressed/changed this frame"; the frame ends in a DrawList for a backend to draw.
// The Ui keeps only ids, panel rectangles and a little per-id state. No GL, no window system.
//
// A frame:
//   ui.beginFrame(input);
//   if (ui.beginPanel("Settings")) {          // false when collapsed: skip its widgets
//     ui.checkbox("Reflections", &enabled);
//     ui.sliderInt("Depth", &depth, 0, 8);
//   }
//   ui.endPanel();                              // always, like ImGui::End
//   const DrawList& list = ui.endFrame();       // hand to GlRenderer::render
//
// Sections of ui.cpp: frame, panels, layout, behaviour; widgets.cpp: the widgets.
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/base/result.h"
#include "ui/draw_list.h"
#include "ui/font.h"
#include "ui/input.h"
#include "ui/style.h"
#include "ui/types.h"

namespace specula::ui {

struct UiDesc {
  std::string fontPath;           // empty: defaultFontPath() (DejaVu Sans)
  float fontSize = 15.0f;         // logical pixels
  float framebufferScale = 1.0f;  // initial bake; beginFrame rebakes when Input's scale differs
};

struct PanelDesc {
  glm::vec2 position{16.0f, 16.0f};  // top-left on first appearance; remembered afterwards
  // Outer size (title bar included). Zero in an axis: the panel sizes itself to its content in
  // that axis each frame. A fixed size clips the content; a fixed height scrolls with the wheel
  // when the content does not fit.
  glm::vec2 size{0.0f, 0.0f};
  bool startCollapsed = false;  // state on first appearance
  bool movable = true;          // drag the title bar to move it
  // The caller places the panel: `position` applies every frame (not only the first) and the
  // panel cannot be dragged; a layout (the viewer's columns) owns where it goes.
  bool placed = false;
  bool collapsible = true;      // the title bar's triangle collapses it to the title bar
};

// A slider's ranges (Ui::sliderInt, sliderFloat): what dragging covers and what typing reaches.
struct SliderLimits {
  double min = 0.0, max = 1.0;            // the drag span, min <= max
  double typedMin = 0.0, typedMax = 1.0;  // typing and arrows, typedMin <= min, max <= typedMax
  double step = 0.0;                      // dragged values are multiples of it; 0: any (integers: 1)
  // Dragging and typing reach the same [min, max] in steps of `step`.
  static SliderLimits span(double min, double max, double step = 0.0) {
    return {min, max, min, max, step};
  }
};

struct PlotDesc {
  // Vertical range; NaN: from the values (both series). Values outside are clamped.
  float min = std::numeric_limits<float>::quiet_NaN();
  float max = std::numeric_limits<float>::quiet_NaN();
  glm::vec2 size{0.0f, 0.0f};     // zero: Style::itemWidth x Style::plotHeight
  std::span<const float> second;  // an optional second series, drawn over the first
  Color color = 0;                // zero: Style::plotLine
  Color color2 = 0;               // zero: Style::plotLine2
  std::string_view overlay;       // text in the plot's top-left corner, e.g. "16.7 ms"
};

class Ui {
 public:
  // Loads the font; fails with a message naming the font file when it is missing.
  static Result<Ui> create(const UiDesc& desc = {});

  Ui(Ui&&) noexcept;
  Ui& operator=(Ui&&) noexcept;
  ~Ui();

  Style& style() { return mStyle; }
  const Font& font() const { return *mFont; }
  FontAtlas& fontAtlas() { return mFont->atlas(); }  // the backend uploads it and sets its id

  // ---- Frame -------------------------------------------------------------------------------
  void beginFrame(const Input& input);  // starts a frame; precondition: no frame open
  const DrawList& endFrame();           // ends it; the list stays valid until the next beginFrame
  // Whether the overlay uses the mouse / keyboard: the viewer should then not move its camera.
  // Valid after beginFrame (from last frame's rectangles) and updated by endFrame.
  bool wantsMouse() const { return mWantsMouse; }
  bool wantsKeyboard() const { return mWantsKeyboard; }

  // ---- Panels ------------------------------------------------------------------------------
  // Begins a panel (ids: its title, "##" hides a suffix); returns false when it is collapsed,
  // then only its title bar is drawn. Call endPanel() either way. Panels do not nest.
  bool beginPanel(std::string_view title, const PanelDesc& desc = {});
  void endPanel();
  // Last frame's outer rectangle of a panel (its title bar only when collapsed), if it exists.
  std::optional<Rect> panelRect(std::string_view title) const;
  // What a panel would take sized to its content (outer size, title bar included; the title
  // bar alone when collapsed), from last frame's items, and whether it is collapsed: what a
  // layout needs to place it. Empty for a panel never begun.
  struct PanelNeed {
    glm::vec2 natural{0.0f};
    bool collapsed = false;
  };
  std::optional<PanelNeed> panelNeed(std::string_view title) const;

  // ---- Ids ---------------------------------------------------------------------------------
  void pushId(std::string_view label);  // scopes the ids of the widgets that follow
  void pushId(int value);               // e.g. a loop index
  void popId();
  Id makeId(std::string_view label) const;  // the id a widget with this label would get here

  // ---- Layout (inside a panel) -------------------------------------------------------------
  void sameLine(float spacing = -1.0f);  // next item to the right of the last (-1: style spacing)
  void spacing();                        // an empty vertical gap of one item spacing
  void indent(float width = 0.0f);       // shifts the following items right (0: Style::indent)
  void unindent(float width = 0.0f);
  void separator();                                      // a horizontal line across the panel
  // A region of `size` (zero width: the available width) placed as one item, whose items, those
  // submitted until endScrollRegion(), are clipped to it and scroll with the wheel while the
  // mouse is over it (its own offset, kept per id, apart from a fixed-height panel's). A thumb
  // on its right shows the position when they do not fit. Regions do not nest.
  void beginScrollRegion(std::string_view label, glm::vec2 size);
  void endScrollRegion();
  // Pixels a panel's region (begun directly in the panel, no pushId) is scrolled up.
  float scrollRegionOffset(std::string_view panelTitle, std::string_view label) const;
  Rect lastItemRect() const { return mLastItemRect; }    // previous item's frame (no label)
  bool itemHovered() const { return mLastItemHovered; }  // the mouse is over the previous item

  // ---- Widgets (inside a panel) ------------------------------------------------------------
  void text(std::string_view text);  // UTF-8, "\n" for more lines
  void textf(const char* format, ...) __attribute__((format(printf, 2, 3)));  // printf-style
  void textColored(Color color, std::string_view text);
  bool button(std::string_view label, glm::vec2 size = {0.0f, 0.0f});  // true on release inside
  bool checkbox(std::string_view label, bool* value);                  // true when *value toggled
  // Drag or click to set, clamped to [min, max]. Clicking focuses it for the keyboard: Tab and
  // shift+Tab cycle the focus between sliders, arrows step, typing digits enters a value
  // (Backspace deletes, Enter commits, Escape cancels); Enter or Escape leave the slider.
  // True when *value changed this frame. `valueText`, when not empty, is shown instead of the
  // number (a value with a name: "scene (2)").
  bool sliderInt(std::string_view label, int* value, int min, int max,
                 std::string_view valueText = {});
  bool sliderFloat(std::string_view label, float* value, float min, float max,
                   const char* format = "%.3f");
  // The same over a drag span narrower than what typing reaches: dragging covers
  // [limits.min, limits.max] in steps of limits.step (a slider of a value whose accepted range
  // is too wide to drag: a depth of 0 to 64 drags over 0 to 16, one step per ten pixels);
  // typing and the arrows reach [limits.typedMin, limits.typedMax]. A value beyond the drag
  // span is shown with its grab at that end.
  bool sliderInt(std::string_view label, int* value, const SliderLimits& limits,
                 std::string_view valueText = {});
  bool sliderFloat(std::string_view label, float* value, const SliderLimits& limits,
                   const char* format = "%.3f");
  // A box showing items[*current]; a click opens a list drawn over everything, a click on an
  // item selects it and closes it. True when *current changed.
  bool combo(std::string_view label, int* current, std::span<const std::string_view> items);
  bool combo(std::string_view label, int* current, std::span<const std::string> items);
  bool combo(std::string_view label, int* current, std::initializer_list<std::string_view> items);
  // A full-width header that opens and closes on click (state kept per id); returns whether it
  // is open, i.e. whether to submit its contents.
  bool collapsingHeader(std::string_view label, bool defaultOpen = false);
  // Shows `text` near the mouse once the previous item has been hovered long enough
  // (Style::tooltipDelaySeconds / tooltipDelayFrames). Returns whether it was shown. A text
  // item's id is its text, so text that changes every frame restarts the delay every frame.
  bool tooltip(std::string_view text);
  // A textured rectangle of `size` logical pixels: a 2D texture, or a cube map face
  // (texture.layer = 0..5) registered with the backend. uv0 is the top-left, uv1 the bottom-right;
  // pass uv0 = (0, 1), uv1 = (1, 0) to show a GL-rendered image (row 0 at the bottom) upright.
  void image(TextureRef texture, glm::vec2 size, glm::vec2 uv0 = {0.0f, 0.0f},
             glm::vec2 uv1 = {1.0f, 1.0f}, Color tint = rgba(255, 255, 255));
  // A line plot of `values` (oldest first) with the label to its right; hovering shows the
  // value under the mouse.
  void plotLines(std::string_view label, std::span<const float> values, const PlotDesc& desc = {});

  // ---- State for tests and tools -----------------------------------------------------------
  Id focusedId() const { return mFocusId; }  // the slider the keyboard edits, 0 when none
  Id activeId() const { return mActiveId; }  // the item the mouse holds, 0 when none
  bool popupOpen() const { return mOpenPopup != 0; }
  int frameCount() const { return mFrame; }

 private:
  struct Panel;
  Ui();

  // Frame input derived in beginFrame.
  bool clicked(MouseButton b = MouseButton::Left) const;
  bool released(MouseButton b = MouseButton::Left) const;
  bool down(MouseButton b = MouseButton::Left) const;

  Panel* findPanel(Id id) const;
  void bringToFront(Panel* panel);
  Panel& current();
  float frameHeight() const;
  float availableWidth() const;
  // Places an item of `size` at the layout cursor. Items that stretch across the panel
  // (headers, separators) pass the width they need at least, so that they widen an
  // auto-sized panel only that far; -1: the item does not stretch.
  Rect placeItem(glm::vec2 size, float stretchMinWidth = -1.0f);
  // The item just placed: records it as the last item and decides whether it is hovered.
  bool itemAdd(Id id, const Rect& rect);
  bool itemHoverable(Id id, const Rect& rect) const;
  struct ButtonState {
    bool hovered = false;
    bool held = false;
    bool pressed = false;  // released over the item after being pressed on it
  };
  ButtonState buttonBehavior(Id id, const Rect& rect);
  bool sliderScalar(std::string_view label, double* value, const SliderLimits& limits,
                    bool integer, const char* format, std::string_view valueText = {});
  bool comboImpl(std::string_view label, int* current, int count,
                 std::string_view (*itemAt)(const void*, int), const void* items);
  void drawTooltip(std::string_view text);
  void drawArrow(glm::vec2 center, float size, bool down, Color color);
  // The 3-pixel thumb of a scrolled list (a fixed-height panel, a scroll region): `track`
  // pixels tall from `trackTop`, `visible` of `content` pixels shown, `scroll` of them above.
  void drawScrollThumb(DrawList& draw, glm::vec2 trackTop, float track, float visible,
                       float content, float scroll) const;

  Style mStyle;
  std::unique_ptr<Font> mFont;

  // Frame input.
  Input mInput;
  std::array<bool, kMouseButtonCount> mDown{};
  std::array<bool, kMouseButtonCount> mClicked{};
  std::array<bool, kMouseButtonCount> mReleased{};
  std::array<bool, kMouseButtonCount> mPressOnUi{};  // the held button went down on the UI
  int mFrame = 0;
  bool mInFrame = false;

  // Panels, back to front (z-order); a panel not begun this frame keeps its state but is not drawn.
  std::vector<std::unique_ptr<Panel>> mPanels;
  Panel* mCurrent = nullptr;
  Panel* mHoveredPanel = nullptr;  // topmost panel under the mouse (last frame's rectangles)
  bool mMouseOverPopup = false;
  std::vector<Id> mIdStack;

  // Interaction state, by id.
  Id mActiveId = 0;
  bool mActiveSeen = false;  // the active item was submitted this frame
  glm::vec2 mDragOffset{0.0f};
  Id mFocusId = 0;
  bool mFocusClaimed = false;       // a click this frame landed on a focusable item
  std::vector<Id> mFocusOrder;      // focusable items in submission order, this frame
  std::vector<Id> mFocusOrderPrev;  // and last frame (Tab moves through it)
  bool mEditing = false;            // the focused slider is being typed into
  std::string mEditText;
  Id mOpenPopup = 0;
  bool mPopupSeen = false;
  Rect mPopupRect;      // this frame's
  Rect mPopupRectPrev;  // last frame's: decides what the mouse is over
  std::unordered_map<Id, bool> mOpenHeaders;

  // The scroll region being filled: the panel's layout state it replaced, restored at its end.
  struct ScrollRegion {
    Id id = 0;
    Rect rect;
    float top = 0.0f;  // where its content starts (rect.min.y scrolled)
    float cursorY = 0.0f, lineBottom = 0.0f, contentMaxX = 0.0f;
    glm::vec2 contentMax{0.0f};
    Rect clip;
  };
  std::optional<ScrollRegion> mRegion;
  // Per region id: pixels scrolled up, and last frame's content height.
  std::unordered_map<Id, glm::vec2> mRegionScroll;

  // Hover timing for tooltips: the item hovered last frame and for how long.
  Id mHoverItem = 0;
  Id mPrevHoverItem = 0;
  int mPrevHoverFrames = 0;
  float mPrevHoverSeconds = 0.0f;

  Id mLastItemId = 0;
  Rect mLastItemRect;
  bool mLastItemHovered = false;

  DrawList mPopups;    // combo lists, over every panel
  DrawList mTooltips;  // over the popups
  DrawList mOutput;
  bool mWantsMouse = false;
  bool mWantsKeyboard = false;
};

}  // namespace specula::ui
