// Live GL object counters (see live_objects.h).
#include "core/gl/live_objects.h"

#include <atomic>
#include <cstdio>

namespace specula::gl {
namespace {

// Relaxed atomics: the counters are statistics; each context is used by one thread at a time,
// but tests and the viewer may own contexts on different threads.
std::array<std::atomic<std::int64_t>, kObjectKinds> gCount{};
std::array<std::atomic<std::int64_t>, kObjectKinds> gBytes{};

std::string formatBytes(std::int64_t bytes) {
  char text[32];
  const double b = static_cast<double>(bytes);
  const double magnitude = b < 0 ? -b : b;
  if (magnitude >= 1024.0 * 1024.0) {
    std::snprintf(text, sizeof text, "%.1f MiB", b / (1024.0 * 1024.0));
  } else if (magnitude >= 1024.0) {
    std::snprintf(text, sizeof text, "%.1f KiB", b / 1024.0);
  } else {
    std::snprintf(text, sizeof text, "%lld B", static_cast<long long>(bytes));
  }
  return text;
}

}  // namespace

const char* toString(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::Texture: return "texture";
    case ObjectKind::CubeTexture: return "cube texture";
    case ObjectKind::Renderbuffer: return "renderbuffer";
    case ObjectKind::Framebuffer: return "framebuffer";
    case ObjectKind::Buffer: return "buffer";
    case ObjectKind::Program: return "program";
    case ObjectKind::Shader: return "shader";
    case ObjectKind::Sampler: return "sampler";
    case ObjectKind::VertexArray: return "vertex array";
    case ObjectKind::Query: return "query";
    case ObjectKind::BufferTexture: return "buffer texture";
  }
  return "?";
}

std::int64_t LiveObjects::totalCount() const {
  std::int64_t total = 0;
  for (std::int64_t c : count) total += c;
  return total;
}

std::int64_t LiveObjects::totalBytes() const {
  std::int64_t total = 0;
  for (std::int64_t b : bytes) total += b;
  return total;
}

LiveObjects LiveObjects::operator-(const LiveObjects& earlier) const {
  LiveObjects d;
  for (std::size_t i = 0; i < kObjectKinds; ++i) {
    d.count[i] = count[i] - earlier.count[i];
    d.bytes[i] = bytes[i] - earlier.bytes[i];
  }
  return d;
}

LiveObjects liveObjects() {
  LiveObjects snapshot;
  for (std::size_t i = 0; i < kObjectKinds; ++i) {
    snapshot.count[i] = gCount[i].load(std::memory_order_relaxed);
    snapshot.bytes[i] = gBytes[i].load(std::memory_order_relaxed);
  }
  return snapshot;
}

std::string formatLiveObjects(const LiveObjects& objects) {
  std::string text;
  for (std::size_t i = 0; i < kObjectKinds; ++i) {
    if (objects.count[i] == 0 && objects.bytes[i] == 0) continue;
    if (!text.empty()) text += ", ";
    text += toString(static_cast<ObjectKind>(i));
    text += " " + std::to_string(objects.count[i]);
    if (objects.bytes[i] != 0) text += " (" + formatBytes(objects.bytes[i]) + ")";
  }
  return text.empty() ? "none" : text;
}

namespace detail {

void countCreated(ObjectKind kind, std::int64_t bytes) {
  const auto i = static_cast<std::size_t>(kind);
  gCount[i].fetch_add(1, std::memory_order_relaxed);
  gBytes[i].fetch_add(bytes, std::memory_order_relaxed);
}

void countDestroyed(ObjectKind kind, std::int64_t bytes) {
  const auto i = static_cast<std::size_t>(kind);
  gCount[i].fetch_sub(1, std::memory_order_relaxed);
  gBytes[i].fetch_sub(bytes, std::memory_order_relaxed);
}

}  // namespace detail
}  // namespace specula::gl
