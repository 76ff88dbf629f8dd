// The viewer's texture taps and image uploads (see view_gl.h).
#include "app/view_gl.h"

namespace specula::app {
namespace {

TappedTexture tapOf(const gl::Texture& texture) {
  return {texture.id(), texture.width(), texture.height()};
}

TappedTexture tapOf(const ReflectionMap& m, long long frame) {
  TappedTexture t = tapOf(*m.texture);
  t.level = m.level;
  t.node = m.node;
  t.lastNode = m.lastNode;
  t.sphereMap = m.sphereMap;
  t.frame = frame;
  return t;
}

}  // namespace

void RendererTaps::update(const SceneRenderer& renderer, long long frame) {
  const ReflectionMaps maps = renderer.reflectionMaps();
  mScene = maps.frameColor != nullptr ? tapOf(*maps.frameColor) : TappedTexture{};
  mMaps.clear();
  for (const ReflectionMap& m : maps.planar) mMaps.push_back(tapOf(m, frame));
  mSelectedNode = maps.selectedNode;
  mSelected = maps.selected.texture != nullptr ? tapOf(maps.selected, frame) : TappedTexture{};
  // An environment map keeps the frame it was last drawn in while the same texture stays.
  const std::vector<TappedCube> before = std::move(mCubes);
  mCubes.clear();
  for (const ReflectionMap& m : maps.environment) {
    if (mCubes.empty() || mCubes.back().object != m.object)
      mCubes.push_back({m.object, {0, 0}, m.kind == ReflectionMapKind::EnvParaboloid});
    TappedCube& cube = mCubes.back();
    const auto k = static_cast<std::size_t>(m.buffer);
    cube.buffers[k] = m.cube != nullptr ? m.cube->id() : m.texture->id();
    cube.looked[k] = m.looked;
    cube.frames[k] = frame;
    if (m.drawnThisFrame) continue;
    for (const TappedCube& old : before) {
      if (old.object == cube.object && old.paraboloid == cube.paraboloid &&
          old.buffers[k] == cube.buffers[k])
        cube.frames[k] = old.frames[k];
    }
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
