// PNG/JPEG decoding with caps (see gltf_images.h).
#include "core/scene/gltf_images.h"

#include <stb_image.h>

#include <climits>
#include <cstring>
#include <string>

namespace specula::gltf {
namespace {

// stb_image's reason, printable: for an unknown PNG chunk stb copies the chunk's four type bytes
// from the file into the message, so a newline or escape sequence there would break the one-line
// error (found by the fuzzer, tests/fuzz/regressions/png-chunk-newline-8387950d.glb).
std::string stbReason() {
  std::string reason = stbi_failure_reason() ? stbi_failure_reason() : "unknown";
  for (char& c : reason) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7F) c = '?';
  }
  return reason;
}

}  // namespace

ImageFormat sniffImageFormat(const std::uint8_t* bytes, std::size_t size) {
  static constexpr std::uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (size >= 8 && std::memcmp(bytes, kPng, 8) == 0) return ImageFormat::Png;
  if (size >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF)
    return ImageFormat::Jpeg;
  return ImageFormat::Other;
}

Status checkJpegHuffmanTables(const std::uint8_t* bytes, std::size_t size) {
  // stb_image 2.27 (Debian 12's libstb) builds each Huffman table into a 257-entry size list
  // without checking that the 16 code counts add up to at most 256: a table claiming up to
  // 16 * 255 codes writes past the list into the rest of its decoder state (found by the
  // fuzzer, tests/fuzz/regressions/jpeg-huffman-overflow-60b606c0.glb; stb 2.28 checks it).
  // stb finds markers by scanning for 0xFF bytes between segments, so every "FF C4" anywhere
  // is read here as stb would read a DHT segment: a superset of the tables stb can build.
  auto byteAt = [&](std::size_t i) -> unsigned { return i < size ? bytes[i] : 0u; };  // stb: 0 past the end
  for (std::size_t at = 0; at + 1 < size; ++at) {
    if (bytes[at] != 0xFF || bytes[at + 1] != 0xC4) continue;
    std::size_t pos = at + 2;
    long remaining = static_cast<long>((byteAt(pos) << 8) | byteAt(pos + 1)) - 2;
    pos += 2;
    while (remaining > 0 && pos < size) {
      const unsigned q = byteAt(pos++);
      if ((q >> 4) > 1 || (q & 15) > 3) break;  // stb rejects the segment here
      unsigned codes = 0;
      for (int i = 0; i < 16; ++i) codes += byteAt(pos++);
      if (codes > 256) {
        return makeError("corrupt JPEG data (a Huffman table with " + std::to_string(codes) +
                         " codes; at most 256)");
      }
      pos += codes;
      remaining -= 17 + static_cast<long>(codes);
    }
  }
  return Ok{};
}

Result<ImageData> decodeImage(const std::uint8_t* bytes, std::size_t size,
                              const ImageLimits& limits) {
  const ImageFormat format = sniffImageFormat(bytes, size);
  const char* kind = format == ImageFormat::Png ? "PNG" : "JPEG";
  if (format == ImageFormat::Other) return makeError("not a PNG or JPEG image");
  if (size > static_cast<std::size_t>(INT_MAX)) return makeError("image data over 2 GiB");
  // Even stbi_info reads the Huffman tables of a JPEG, so they are checked first.
  if (format == ImageFormat::Jpeg) {
    if (Status s = checkJpegHuffmanTables(bytes, size); !s) return s.error();
  }
  const int length = static_cast<int>(size);
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(bytes, length, &width, &height, &channels)) {
    return makeError(std::string("corrupt ") + kind + " header (" + stbReason() + ")");
  }
  if (width <= 0 || height <= 0) return makeError(std::string(kind) + " has no pixels");
  if (width > limits.maxDimension || height > limits.maxDimension) {
    return makeError(std::to_string(width) + "x" + std::to_string(height) + " exceeds the " +
                     std::to_string(limits.maxDimension) + "-pixel dimension limit");
  }
  const std::uint64_t pixels =
      static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
  if (pixels > limits.maxPixels) {
    return makeError(std::to_string(width) + "x" + std::to_string(height) + " exceeds the " +
                     std::to_string(limits.maxPixels) + "-pixel limit");
  }
  int w = 0, h = 0, n = 0;
  stbi_uc* decoded = stbi_load_from_memory(bytes, length, &w, &h, &n, 4);
  if (!decoded) {
    return makeError(std::string("corrupt ") + kind + " data (" + stbReason() + ")");
  }
  if (w != width || h != height) {
    stbi_image_free(decoded);
    return makeError(std::string(kind) + " header and data disagree on the size");
  }
  ImageData out;
  out.width = w;
  out.height = h;
  out.rgba.assign(decoded, decoded + pixels * 4);
  stbi_image_free(decoded);
  return out;
}

}  // namespace specula::gltf
