// checkJpegHuffmanTables (core/scene/gltf_images.h): the guard in front of stb_image 2.27's
// Huffman table builder, which writes past a 257-entry list when a table claims more than 256
// codes. Unit test: no GL.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "core/scene/gltf_images.h"

namespace specula::gltf {
namespace {

// SOI, then one DHT segment holding one table whose 16 code counts are `counts`.
std::vector<std::uint8_t> jpegWithTable(const std::vector<std::uint8_t>& counts) {
  unsigned total = 0;
  for (std::uint8_t c : counts) total += c;
  const unsigned length = 2 + 17 + total;
  // Built by push_back: GCC 12's -Warray-bounds misreads insert() after an initializer list.
  std::vector<std::uint8_t> bytes;
  bytes.reserve(7 + counts.size() + total);
  for (std::uint8_t b : {std::uint8_t{0xFF}, std::uint8_t{0xD8}, std::uint8_t{0xFF},
                         std::uint8_t{0xC4}, static_cast<std::uint8_t>(length >> 8),
                         static_cast<std::uint8_t>(length & 0xFF), std::uint8_t{0x10}})
    bytes.push_back(b);
  for (std::uint8_t c : counts) bytes.push_back(c);
  for (std::size_t i = 0; i < total; ++i) bytes.push_back(0x01);
  return bytes;
}

TEST(JpegGuard, AcceptsTablesOfAtMost256Codes) {
  std::vector<std::uint8_t> counts(16, 0);
  counts[7] = 200;
  counts[8] = 56;
  const auto bytes = jpegWithTable(counts);
  EXPECT_TRUE(checkJpegHuffmanTables(bytes.data(), bytes.size()).ok());
}

TEST(JpegGuard, RejectsATableOf257CodesAndSaysWhy) {
  std::vector<std::uint8_t> counts(16, 0);
  counts[7] = 200;
  counts[8] = 57;
  const auto bytes = jpegWithTable(counts);
  const Status s = checkJpegHuffmanTables(bytes.data(), bytes.size());
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().message, "corrupt JPEG data (a Huffman table with 257 codes; at most 256)");
  // decodeImage refuses it before stb reads a byte (stbi_info parses the tables too).
  auto decoded = decodeImage(bytes.data(), bytes.size(), ImageLimits{});
  ASSERT_FALSE(decoded);
  EXPECT_EQ(decoded.error().message, s.error().message);
}

TEST(JpegGuard, CountsPastTheEndReadAsZeroLikeStb) {
  // A DHT cut off inside its counts: stb reads zeros there, so nothing overflows.
  const std::vector<std::uint8_t> bytes = {0xFF, 0xD8, 0xFF, 0xC4, 0x00, 0x40, 0x00, 0xFF};
  EXPECT_TRUE(checkJpegHuffmanTables(bytes.data(), bytes.size()).ok());
}

}  // namespace
}  // namespace specula::gltf
