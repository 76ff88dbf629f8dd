// The overlay's widgets (see ui.h). Each has the same shape: make an id from the label, reserve
// its rectangle, run its behaviour (hover, active, clicked), draw it, return whether it was
// pressed or changed this frame. No GL.
// Sections: text, button, checkbox, sliders, combo, collapsing header, tooltip, image, plot.
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/base/check.h"
#include "ui/id.h"
#include "ui/panel.h"
#include "ui/ui.h"

namespace specula::ui {
namespace {

// Rounds to whole logical pixels so that boxes and text line up at 1x.
glm::vec2 snap(glm::vec2 p) { return glm::floor(p + 0.5f); }

std::string formatValue(const char* format, double value, bool integer) {
  char buffer[64];
  if (integer) {
    std::snprintf(buffer, sizeof(buffer), "%d", static_cast<int>(value));
  } else {
    std::snprintf(buffer, sizeof(buffer), format, value);
  }
  return buffer;
}

bool isNumberChar(char32_t c) {
  return (c >= U'0' && c <= U'9') || c == U'-' || c == U'+' || c == U'.' || c == U'e' || c == U'E';
}

}  // namespace

// ---- Text ----------------------------------------------------------------------------------

void Ui::text(std::string_view text) { textColored(mStyle.text, text); }

void Ui::textColored(Color color, std::string_view text) {
  Panel& p = current();
  if (p.collapsed) return;
  const Rect rect = placeItem(mFont->measure(text));
  itemAdd(hashLabel(text, makeId("##text")), rect);
  p.draw.addText(rect.min, color, text);
}

void Ui::textf(const char* format, ...) {
  char buffer[1024];
  va_list args;
  va_start(args, format);
  const int n = std::vsnprintf(buffer, sizeof(buffer), format, args);
  va_end(args);
  if (n < 0) return;
  if (static_cast<std::size_t>(n) < sizeof(buffer)) {
    text(std::string_view(buffer, static_cast<std::size_t>(n)));
    return;
  }
  std::string big(static_cast<std::size_t>(n) + 1, '\0');
  va_start(args, format);
  std::vsnprintf(big.data(), big.size(), format, args);
  va_end(args);
  big.resize(static_cast<std::size_t>(n));
  text(big);
}

// ---- Button --------------------------------------------------------------------------------

bool Ui::button(std::string_view label, glm::vec2 size) {
  Panel& p = current();
  if (p.collapsed) return false;
  const Id id = makeId(label);
  const std::string_view shown = displayText(label);
  const glm::vec2 textSize = mFont->measure(shown);
  const glm::vec2 itemSize(size.x > 0.0f ? size.x : textSize.x + 2.0f * mStyle.framePadding.x,
                           size.y > 0.0f ? size.y : frameHeight());
  const Rect rect = placeItem(itemSize);
  const ButtonState state = buttonBehavior(id, rect);

  const Color color = state.held      ? mStyle.buttonActive
                      : state.hovered ? mStyle.buttonHovered
                                      : mStyle.button;
  p.draw.addRectFilled(rect, color);
  p.draw.addText(snap(rect.center() - textSize * 0.5f), mStyle.text, shown);
  return state.pressed;
}

// ---- Checkbox ------------------------------------------------------------------------------

bool Ui::checkbox(std::string_view label, bool* value) {
  SPECULA_CHECK(value != nullptr);
  Panel& p = current();
  if (p.collapsed) return false;
  const Id id = makeId(label);
  const std::string_view shown = displayText(label);
  const float box = frameHeight();
  const float labelWidth = shown.empty() ? 0.0f : mStyle.framePadding.x + mFont->measure(shown).x;
  const Rect rect = placeItem(glm::vec2(box + labelWidth, box));
  const ButtonState state = buttonBehavior(id, rect);  // the label is part of the target
  if (state.pressed) *value = !*value;

  const Rect boxRect{rect.min, rect.min + glm::vec2(box)};
  p.draw.addRectFilled(boxRect, state.held      ? mStyle.frameActive
                                : state.hovered ? mStyle.frameHovered
                                                : mStyle.frame);
  if (*value) {
    // A check mark: two strokes through points a third of the box apart.
    const float s = box;
    const glm::vec2 o = boxRect.min;
    const float thickness = std::max(1.5f, s / 7.0f);
    p.draw.addLine(o + glm::vec2(s * 0.22f, s * 0.52f), o + glm::vec2(s * 0.42f, s * 0.72f),
                   mStyle.checkMark, thickness);
    p.draw.addLine(o + glm::vec2(s * 0.40f, s * 0.72f), o + glm::vec2(s * 0.78f, s * 0.28f),
                   mStyle.checkMark, thickness);
  }
  if (!shown.empty()) {
    p.draw.addText(
        glm::vec2(boxRect.max.x + mStyle.framePadding.x, rect.min.y + mStyle.framePadding.y),
        mStyle.text, shown);
  }
  return state.pressed;
}

// ---- Sliders -------------------------------------------------------------------------------

bool Ui::sliderInt(std::string_view label, int* value, int min, int max,
                   std::string_view valueText) {
  return sliderInt(label, value, SliderLimits::span(min, max, 1.0), valueText);
}

bool Ui::sliderFloat(std::string_view label, float* value, float min, float max,
                     const char* format) {
  return sliderFloat(label, value, SliderLimits::span(min, max), format);
}

bool Ui::sliderInt(std::string_view label, int* value, const SliderLimits& limits,
                   std::string_view valueText) {
  SPECULA_CHECK(value != nullptr);
  double v = *value;
  const bool changed = sliderScalar(label, &v, limits, true, "%d", valueText);
  if (changed) *value = static_cast<int>(v);
  return changed;
}

bool Ui::sliderFloat(std::string_view label, float* value, const SliderLimits& limits,
                     const char* format) {
  SPECULA_CHECK(value != nullptr && format != nullptr);
  double v = *value;
  const bool changed = sliderScalar(label, &v, limits, false, format);
  if (changed) *value = static_cast<float>(v);
  return changed;
}

bool Ui::sliderScalar(std::string_view label, double* value, const SliderLimits& limits,
                      bool integer, const char* format, std::string_view valueText) {
  SPECULA_CHECK(limits.typedMin <= limits.min && limits.min <= limits.max &&
                limits.max <= limits.typedMax);
  Panel& p = current();
  if (p.collapsed) return false;
  const Id id = makeId(label);
  const std::string_view shown = displayText(label);
  const float labelWidth = shown.empty() ? 0.0f : mStyle.framePadding.x + mFont->measure(shown).x;
  const Rect rect = placeItem(glm::vec2(mStyle.itemWidth + labelWidth, frameHeight()));
  const Rect frame{rect.min, rect.min + glm::vec2(mStyle.itemWidth, frameHeight())};
  const bool hovered = itemAdd(id, frame);
  mFocusOrder.push_back(id);

  const double min = limits.min, max = limits.max;
  const double step = limits.step > 0.0 ? limits.step : integer ? 1.0 : 0.0;
  const double range = max - min;
  bool changed = false;
  const auto set = [&](double v, double lo, double hi) {
    v = std::clamp(v, lo, hi);
    if (integer) v = std::round(v);
    if (v != *value) {
      *value = v;
      changed = true;
    }
  };

  // Mouse: a click grabs the slider and focuses it; while held, the value follows the mouse.
  const float grab = std::min(mStyle.grabWidth, frame.width());
  if (hovered && clicked()) {
    mActiveId = id;
    mFocusId = id;
    mFocusClaimed = true;
    mEditing = false;
  }
  if (mActiveId == id) {
    mActiveSeen = true;
    if (down()) {
      const float usable = std::max(1.0f, frame.width() - grab);
      const float t =
          std::clamp((mInput.mousePos.x - frame.min.x - grab * 0.5f) / usable, 0.0f, 1.0f);
      double dragged = min + static_cast<double>(t) * range;
      if (step > 0.0) dragged = std::round(dragged / step) * step;
      set(dragged, min, max);
    } else {
      mActiveId = 0;
    }
  }

  // Keyboard, while focused: typed digits, Enter, Escape, arrows.
  if (mFocusId == id) {
    for (char32_t c : mInput.text) {
      if (!isNumberChar(c)) continue;
      if (!mEditing) {
        mEditing = true;
        mEditText.clear();
      }
      mEditText.push_back(static_cast<char>(c));
    }
    if (mEditing && mInput.keyPressed(Key::Backspace) && !mEditText.empty()) mEditText.pop_back();
    if (mInput.keyPressed(Key::Enter)) {
      if (mEditing && !mEditText.empty()) {
        char* end = nullptr;
        const double typed = std::strtod(mEditText.c_str(), &end);
        if (end != mEditText.c_str() && std::isfinite(typed))
          set(typed, limits.typedMin, limits.typedMax);
      }
      mEditing = false;
      mFocusId = 0;
    } else if (mInput.keyPressed(Key::Escape)) {
      mEditing = false;
      mFocusId = 0;
    } else if (!mEditing) {
      const int direction = (mInput.keyPressed(Key::Right) || mInput.keyPressed(Key::Up) ? 1 : 0) -
                            (mInput.keyPressed(Key::Left) || mInput.keyPressed(Key::Down) ? 1 : 0);
      if (direction != 0) {
        double keyStep = step > 0.0 ? step : range * static_cast<double>(mStyle.sliderKeyStep);
        if (mInput.shift) keyStep *= 10.0;
        set(*value + direction * keyStep, limits.typedMin, limits.typedMax);
      }
    }
  }

  // Drawing: frame, grab at the value's position, value text, focus ring, label.
  const bool focused = mFocusId == id;
  p.draw.addRectFilled(frame, mActiveId == id ? mStyle.frameActive
                              : hovered       ? mStyle.frameHovered
                                              : mStyle.frame);
  const double t = range > 0.0 ? std::clamp((*value - min) / range, 0.0, 1.0) : 0.0;
  const float grabX = frame.min.x + static_cast<float>(t) * (frame.width() - grab);
  p.draw.addRectFilled(Rect{{grabX, frame.min.y + 2.0f}, {grabX + grab, frame.max.y - 2.0f}},
                       mActiveId == id ? mStyle.sliderGrabActive : mStyle.sliderGrab);
  const std::string shownValue = focused && mEditing ? mEditText + "_"
                                 : !valueText.empty() && !changed
                                     ? std::string(valueText)
                                     : formatValue(format, *value, integer);
  const glm::vec2 valueSize = mFont->measure(shownValue);
  p.draw.addText(snap(frame.center() - valueSize * 0.5f), mStyle.text, shownValue);
  if (focused) p.draw.addRect(frame, mStyle.focusBorder, 1.0f);
  if (!shown.empty()) {
    p.draw.addText(
        glm::vec2(frame.max.x + mStyle.framePadding.x, frame.min.y + mStyle.framePadding.y),
        mStyle.text, shown);
  }
  return changed;
}

// ---- Combo ---------------------------------------------------------------------------------

bool Ui::combo(std::string_view label, int* current, std::span<const std::string_view> items) {
  return comboImpl(
      label, current, static_cast<int>(items.size()),
      [](const void* data, int i) {
        return static_cast<const std::string_view*>(data)[static_cast<std::size_t>(i)];
      },
      items.data());
}

bool Ui::combo(std::string_view label, int* current, std::span<const std::string> items) {
  return comboImpl(
      label, current, static_cast<int>(items.size()),
      [](const void* data, int i) {
        return std::string_view(static_cast<const std::string*>(data)[static_cast<std::size_t>(i)]);
      },
      items.data());
}

bool Ui::combo(std::string_view label, int* current,
               std::initializer_list<std::string_view> items) {
  return combo(label, current, std::span<const std::string_view>(items.begin(), items.size()));
}

bool Ui::comboImpl(std::string_view label, int* current, int count,
                   std::string_view (*itemAt)(const void*, int), const void* items) {
  SPECULA_CHECK(current != nullptr);
  Panel& p = this->current();
  if (p.collapsed) return false;
  const Id id = makeId(label);
  const std::string_view shown = displayText(label);
  const float labelWidth = shown.empty() ? 0.0f : mStyle.framePadding.x + mFont->measure(shown).x;
  const float h = frameHeight();
  const Rect rect = placeItem(glm::vec2(mStyle.itemWidth + labelWidth, h));
  const Rect frame{rect.min, rect.min + glm::vec2(mStyle.itemWidth, h)};
  const bool hovered = itemAdd(id, frame);
  if (hovered && clicked()) mOpenPopup = mOpenPopup == id ? 0 : id;  // a click toggles the list
  bool open = mOpenPopup == id;

  // The box: current item, then a down arrow in a square at the right.
  p.draw.addRectFilled(frame, open      ? mStyle.frameActive
                              : hovered ? mStyle.frameHovered
                                        : mStyle.frame);
  const Rect arrowBox{{frame.max.x - h, frame.min.y}, frame.max};
  p.draw.addRectFilled(arrowBox, hovered || open ? mStyle.buttonHovered : mStyle.button);
  drawArrow(arrowBox.center(), mFont->lineHeight() * 0.5f, true, mStyle.text);
  if (*current >= 0 && *current < count) {
    const Rect previewClip{frame.min, {arrowBox.min.x - 2.0f, frame.max.y}};
    p.draw.setClipRect(previewClip.intersect(p.clip));
    p.draw.addText(frame.min + mStyle.framePadding, mStyle.text, itemAt(items, *current));
    p.draw.setClipRect(p.clip);
  }
  if (!shown.empty()) {
    p.draw.addText(
        glm::vec2(frame.max.x + mStyle.framePadding.x, frame.min.y + mStyle.framePadding.y),
        mStyle.text, shown);
  }

  // The list, drawn over every panel; it reads the mouse itself because the panels under it
  // ignore the mouse while it is over the list.
  bool changed = false;
  if (open) {
    mPopupSeen = true;
    const float rowHeight = mFont->lineHeight() + mStyle.framePadding.y;
    float width = frame.width();
    for (int i = 0; i < count; ++i) {
      width = std::max(width, mFont->measure(itemAt(items, i)).x + 2.0f * mStyle.framePadding.x);
    }
    const glm::vec2 size(width, rowHeight * static_cast<float>(count) + 4.0f);
    glm::vec2 at(frame.min.x, frame.max.y);
    if (mInput.displaySize.y > 0.0f && at.y + size.y > mInput.displaySize.y &&
        frame.min.y - size.y >= 0.0f) {
      at.y = frame.min.y - size.y;  // no room below: open upwards
    }
    const Rect popup{at, at + size};
    mPopupRect = popup;
    mPopups.addRectFilled(popup, mStyle.popupBackground);
    mPopups.addRect(popup, mStyle.border, mStyle.borderThickness);
    const glm::vec2 mouse = mInput.mousePos;
    for (int i = 0; i < count; ++i) {
      const glm::vec2 rowMin =
          popup.min + glm::vec2(2.0f, 2.0f + rowHeight * static_cast<float>(i));
      const Rect row{rowMin, rowMin + glm::vec2(popup.width() - 4.0f, rowHeight)};
      const bool rowHovered = mActiveId == 0 && row.contains(mouse);
      if (rowHovered) {
        mPopups.addRectFilled(row, mStyle.frameHovered);
      } else if (i == *current) {
        mPopups.addRectFilled(row, mStyle.selection);
      }
      mPopups.addText(
          row.min + glm::vec2(mStyle.framePadding.x - 2.0f, mStyle.framePadding.y * 0.5f),
          mStyle.text, itemAt(items, i));
      if (rowHovered && clicked()) {
        changed = *current != i;
        *current = i;
        mOpenPopup = 0;
      }
    }
    if (mOpenPopup == id && ((clicked() && !popup.contains(mouse) && !frame.contains(mouse)) ||
                             mInput.keyPressed(Key::Escape))) {
      mOpenPopup = 0;
    }
  }
  return changed;
}

// ---- Collapsing header ---------------------------------------------------------------------

bool Ui::collapsingHeader(std::string_view label, bool defaultOpen) {
  Panel& p = current();
  if (p.collapsed) return false;
  const Id id = makeId(label);
  const float h = frameHeight();
  const float minWidth = h + mFont->measure(displayText(label)).x + mStyle.framePadding.x;
  const Rect rect = placeItem(glm::vec2(std::max(availableWidth(), minWidth), h), minWidth);
  bool& open = mOpenHeaders.try_emplace(id, defaultOpen).first->second;
  const ButtonState state = buttonBehavior(id, rect);
  if (state.pressed) open = !open;

  p.draw.addRectFilled(rect, state.held      ? mStyle.headerActive
                             : state.hovered ? mStyle.headerHovered
                                             : mStyle.header);
  drawArrow(rect.min + glm::vec2(h * 0.5f), mFont->lineHeight() * 0.5f, open, mStyle.text);
  p.draw.addText(rect.min + glm::vec2(h, mStyle.framePadding.y), mStyle.text, displayText(label));
  return open;
}

// ---- Tooltip -------------------------------------------------------------------------------

bool Ui::tooltip(std::string_view text) {
  if (mCurrent == nullptr || mLastItemId == 0 || !mLastItemHovered) return false;
  // The same counting as endFrame's, including this frame.
  const bool same = mLastItemId == mPrevHoverItem;
  const int frames = same ? mPrevHoverFrames + 1 : 1;
  const float seconds = same ? mPrevHoverSeconds + mInput.deltaTime : 0.0f;
  if (frames < mStyle.tooltipDelayFrames && seconds < mStyle.tooltipDelaySeconds) return false;
  drawTooltip(text);
  return true;
}

void Ui::drawTooltip(std::string_view text) {
  const glm::vec2 size = mFont->measure(text) + 2.0f * mStyle.framePadding;
  glm::vec2 at = mInput.mousePos + mStyle.tooltipOffset;
  if (mInput.displaySize.x > 0.0f && mInput.displaySize.y > 0.0f) {
    // Stay on screen: flip to the other side of the mouse when there is no room.
    if (at.x + size.x > mInput.displaySize.x) at.x = std::max(0.0f, mInput.displaySize.x - size.x);
    if (at.y + size.y > mInput.displaySize.y) {
      at.y = std::max(0.0f, mInput.mousePos.y - size.y - 4.0f);
    }
  }
  at = snap(at);
  const Rect box{at, at + size};
  mTooltips.addRectFilled(box, mStyle.tooltipBackground);
  mTooltips.addRect(box, mStyle.border, mStyle.borderThickness);
  mTooltips.addText(box.min + mStyle.framePadding, mStyle.text, text);
}

// ---- Image ---------------------------------------------------------------------------------

void Ui::image(TextureRef texture, glm::vec2 size, glm::vec2 uv0, glm::vec2 uv1, Color tint) {
  Panel& p = current();
  if (p.collapsed) return;
  const Rect rect = placeItem(size);
  const Id id =
      hashInt(static_cast<int>(texture.id.value * 8u + static_cast<unsigned>(texture.layer)),
              makeId("##image"));
  itemAdd(id, rect);
  p.draw.addImage(texture, rect, uv0, uv1, tint);
}

// ---- Plot ----------------------------------------------------------------------------------

void Ui::plotLines(std::string_view label, std::span<const float> values, const PlotDesc& desc) {
  Panel& p = current();
  if (p.collapsed) return;
  const Id id = makeId(label);
  const std::string_view shown = displayText(label);
  const glm::vec2 size(desc.size.x > 0.0f ? desc.size.x : mStyle.itemWidth,
                       desc.size.y > 0.0f ? desc.size.y : mStyle.plotHeight);
  const float labelWidth = shown.empty() ? 0.0f : mStyle.framePadding.x + mFont->measure(shown).x;
  const Rect rect = placeItem(glm::vec2(size.x + labelWidth, size.y));
  const Rect frame{rect.min, rect.min + size};
  const bool hovered = itemAdd(id, frame);

  // Vertical range: given, or from the finite values of both series.
  float lo = desc.min;
  float hi = desc.max;
  if (std::isnan(lo) || std::isnan(hi)) {
    float foundLo = INFINITY;
    float foundHi = -INFINITY;
    for (std::span<const float> series : {values, desc.second}) {
      for (float v : series) {
        if (!std::isfinite(v)) continue;
        foundLo = std::min(foundLo, v);
        foundHi = std::max(foundHi, v);
      }
    }
    if (foundLo > foundHi) {  // nothing finite
      foundLo = 0.0f;
      foundHi = 1.0f;
    }
    if (std::isnan(lo)) lo = foundLo;
    if (std::isnan(hi)) hi = foundHi;
  }
  if (!(hi > lo)) {  // a flat series sits in the middle
    lo -= 0.5f;
    hi = lo + 1.0f;
  }

  p.draw.addRectFilled(frame, mStyle.plotBackground);
  const Rect inner{frame.min + glm::vec2(2.0f), frame.max - glm::vec2(2.0f)};
  p.draw.setClipRect(frame.intersect(p.clip));
  const auto pointAt = [&](std::size_t i, std::size_t n, float v) {
    const float x = n > 1 ? static_cast<float>(i) / static_cast<float>(n - 1) : 0.5f;
    const float y = (std::clamp(v, lo, hi) - lo) / (hi - lo);
    return glm::vec2(inner.min.x + x * inner.width(), inner.max.y - y * inner.height());
  };
  std::vector<glm::vec2> run;
  const auto drawSeries = [&](std::span<const float> series, Color color) {
    run.clear();
    for (std::size_t i = 0; i < series.size(); ++i) {
      if (!std::isfinite(series[i])) {  // a gap in the data breaks the line
        p.draw.addPolyline(run, color, 1.0f);
        run.clear();
        continue;
      }
      run.push_back(pointAt(i, series.size(), series[i]));
    }
    if (run.size() == 1) run.push_back(run.front() + glm::vec2(1.0f, 0.0f));  // a single value
    p.draw.addPolyline(run, color, 1.0f);
  };
  drawSeries(values, desc.color != 0 ? desc.color : mStyle.plotLine);
  if (!desc.second.empty())
    drawSeries(desc.second, desc.color2 != 0 ? desc.color2 : mStyle.plotLine2);
  if (!desc.overlay.empty())
    p.draw.addText(inner.min + glm::vec2(2.0f, 0.0f), mStyle.text, desc.overlay);

  // Hovering shows the values under the mouse.
  if (hovered && !values.empty()) {
    const float x =
        std::clamp((mInput.mousePos.x - inner.min.x) / std::max(1.0f, inner.width()), 0.0f, 1.0f);
    const auto i = static_cast<std::size_t>(std::lround(x * static_cast<float>(values.size() - 1)));
    const float markerX = pointAt(i, values.size(), lo).x;
    p.draw.addLine({markerX, inner.min.y}, {markerX, inner.max.y}, mStyle.border, 1.0f);
    char buffer[96];
    if (i < desc.second.size()) {
      std::snprintf(buffer, sizeof(buffer), "%zu: %.4g / %.4g", i, static_cast<double>(values[i]),
                    static_cast<double>(desc.second[i]));
    } else {
      std::snprintf(buffer, sizeof(buffer), "%zu: %.4g", i, static_cast<double>(values[i]));
    }
    drawTooltip(buffer);
  }
  p.draw.setClipRect(p.clip);
  if (!shown.empty()) {
    p.draw.addText(
        glm::vec2(frame.max.x + mStyle.framePadding.x, frame.min.y + mStyle.framePadding.y),
        mStyle.text, shown);
  }
}

}  // namespace specula::ui
