// The viewer's texture taps and image uploads (see view_gl.h).
#include "app/view_gl.h"

namespace specula::app {
namespace {

TappedTexture tapOf(const gl::Texture& texture) {
  return {texture.id(), texture.width(), texture.height()};
}

}  // namespace

void RendererTaps::update(const SceneRenderer& renderer) {
  const ReflectionMaps maps = renderer.reflectionMaps();
  mScene = maps.frameColor != nullptr ? tapOf(*maps.frameColor) : TappedTexture{};
  mMaps.clear();
  for (const ReflectionMap& m : maps.planar) mMaps.push_back(tapOf(*m.texture));
  mCubes.clear();
  for (const ReflectionMap& m : maps.environment) {
    if (mCubes.empty() || mCubes.back().object != m.object)
      mCubes.push_back({m.object, {0, 0}, m.kind == ReflectionMapKind::EnvParaboloid});
    mCubes.back().buffers[m.buffer] = m.cube != nullptr ? m.cube->id() : m.texture->id();
  }
}

Status ImageTexture::set(const Image& image, const std::string& label) {
  if (image.empty()) {
    clear();
    return Ok{};
  }
  if (!mTexture.valid() || mTexture.width() != image.width() || mTexture.height() != image.height()) {
    auto texture = gl::Texture::create2D({image.width(), image.height(), 1, gl::TextureFormat::RGBA32F, label});
    if (!texture) return texture.error();
    mTexture = std::move(texture).value();
  }
  mTexture.upload(0, 0, 0, image.width(), image.height(), gl::PixelType::RGBA32F, image.data());
  return Ok{};
}

}  // namespace specula::app
