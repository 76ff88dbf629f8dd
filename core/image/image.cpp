// Image storage and the sRGB transfer functions (see image.h).
#include "core/image/image.h"

#include <algorithm>
#include <cmath>

#include "core/base/check.h"

namespace specula {

Image::Image(int width, int height, glm::vec4 fill) : mWidth(width), mHeight(height) {
  SPECULA_CHECK(width >= 0 && height >= 0);
  mPixels.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill);
}

void Image::flipVertically() {
  const auto w = static_cast<std::ptrdiff_t>(mWidth);
  for (int y = 0; y < mHeight / 2; ++y) {
    auto top = mPixels.begin() + static_cast<std::ptrdiff_t>(y) * w;
    auto bottom = mPixels.begin() + static_cast<std::ptrdiff_t>(mHeight - 1 - y) * w;
    std::swap_ranges(top, top + w, bottom);
  }
}

std::int64_t countNonFinitePixels(const Image& image) {
  std::int64_t count = 0;
  const glm::vec4* p = image.data();
  for (std::size_t i = 0; i < image.pixelCount(); ++i) {
    if (!std::isfinite(p[i].r) || !std::isfinite(p[i].g) || !std::isfinite(p[i].b) ||
        !std::isfinite(p[i].a))
      ++count;
  }
  return count;
}

float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

}  // namespace specula
