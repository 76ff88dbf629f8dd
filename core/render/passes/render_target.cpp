// Colour + depth render targets (see render_target.h).
#include "core/render/passes/render_target.h"

#include "core/gl/pipeline.h"

namespace specula {

Status RenderTarget::resize(int width, int height) {
  if (width == mWidth && height == mHeight && mFramebuffer.valid()) return Ok{};
  const int maxSize = gl::maxTextureSize();
  if (width < 1 || height < 1 || width > maxSize || height > maxSize) {
    return makeError("render size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is invalid: width and height must be 1.." + std::to_string(maxSize));
  }
  Result<gl::Texture> color = gl::Texture::create2D(
      {width, height, 1, mColorFormat, mLabel + " colour"});
  if (!color) return color.error();
  // A texture rather than a renderbuffer: the gloss filter reads a map's depth.
  Result<gl::Texture> depth =
      gl::Texture::create2D({width, height, 1, mDepthFormat, mLabel + " depth"});
  if (!depth) return depth.error();
  gl::Framebuffer framebuffer = gl::Framebuffer::create(mLabel);
  framebuffer.attachColor(0, color.value());
  framebuffer.attachDepth(depth.value());
  Status complete = framebuffer.checkComplete();
  if (!complete) return complete;
  mColor = std::move(color).value();
  mDepth = std::move(depth).value();
  mFramebuffer = std::move(framebuffer);
  mWidth = width;
  mHeight = height;
  return Ok{};
}

void RenderTarget::bindAndClear(const glm::vec4& clearColor) {
  gl::bindFramebuffer(mFramebuffer, mWidth, mHeight);
  gl::applyPipelineState({});  // clears obey the scissor test; start from the default state
  mFramebuffer.clearColor(0, clearColor);
  if (gl::hasStencilBits(mDepthFormat)) {
    mFramebuffer.clearDepthStencil(0.0f, 0);
  } else {
    mFramebuffer.clearDepth(0.0f);
  }
}

void RenderTarget::bind() { gl::bindFramebuffer(mFramebuffer, mWidth, mHeight); }

std::size_t RenderTarget::bytes() const {
  if (!mFramebuffer.valid()) return 0;
  const std::size_t texels = static_cast<std::size_t>(mWidth) * static_cast<std::size_t>(mHeight);
  return texels * static_cast<std::size_t>(gl::bytesPerTexel(mColorFormat) +
                                           gl::bytesPerTexel(mDepthFormat));
}

Image RenderTarget::readColor() const {
  Image image(mWidth, mHeight);
  mColor.download(0, gl::PixelType::RGBA32F, image.data(), image.pixelCount() * sizeof(glm::vec4));
  image.flipVertically();  // GL row 0 is the bottom
  return image;
}

}  // namespace specula
