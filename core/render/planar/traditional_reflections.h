// TraditionalReflections: the classic baseline that engines use, generalised to recursion. Before
// the main view is drawn, every reflection of the frame's tree gets a texture of its own (at
// map size, the whole mirrored view, no scissor), deepest first, so that a texture's view can
// sample its children's textures; then the main view is drawn sampling the first level. Memory
// grows with the number of reflections (exponentially with depth), which the paper's method
// avoids. Same image as PlanarTracer up to rounding. Depends on core/render and core/gl.
#pragma once

#include <cstddef>
#include <vector>

#include "core/base/result.h"
#include "core/gl/framebuffer.h"
#include "core/gl/texture.h"
#include "core/render/passes/render_target.h"
#include "core/render/planar/frame_context.h"

namespace specula {

class TraditionalReflections {
 public:
  // Renders ctx.tree into `screen`. Allocates exactly one RGBA16F texture per rendered
  // reflection of the tree (freeing the extra ones of an earlier frame) and one shared 32-bit
  // float depth buffer. Fails when a texture cannot be made.
  Status render(FrameContext& ctx, RenderTarget& screen);

  // Frees every texture (another method is in use).
  void release();

  std::size_t bytes() const;
  int textures() const { return static_cast<int>(mTextures.size()); }
  // Texture `i` (0 <= i < textures(), generation order) and the tree node whose reflection it
  // holds (-1 before a render; for SceneRenderer::reflectionMaps).
  const gl::Texture& texture(int i) const { return mTextures[static_cast<std::size_t>(i)]; }
  int nodeOf(int i) const;

 private:
  // Renders node's texture after its children's.
  void generate(FrameContext& ctx, int node);
  // Draws node's view into the bound target: plain objects, then traced reflectors with their
  // textures.
  void drawView(FrameContext& ctx, int node, int targetWidth, int targetHeight);

  std::vector<gl::Texture> mTextures;
  std::vector<int> mTextureOf;  // per tree node: index into mTextures, -1 for none
  gl::Texture mDepth;  // sampleable: the gloss filter reads it
  gl::Framebuffer mFramebuffer;
  int mWidth = 0;
  int mHeight = 0;
};

}  // namespace specula
