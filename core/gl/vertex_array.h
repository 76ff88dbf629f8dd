// VertexArray: the vertex format and buffer bindings of a draw (glVertexArray* DSA calls).
// Free of GL headers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/gl/types.h"

namespace specula::gl {

class Buffer;

class VertexArray {
 public:
  VertexArray() = default;
  static VertexArray create(std::string_view label = {});

  // Binds `buffer` to vertex buffer binding point `binding`, starting at byte `offset`, with
  // `stride` bytes between vertices.
  void setVertexBuffer(int binding, const Buffer& buffer, std::size_t offset, int stride);
  // Enables attribute `location` (the shader's layout(location = ...)) as float components
  // read from `binding` at `relativeOffset` bytes into each vertex.
  void setAttribute(int location, int binding, VertexFormat format, std::uint32_t relativeOffset);
  // The element buffer: 32-bit unsigned indices.
  void setIndexBuffer(const Buffer& buffer);

  bool valid() const { return mName.get() != 0; }
  std::uint32_t id() const { return mName.get(); }

 private:
  detail::UniqueName<ObjectKind::VertexArray, detail::deleteVertexArray> mName;
};

}  // namespace specula::gl
