// Image decoding for the glTF loader: PNG and JPEG only (the formats core glTF allows), through
// stb_image from memory, after the dimensions have been read from the header and checked
// against the caps. Depends on stb_image and core/scene/scene.h (ImageData).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/base/result.h"
#include "core/scene/scene.h"

namespace specula::gltf {

enum class ImageFormat { Png, Jpeg, Other };
ImageFormat sniffImageFormat(const std::uint8_t* bytes, std::size_t size);

struct ImageLimits {
  int maxDimension = 16384;
  std::uint64_t maxPixels = 64ull << 20;
};

// Rejects a JPEG whose Huffman tables stb_image 2.27 would overflow (more than 256 codes in
// one table). decodeImage calls it; exposed for its test.
Status checkJpegHuffmanTables(const std::uint8_t* bytes, std::size_t size);

// Decodes to 8-bit RGBA, rows top to bottom. Precondition: the format is Png or Jpeg. The
// error is a bare reason ("corrupt PNG: ...", "20000x100 exceeds the 16384-pixel dimension
// limit").
Result<ImageData> decodeImage(const std::uint8_t* bytes, std::size_t size,
                              const ImageLimits& limits);

}  // namespace specula::gltf
