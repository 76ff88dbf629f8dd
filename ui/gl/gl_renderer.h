// GlRenderer: draws the overlay's DrawList with OpenGL 4.5 into the bound framebuffer, and keeps
// the registry that turns TextureIds into GL textures (the font atlas, 2D textures, cube map
// faces). The only GL-aware part of ui/; uses core/gl; free of GL headers itself.
//
//   auto renderer = ui::GlRenderer::create(ui.fontAtlas());     // uploads the atlas, sets its id
//   ui::TextureId map = renderer->registerCubeMap(cube.id());   // once per user texture
//   ... ui.image({map, face}, {128, 128}); ...
//   renderer->render(ui.endFrame());                            // after the scene, before swap
//
// Blending: straight (non-premultiplied) alpha, src-alpha / one-minus-src-alpha for colour and
// one / one-minus-src-alpha for alpha. Colours are written unconverted (GL_FRAMEBUFFER_SRGB is
// off while drawing): they are display-encoded values meant for the displayed framebuffer.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/base/result.h"
#include "core/gl/buffer.h"
#include "core/gl/program.h"
#include "core/gl/texture.h"
#include "core/gl/vertex_array.h"
#include "ui/draw_list.h"
#include "ui/font.h"
#include "ui/types.h"

namespace specula::ui {

// How a registered user texture is shown by Ui::image.
struct ImageOptions {
  bool ignoreAlpha = true;    // show RGB opaque (rendered maps rarely carry a meaningful alpha)
  bool linearToSrgb = false;  // encode linear values (HDR renders, sRGB textures) for display
  bool alphaAsGrey = false;   // show the alpha channel alone, as grey (distance maps)
  // Drawn without blending: the image replaces what lies under it (a full-window render), so
  // a software rasterizer need not read the framebuffer back for every pixel.
  bool opaque = false;
};

class GlRenderer {
 public:
  // Compiles the overlay's shaders and uploads `atlas`, writing its TextureId into
  // atlas.textureId. Precondition: an OpenGL 4.5 context is current (it must stay current for
  // every later call and for destruction). Fails with the shader log if compilation fails.
  static Result<std::unique_ptr<GlRenderer>> create(FontAtlas& atlas);
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  // Registers a GL texture name the caller owns (it must outlive its use in draw lists, or be
  // updated or unregistered first). 2D: GL_TEXTURE_2D; cube: GL_TEXTURE_CUBE_MAP, whose face is
  // chosen per draw by TextureRef::layer (0..5 = +X, -X, +Y, -Y, +Z, -Z) and shown as stored:
  // face texture coordinate (0, 0) at the image's top-left.
  TextureId registerTexture2D(std::uint32_t glName, const ImageOptions& options = {});
  TextureId registerTexture(const gl::Texture& texture, const ImageOptions& options = {});
  TextureId registerCubeMap(std::uint32_t glName, const ImageOptions& options = {});
  // Points an id at another name of the same kind (the caller recreated its texture).
  void updateTexture(TextureId id, std::uint32_t glName);
  void unregisterTexture(TextureId id);

  // Draws `list` into the framebuffer bound for drawing, which must be
  // list.displaySize * list.framebufferScale pixels (rounded) in size, top of the UI at its
  // top row. Re-uploads the font atlas first when list.fontAtlas has a newer revision.
  // Changes and then restores: program, vertex array, texture and sampler bindings of units 0
  // and 1, active texture unit, blend enable/function/equation, scissor test and box, depth
  // test, face culling, stencil test, GL_FRAMEBUFFER_SRGB, colour mask, polygon mode, clip
  // control and viewport. Leaves the unpack alignment at 1 after an atlas upload.
  // Commands naming an unregistered texture are skipped (and counted in skippedCommands()).
  void render(const DrawList& list);

  // Statistics of the last render call.
  int drawCalls() const { return mDrawCalls; }
  int skippedCommands() const { return mSkipped; }

 private:
  enum class Kind { None, Atlas, Texture2D, CubeMap };
  struct Entry {
    Kind kind = Kind::None;
    std::uint32_t name = 0;
    ImageOptions options;
  };
  GlRenderer() = default;
  TextureId add(Kind kind, std::uint32_t name, const ImageOptions& options);
  const Entry* find(TextureId id) const;
  Status uploadAtlas(const FontAtlas& atlas);
  void ensureCapacity(std::size_t vertexBytes, std::size_t indexBytes);

  // The overlay's program for 2D textures ([0]) and cube-map faces ([1]), ui/gl/shaders.
  struct OverlayProgram {
    static Result<OverlayProgram> build(bool cube);
    gl::Program program;
    int transform = -1, face = -1, ignoreAlpha = -1, srgb = -1, alphaAsGrey = -1;
  };
  OverlayProgram mPrograms[2];
  gl::Sampler mSampler;
  gl::Texture mAtlasTexture;
  TextureId mAtlasId;
  std::uint64_t mAtlasRevision = 0;
  gl::VertexArray mVertexArray;
  gl::Buffer mVertexBuffer;
  gl::Buffer mIndexBuffer;
  std::vector<Entry> mEntries;  // TextureId::value - 1 indexes this
  int mDrawCalls = 0;
  int mSkipped = 0;
};

}  // namespace specula::ui
