// Image metrics with known answers.
#include "core/metrics/metrics.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace specula {
namespace {

TEST(Metrics, IdenticalImagesHaveZeroErrorAndCappedPsnr) {
  Image a(4, 4, glm::vec4(0.3f, 0.5f, 0.7f, 1.0f));
  auto c = compareImages(a, a);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->all.rmse, 0.0);
  EXPECT_EQ(c->all.psnr, kMaxPsnr);
  EXPECT_EQ(c->all.pixels, 16u);
}

TEST(Metrics, KnownDifferenceOnDisplayedValues) {
  // Linear 1.0 and 0.0 display as 1 and 0: an error of 1 in one channel of one pixel of four.
  Image a(2, 2, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  Image b = a;
  b.at(1, 0).g = 1.0f;
  auto c = compareImages(a, b);
  ASSERT_TRUE(c.ok());
  // (sRGB encoding of 1.0 in float is 1 - 6e-8, hence the tolerance.)
  EXPECT_NEAR(c->all.rmse, std::sqrt(1.0 / 12.0), 1e-6);
  EXPECT_NEAR(c->all.psnr, 20.0 * std::log10(1.0 / std::sqrt(1.0 / 12.0)), 1e-5);
  EXPECT_NEAR(c->all.max, 1.0, 1e-6);
  EXPECT_NEAR(c->all.mean, 1.0 / 12.0, 1e-6);
}

TEST(Metrics, MaskSelectsPixels) {
  Image a(2, 1, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  Image b = a;
  b.at(0, 0) = glm::vec4(1.0f, 1.0f, 1.0f, 1.0f);
  Image mask(2, 1, glm::vec4(0.0f));
  mask.at(1, 0).b = 1.0f;  // only the pixel that agrees
  auto c = compareImages(a, b, &mask);
  ASSERT_TRUE(c.ok());
  ASSERT_TRUE(c->masked.has_value());
  EXPECT_EQ(c->masked->pixels, 1u);
  EXPECT_EQ(c->masked->rmse, 0.0);
  EXPECT_GT(c->all.rmse, 0.5);
}

TEST(Metrics, NonFinitePixelsCountAsFullError) {
  Image a(1, 1, glm::vec4(0.5f));
  Image b = a;
  b.at(0, 0).r = std::numeric_limits<float>::quiet_NaN();
  auto c = compareImages(a, b);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->nonFinite, 1u);
  EXPECT_NEAR(c->all.max, 1.0, 1e-6);
}

TEST(Metrics, SizeMismatchIsAnError) {
  EXPECT_FALSE(compareImages(Image(2, 2), Image(2, 3)).ok());
  Image mask(1, 1);
  EXPECT_FALSE(compareImages(Image(2, 2), Image(2, 2), &mask).ok());
}

TEST(Metrics, DifferenceImageIsDarkWhereEqualAndBrightWhereNot) {
  Image a(2, 1, glm::vec4(0.2f, 0.2f, 0.2f, 1.0f));
  Image b = a;
  b.at(1, 0) = glm::vec4(1.0f);
  auto d = differenceImage(a, b, 0.1f);
  ASSERT_TRUE(d.ok());
  const glm::vec4 same = d->at(0, 0), differ = d->at(1, 0);
  EXPECT_LT(same.r + same.g + same.b, 0.05f);
  EXPECT_GT(differ.r + differ.g + differ.b, 1.0f);
}

TEST(Metrics, ReflectedSamplesCountEveryBounceOfTheMask) {
  // G = the reflected rays on each pixel's path (ReferenceMask::toImage()).
  Image mask(3, 2, glm::vec4(0, 0, 0, 1));
  mask.at(0, 0).g = 1.0f;
  mask.at(1, 0).g = 2.0f;
  mask.at(2, 1).g = 3.0f;
  EXPECT_EQ(reflectedSamples(mask), 6);
  EXPECT_EQ(reflectedSamplesPerLevel(mask, 2), (std::vector<long long>{3, 2}));
  EXPECT_DOUBLE_EQ(texelEfficiency(9, 6), 1.5);
  EXPECT_DOUBLE_EQ(texelEfficiency(9, 0), 0.0);
}

}  // namespace
}  // namespace specula
