// The overlay's frame, panels, ids, layout and item behaviour (see ui.h); the widgets are in
// widgets.cpp. No GL. Sections: creation, frame, panels, ids, layout, behaviour.
#include "ui/ui.h"

#include <algorithm>
#include <cmath>

#include "core/base/check.h"
#include "ui/id.h"
#include "ui/panel.h"

namespace specula::ui {

// ---- Creation ------------------------------------------------------------------------------

Ui::Ui() = default;
Ui::Ui(Ui&&) noexcept = default;
Ui& Ui::operator=(Ui&&) noexcept = default;
Ui::~Ui() = default;

Result<Ui> Ui::create(const UiDesc& desc) {
  const std::string path = desc.fontPath.empty() ? std::string(defaultFontPath()) : desc.fontPath;
  Result<Font> font = Font::load(path, desc.fontSize, desc.framebufferScale);
  if (!font) return font.error();
  Ui ui;
  ui.mFont = std::make_unique<Font>(std::move(font).value());
  return ui;
}

// ---- Frame ---------------------------------------------------------------------------------

bool Ui::clicked(MouseButton b) const { return mClicked[static_cast<std::size_t>(b)]; }
bool Ui::released(MouseButton b) const { return mReleased[static_cast<std::size_t>(b)]; }
bool Ui::down(MouseButton b) const { return mDown[static_cast<std::size_t>(b)]; }

namespace {

Rect displayRect(const Input& input) {
  if (input.displaySize.x <= 0.0f || input.displaySize.y <= 0.0f) {
    return Rect{glm::vec2(-1e6f), glm::vec2(1e6f)};  // size unknown (tests): no limit
  }
  return Rect{glm::vec2(0.0f), input.displaySize};
}

}  // namespace

void Ui::beginFrame(const Input& input) {
  SPECULA_CHECK_MSG(!mInFrame, "beginFrame called twice without endFrame");
  mInFrame = true;
  ++mFrame;
  mInput = input;
  if (input.framebufferScale > 0.0f && input.framebufferScale != mFont->framebufferScale()) {
    mFont->setFramebufferScale(input.framebufferScale);
  }

  // Buttons: a press reported only as an event (released again before this frame) still
  // counts as down for this one frame, so the release is seen on the next.
  for (std::size_t b = 0; b < kMouseButtonCount; ++b) {
    const bool previous = mDown[b];
    const bool now = input.mouseDown[b] || (input.mousePressed[b] && !previous);
    mClicked[b] = now && !previous;
    mReleased[b] = !now && previous;
    mDown[b] = now;
  }

  // What the mouse is over, from last frame's rectangles: an open popup first, then panels
  // front to back.
  const glm::vec2 mouse = input.mousePos;
  mMouseOverPopup = mOpenPopup != 0 && mPopupRectPrev.contains(mouse);
  mHoveredPanel = nullptr;
  if (!mMouseOverPopup) {
    for (auto it = mPanels.rbegin(); it != mPanels.rend(); ++it) {
      Panel& panel = **it;
      if (panel.lastFrame == mFrame - 1 && panel.rect().contains(mouse)) {
        mHoveredPanel = &panel;
        break;
      }
    }
  }
  for (std::size_t b = 0; b < kMouseButtonCount; ++b) {
    if (mClicked[b]) mPressOnUi[b] = mHoveredPanel != nullptr || mMouseOverPopup;
    if (!mDown[b]) mPressOnUi[b] = false;
  }
  if (clicked() && mHoveredPanel != nullptr) bringToFront(mHoveredPanel);

  // Tab moves the keyboard focus through last frame's sliders.
  if (input.keyPressed(Key::Tab) && !mFocusOrderPrev.empty()) {
    const auto it = std::find(mFocusOrderPrev.begin(), mFocusOrderPrev.end(), mFocusId);
    const std::size_t n = mFocusOrderPrev.size();
    if (it == mFocusOrderPrev.end()) {
      mFocusId = input.shift ? mFocusOrderPrev.back() : mFocusOrderPrev.front();
    } else {
      const auto i = static_cast<std::size_t>(it - mFocusOrderPrev.begin());
      mFocusId = mFocusOrderPrev[input.shift ? (i + n - 1) % n : (i + 1) % n];
    }
    mEditing = false;
  }

  mIdStack.clear();
  mFocusOrder.clear();
  mFocusClaimed = false;
  mActiveSeen = false;
  mPopupSeen = false;
  mPopupRect = Rect{};
  mHoverItem = 0;
  mLastItemId = 0;
  mLastItemRect = Rect{};
  mLastItemHovered = false;
  for (DrawList* list : {&mPopups, &mTooltips}) {
    list->clear();
    list->setFont(mFont.get());
    list->setClipRect(displayRect(input));
  }

  bool pressHeld = false;
  for (std::size_t b = 0; b < kMouseButtonCount; ++b) pressHeld = pressHeld || mPressOnUi[b];
  mWantsMouse = mHoveredPanel != nullptr || mMouseOverPopup || mActiveId != 0 || pressHeld;
  mWantsKeyboard = mFocusId != 0 || mOpenPopup != 0;
}

const DrawList& Ui::endFrame() {
  SPECULA_CHECK_MSG(mInFrame, "endFrame without beginFrame");
  SPECULA_CHECK_MSG(mCurrent == nullptr, "a panel was begun but not ended");
  mInFrame = false;

  // An item that held the mouse but was not submitted this frame (its panel closed) lets go.
  if (mActiveId != 0 && (!mActiveSeen || !down())) mActiveId = 0;
  // A click anywhere but on a slider takes the keyboard focus away; so does a vanished slider.
  if (clicked() && !mFocusClaimed) mFocusId = 0;
  if (mFocusId != 0 &&
      std::find(mFocusOrder.begin(), mFocusOrder.end(), mFocusId) == mFocusOrder.end()) {
    mFocusId = 0;
  }
  if (mFocusId == 0) mEditing = false;
  mFocusOrderPrev.swap(mFocusOrder);
  if (mOpenPopup != 0 && !mPopupSeen) mOpenPopup = 0;
  mPopupRectPrev = mOpenPopup != 0 ? mPopupRect : Rect{};

  if (mHoverItem != 0 && mHoverItem == mPrevHoverItem) {
    ++mPrevHoverFrames;
    mPrevHoverSeconds += mInput.deltaTime;
  } else {
    mPrevHoverItem = mHoverItem;
    mPrevHoverFrames = mHoverItem != 0 ? 1 : 0;
    mPrevHoverSeconds = 0.0f;
  }

  // Panels back to front, then the popups and tooltips over all of them.
  mOutput.clear();
  bool overPanel = false;
  for (const auto& panel : mPanels) {
    if (panel->lastFrame != mFrame) continue;
    mOutput.append(panel->draw);
    overPanel = overPanel || panel->rect().contains(mInput.mousePos);
  }
  mOutput.append(mPopups);
  mOutput.append(mTooltips);
  mOutput.displaySize = mInput.displaySize;
  mOutput.framebufferScale = mFont->framebufferScale();
  mOutput.fontAtlas = &mFont->atlas();

  bool pressHeld = false;
  for (std::size_t b = 0; b < kMouseButtonCount; ++b) pressHeld = pressHeld || mPressOnUi[b];
  mWantsMouse = overPanel || (mOpenPopup != 0 && mPopupRect.contains(mInput.mousePos)) ||
                mActiveId != 0 || pressHeld;
  mWantsKeyboard = mFocusId != 0 || mOpenPopup != 0;
  return mOutput;
}

// ---- Panels --------------------------------------------------------------------------------

Ui::Panel* Ui::findPanel(Id id) const {
  for (const auto& panel : mPanels) {
    if (panel->id == id) return panel.get();
  }
  return nullptr;
}

void Ui::bringToFront(Panel* panel) {
  const auto it = std::find_if(mPanels.begin(), mPanels.end(),
                               [panel](const auto& p) { return p.get() == panel; });
  SPECULA_CHECK(it != mPanels.end());
  std::rotate(it, it + 1, mPanels.end());
}

Ui::Panel& Ui::current() {
  SPECULA_CHECK_MSG(mCurrent != nullptr,
                    "widgets must be submitted between beginPanel and endPanel");
  return *mCurrent;
}

float Ui::frameHeight() const { return mFont->lineHeight() + 2.0f * mStyle.framePadding.y; }

std::optional<Rect> Ui::panelRect(std::string_view title) const {
  const Panel* panel = findPanel(hashLabel(title, 0));
  if (panel == nullptr) return std::nullopt;
  return panel->rect();
}

std::optional<Ui::PanelNeed> Ui::panelNeed(std::string_view title) const {
  const Panel* panel = findPanel(hashLabel(title, 0));
  if (panel == nullptr) return std::nullopt;
  const float titleHeight = frameHeight();
  PanelNeed need;
  need.collapsed = panel->collapsed;
  need.natural.x = std::max(panel->contentWidth + 2.0f * mStyle.panelPadding.x, panel->titleWidth);
  need.natural.y = panel->collapsed
                       ? titleHeight
                       : titleHeight + panel->contentHeight + 2.0f * mStyle.panelPadding.y;
  return need;
}

bool Ui::beginPanel(std::string_view title, const PanelDesc& desc) {
  SPECULA_CHECK_MSG(mInFrame, "beginPanel outside beginFrame/endFrame");
  SPECULA_CHECK_MSG(mCurrent == nullptr, "panels do not nest: call endPanel first");
  const Id id = hashLabel(title, 0);
  Panel* panel = findPanel(id);
  if (panel == nullptr) {
    auto created = std::make_unique<Panel>();
    created->id = id;
    created->pos = desc.position;
    created->collapsed = desc.startCollapsed;
    panel = created.get();
    mPanels.push_back(std::move(created));  // new panels open in front
  }
  SPECULA_CHECK_MSG(panel->lastFrame != mFrame, "a panel was begun twice in one frame");
  Panel& p = *panel;
  mCurrent = panel;
  p.lastFrame = mFrame;
  p.title = std::string(displayText(title));
  p.fixedSize = desc.size;
  if (desc.placed) p.pos = desc.position;
  p.movable = desc.movable && !desc.placed;
  p.collapsible = desc.collapsible;
  mIdStack.push_back(id);

  const float titleHeight = frameHeight();
  const float arrowSpace = p.collapsible ? titleHeight : mStyle.framePadding.x;
  p.titleWidth = arrowSpace + mFont->measure(p.title).x + 2.0f * mStyle.framePadding.x;
  p.width = p.autoWidth() ? std::max(p.contentWidth + 2.0f * mStyle.panelPadding.x, p.titleWidth)
                          : p.fixedSize.x;

  // Title bar behaviour, before anything is laid out so a move applies this frame.
  const Rect titleRect{p.pos, p.pos + glm::vec2(p.width, titleHeight)};
  const Rect arrowRect{p.pos, p.pos + glm::vec2(arrowSpace, titleHeight)};
  const bool panelHovered = mHoveredPanel == panel;
  if (p.collapsible) {
    const Id collapseId = hashLabel("#collapse", id);
    if (panelHovered && clicked() && arrowRect.contains(mInput.mousePos) &&
        (mActiveId == 0 || mActiveId == collapseId)) {
      mActiveId = collapseId;
    }
    if (mActiveId == collapseId) {
      mActiveSeen = true;
      if (released()) {
        if (arrowRect.contains(mInput.mousePos)) p.collapsed = !p.collapsed;
        mActiveId = 0;
      }
    }
  }
  if (p.movable) {
    const Id moveId = hashLabel("#move", id);
    if (panelHovered && clicked() && mActiveId == 0 && titleRect.contains(mInput.mousePos) &&
        !(p.collapsible && arrowRect.contains(mInput.mousePos))) {
      mActiveId = moveId;
      mDragOffset = mInput.mousePos - p.pos;
    }
    if (mActiveId == moveId) {
      mActiveSeen = true;
      if (down()) {
        p.pos = mInput.mousePos - mDragOffset;
        // Keep a grip of the title bar on screen so the panel can always be dragged back.
        if (mInput.displaySize.x > 0.0f && mInput.displaySize.y > 0.0f) {
          const float grip = std::min(32.0f, p.width);
          p.pos.x = std::clamp(p.pos.x, grip - p.width, mInput.displaySize.x - grip);
          p.pos.y = std::clamp(p.pos.y, 0.0f, std::max(0.0f, mInput.displaySize.y - titleHeight));
        }
      }
    }
  }
  if (!p.autoHeight() && !p.collapsed && panelHovered && mInput.wheel != 0.0f) {
    p.scrollY -= mInput.wheel * 3.0f * mFont->lineHeight();
  }
  if (!p.autoHeight()) {
    const float visible = p.fixedSize.y - titleHeight - 2.0f * mStyle.panelPadding.y;
    p.scrollY = std::clamp(p.scrollY, 0.0f, std::max(0.0f, p.contentHeight - visible));
  } else {
    p.scrollY = 0.0f;
  }

  // Background and title bar first (their size is only known at endPanel), then the title.
  const Rect display = displayRect(mInput);
  const Rect outerClip{
      p.pos, p.pos + glm::vec2(p.autoWidth() ? 1e5f : p.fixedSize.x,
                               (p.autoHeight() || p.collapsed) ? (p.collapsed ? titleHeight : 1e5f)
                                                               : p.fixedSize.y)};
  p.draw.clear();
  p.draw.setFont(mFont.get());
  p.draw.setClipRect(outerClip.intersect(display));
  if (!p.collapsed) p.backgroundQuad = p.draw.addPlaceholderRect(mStyle.panelBackground);
  const bool frontmost = !mPanels.empty() && mPanels.back().get() == panel;
  p.titleQuad = p.draw.addPlaceholderRect(frontmost ? mStyle.titleBarActive : mStyle.titleBar);
  if (p.collapsible) {
    drawArrow(p.pos + glm::vec2(arrowSpace * 0.5f, titleHeight * 0.5f), mFont->lineHeight() * 0.5f,
              !p.collapsed, mStyle.text);
  }
  p.draw.addText(p.pos + glm::vec2(arrowSpace, mStyle.framePadding.y), mStyle.text, p.title);

  // Layout of the content.
  p.origin =
      p.pos + glm::vec2(mStyle.panelPadding.x, titleHeight + mStyle.panelPadding.y - p.scrollY);
  p.cursorY = p.origin.y;
  p.lineBottom = p.origin.y;
  p.indentX = 0.0f;
  p.sameLine = false;
  p.lastItem = Rect{p.origin, p.origin};
  p.contentMax = p.origin;
  p.contentMaxX = p.origin.x;
  const glm::vec2 inset = mStyle.panelPadding * 0.5f;
  p.clip = Rect{p.pos + glm::vec2(inset.x, titleHeight),
                glm::vec2(p.autoWidth() ? 1e5f : p.pos.x + p.fixedSize.x - inset.x,
                          p.autoHeight() ? 1e5f : p.pos.y + p.fixedSize.y - inset.y)}
               .intersect(display);
  if (p.collapsed) return false;
  p.draw.setClipRect(p.clip);
  return true;
}

void Ui::endPanel() {
  SPECULA_CHECK_MSG(!mRegion, "endPanel inside a scroll region (endScrollRegion first)");
  Panel& p = current();
  const float titleHeight = frameHeight();
  const float contentWidth = std::max(0.0f, p.contentMaxX - p.origin.x);
  const float contentHeight = std::max(0.0f, p.contentMax.y - p.origin.y);
  if (!p.collapsed) {
    p.contentWidth = contentWidth;
    p.contentHeight = contentHeight;
  }
  const float width = p.autoWidth()
                          ? std::max(contentWidth + 2.0f * mStyle.panelPadding.x, p.titleWidth)
                          : p.fixedSize.x;
  const float height = p.collapsed      ? titleHeight
                       : p.autoHeight() ? titleHeight + contentHeight + 2.0f * mStyle.panelPadding.y
                                        : p.fixedSize.y;
  p.size = glm::vec2(width, height);
  if (!p.collapsed) {
    p.draw.setPlaceholderRect(p.backgroundQuad,
                              Rect{p.pos + glm::vec2(0.0f, titleHeight), p.pos + p.size});
  }
  p.draw.setPlaceholderRect(p.titleQuad, Rect{p.pos, p.pos + glm::vec2(width, titleHeight)});

  p.draw.setClipRect(p.rect().intersect(displayRect(mInput)));
  if (!p.collapsed && !p.autoHeight()) {
    // A scroll position indicator when the content does not fit.
    const float visible = p.fixedSize.y - titleHeight - 2.0f * mStyle.panelPadding.y;
    if (p.contentHeight > visible && visible > 0.0f) {
      drawScrollThumb(p.draw, p.pos + glm::vec2(width - 5.0f, titleHeight + 2.0f),
                      p.fixedSize.y - titleHeight - 4.0f, visible, p.contentHeight, p.scrollY);
    }
  }
  p.draw.addRect(p.rect(), mStyle.border, mStyle.borderThickness);

  mIdStack.pop_back();
  mCurrent = nullptr;
  mLastItemId = 0;
  mLastItemRect = Rect{};
  mLastItemHovered = false;
}

// ---- Ids -----------------------------------------------------------------------------------

void Ui::pushId(std::string_view label) { mIdStack.push_back(makeId(label)); }

void Ui::pushId(int value) {
  mIdStack.push_back(hashInt(value, mIdStack.empty() ? 0 : mIdStack.back()));
}

void Ui::popId() {
  // The bottom entry belongs to the current panel (endPanel pops it).
  SPECULA_CHECK_MSG(mIdStack.size() > (mCurrent != nullptr ? 1u : 0u), "popId without pushId");
  mIdStack.pop_back();
}

Id Ui::makeId(std::string_view label) const {
  return hashLabel(label, mIdStack.empty() ? 0 : mIdStack.back());
}

// ---- Layout --------------------------------------------------------------------------------

void Ui::sameLine(float spacing) {
  Panel& p = current();
  p.sameLine = true;
  p.sameLineSpacing = spacing < 0.0f ? mStyle.itemSpacing.x : spacing;
}

void Ui::spacing() {
  Panel& p = current();
  p.cursorY += mStyle.itemSpacing.y;
  p.sameLine = false;
}

void Ui::indent(float width) { current().indentX += width > 0.0f ? width : mStyle.indent; }

void Ui::unindent(float width) {
  Panel& p = current();
  p.indentX = std::max(0.0f, p.indentX - (width > 0.0f ? width : mStyle.indent));
}

float Ui::availableWidth() const {
  const Panel& p = *mCurrent;
  // An auto-sized panel is as wide as last frame's widest item or its title (p.width).
  const float inner = p.width - 2.0f * mStyle.panelPadding.x;
  return std::max(1.0f, inner - p.indentX);
}

Rect Ui::placeItem(glm::vec2 size, float stretchMinWidth) {
  Panel& p = current();
  glm::vec2 at;
  if (p.sameLine) {
    at = glm::vec2(p.lastItem.max.x + p.sameLineSpacing, p.lastItem.min.y);
    p.lineBottom = std::max(p.lineBottom, at.y + size.y);
    p.sameLine = false;
  } else {
    at = glm::vec2(p.origin.x + p.indentX, p.cursorY);
    p.lineBottom = at.y + size.y;
  }
  const Rect rect{at, at + size};
  p.cursorY = p.lineBottom + mStyle.itemSpacing.y;
  p.contentMax = glm::max(p.contentMax, rect.max);
  // A stretching item widens an auto-sized panel only to its own minimum width.
  const float counted = stretchMinWidth < 0.0f ? size.x : stretchMinWidth;
  p.contentMaxX = std::max(p.contentMaxX, at.x + counted);
  p.lastItem = rect;
  return rect;
}

void Ui::separator() {
  Panel& p = current();
  if (p.collapsed) return;
  const Rect rect = placeItem(glm::vec2(availableWidth(), 1.0f), 0.0f);
  p.draw.addRectFilled(rect, mStyle.separator);
}

void Ui::beginScrollRegion(std::string_view label, glm::vec2 size) {
  Panel& p = current();
  SPECULA_CHECK_MSG(!mRegion, "scroll regions do not nest");
  const Id id = makeId(label);
  const Rect rect = placeItem(glm::vec2(size.x > 0.0f ? size.x : availableWidth(), size.y));
  glm::vec2& scroll = mRegionScroll[id];  // (offset, content height last frame)
  const bool hovered = mHoveredPanel == &p && !mMouseOverPopup &&
                       rect.contains(mInput.mousePos) && p.clip.contains(mInput.mousePos);
  if (hovered && mInput.wheel != 0.0f) scroll.x -= mInput.wheel * 3.0f * mFont->lineHeight();
  scroll.x = std::clamp(scroll.x, 0.0f, std::max(0.0f, scroll.y - rect.height()));

  ScrollRegion r;
  r.id = id;
  r.rect = rect;
  r.top = rect.min.y - scroll.x;
  r.cursorY = p.cursorY;
  r.lineBottom = p.lineBottom;
  r.contentMax = p.contentMax;
  r.contentMaxX = p.contentMaxX;
  r.clip = p.clip;
  mRegion = r;
  // Its items start at its top, scrolled, and draw and hover only inside it.
  p.cursorY = r.top;
  p.lineBottom = r.top;
  p.sameLine = false;
  p.clip = rect.intersect(p.clip);
  p.draw.setClipRect(p.clip);
}

void Ui::endScrollRegion() {
  Panel& p = current();
  SPECULA_CHECK_MSG(mRegion.has_value(), "endScrollRegion without beginScrollRegion");
  const ScrollRegion r = *mRegion;
  mRegion.reset();
  glm::vec2& scroll = mRegionScroll[r.id];
  scroll.y = std::max(0.0f, p.contentMax.y - r.top);
  // The panel sees the region as the one item placed at its begin: its content does not size it.
  p.cursorY = r.cursorY;
  p.lineBottom = r.lineBottom;
  p.contentMax = r.contentMax;
  p.contentMaxX = r.contentMaxX;
  p.sameLine = false;
  p.lastItem = r.rect;
  p.clip = r.clip;
  p.draw.setClipRect(p.clip);
  const float visible = r.rect.height();
  if (scroll.y > visible && visible > 0.0f)
    drawScrollThumb(p.draw, {r.rect.max.x - 4.0f, r.rect.min.y}, visible, visible, scroll.y, scroll.x);
  mLastItemRect = r.rect;
}

void Ui::drawScrollThumb(DrawList& draw, glm::vec2 trackTop, float track, float visible,
                         float content, float scroll) const {
  const float thumb = std::max(8.0f, track * visible / content);
  const float top = (track - thumb) * std::min(1.0f, scroll / (content - visible));
  const glm::vec2 at = trackTop + glm::vec2(0.0f, top);
  draw.addRectFilled(Rect{at, at + glm::vec2(3.0f, thumb)}, mStyle.scrollbar);
}

float Ui::scrollRegionOffset(std::string_view panelTitle, std::string_view label) const {
  const auto found = mRegionScroll.find(hashLabel(label, hashLabel(panelTitle, 0)));
  return found == mRegionScroll.end() ? 0.0f : found->second.x;
}

// ---- Behaviour -----------------------------------------------------------------------------

bool Ui::itemHoverable(Id id, const Rect& rect) const {
  if (mHoveredPanel != mCurrent || mCurrent == nullptr) return false;
  if (mActiveId != 0 && mActiveId != id) return false;
  return rect.contains(mInput.mousePos) && mCurrent->clip.contains(mInput.mousePos);
}

bool Ui::itemAdd(Id id, const Rect& rect) {
  mLastItemId = id;
  mLastItemRect = rect;
  mLastItemHovered = itemHoverable(id, rect);
  if (mLastItemHovered) mHoverItem = id;
  return mLastItemHovered;
}

Ui::ButtonState Ui::buttonBehavior(Id id, const Rect& rect) {
  ButtonState state;
  state.hovered = itemAdd(id, rect);
  if (state.hovered && clicked()) mActiveId = id;
  if (mActiveId == id) {
    mActiveSeen = true;
    if (released()) {
      state.pressed = state.hovered;
      mActiveId = 0;
    }
  }
  state.held = mActiveId == id && down();
  return state;
}

void Ui::drawArrow(glm::vec2 center, float size, bool pointsDown, Color color) {
  DrawList& list = current().draw;
  const float h = size * 0.5f;
  if (pointsDown) {
    list.addTriangleFilled(center + glm::vec2(-h, -h * 0.6f), center + glm::vec2(h, -h * 0.6f),
                           center + glm::vec2(0.0f, h * 0.8f), color);
  } else {
    list.addTriangleFilled(center + glm::vec2(-h * 0.6f, -h), center + glm::vec2(h * 0.8f, 0.0f),
                           center + glm::vec2(-h * 0.6f, h), color);
  }
}

}  // namespace specula::ui
