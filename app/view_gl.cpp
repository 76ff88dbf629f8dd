// The viewer's texture taps and image uploads (see view_gl.h).
#include "app/view_gl.h"

#include <epoxy/gl.h>

#include <algorithm>

namespace specula::app {
namespace {

std::string labelOf(GLuint name) {
  char buffer[256];
  GLsizei length = 0;
  glGetObjectLabel(GL_TEXTURE, name, sizeof buffer, &length, buffer);
  return std::string(buffer, static_cast<std::size_t>(std::max(length, 0)));
}

TappedTexture describe(GLuint name) {
  TappedTexture t;
  t.name = name;
  GLint w = 0, h = 0;
  glGetTextureLevelParameteriv(name, 0, GL_TEXTURE_WIDTH, &w);
  glGetTextureLevelParameteriv(name, 0, GL_TEXTURE_HEIGHT, &h);
  t.width = w;
  t.height = h;
  return t;
}

// Every texture name that exists, with its label. Names are small integers handed out in
// order; the scan runs past the newest name (a probe) until many in a row are unused.
std::vector<std::pair<GLuint, std::string>> allTextures() {
  GLuint probe = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &probe);
  glDeleteTextures(1, &probe);
  std::vector<std::pair<GLuint, std::string>> out;
  GLuint unused = 0;
  for (GLuint name = 1; name <= probe || unused < 512; ++name) {
    if (glIsTexture(name) != GL_TRUE) {
      ++unused;
      continue;
    }
    unused = 0;
    out.emplace_back(name, labelOf(name));
  }
  return out;
}

}  // namespace

bool RendererTaps::valid(const TappedTexture& t, const std::string& label) const {
  if (t.name == 0 || glIsTexture(t.name) != GL_TRUE) return false;
  if (labelOf(t.name) != label) return false;
  const TappedTexture now = describe(t.name);
  return now.width == t.width && now.height == t.height;
}

void RendererTaps::update(const RenderSettings& settings, const FrameStats& stats) {
  const std::string sceneLabel = settings.method == ReflectionMethod::Stencil
                                     ? "scene renderer (stencil) colour"
                                     : "scene renderer colour";
  std::size_t expectedMaps = 0;
  if (settings.method == ReflectionMethod::ReflectionTracing)
    expectedMaps = static_cast<std::size_t>(std::max(stats.mapLevels, 0));  // the plan's levels
  if (settings.method == ReflectionMethod::Traditional) expectedMaps = static_cast<std::size_t>(stats.reflections);
  const std::size_t expectedCubes =
      stats.curved == CurvedMethod::ViewIndependent
          ? static_cast<std::size_t>(std::max(stats.curvedReflectors, 0))
          : 0;
  mEnvPrefix = stats.envMap == EnvMap::Paraboloid ? "paraboloid map " : "cube map ";

  bool ok = sceneLabel == mSceneLabel && expectedMaps == mExpectedMaps && expectedCubes == mExpectedCubes &&
            valid(mScene, mSceneLabel) && mScene.width == stats.width && mScene.height == stats.height &&
            mMaps.size() == expectedMaps && mCubes.size() == expectedCubes;
  for (std::size_t i = 0; ok && i < mMaps.size(); ++i) ok = valid(mMaps[i], mMapLabels[i]);
  for (std::size_t i = 0; ok && i < mCubes.size(); ++i) {
    for (int k = 0; ok && k < 2; ++k) {
      const GLuint name = mCubes[i].buffers[k];
      ok = name == 0 || (glIsTexture(name) == GL_TRUE &&
                         labelOf(name) == mEnvPrefix + std::to_string(mCubes[i].object) + "/" + std::to_string(k));
    }
  }
  ++mFramesSinceScan;
  if (ok) return;
  // A cache that was complete went stale (a texture was recreated) or the settings changed:
  // rescan at once. A scan that found too little (labels renamed): retry twice a second only.
  const bool changed = sceneLabel != mSceneLabel || expectedMaps != mExpectedMaps || expectedCubes != mExpectedCubes;
  if (!changed && !mComplete && mFramesSinceScan < 30) return;
  mSceneLabel = sceneLabel;
  mExpectedMaps = expectedMaps;
  mExpectedCubes = expectedCubes;
  rescan(settings, stats);
  mComplete = mScene.name != 0 && mMaps.size() == mExpectedMaps && mCubes.size() == mExpectedCubes;
}

void RendererTaps::rescan(const RenderSettings& settings, const FrameStats& stats) {
  mFramesSinceScan = 0;
  mScene = {};
  mMaps.clear();
  mMapLabels.clear();
  mCubes.clear();
  const auto textures = allTextures();
  for (const auto& [name, label] : textures) {
    if (label != mSceneLabel) continue;
    const TappedTexture t = describe(name);
    if (t.width == stats.width && t.height == stats.height) mScene = t;
  }
  auto labelFor = [&](std::size_t i) {
    return settings.method == ReflectionMethod::Traditional
               ? "traditional reflection " + std::to_string(i)
               : "reflection map " + std::to_string(i) + " colour";
  };
  for (std::size_t i = 0; i < mExpectedMaps; ++i) {
    const std::string wanted = labelFor(i);
    // The cube faces' own planar tracer labels its maps the same way: the frame's maps are the
    // ones at the frame's map size.
    TappedTexture found;
    for (const auto& [name, label] : textures) {
      if (label != wanted) continue;
      const TappedTexture t = describe(name);
      if (t.width == stats.mapWidth && t.height == stats.mapHeight) found = t;
    }
    if (found.name == 0) break;
    mMaps.push_back(found);
    mMapLabels.push_back(wanted);
  }
  if (mExpectedCubes == 0) return;
  // "cube map OBJECT/K" or "paraboloid map OBJECT/K", K = 0 or 1.
  const std::string& prefix = mEnvPrefix;
  for (const auto& [name, label] : textures) {
    if (label.rfind(prefix, 0) != 0) continue;
    const std::string rest = label.substr(prefix.size());
    const auto slash = rest.find('/');
    if (slash == std::string::npos) continue;
    try {
      const int object = std::stoi(rest.substr(0, slash));
      const int k = std::stoi(rest.substr(slash + 1));
      if (k < 0 || k > 1) continue;
      auto it = std::find_if(mCubes.begin(), mCubes.end(), [&](const TappedCube& c) { return c.object == object; });
      if (it == mCubes.end()) {
        mCubes.push_back({object, {0, 0}, prefix == "paraboloid map "});
        it = mCubes.end() - 1;
      }
      it->buffers[k] = name;
    } catch (const std::exception&) {
      continue;
    }
  }
  std::sort(mCubes.begin(), mCubes.end(), [](const TappedCube& a, const TappedCube& b) { return a.object < b.object; });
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
