// Vertex array objects (see vertex_array.h).
#include "core/gl/vertex_array.h"

#include <epoxy/gl.h>

#include "core/base/check.h"
#include "core/gl/buffer.h"
#include "core/gl/gl_enums.h"

namespace specula::gl {

void detail::deleteVertexArray(std::uint32_t name) { glDeleteVertexArrays(1, &name); }

VertexArray VertexArray::create(std::string_view label) {
  GLuint id = 0;
  glCreateVertexArrays(1, &id);
  if (!label.empty()) {
    glObjectLabel(GL_VERTEX_ARRAY, id, static_cast<GLsizei>(label.size()), label.data());
  }
  VertexArray vertexArray;
  vertexArray.mName = detail::UniqueName<ObjectKind::VertexArray, detail::deleteVertexArray>(id);
  return vertexArray;
}

void VertexArray::setVertexBuffer(int binding, const Buffer& buffer, std::size_t offset,
                                  int stride) {
  SPECULA_CHECK(valid() && buffer.valid() && binding >= 0 && stride > 0);
  glVertexArrayVertexBuffer(mName.get(), static_cast<GLuint>(binding), buffer.id(),
                            static_cast<GLintptr>(offset), stride);
}

void VertexArray::setAttribute(int location, int binding, VertexFormat format,
                               std::uint32_t relativeOffset) {
  SPECULA_CHECK(valid() && location >= 0 && binding >= 0);
  const auto loc = static_cast<GLuint>(location);
  glEnableVertexArrayAttrib(mName.get(), loc);
  glVertexArrayAttribFormat(mName.get(), loc, componentsOf(format), GL_FLOAT, GL_FALSE,
                            relativeOffset);
  glVertexArrayAttribBinding(mName.get(), loc, static_cast<GLuint>(binding));
}

void VertexArray::setIndexBuffer(const Buffer& buffer) {
  SPECULA_CHECK(valid() && buffer.valid());
  glVertexArrayElementBuffer(mName.get(), buffer.id());
}

}  // namespace specula::gl
