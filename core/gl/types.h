// Engine-level enums and the RAII name holder shared by every GL object wrapper. Deliberately
// free of GL headers: core/render and ui/ use these types without ever including GL; the
// GLenum conversions live in core/gl/gl_enums.h (included only by core/gl/*.cpp).
#pragma once

#include <cstdint>
#include <utility>

#include "core/gl/live_objects.h"

namespace specula::gl {

// Internal formats of textures and renderbuffers.
enum class TextureFormat {
  RGBA8,
  SRGB8_ALPHA8,  // 8-bit sRGB-encoded colour; sampling returns linear values
  RGBA16F,
  RGBA32F,
  R32F,
  Depth32F,
  Depth24Stencil8,
  Depth32FStencil8,
};

// Nominal bytes per texel of each internal format, the figure Specula's memory statistics
// count (drivers may pad: Depth32FStencil8 is stored as 64 bits, as counted here).
constexpr int bytesPerTexel(TextureFormat format) {
  switch (format) {
    case TextureFormat::RGBA8:
    case TextureFormat::SRGB8_ALPHA8:
    case TextureFormat::R32F:
    case TextureFormat::Depth32F:
    case TextureFormat::Depth24Stencil8: return 4;
    case TextureFormat::RGBA16F:
    case TextureFormat::Depth32FStencil8: return 8;
    case TextureFormat::RGBA32F: return 16;
  }
  return 0;
}

constexpr bool hasStencilBits(TextureFormat format) {
  return format == TextureFormat::Depth24Stencil8 || format == TextureFormat::Depth32FStencil8;
}

// Client-side pixel layouts for uploads and downloads (always 4 channels or one depth value).
enum class PixelType {
  RGBA8,    // 4 x uint8
  RGBA32F,  // 4 x float
  R32F,     // 1 x float
  Depth32F, // 1 x float, depth component
};

enum class Filter { Nearest, Linear };
enum class MipmapMode { None, Nearest, Linear };  // None: the base level only
enum class WrapMode { Repeat, ClampToEdge, MirroredRepeat };

enum class CompareFunc { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };
enum class CullMode { None, Back, Front };
// What a fragment does to the stencil value (glStencilOp): Increment and Decrement clamp.
enum class StencilOp { Keep, Zero, Replace, Increment, Decrement, Invert };
enum class FrontFace { CounterClockwise, Clockwise };

enum class VertexFormat { Float1, Float2, Float3, Float4 };
enum class BufferUsage { Static, Dynamic };  // Dynamic: may be rewritten with Buffer::update

enum class ShaderStage { Vertex, Fragment, Geometry, Compute, TessControl, TessEvaluation };
const char* toString(ShaderStage stage);

namespace detail {

// Deleters, defined beside each wrapper in core/gl/*.cpp (they need GL). Each takes a GL name.
void deleteBuffer(std::uint32_t name);
void deleteTexture(std::uint32_t name);
void deleteSampler(std::uint32_t name);
void deleteFramebuffer(std::uint32_t name);
void deleteRenderbuffer(std::uint32_t name);
void deleteVertexArray(std::uint32_t name);
void deleteShader(std::uint32_t name);
void deleteProgram(std::uint32_t name);
void deleteQuery(std::uint32_t name);

// Owns one GL object name; move-only. Each wrapper class holds one with its own kind and
// deleter, so the wrappers are distinct types (a Texture cannot be passed where a Buffer is
// wanted). It also keeps the live-object counters (core/gl/live_objects.h): taking a non-zero
// name counts one object of `Kind` with `bytes` of storage, reset() or destruction uncounts it,
// and a move hands the name and its bytes over without touching the counters.
// Precondition for destruction and reset(): the context that made the name is current.
template <ObjectKind Kind, void (*Delete)(std::uint32_t)>
class UniqueName {
 public:
  UniqueName() = default;
  explicit UniqueName(std::uint32_t name, std::int64_t bytes = 0)
      : mName(name), mBytes(name != 0 ? bytes : 0) {
    if (mName != 0) countCreated(Kind, mBytes);
  }
  ~UniqueName() { reset(); }
  UniqueName(const UniqueName&) = delete;
  UniqueName& operator=(const UniqueName&) = delete;
  UniqueName(UniqueName&& other) noexcept
      : mName(std::exchange(other.mName, 0u)), mBytes(std::exchange(other.mBytes, 0)) {}
  UniqueName& operator=(UniqueName&& other) noexcept {
    if (this != &other) {
      reset();
      mName = std::exchange(other.mName, 0u);
      mBytes = std::exchange(other.mBytes, 0);
    }
    return *this;
  }
  std::uint32_t get() const { return mName; }
  std::int64_t bytes() const { return mBytes; }
  void reset() {
    if (mName != 0) {
      Delete(mName);
      countDestroyed(Kind, mBytes);
    }
    mName = 0;
    mBytes = 0;
  }

 private:
  std::uint32_t mName = 0;
  std::int64_t mBytes = 0;
};

}  // namespace detail
}  // namespace specula::gl
