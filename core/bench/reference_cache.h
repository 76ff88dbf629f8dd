// The reference images `specula bench` compares with are cached on disk, named by a key over
// everything that changes the traced image: the scene's bytes (the file and the files its
// "uri"s name), the camera, the size, the depth, the samples. Same inputs, same key, so a
// rerun reads the images back instead of tracing again. No GL.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/base/result.h"
#include "core/scene/scene.h"

namespace specula::bench {

// FNV-1a, 64 bit, continuing from `seed`.
std::uint64_t fnv1a(std::string_view bytes, std::uint64_t seed = 14695981039346656037ull);

// The hash of a scene file's content: its bytes and, for .gltf, those of every relative
// (non-data) "uri" it names. Errors: a file that cannot be read.
Result<std::uint64_t> sceneContentHash(const std::string& path);

struct ReferenceKey {
  std::uint64_t sceneHash = 0;
  View view;
  float time = 0.0f;
  int width = 0, height = 0;
  int depth = 0;
  int samplesPerPixel = 1;
  int glossSamples = 16;
};

// 16 hex digits over the exact bits of every field (the view's matrices and lens included).
std::string referenceCacheKey(const ReferenceKey& key);

}  // namespace specula::bench
