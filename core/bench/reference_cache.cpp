// Reference cache keys (see reference_cache.h).
#include "core/bench/reference_cache.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/base/text_file.h"
#include "core/image/image_io.h"

namespace specula::bench {
namespace {

namespace fs = std::filesystem;

Result<std::string> readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return makeError(path.string() + ": cannot read");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// Appends a value's bytes, so that the key changes with any bit of it.
template <typename T>
void put(std::string& out, const T& value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

}  // namespace

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t seed) {
  std::uint64_t hash = seed;
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

Result<std::uint64_t> sceneContentHash(const std::string& path) {
  auto bytes = readBytes(path);
  if (!bytes) return bytes.error();
  std::uint64_t hash = fnv1a(*bytes);
  if (fs::path(path).extension() != ".gltf") return hash;
  // External buffers and images: every "uri": "..." that is not a data URI. A textual scan is
  // enough here; the loader validates the file itself.
  const std::string& text = *bytes;
  for (std::size_t at = text.find("\"uri\""); at != std::string::npos; at = text.find("\"uri\"", at + 5)) {
    const std::size_t open = text.find('"', text.find(':', at + 5));
    if (open == std::string::npos) break;
    const std::size_t close = text.find('"', open + 1);
    if (close == std::string::npos) break;
    const std::string uri = text.substr(open + 1, close - open - 1);
    if (uri.rfind("data:", 0) == 0) continue;
    auto external = readBytes(fs::path(path).parent_path() / uri);
    if (!external) return external.error();
    hash = fnv1a(*external, fnv1a(uri, hash));
  }
  return hash;
}

std::string referenceCacheKey(const ReferenceKey& key) {
  std::string bytes;
  put(bytes, key.sceneHash);
  put(bytes, key.view.eye);
  put(bytes, key.view.viewMatrix);
  const Camera& c = key.view.camera;
  put(bytes, c.perspective);
  for (float f : {c.yfov, c.aspectRatio, c.xmag, c.ymag, c.znear, c.zfar, key.time}) put(bytes, f);
  for (int i : {key.width, key.height, key.depth, key.samplesPerPixel, key.glossSamples}) put(bytes, i);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(bytes)));
  return hex;
}

Result<CachedReference> readCachedReference(const fs::path& stem) {
  CachedReference ref;
  const fs::path meta = stem.string() + ".json";
  std::ifstream in(meta);
  if (!in) return makeError(meta.string() + ": cannot read");
  try {
    const auto json = nlohmann::json::parse(in);
    ref.seconds = json.at("seconds").get<double>();
  } catch (const std::exception& e) {
    return makeError(meta.string() + ": " + e.what());
  }
  auto image = readImage(stem.string() + ".exr");
  if (!image) return image.error();
  auto mask = readImage(stem.string() + "-mask.exr");
  if (!mask) return mask.error();
  ref.image = std::move(image).value();
  ref.mask = std::move(mask).value();
  ref.cached = true;
  return ref;
}

Result<CachedReference> traceAndCacheReference(const ReferenceTracer& tracer, const View& view,
                                               const ReferenceSettings& settings,
                                               const fs::path& stem) {
  auto result = tracer.render(view, settings);
  if (!result) return result.error();
  WriteOptions write;
  write.overwrite = true;  // the cache's own files: a half-written earlier one is replaced
  if (auto w = writeImage(stem.string() + ".exr", result->image, write); !w) return w.error();
  if (auto w = writeImage(stem.string() + "-mask.exr", result->mask.toImage(), write); !w) return w.error();
  const nlohmann::json meta = {{"seconds", result->seconds}, {"buildSeconds", result->buildSeconds},
                               {"rays", result->rays}, {"width", settings.width},
                               {"height", settings.height}, {"depth", settings.depth},
                               {"glossSamples", settings.glossSamples}};
  if (auto w = writeFileAtomically(stem.string() + ".json", meta.dump(2) + "\n"); !w) return w.error();
  auto ref = readCachedReference(stem);
  if (!ref) return ref.error();
  ref->cached = false;
  return ref;
}

SceneReferences::SceneReferences(const Scene& scene, std::string name, std::uint64_t sceneHash,
                                 fs::path folder)
    : mScene(&scene), mName(std::move(name)), mSceneHash(sceneHash), mFolder(std::move(folder)) {}

Result<SceneReferences::Lookup> SceneReferences::get(const View& view, int width, int height,
                                                     int depth, int glossSamples,
                                                     const std::function<void(float)>& progress) {
  ReferenceKey key;
  key.sceneHash = mSceneHash;
  key.view = view;
  key.width = width;
  key.height = height;
  key.depth = depth;
  key.glossSamples = glossSamples;
  const std::string keyText = referenceCacheKey(key);
  const fs::path stem = mFolder / (mName + "-" + keyText);
  Lookup lookup;
  lookup.file = stem.string() + ".exr";
  if (auto known = mReferences.find(keyText); known != mReferences.end()) {
    lookup.reference = &known->second;
    return lookup;
  }
  auto ref = readCachedReference(stem);
  if (!ref) {
    if (!mTracer) {
      auto made = ReferenceTracer::create(*mScene);
      if (!made) return made.error();
      mTracer = std::move(made).value();
    }
    ReferenceSettings settings;
    settings.width = width;
    settings.height = height;
    settings.depth = depth;
    settings.glossSamples = glossSamples;
    settings.progress = progress;
    ref = traceAndCacheReference(*mTracer, view, settings, stem);
    if (!ref) return ref.error();
  }
  lookup.reference = &mReferences.emplace(keyText, std::move(ref).value()).first->second;
  lookup.first = true;
  return lookup;
}

}  // namespace specula::bench
