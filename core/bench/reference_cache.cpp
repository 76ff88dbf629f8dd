// Reference cache keys (see reference_cache.h).
#include "core/bench/reference_cache.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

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

}  // namespace specula::bench
