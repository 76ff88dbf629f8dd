// Small pieces shared by the glTF loader's stages (preflight, validation, conversion): element
// names for messages, the warning sink with the file prefix, the supported extensions, and
// overflow-checked size arithmetic. Standard library and core/base only; no tinygltf.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/base/log.h"
#include "core/base/message_text.h"

namespace specula::gltf {

// "accessors[3]"
inline std::string elem(std::string_view array, std::size_t index) {
  return std::string(array) + "[" + std::to_string(index) + "]";
}
inline std::string elem(std::string_view array, int index) {
  return std::string(array) + "[" + std::to_string(index) + "]";
}

// Warnings carry the same "<path>: <element>: <what>" shape as errors.
struct Diagnostics {
  std::string path;
  void warn(const std::string& element, const std::string& what) const {
    logWarning(printableForMessage(path) + ": " + printableForMessage(element) + ": " + what);
  }
};

// Extensions the loader implements; any other one in extensionsRequired is an error.
inline bool isSupportedExtension(std::string_view name) {
  return name == "KHR_lights_punctual" || name == "KHR_materials_unlit" ||
         name == "KHR_materials_emissive_strength" || name == "KHR_texture_transform" ||
         name == "KHR_mesh_quantization";
}

// a * b + c without wrapping; false when the result does not fit 64 bits.
inline bool mulAdd(std::uint64_t a, std::uint64_t b, std::uint64_t c, std::uint64_t& out) {
  std::uint64_t product = 0;
  return !__builtin_mul_overflow(a, b, &product) && !__builtin_add_overflow(product, c, &out);
}

// Text from the file, made safe for a one-line message: control characters escaped and long
// text (a whole data: URI) cut (core/base/message_text.h).
inline std::string oneLine(std::string_view s) { return printableForMessage(s); }

inline std::string quote(std::string_view s) { return "'" + oneLine(s) + "'"; }

}  // namespace specula::gltf
