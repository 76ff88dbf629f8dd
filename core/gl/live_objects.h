// Accounting of live GL objects: every RAII wrapper of core/gl counts its object, per kind, from
// creation to destruction (moves transfer the count with the name), with the bytes of its
// storage where the wrapper knows them. For leak checks (specula soak, tests) and statistics.
// Free of GL headers: the counters are plain process-wide atomics, usable without a context.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace specula::gl {

// One kind per wrapper (core/gl/*.h). Texture and CubeTexture are counted apart although both
// are GL texture objects, so that a report says which one grew.
enum class ObjectKind {
  Texture,       // gl::Texture (2D)
  CubeTexture,   // gl::CubeTexture
  Renderbuffer,  // gl::Renderbuffer
  Framebuffer,   // gl::Framebuffer
  Buffer,        // gl::Buffer
  Program,       // gl::Program
  Shader,        // gl::Shader
  Sampler,       // gl::Sampler
  VertexArray,   // gl::VertexArray
  Query,         // gl::TimestampQuery
  BufferTexture, // gl::BufferTexture (a view of a buffer: no storage of its own)
};
inline constexpr std::size_t kObjectKinds = 11;

// "texture", "cube texture", "renderbuffer", ... (for tables).
const char* toString(ObjectKind kind);

// A snapshot of the counters.
struct LiveObjects {
  std::array<std::int64_t, kObjectKinds> count{};  // objects alive, per kind
  // Bytes of storage per kind, as the wrappers count them: textures and cube textures every
  // mipmap level at bytesPerTexel (core/gl/types.h), renderbuffers width * height *
  // bytesPerTexel, buffers the store allocated. 0 for kinds without storage of their own.
  // Nominal figures: drivers pad and keep their own copies.
  std::array<std::int64_t, kObjectKinds> bytes{};

  std::int64_t countOf(ObjectKind kind) const { return count[static_cast<std::size_t>(kind)]; }
  std::int64_t bytesOf(ObjectKind kind) const { return bytes[static_cast<std::size_t>(kind)]; }
  std::int64_t totalCount() const;
  std::int64_t totalBytes() const;
  // Texture and cube texture bytes together (what most memory statistics call texture memory).
  std::int64_t textureBytes() const {
    return bytesOf(ObjectKind::Texture) + bytesOf(ObjectKind::CubeTexture);
  }

  // Per-kind difference this - earlier (counts and bytes).
  LiveObjects operator-(const LiveObjects& earlier) const;
  bool operator==(const LiveObjects&) const = default;
};

// The counters now, over every context of the process.
LiveObjects liveObjects();

// "texture 12 (3.1 MiB), framebuffer 5, ..." listing the kinds with a non-zero count (or, for a
// difference, a non-zero count or bytes), "none" when there are none.
std::string formatLiveObjects(const LiveObjects& objects);

namespace detail {
// Called by UniqueName (core/gl/types.h) when it takes and when it gives up an object name.
void countCreated(ObjectKind kind, std::int64_t bytes);
void countDestroyed(ObjectKind kind, std::int64_t bytes);
}  // namespace detail

}  // namespace specula::gl
