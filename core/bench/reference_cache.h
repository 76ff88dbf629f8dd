// The reference images `specula bench` and `specula stability` compare with are cached on
// disk, named by a key over everything that changes the traced image: the scene's bytes (the
// file and the files its "uri"s name), the camera, the size, the depth, the samples. Same
// inputs, same key, so a rerun reads the images back instead of tracing again.
// SceneReferences does the lookups for one scene. No GL.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "core/base/result.h"
#include "core/image/image.h"
#include "core/reference/reference_tracer.h"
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

// A reference image with its mask and the tracer's time, from the cache or freshly traced.
struct CachedReference {
  Image image;
  Image mask;
  double seconds = 0.0;  // the tracer's time for the image
  bool cached = false;   // read from disk rather than traced now
};

// Reads STEM.exr, STEM-mask.exr and STEM.json. Errors: a missing or unreadable file.
Result<CachedReference> readCachedReference(const std::filesystem::path& stem);

// Traces the reference, stores it under `stem` (replacing a half-written earlier one) and reads
// it back, so that a first run and a cached rerun compare against the same (half-float) pixels.
Result<CachedReference> traceAndCacheReference(const ReferenceTracer& tracer, const View& view,
                                               const ReferenceSettings& settings,
                                               const std::filesystem::path& stem);

// The references of one scene, by key: in memory, else from `folder`, else traced (the tracer
// is built on the first miss) and stored there. `scene` must outlive this object; `folder`
// must exist.
class SceneReferences {
 public:
  SceneReferences(const Scene& scene, std::string name, std::uint64_t sceneHash,
                  std::filesystem::path folder);

  struct Lookup {
    const CachedReference* reference = nullptr;  // owned by this object
    bool first = false;          // the first lookup of this key (a row, a line to print)
    std::filesystem::path file;  // the cached colour image, FOLDER/NAME-KEY.exr
  };
  // `progress` is called while tracing (from worker threads), may be empty.
  Result<Lookup> get(const View& view, int width, int height, int depth, int glossSamples,
                     const std::function<void(float)>& progress = {});

 private:
  const Scene* mScene;
  std::string mName;
  std::uint64_t mSceneHash;
  std::filesystem::path mFolder;
  std::unique_ptr<ReferenceTracer> mTracer;
  std::map<std::string, CachedReference> mReferences;
};

}  // namespace specula::bench
