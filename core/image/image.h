// Image: float RGBA pixels in linear light, the currency between renderers, the reference ray
// tracer, metrics and files. Row 0 is the TOP row (as in PNG/EXR files), x grows to the right.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace specula {

class Image {
 public:
  Image() = default;
  Image(int width, int height, glm::vec4 fill = glm::vec4(0.0f));

  int width() const { return mWidth; }
  int height() const { return mHeight; }
  bool empty() const { return mWidth == 0 || mHeight == 0; }

  // Preconditions: 0 <= x < width, 0 <= y < height (y = 0 is the top row).
  glm::vec4& at(int x, int y) { return mPixels[index(x, y)]; }
  const glm::vec4& at(int x, int y) const { return mPixels[index(x, y)]; }

  glm::vec4* data() { return mPixels.data(); }
  const glm::vec4* data() const { return mPixels.data(); }
  std::size_t pixelCount() const { return mPixels.size(); }

  // Swaps rows so that row 0 becomes the bottom one (GL read-back order <-> file order).
  void flipVertically();

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(mWidth) +
           static_cast<std::size_t>(x);
  }
  int mWidth = 0;
  int mHeight = 0;
  std::vector<glm::vec4> mPixels;
};

// Pixels with at least one NaN or Inf channel (alpha included): what a frame must never hold.
std::int64_t countNonFinitePixels(const Image& image);

// sRGB transfer functions (IEC 61966-2-1), per channel, for values in [0, 1].
float srgbToLinear(float encoded);
float linearToSrgb(float linear);

}  // namespace specula
