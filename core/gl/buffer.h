// Buffer: an immutable-storage GL buffer object (glNamedBufferStorage), used as vertex, index,
// uniform or shader-storage buffer. Free of GL headers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/gl/types.h"

namespace specula::gl {

class Buffer {
 public:
  Buffer() = default;  // no buffer: valid() is false

  // `bytes` of storage initialised from `data` (may be null: zero-filled). Dynamic buffers can
  // be rewritten with update(). A zero-byte request still allocates a small store so the
  // buffer can be bound (GL forbids empty storage); size() then reports 0.
  // `label` names it in KHR_debug messages. Precondition: a current context.
  static Buffer create(std::size_t bytes, const void* data, BufferUsage usage,
                       std::string_view label = {});

  // Precondition: created Dynamic, offset + bytes <= size().
  void update(std::size_t offset, std::size_t bytes, const void* data);
  // Copies `bytes` from `offset` into `out` (waits for the GPU's writes). Precondition:
  // offset + bytes <= size().
  void read(std::size_t offset, std::size_t bytes, void* out) const;

  bool valid() const { return mName.get() != 0; }
  std::uint32_t id() const { return mName.get(); }
  std::size_t size() const { return mSize; }
  BufferUsage usage() const { return mUsage; }

 private:
  detail::UniqueName<ObjectKind::Buffer, detail::deleteBuffer> mName;
  std::size_t mSize = 0;
  BufferUsage mUsage = BufferUsage::Static;
};

}  // namespace specula::gl
