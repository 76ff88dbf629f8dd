// Text drawn into an Image: OpenImageIO's render_text (FreeType) rasterises the glyphs, which are
// blended here in display (sRGB) space so that antialiased edges look as the font meant them on
// the PNG. No GL; the font is a TrueType file (core/base/font_path.h by default).
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <string_view>
#include <unordered_map>

#include "core/base/result.h"
#include "core/image/image.h"

namespace specula {

// A rectangle of pixels, half-open: x0 <= x < x1, y0 <= y < y1 (y down, as Image rows).
struct ImageRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  // True when they share a pixel; an empty rectangle overlaps nothing.
  bool overlaps(const ImageRect& o) const {
    return !empty() && !o.empty() && x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
  }
  ImageRect moved(int dx, int dy) const { return {x0 + dx, y0 + dy, x1 + dx, y1 + dy}; }
  ImageRect grown(int by) const { return {x0 - by, y0 - by, x1 + by, y1 + by}; }
};

// One TrueType font at one pixel size (the em height). Measurements are cached, so a face is
// not for concurrent use; copies are cheap until they measure.
class TextFace {
 public:
  // Checks that `path` opens as a font FreeType can draw; the error names the path and the
  // package, e.g. "font '/x.ttf': cannot open file (install fonts-dejavu-core ...)".
  // Precondition: 4 <= pixelSize <= 256.
  static Result<TextFace> open(const std::string& path, int pixelSize);

  int pixelSize() const { return mPixelSize; }
  const std::string& path() const { return mPath; }
  // Pixels above and below the baseline that this size's Latin text stays within (capitals,
  // descenders, brackets), for line boxes.
  int ascent() const { return mAscent; }
  int descent() const { return mDescent; }

  // The box of the ink of UTF-8 `text` drawn with its pen at (0, 0) on the baseline (negative y
  // above it); empty for text with no ink (spaces, ""). Characters outside printable ASCII
  // measure and draw as '?' (OpenImageIO 2.4 cannot draw them; text.cpp).
  ImageRect measure(std::string_view text) const;

  // Draws `text` with its pen at (x, baseline) in `color` (linear RGB; alpha scales the glyphs'
  // coverage), clipped to the image. Draws exactly within measure(text).moved(x, baseline).
  void draw(Image& image, int x, int baseline, std::string_view text, glm::vec4 color) const;

 private:
  std::string mPath;
  int mPixelSize = 0;
  int mAscent = 0, mDescent = 0;
  mutable std::unordered_map<std::string, ImageRect> mMeasured;
};

}  // namespace specula
