// PNG files with a patched header (see png_header.h).
#include "tests/support/png_header.h"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include "core/image/image_io.h"

namespace specula::test {
namespace {

// CRC-32 as PNG chunks use it (ISO 3309, reflected polynomial 0xEDB88320).
std::uint32_t crc32(const std::uint8_t* data, std::size_t size) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xFFFFFFFFu;
}

void putBigEndian(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint32_t value) {
  for (int i = 0; i < 4; ++i)
    bytes[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(value >> (24 - 8 * i));
}

}  // namespace

std::string writePngClaimingSize(const std::string& path, unsigned width, unsigned height) {
  if (!writeImage(path, Image(2, 2, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)), {.overwrite = true}))
    throw std::runtime_error(path + ": cannot write the test PNG");
  std::vector<std::uint8_t> bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // Signature (8 bytes), then IHDR: length (4), "IHDR" (4), width (4), height (4), 5 more bytes
  // of data, CRC (4) over the type and the 13 data bytes.
  const std::uint8_t ihdr[] = {'I', 'H', 'D', 'R'};
  if (bytes.size() < 33 || !std::equal(ihdr, ihdr + 4, bytes.begin() + 12))
    throw std::runtime_error(path + ": no IHDR chunk where PNG puts it");
  putBigEndian(bytes, 16, width);
  putBigEndian(bytes, 20, height);
  putBigEndian(bytes, 29, crc32(bytes.data() + 12, 17));
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return path;
}

}  // namespace specula::test
