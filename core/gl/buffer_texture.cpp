// Buffer textures (see buffer_texture.h).
#include "core/gl/buffer_texture.h"

#include <string>

#include <epoxy/gl.h>

#include "core/base/check.h"
#include "core/gl/pipeline.h"

namespace specula::gl {
namespace {

std::size_t bytesPerTexel(BufferTexelFormat format) {
  switch (format) {
    case BufferTexelFormat::R32UI: return 4;
    case BufferTexelFormat::RGBA16: return 8;
    case BufferTexelFormat::RGBA32UI: return 16;
  }
  return 16;
}

GLenum toGL(BufferTexelFormat format) {
  switch (format) {
    case BufferTexelFormat::R32UI: return GL_R32UI;
    case BufferTexelFormat::RGBA16: return GL_RGBA16;
    case BufferTexelFormat::RGBA32UI: return GL_RGBA32UI;
  }
  return GL_RGBA32UI;
}

}  // namespace

Result<BufferTexture> BufferTexture::create(const Buffer& buffer, BufferTexelFormat format,
                                            std::string_view label) {
  SPECULA_CHECK(buffer.valid());
  const std::size_t texels = buffer.size() / bytesPerTexel(format);
  if (const std::size_t limit = maxBufferTexels(); texels > limit) {
    return makeError("buffer texture '" + std::string(label) + "': " + std::to_string(texels) +
                     " texels, more than this GL's " + std::to_string(limit));
  }
  GLuint id = 0;
  glCreateTextures(GL_TEXTURE_BUFFER, 1, &id);
  glTextureBuffer(id, toGL(format), buffer.id());
  if (!label.empty()) {
    glObjectLabel(GL_TEXTURE, id, static_cast<GLsizei>(label.size()), label.data());
  }
  BufferTexture view;
  view.mName = detail::UniqueName<ObjectKind::BufferTexture, detail::deleteTexture>(id);
  view.mTexels = texels;
  view.mFormat = format;
  return view;
}

std::uint32_t BufferTexture::glFormat() const { return toGL(mFormat); }

}  // namespace specula::gl
