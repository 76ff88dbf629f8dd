// Safe loading of .gltf / .glb files into specula::Scene: tinygltf parses, Specula validates
// every range, reference and number itself first (tinygltf 2.7.0 checks almost nothing; see
// tests/data/corpus/README.md). Depends on core/base and core/scene/scene.h; callers never see
// tinygltf.
#pragma once

#include <cstdint>
#include <string>

#include "core/base/result.h"
#include "core/scene/scene.h"

namespace specula {

struct LoadOptions {
  std::uint64_t maxFileBytes = 256ull << 20;  // any single file (gltf, glb, bin, image)
  std::uint64_t maxTotalBytes = 1ull << 30;   // all files, decoded images and mesh arrays together
  int maxJsonDepth = 64;  // JSON nesting bound checked BEFORE tinygltf parses (tinygltf recurses
                          // once per level of `extras`: keep this small)
  std::uint64_t maxImagePixels = 64ull << 20;  // width * height of any one image
  int maxImageDimension = 16384;               // width or height (the GL texture limit here)
};

// Loads `path` (binary when it ends in .glb or starts with "glTF", JSON otherwise) and all it uses.
// External URIs must resolve inside the folder of `path`. Never throws. On failure the error is
// one line "<path as given>: <element>: <what was wrong>", e.g.
//   "scene.gltf: accessors[3]: count 4294967295 exceeds bufferView 1 (96 bytes)".
// Warnings (skipped primitives, ignored optional extensions, ...) go to logWarning.
// On success the Scene has objects built (buildObjects) and its time set to 0.
Result<Scene> loadScene(const std::string& path, const LoadOptions& options = {});

}  // namespace specula
