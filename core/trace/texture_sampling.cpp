// Texture sampling shared by the tracers (see texture_sampling.h). The rules are those of the
// OpenGL 4.5 specification, section 8.14 (texture minification and magnification).
#include "core/trace/texture_sampling.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/image/image.h"

namespace specula {
namespace {

int wrapIndex(int i, int n, Wrap mode) {
  switch (mode) {
    case Wrap::ClampToEdge: return std::clamp(i, 0, n - 1);
    case Wrap::MirroredRepeat: {
      const int period = 2 * n;
      int m = i % period;
      if (m < 0) m += period;
      return m < n ? m : period - 1 - m;
    }
    case Wrap::Repeat: break;
  }
  int m = i % n;
  return m < 0 ? m + n : m;
}

const glm::vec4& texel(const LinearImage& img, int x, int y) {
  return img.texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) +
                    static_cast<std::size_t>(x)];
}

// GL_NEAREST: the texel whose square holds uv, i = floor(u * width).
glm::vec4 sampleNearest(const LinearImage& img, const TextureRef& ref, glm::vec2 uv) {
  const float fx = std::floor(uv.x * static_cast<float>(img.width));
  const float fy = std::floor(uv.y * static_cast<float>(img.height));
  return texel(img, wrapIndex(static_cast<int>(fx), img.width, ref.wrapS),
               wrapIndex(static_cast<int>(fy), img.height, ref.wrapT));
}

// GL_LINEAR: the four texels around uv, i0 = floor(u * width - 0.5), weights from the fraction.
glm::vec4 sampleLinear(const LinearImage& img, const TextureRef& ref, glm::vec2 uv) {
  const float fx = uv.x * static_cast<float>(img.width) - 0.5f;
  const float fy = uv.y * static_cast<float>(img.height) - 0.5f;
  const float x0f = std::floor(fx), y0f = std::floor(fy);
  const float ax = fx - x0f, ay = fy - y0f;
  const int x0 = static_cast<int>(x0f), y0 = static_cast<int>(y0f);
  const int xa = wrapIndex(x0, img.width, ref.wrapS), xb = wrapIndex(x0 + 1, img.width, ref.wrapS);
  const int ya = wrapIndex(y0, img.height, ref.wrapT), yb = wrapIndex(y0 + 1, img.height, ref.wrapT);
  const glm::vec4 top = glm::mix(texel(img, xa, ya), texel(img, xb, ya), ax);
  const glm::vec4 bottom = glm::mix(texel(img, xa, yb), texel(img, xb, yb), ax);
  return glm::mix(top, bottom, ay);
}

glm::vec4 sampleLevel(const LinearImage& img, const TextureRef& ref, glm::vec2 uv,
                      TextureFilter filter) {
  return filter == TextureFilter::Nearest ? sampleNearest(img, ref, uv) : sampleLinear(img, ref, uv);
}

// What the GL texture holds: 8-bit sRGB colour and 8-bit linear alpha.
glm::vec4 stored(const glm::vec4& linear, const float* decodeTable) {
  return glm::vec4(decodeTable[quantiseUnorm8(linearToSrgb(linear.r))],
                   decodeTable[quantiseUnorm8(linearToSrgb(linear.g))],
                   decodeTable[quantiseUnorm8(linearToSrgb(linear.b))],
                   static_cast<float>(quantiseUnorm8(linear.a)) / 255.0f);
}

// The next level: each texel a bilinear, clamped sample of `parent` at its centre, which for
// an even size is the average of the 2x2 texels under it.
LinearImage halve(const LinearImage& parent, const float* decodeTable) {
  LinearImage out;
  out.width = std::max(1, parent.width / 2);
  out.height = std::max(1, parent.height / 2);
  out.texels.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height));
  TextureRef clamp;
  clamp.wrapS = clamp.wrapT = Wrap::ClampToEdge;
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const glm::vec2 uv((static_cast<float>(x) + 0.5f) / static_cast<float>(out.width),
                         (static_cast<float>(y) + 0.5f) / static_cast<float>(out.height));
      out.texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(out.width) +
                 static_cast<std::size_t>(x)] = stored(sampleLinear(parent, clamp, uv), decodeTable);
    }
  return out;
}

}  // namespace

std::uint8_t quantiseUnorm8(float value) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

const std::array<float, 256>& srgbDecodeTable() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i)
      t[static_cast<std::size_t>(i)] = srgbToLinear(static_cast<float>(i) / 255.0f);
    return t;
  }();
  return table;
}

TracedTexture makeTracedTexture(const ImageData& image, bool mipmaps) {
  TracedTexture out;
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4)
    return out;
  const float* table = srgbDecodeTable().data();
  LinearImage base;
  base.width = image.width;
  base.height = image.height;
  base.texels.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height));
  for (std::size_t i = 0; i < base.texels.size(); ++i) {
    const std::uint8_t* p = &image.rgba[i * 4];
    base.texels[i] = glm::vec4(table[p[0]], table[p[1]], table[p[2]], static_cast<float>(p[3]) / 255.0f);
  }
  out.levels.push_back(std::move(base));
  while (mipmaps && (out.levels.back().width > 1 || out.levels.back().height > 1))
    out.levels.push_back(halve(out.levels.back(), table));
  return out;
}

glm::vec4 sampleTexture(const TracedTexture& texture, const TextureRef& ref, glm::vec2 uv,
                        float lambda) {
  if (texture.levels.empty()) return glm::vec4(1.0f);
  const std::vector<LinearImage>& levels = texture.levels;
  // GL 4.5 8.14: lambda <= 0 magnifies (the NaN of a degenerate footprint too).
  if (!(lambda > 0.0f)) return sampleLevel(levels[0], ref, uv, ref.magFilter);
  const int q = static_cast<int>(levels.size()) - 1;  // the last level
  if (ref.mipmap == MipmapFilter::None || q == 0) return sampleLevel(levels[0], ref, uv, ref.minFilter);
  if (ref.mipmap == MipmapFilter::Nearest) {
    // d = ceil(lambda + 1/2) - 1 above 1/2, level 0 below, clamped to q.
    const int d = lambda <= 0.5f ? 0 : std::min(q, static_cast<int>(std::ceil(lambda + 0.5f)) - 1);
    return sampleLevel(levels[static_cast<std::size_t>(d)], ref, uv, ref.minFilter);
  }
  if (lambda >= static_cast<float>(q)) return sampleLevel(levels.back(), ref, uv, ref.minFilter);
  const float d1 = std::floor(lambda);
  const auto level = static_cast<std::size_t>(d1);
  return glm::mix(sampleLevel(levels[level], ref, uv, ref.minFilter),
                  sampleLevel(levels[level + 1], ref, uv, ref.minFilter), lambda - d1);
}

}  // namespace specula
