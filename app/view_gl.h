// GL helpers of the viewer: RendererTaps finds the textures SceneRenderer draws into (the
// frame's colour, the reflection maps per level, the traditional method's textures) by their
// KHR_debug labels, so that the viewer can show them without a CPU round trip and without
// reaching into the renderer; ImageTexture uploads an Image for display. App-only; the rest
// of Specula never depends on this.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/gl/texture.h"
#include "core/image/image.h"
#include "core/render/frame_stats.h"
#include "core/render/render_settings.h"

namespace specula::app {

struct TappedTexture {
  std::uint32_t name = 0;  // GL texture name; 0 = not found
  int width = 0;
  int height = 0;
};

// The environment maps of one curved reflector: double-buffered, so two; cube maps, or 2D
// textures holding both paraboloid halves side by side (2N x N).
struct TappedCube {
  int object = -1;                 // Scene::objects index
  std::uint32_t buffers[2] = {0, 0};  // GL texture names; 0 = not found
  bool paraboloid = false;
};

// Read-only: it queries names, labels and sizes, and never binds or changes a texture. The
// labels are those core/render gives its targets ("scene renderer colour", "reflection map N
// colour", "traditional reflection N", "cube map OBJECT/K", "paraboloid map OBJECT/K"); when they change the viewer falls back to reading the
// frame back (sceneColor() is then 0) and the maps panel says that no maps were found.
class RendererTaps {
 public:
  // After each SceneRenderer::draw: revalidates the cached names (cheap) and rescans the GL
  // names when something is missing or a texture was recreated.
  void update(const RenderSettings& settings, const FrameStats& stats);

  const TappedTexture& sceneColor() const { return mScene; }
  // Reflection tracing: [L] = the map of level L. Traditional: one texture per reflection, in
  // generation order. Stencil: empty.
  const std::vector<TappedTexture>& maps() const { return mMaps; }
  // The curved reflectors' cube maps (RenderSettings::curved == CubeMap), by object index.
  const std::vector<TappedCube>& cubes() const { return mCubes; }

 private:
  void rescan(const RenderSettings& settings, const FrameStats& stats);
  bool valid(const TappedTexture& t, const std::string& label) const;

  TappedTexture mScene;
  std::string mSceneLabel;
  std::vector<TappedTexture> mMaps;
  std::vector<std::string> mMapLabels;
  std::size_t mExpectedMaps = 0;
  std::vector<TappedCube> mCubes;
  std::size_t mExpectedCubes = 0;
  std::string mEnvPrefix = "cube map ";  // the label prefix of this frame's environment maps
  int mFramesSinceScan = 1000;
  bool mComplete = false;  // the last scan found everything it looked for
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
