// StencilReflections: the stencil-buffer baseline. Reflections are drawn straight into the
// screen through nested stencil masks (stencil value = recursion level), with no textures: each
// traced reflector marks its visible pixels, the region is cleared, its mirrored view is drawn
// inside the mask (recursively), and the reflector is composed over it by dual-source blending,
// L = base + (r tint A) * R. Renders the same reflection tree as PlanarTracer and gives the same
// image up to rounding (core/render/README.md). Depends on core/render and core/gl; no GL header.
#pragma once

#include "core/base/result.h"
#include "core/render/passes/forward_pass.h"
#include "core/render/passes/fullscreen_pass.h"
#include "core/render/passes/render_target.h"
#include "core/render/planar/frame_context.h"

namespace specula {

class StencilReflections {
 public:
  static Result<StencilReflections> create();

  // Renders ctx.tree into `screen`, which must have a stencil attachment (Depth32FStencil8)
  // and share the tree's map grid (the tree is built with map size = screen size).
  void render(FrameContext& ctx, RenderTarget& screen);

 private:
  void drawView(FrameContext& ctx, int node);

  ForwardPass mCompose;  // Output::Compose
  FullscreenPass mClear;
};

}  // namespace specula
