// RenderTarget: a colour texture (RGBA32F unless told otherwise) plus a 32-bit float depth (or
// depth-stencil) texture in one framebuffer, resized on demand, read back as a linear Image.
// The screen of every render and the reflection maps are RenderTargets. Depends on core/gl and
// core/image.
#pragma once

#include <cstddef>
#include <string>

#include "core/base/result.h"
#include "core/gl/framebuffer.h"
#include "core/gl/texture.h"
#include "core/image/image.h"

namespace specula {

class RenderTarget {
 public:
  explicit RenderTarget(std::string label = "render target",
                        gl::TextureFormat colorFormat = gl::TextureFormat::RGBA32F,
                        gl::TextureFormat depthFormat = gl::TextureFormat::Depth32F)
      : mLabel(std::move(label)), mColorFormat(colorFormat), mDepthFormat(depthFormat) {}

  // (Re)creates the attachments when the size changes. Fails when the size is outside
  // 1..GL_MAX_TEXTURE_SIZE or the framebuffer is incomplete.
  Status resize(int width, int height);

  // Binds the framebuffer for drawing, sets the viewport and clears colour to `clearColor`
  // and depth to 0 (reversed Z: 0 is the far plane).
  void bindAndClear(const glm::vec4& clearColor);
  // Binds the framebuffer for drawing and sets the viewport to the whole target; no clearing,
  // no state change.
  void bind();

  // Bytes of the colour and depth storage (bytesPerTexel of each format), 0 before resize().
  std::size_t bytes() const;

  // The colour attachment as an Image with row 0 at the top.
  Image readColor() const;

  gl::Framebuffer& framebuffer() { return mFramebuffer; }
  const gl::Texture& color() const { return mColor; }
  const gl::Texture& depth() const { return mDepth; }  // sampleable (texelFetch)
  int width() const { return mWidth; }
  int height() const { return mHeight; }
  gl::TextureFormat colorFormat() const { return mColorFormat; }
  gl::TextureFormat depthFormat() const { return mDepthFormat; }

 private:
  std::string mLabel;
  gl::TextureFormat mColorFormat;
  gl::TextureFormat mDepthFormat;
  gl::Framebuffer mFramebuffer;
  gl::Texture mColor;
  gl::Texture mDepth;
  int mWidth = 0;
  int mHeight = 0;
};

}  // namespace specula
