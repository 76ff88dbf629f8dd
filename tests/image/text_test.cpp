// Text drawn into Images (core/image/text.h): DejaVu Sans through OpenImageIO, checked on pixels.
#include "core/image/text.h"

#include <gtest/gtest.h>

#include "core/base/font_path.h"

namespace specula {
namespace {

// The pixels of `image` darker than its white background, and their bounding box.
struct Ink {
  int count = 0;
  ImageRect box{1 << 20, 1 << 20, -(1 << 20), -(1 << 20)};
};

Ink inkOf(const Image& image) {
  Ink ink;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (image.at(x, y).r < 0.99f) {
        ++ink.count;
        ink.box = {std::min(ink.box.x0, x), std::min(ink.box.y0, y), std::max(ink.box.x1, x + 1),
                   std::max(ink.box.y1, y + 1)};
      }
  return ink;
}

Image drawn(const TextFace& face, const std::string& text) {
  Image image(300, 40, glm::vec4(1.0f));
  face.draw(image, 10, 28, text, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  return image;
}

TEST(TextFace, DrawsExactlyWithinItsMeasuredBox) {
  auto face = TextFace::open(defaultFontPath(), 16);
  ASSERT_TRUE(face) << face.error().message;
  for (const char* text : {"PSNR (dB)", "median 12.5 ms", "gjpqy", "x*X"}) {
    const Ink ink = inkOf(drawn(*face, text));
    const ImageRect box = face->measure(text).moved(10, 28);
    EXPECT_GT(ink.count, 20) << text;
    EXPECT_GE(ink.box.x0, box.x0) << text;
    EXPECT_GE(ink.box.y0, box.y0) << text;
    EXPECT_LE(ink.box.x1, box.x1) << text;
    EXPECT_LE(ink.box.y1, box.y1) << text;
    // ... and fills it: the box is the ink's, not a guess.
    EXPECT_LE(box.width() - ink.box.width(), 2) << text;
    EXPECT_LE(box.height() - ink.box.height(), 2) << text;
  }
  // Descenders and capitals stay within the face's line box.
  const ImageRect line = face->measure("Hgjy(");
  EXPECT_GE(line.y0, -face->ascent());
  EXPECT_LE(line.y1, face->descent());
  EXPECT_TRUE(face->measure(" ").empty() || face->measure(" ").width() <= 1);
}

TEST(TextFace, IsProportionalAndTellsGlyphsApart) {
  auto face = TextFace::open(defaultFontPath(), 16);
  ASSERT_TRUE(face) << face.error().message;
  EXPECT_LT(face->measure("iiii").width() * 2, face->measure("WWWW").width());
  // X and * (one glyph in the old 3x5 font): different ink, and * sits above the baseline.
  const Image x = drawn(*face, "X"), star = drawn(*face, "*");
  int differing = 0;
  for (int py = 0; py < x.height(); ++py)
    for (int px = 0; px < x.width(); ++px)
      differing += std::abs(x.at(px, py).r - star.at(px, py).r) > 0.5f;
  EXPECT_GT(differing, 20);
  EXPECT_LT(face->measure("*").y1, face->measure("X").y1 - 3);
}

TEST(TextFace, BlendsInDisplaySpaceAndClipsToTheImage) {
  auto face = TextFace::open(defaultFontPath(), 16);
  ASSERT_TRUE(face) << face.error().message;
  // Half-covered edge pixels are half way between black and white on the display (sRGB), so
  // their linear value is well under a half.
  const Image image = drawn(*face, "O");
  int edges = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const float srgb = linearToSrgb(image.at(x, y).r);
      if (srgb > 0.4f && srgb < 0.6f) {
        EXPECT_LT(image.at(x, y).r, 0.35f);
        ++edges;
      }
    }
  EXPECT_GT(edges, 0);
  Image small(8, 8, glm::vec4(1.0f));
  face->draw(small, -20, 4, "clipped at every side", glm::vec4(0, 0, 0, 1));  // no crash
  EXPECT_GT(inkOf(small).count, 0);
}

TEST(TextFace, DrawsOtherThanAsciiAsQuestionMarks) {
  // OpenImageIO 2.4 would draw "é" as ")" (text.cpp): a visible stand-in instead.
  auto face = TextFace::open(defaultFontPath(), 16);
  ASSERT_TRUE(face) << face.error().message;
  for (const char* text : {"\xc3\xa9", "\xe2\x80\xa6", "\x01", "\xff"}) {
    const ImageRect q = face->measure("?"), other = face->measure(text);
    EXPECT_EQ(other.x0, q.x0) << text;
    EXPECT_EQ(other.x1, q.x1) << text;
    EXPECT_EQ(other.y0, q.y0) << text;
  }
  const Image a = drawn(*face, "caf\xc3\xa9"), b = drawn(*face, "caf?");
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) ASSERT_EQ(a.at(x, y), b.at(x, y));
}

TEST(TextFace, MissingFontIsAnErrorNamingIt) {
  auto face = TextFace::open("/nonexistent/font.ttf", 12);
  ASSERT_FALSE(face);
  EXPECT_NE(face.error().message.find("/nonexistent/font.ttf"), std::string::npos);
  EXPECT_NE(face.error().message.find("fonts-dejavu-core"), std::string::npos);
}

}  // namespace
}  // namespace specula
