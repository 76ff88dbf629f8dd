// BufferTexture: a buffer texture (GL_TEXTURE_BUFFER) that views a Buffer's store as texels, for
// shaders that read large read-only arrays with texelFetch (a usamplerBuffer) or imageLoad (a
// read-only uimageBuffer). On Mesa llvmpipe both are vector gathers at a per-pixel index, where
// a storage-buffer load at such an index runs a loop over the SIMD lanes with a branch per lane
// and component: several times slower (docs/performance.md, "Traced curved reflections").
// Free of GL headers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/base/result.h"
#include "core/gl/buffer.h"
#include "core/gl/types.h"

namespace specula::gl {

// The texel formats a view reads: one or four 32-bit unsigned integers per texel (floats are
// stored as their bits and read back with uintBitsToFloat, which no driver converts), or four
// 16-bit unsigned normalised values (an imageBuffer with the rgba16 qualifier reads value / 65535).
enum class BufferTexelFormat { R32UI, RGBA32UI, RGBA16 };

class BufferTexture {
 public:
  BufferTexture() = default;

  // A view of all of `buffer`'s store. Fails (naming `label`) when the store holds more texels
  // than GL_MAX_TEXTURE_BUFFER_SIZE allows. The view holds no storage of its own (0 bytes in
  // liveObjects()) and must not outlive the buffer.
  static Result<BufferTexture> create(const Buffer& buffer, BufferTexelFormat format,
                                      std::string_view label);

  // Bound with gl::bindBufferTexture (a usamplerBuffer) or gl::bindImageBuffer (an image;
  // core/gl/pipeline.h).
  bool valid() const { return mName.get() != 0; }
  std::uint32_t id() const { return mName.get(); }
  std::size_t texels() const { return mTexels; }
  BufferTexelFormat format() const { return mFormat; }
  // The format as a GL internal format (GL_R32UI, GL_RGBA32UI or GL_RGBA16).
  std::uint32_t glFormat() const;

 private:
  detail::UniqueName<ObjectKind::BufferTexture, detail::deleteTexture> mName;
  std::size_t mTexels = 0;
  BufferTexelFormat mFormat = BufferTexelFormat::R32UI;
};

}  // namespace specula::gl
