// GL helpers of the viewer: RendererTaps takes the textures SceneRenderer draws into (the
// frame's colour, the reflection maps per level, the traditional method's textures, the
// environment maps) from SceneRenderer::reflectionMaps(), so that the viewer can show them
// without a CPU round trip; ImageTexture uploads an Image for display. App-only; the rest of
// Specula never depends on this.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/gl/texture.h"
#include "core/image/image.h"
#include "core/render/scene_renderer.h"

namespace specula::app {

struct TappedTexture {
  std::uint32_t name = 0;  // GL texture name; 0 = none
  int width = 0;
  int height = 0;
  // What it holds (core/render/reflection_maps.h): planar maps: the recursion level of the
  // views whose reflections it holds, the FrameStats node drawn into it last (the selected
  // copy: the selected node) and whether that is a curved reflector's sphere map.
  int level = -1;
  int node = -1;
  int lastNode = -1;  // planar levels: drawn last (differs from node where that is off screen)
  bool sphereMap = false;
  long long frame = 0;  // the viewer frame it was drawn in
};

// The environment maps of one curved reflector: double-buffered, so two; cube maps, or 2D
// textures holding both paraboloid halves side by side (2N x N).
struct TappedCube {
  int object = -1;                 // Scene::objects index
  std::uint32_t buffers[2] = {0, 0};  // GL texture names; 0 = none
  bool paraboloid = false;
  // Per buffer: the viewer frame its faces were last rendered in (view-independent maps are
  // reused across frames until something changes), and whether the frame's views looked it up.
  long long frames[2] = {0, 0};
  bool looked[2] = {false, false};
};

// The GL names of the last frame's textures, as the viewer's panels bind them. Read-only: it
// never binds or changes a texture.
class RendererTaps {
 public:
  // After each successful SceneRenderer::draw, viewer frame `frame`: takes the frame's
  // textures, dropping every one of the frame before (a method no longer drawn has none).
  void update(const SceneRenderer& renderer, long long frame);

  const TappedTexture& sceneColor() const { return mScene; }
  // Reflection tracing: [L] = the map of level L. Traditional: one texture per reflection, in
  // generation order. Stencil: empty.
  const std::vector<TappedTexture>& maps() const { return mMaps; }
  // The curved reflectors' environment maps (view-independent method), by object index.
  const std::vector<TappedCube>& cubes() const { return mCubes; }
  // The node SceneRenderer::selectNode() resolved to this frame (-1: none) and the map its
  // reflector sampled (name 0: none, e.g. stencil or an environment-mapped reflector).
  int selectedNode() const { return mSelectedNode; }
  const TappedTexture& selected() const { return mSelected; }

 private:
  TappedTexture mScene;
  std::vector<TappedTexture> mMaps;
  std::vector<TappedCube> mCubes;
  int mSelectedNode = -1;
  TappedTexture mSelected;
};

// An Image uploaded as an RGBA32F texture, row 0 (the image's top) at t = 0: show it with
// uv0 = (0, 0), uv1 = (1, 1).
class ImageTexture {
 public:
  Status set(const Image& image, const std::string& label);
  const gl::Texture& texture() const { return mTexture; }
  bool valid() const { return mTexture.valid(); }
  void clear() { mTexture = gl::Texture(); }

 private:
  gl::Texture mTexture;
};

}  // namespace specula::app
