// Text through OpenImageIO's render_text, loaded on first use (see text.h, image_library.h).
// OpenImageIO opens the font file on each call; a chart's hundred labels cost tens of
// milliseconds, so measurements are cached.
// OpenImageIO 2.4 (Debian 12's) decodes UTF-8 wrongly: it keeps the low 6 bits of a sequence's
// last byte, so "é" draws as ")". Text is therefore drawn as ASCII, other characters as '?'.
#include "core/image/text.h"

#include <algorithm>
#include <vector>

#include "core/base/check.h"
#include "core/base/file_check.h"
#include "core/base/utf8.h"
#include "core/image/image_library.h"

namespace specula {
namespace {

// `text` as render_text draws it right: printable ASCII, every other code point '?'.
std::string drawable(std::string_view text) {
  std::string out;
  for (std::size_t pos = 0; pos < text.size();) {
    const char32_t c = decodeUtf8(text, &pos);
    out.push_back(c >= 0x20 && c < 0x7F ? static_cast<char>(c) : '?');
  }
  return out;
}

ImageRect toRect(const imagelib::Box& box) {
  if (box.x1 <= box.x0 || box.y1 <= box.y0) return {};
  return {box.x0, box.y0, box.x1, box.y1};
}

// The module's table; TextFace::open checked that it loads.
const imagelib::Library& library() {
  Result<const imagelib::Library*> loaded = imageLibrary();
  SPECULA_CHECK(loaded.ok());
  return **loaded;
}

}  // namespace

Result<TextFace> TextFace::open(const std::string& path, int pixelSize) {
  SPECULA_CHECK(pixelSize >= 4 && pixelSize <= 256);
  // OpenImageIO reports a missing font only as an empty measurement, so look first (a FIFO
  // or a folder is refused too, before FreeType would block on it or fail silently).
  if (Status file = checkInputFile(path); !file) {
    return makeError("font " + file.error().message +
                     " (install fonts-dejavu-core, or configure with "
                     "-DSPECULA_FONT_PATH=another.ttf)");
  }
  if (Result<const imagelib::Library*> loaded = imageLibrary(); !loaded)
    return makeError("font '" + path + "': " + loaded.error().message);
  TextFace face;
  face.mPath = path;
  face.mPixelSize = pixelSize;
  const ImageRect line = face.measure("HAgjpy|([");
  if (line.empty()) return makeError("font '" + path + "': FreeType draws nothing with it");
  face.mAscent = -line.y0;
  face.mDescent = line.y1;
  return face;
}

ImageRect TextFace::measure(std::string_view text) const {
  const std::string key(text);
  if (auto found = mMeasured.find(key); found != mMeasured.end()) return found->second;
  const ImageRect box = toRect(library().textSize(drawable(text), mPixelSize, mPath));
  mMeasured.emplace(key, box);
  return box;
}

void TextFace::draw(Image& image, int x, int baseline, std::string_view text,
                    glm::vec4 color) const {
  const ImageRect box = measure(text);
  if (box.empty()) return;
  // The glyphs' coverage alone, into a buffer the size of the ink; blended below.
  std::vector<float> coverage(static_cast<std::size_t>(box.width()) *
                              static_cast<std::size_t>(box.height()));
  library().renderText(coverage.data(), box.width(), box.height(), -box.x0, -box.y0,
                       drawable(text), mPixelSize, mPath);
  const glm::vec3 ink(linearToSrgb(color.r), linearToSrgb(color.g), linearToSrgb(color.b));
  const float* a = coverage.data();
  for (int row = 0; row < box.height(); ++row) {
    const int y = baseline + box.y0 + row;
    if (y < 0 || y >= image.height()) continue;
    for (int col = 0; col < box.width(); ++col) {
      const int px = x + box.x0 + col;
      const float alpha = std::clamp(a[row * box.width() + col], 0.0f, 1.0f) * color.a;
      if (px < 0 || px >= image.width() || alpha <= 0.0f) continue;
      glm::vec4& dst = image.at(px, y);
      const glm::vec3 under(linearToSrgb(dst.r), linearToSrgb(dst.g), linearToSrgb(dst.b));
      const glm::vec3 mixed = glm::mix(under, ink, alpha);
      dst = glm::vec4(srgbToLinear(mixed.r), srgbToLinear(mixed.g), srgbToLinear(mixed.b),
                      std::max(dst.a, alpha));
    }
  }
}

}  // namespace specula
