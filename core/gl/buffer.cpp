// Buffer objects (see buffer.h).
#include "core/gl/buffer.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>
#include <string>

#include <epoxy/gl.h>

#include "core/base/check.h"
#include "core/gl/gl_enums.h"

namespace specula::gl {

void detail::deleteBuffer(std::uint32_t name) { glDeleteBuffers(1, &name); }

Buffer Buffer::create(std::size_t bytes, const void* data, BufferUsage usage,
                      std::string_view label) {
  GLuint name = 0;
  glCreateBuffers(1, &name);
  // GL rejects zero-sized storage; a tiny store keeps empty lists bindable.
  const std::size_t storage = std::max<std::size_t>(bytes, 16);
  // GL reads `storage` bytes from the source: a shorter one is copied into a zeroed store.
  std::array<std::byte, 16> padded{};
  const void* source = bytes > 0 ? data : nullptr;
  if (source != nullptr && bytes < storage) {
    std::memcpy(padded.data(), data, bytes);
    source = padded.data();
  }
  glNamedBufferStorage(name, static_cast<GLsizeiptr>(storage), source, toGL(usage));
  if (!label.empty()) {
    glObjectLabel(GL_BUFFER, name, static_cast<GLsizei>(label.size()), label.data());
  }
  Buffer buffer;
  buffer.mName = detail::UniqueName<ObjectKind::Buffer, detail::deleteBuffer>(
      name, static_cast<std::int64_t>(storage));
  buffer.mSize = bytes;
  buffer.mUsage = usage;
  return buffer;
}

void Buffer::update(std::size_t offset, std::size_t bytes, const void* data) {
  SPECULA_CHECK(valid() && mUsage == BufferUsage::Dynamic);
  SPECULA_CHECK(offset + bytes <= mSize);
  if (bytes == 0) return;
  glNamedBufferSubData(mName.get(), static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes),
                       data);
}

void Buffer::read(std::size_t offset, std::size_t bytes, void* out) const {
  SPECULA_CHECK(valid() && offset + bytes <= mSize);
  if (bytes == 0) return;
  // Storage-buffer writes of shaders become visible to the read-back after this barrier.
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glGetNamedBufferSubData(mName.get(), static_cast<GLintptr>(offset),
                          static_cast<GLsizeiptr>(bytes), out);
}

}  // namespace specula::gl
