// Framebuffer and Renderbuffer objects (direct state access). Headless contexts have no default
// framebuffer, so every pass renders into one of these. Free of GL headers.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "core/base/result.h"
#include "core/gl/types.h"

namespace specula::gl {

class Texture;

class Renderbuffer {
 public:
  Renderbuffer() = default;
  // Fails when the size is outside 1..GL_MAX_RENDERBUFFER_SIZE.
  static Result<Renderbuffer> create(TextureFormat format, int width, int height,
                                     std::string_view label = {});

  bool valid() const { return mName.get() != 0; }
  std::uint32_t id() const { return mName.get(); }
  int width() const { return mWidth; }
  int height() const { return mHeight; }
  TextureFormat format() const { return mFormat; }

 private:
  detail::UniqueName<ObjectKind::Renderbuffer, detail::deleteRenderbuffer> mName;
  int mWidth = 0;
  int mHeight = 0;
  TextureFormat mFormat = TextureFormat::Depth32F;
};

class Framebuffer {
 public:
  Framebuffer() = default;
  static Framebuffer create(std::string_view label = {});

  // Colour attachment `index` (0..7); the draw buffers follow the attached indices.
  void attachColor(int index, const Texture& texture, int level = 0);
  // Depth (and stencil, when the format has it) attachment.
  void attachDepth(const Texture& texture, int level = 0);
  void attachDepth(const Renderbuffer& renderbuffer);
  // Error "framebuffer 'label' incomplete: GL_FRAMEBUFFER_UNSUPPORTED" when not complete.
  Status checkComplete() const;

  // Clears without touching the bound framebuffer or the scissor/mask state of a pass.
  void clearColor(int index, const glm::vec4& rgba);
  void clearDepth(float depth);
  // Depth and stencil together (the attachment must have stencil).
  void clearDepthStencil(float depth, int stencil);

  bool valid() const { return mName.get() != 0; }
  std::uint32_t id() const { return mName.get(); }
  const std::string& label() const { return mLabel; }

 private:
  detail::UniqueName<ObjectKind::Framebuffer, detail::deleteFramebuffer> mName;
  std::string mLabel;
  std::uint32_t mColorMask = 0;  // bit i: colour attachment i present
};

}  // namespace specula::gl
