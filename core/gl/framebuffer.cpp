// Framebuffer and Renderbuffer objects (see framebuffer.h).
#include "core/gl/framebuffer.h"

#include <vector>

#include <epoxy/gl.h>

#include "core/base/check.h"
#include "core/gl/gl_enums.h"
#include "core/gl/out_of_memory.h"
#include "core/gl/pipeline.h"
#include "core/gl/texture.h"

namespace specula::gl {

void detail::deleteFramebuffer(std::uint32_t name) { glDeleteFramebuffers(1, &name); }
void detail::deleteRenderbuffer(std::uint32_t name) { glDeleteRenderbuffers(1, &name); }

Result<Renderbuffer> Renderbuffer::create(TextureFormat format, int width, int height,
                                          std::string_view label) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (width < 1 || height < 1 || width > maxSize || height > maxSize) {
    return makeError("renderbuffer '" + std::string(label) + "': size " + std::to_string(width) +
                     "x" + std::to_string(height) + " is outside 1.." + std::to_string(maxSize));
  }
  GLuint id = 0;
  glCreateRenderbuffers(1, &id);
  beginAllocation();
  glNamedRenderbufferStorage(id, toGL(format), width, height);
  if (takeOutOfMemory()) {
    glDeleteRenderbuffers(1, &id);
    return makeError("renderbuffer '" + std::string(label) + "': out of GPU memory for " +
                     std::to_string(width) + "x" + std::to_string(height) + " texels");
  }
  if (!label.empty()) {
    glObjectLabel(GL_RENDERBUFFER, id, static_cast<GLsizei>(label.size()), label.data());
  }
  Renderbuffer renderbuffer;
  renderbuffer.mName = detail::UniqueName<ObjectKind::Renderbuffer, detail::deleteRenderbuffer>(
      id, static_cast<std::int64_t>(width) * height * bytesPerTexel(format));
  renderbuffer.mWidth = width;
  renderbuffer.mHeight = height;
  renderbuffer.mFormat = format;
  return renderbuffer;
}

Framebuffer Framebuffer::create(std::string_view label) {
  GLuint id = 0;
  glCreateFramebuffers(1, &id);
  if (!label.empty()) {
    glObjectLabel(GL_FRAMEBUFFER, id, static_cast<GLsizei>(label.size()), label.data());
  }
  Framebuffer framebuffer;
  framebuffer.mName = detail::UniqueName<ObjectKind::Framebuffer, detail::deleteFramebuffer>(id);
  framebuffer.mLabel = std::string(label);
  return framebuffer;
}

void Framebuffer::attachColor(int index, const Texture& texture, int level) {
  SPECULA_CHECK(valid() && texture.valid() && index >= 0 && index < 8);
  glNamedFramebufferTexture(mName.get(), GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(index),
                            texture.id(), level);
  mColorMask |= 1u << index;
  std::vector<GLenum> buffers;
  for (GLenum i = 0; i < 8; ++i) {
    buffers.push_back(((mColorMask >> i) & 1u) != 0 ? GL_COLOR_ATTACHMENT0 + i : GL_NONE);
  }
  while (!buffers.empty() && buffers.back() == GL_NONE) buffers.pop_back();
  glNamedFramebufferDrawBuffers(mName.get(), static_cast<GLsizei>(buffers.size()), buffers.data());
  glNamedFramebufferReadBuffer(mName.get(), GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(index));
}

void Framebuffer::attachDepth(const Texture& texture, int level) {
  SPECULA_CHECK(valid() && texture.valid() && isDepthFormat(texture.format()));
  const GLenum point =
      hasStencil(texture.format()) ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT;
  glNamedFramebufferTexture(mName.get(), point, texture.id(), level);
}

void Framebuffer::attachDepth(const Renderbuffer& renderbuffer) {
  SPECULA_CHECK(valid() && renderbuffer.valid() && isDepthFormat(renderbuffer.format()));
  const GLenum point =
      hasStencil(renderbuffer.format()) ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT;
  glNamedFramebufferRenderbuffer(mName.get(), point, GL_RENDERBUFFER, renderbuffer.id());
}

Status Framebuffer::checkComplete() const {
  SPECULA_CHECK(valid());
  const GLenum status = glCheckNamedFramebufferStatus(mName.get(), GL_DRAW_FRAMEBUFFER);
  if (status == GL_FRAMEBUFFER_COMPLETE) return Ok{};
  return makeError("framebuffer '" + mLabel + "' incomplete: " + glEnumName(status));
}

void Framebuffer::clearColor(int index, const glm::vec4& rgba) {
  SPECULA_CHECK(valid() && ((mColorMask >> index) & 1u));
  // Clears obey the colour write mask; a pass may have left it off.
  glColorMaski(static_cast<GLuint>(index), GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearNamedFramebufferfv(mName.get(), GL_COLOR, index, &rgba.x);
}

void Framebuffer::clearDepth(float depth) {
  SPECULA_CHECK(valid());
  glDepthMask(GL_TRUE);  // clears obey the depth write mask
  glClearNamedFramebufferfv(mName.get(), GL_DEPTH, 0, &depth);
}

void Framebuffer::clearDepthStencil(float depth, int stencil) {
  SPECULA_CHECK(valid());
  glDepthMask(GL_TRUE);   // clears obey the depth and stencil write masks
  glStencilMask(0xFFu);
  glClearNamedFramebufferfi(mName.get(), GL_DEPTH_STENCIL, 0, depth, stencil);
}

}  // namespace specula::gl
