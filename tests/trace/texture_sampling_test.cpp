// The reference tracer's texture sampling against GL's rules with analytic texel values:
// NEAREST and LINEAR magnification and minification, the mip chain glGenerateMipmap makes for
// SRGB8_ALPHA8, and the level selection of the four mipmap modes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "core/image/image.h"
#include "core/trace/texture_sampling.h"

namespace specula {
namespace {

// Texels of sRGB 0 or 255 decode to exactly 0 or 1.
ImageData image(int width, int height, const std::vector<std::uint8_t>& red) {
  ImageData out;
  out.name = "test";
  out.width = width;
  out.height = height;
  for (std::uint8_t r : red) out.rgba.insert(out.rgba.end(), {r, 0, 0, 255});
  return out;
}

// A 2x2 checker: red texels (0, 0) and (1, 1), black (1, 0) and (0, 1).
const ImageData kChecker = image(2, 2, {255, 0, 0, 255});

TextureRef filters(TextureFilter mag, TextureFilter min, MipmapFilter mipmap = MipmapFilter::None) {
  TextureRef ref;
  ref.image = 0;
  ref.magFilter = mag;
  ref.minFilter = min;
  ref.mipmap = mipmap;
  return ref;
}

float red(const TracedTexture& t, const TextureRef& ref, glm::vec2 uv, float lambda) {
  return sampleTexture(t, ref, uv, lambda).r;
}

TEST(TextureSampling, NearestMagnificationTakesTheTexelUnderTheCoordinate) {
  const TracedTexture t = makeTracedTexture(kChecker, false);
  const TextureRef nearest = filters(TextureFilter::Nearest, TextureFilter::Linear);
  constexpr float kMag = -1.0f;
  EXPECT_EQ(red(t, nearest, {0.25f, 0.25f}, kMag), 1.0f);
  EXPECT_EQ(red(t, nearest, {0.49f, 0.01f}, kMag), 1.0f);  // still texel (0, 0)
  EXPECT_EQ(red(t, nearest, {0.51f, 0.01f}, kMag), 0.0f);  // texel (1, 0)
  EXPECT_EQ(red(t, nearest, {0.75f, 0.75f}, kMag), 1.0f);
  EXPECT_EQ(red(t, nearest, {0.75f, 0.25f}, kMag), 0.0f);
  EXPECT_EQ(red(t, nearest, {1.25f, -0.75f}, kMag), 1.0f);  // repeat: texel (0, 0)
  TextureRef clamped = nearest;
  clamped.wrapS = Wrap::ClampToEdge;
  EXPECT_EQ(red(t, clamped, {1.75f, 0.25f}, kMag), 0.0f);  // clamped to texel (1, 0)
  TextureRef mirrored = nearest;
  mirrored.wrapS = Wrap::MirroredRepeat;
  EXPECT_EQ(red(t, mirrored, {1.25f, 0.25f}, kMag), 0.0f);  // mirrored: texel (1, 0)
}

TEST(TextureSampling, LinearMagnificationBlendsAroundTexelCentres) {
  const TracedTexture t = makeTracedTexture(kChecker, false);
  const TextureRef linear = filters(TextureFilter::Linear, TextureFilter::Nearest);
  constexpr float kMag = -1.0f;
  EXPECT_FLOAT_EQ(red(t, linear, {0.25f, 0.25f}, kMag), 1.0f);   // a texel centre
  EXPECT_FLOAT_EQ(red(t, linear, {0.5f, 0.25f}, kMag), 0.5f);    // between two centres
  EXPECT_FLOAT_EQ(red(t, linear, {0.375f, 0.25f}, kMag), 0.75f);  // a quarter of the way
  EXPECT_FLOAT_EQ(red(t, linear, {0.5f, 0.5f}, kMag), 0.5f);
  // floor(u * w - 0.5) reaches across the repeat seam: u = 0 lies between texels 1 and 0.
  EXPECT_FLOAT_EQ(red(t, linear, {0.0f, 0.25f}, kMag), 0.5f);
  TextureRef clamped = linear;
  clamped.wrapS = Wrap::ClampToEdge;
  EXPECT_FLOAT_EQ(red(t, clamped, {0.0f, 0.25f}, kMag), 1.0f);
}

TEST(TextureSampling, LambdaChoosesBetweenMagnificationAndMinificationFilters) {
  const TracedTexture t = makeTracedTexture(kChecker, false);
  const TextureRef ref = filters(TextureFilter::Linear, TextureFilter::Nearest);
  EXPECT_FLOAT_EQ(red(t, ref, {0.5f, 0.25f}, 0.0f), 0.5f);  // lambda <= 0: magnified
  EXPECT_FLOAT_EQ(red(t, ref, {0.49f, 0.25f}, 0.01f), 1.0f);  // > 0: minified, nearest
  EXPECT_FLOAT_EQ(red(t, ref, {0.5f, 0.25f}, std::nanf("")), 0.5f);
}

TEST(TextureSampling, MipChainAveragesInLinearSpaceAndStoresSrgb8) {
  const TracedTexture t = makeTracedTexture(image(4, 2, {255, 0, 255, 255, 0, 0, 255, 0}), true);
  ASSERT_EQ(t.levels.size(), 3u);  // 4x2, 2x1, 1x1
  EXPECT_EQ(t.levels[1].width, 2);
  EXPECT_EQ(t.levels[1].height, 1);
  EXPECT_EQ(t.levels[2].width, 1);
  // Level 1: the 2x2 means 0.25 and 0.75 in linear light, each stored as the nearest sRGB byte.
  const auto storedAs = [](float linear) {
    return srgbToLinear(std::round(linearToSrgb(linear) * 255.0f) / 255.0f);
  };
  EXPECT_FLOAT_EQ(t.levels[1].texels[0].r, storedAs(0.25f));
  EXPECT_FLOAT_EQ(t.levels[1].texels[1].r, storedAs(0.75f));
  EXPECT_FLOAT_EQ(t.levels[1].texels[0].a, 1.0f);
  const float level2 = storedAs(0.5f * (storedAs(0.25f) + storedAs(0.75f)));
  EXPECT_FLOAT_EQ(t.levels[2].texels[0].r, level2);
  EXPECT_EQ(makeTracedTexture(kChecker, false).levels.size(), 1u);  // without mipmaps
}

TEST(TextureSampling, MipmapModesSelectAndBlendLevelsAsGlDoes) {
  // A 4x4 texture, red in its top half only: level 1 is 2x2 (rows red, black), level 2 is 1x1.
  const TracedTexture t =
      makeTracedTexture(image(4, 4, {255, 255, 255, 255, 255, 255, 255, 255, 0, 0, 0, 0, 0, 0, 0, 0}), true);
  ASSERT_EQ(t.levels.size(), 3u);
  const float l2 = t.levels[2].texels[0].r;  // the stored sRGB byte nearest linear 0.5
  const glm::vec2 uv(0.3f, 0.3f);            // level 0 and 1: red; level 2: l2
  const TextureRef nn = filters(TextureFilter::Linear, TextureFilter::Nearest, MipmapFilter::Nearest);
  EXPECT_EQ(red(t, nn, uv, 0.5f), 1.0f);   // d = 0 up to lambda 1/2
  EXPECT_EQ(red(t, nn, uv, 1.49f), 1.0f);  // d = ceil(lambda + 1/2) - 1 = 1
  EXPECT_EQ(red(t, nn, uv, 1.51f), l2);    // d = 2
  EXPECT_EQ(red(t, nn, uv, 9.0f), l2);     // clamped to the last level
  const TextureRef nl = filters(TextureFilter::Linear, TextureFilter::Nearest, MipmapFilter::Linear);
  EXPECT_FLOAT_EQ(red(t, nl, uv, 1.25f), 0.75f * 1.0f + 0.25f * l2);
  EXPECT_FLOAT_EQ(red(t, nl, uv, 2.5f), l2);
  // LINEAR within a level: at uv (0.5, 0.5) level 1 blends its red and black rows halfway.
  const TextureRef ll = filters(TextureFilter::Linear, TextureFilter::Linear, MipmapFilter::Linear);
  EXPECT_FLOAT_EQ(red(t, ll, {0.5f, 0.5f}, 0.5f), 0.5f);  // levels 0 and 1 both give 0.5 there
  const TextureRef ln = filters(TextureFilter::Linear, TextureFilter::Linear, MipmapFilter::Nearest);
  EXPECT_FLOAT_EQ(red(t, ln, {0.5f, 0.5f}, 1.6f), l2);
  // Level 1 (d = ceil(1.5) - 1) at v = 0.3: 0.1 of the way from the red row to the black one.
  EXPECT_NEAR(red(t, ln, {0.5f, 0.3f}, 1.0f), 0.9f, 1e-5f);
}

}  // namespace
}  // namespace specula
