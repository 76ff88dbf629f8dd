// PlanarTracer: the paper's reflection tracing (Fig. 4) over a frame's reflection tree. Drawing a
// view at recursion level L, each traced planar reflector first gets its mirrored view rendered
// into the reflection map of level L (recursively, with the maps of the deeper levels), then is
// drawn sampling it. One map per level, reused through the frame: texture memory depends only on
// how deep the frame's tree goes (ReflectionTree::deepestLevel()), not on the depth asked for. Depends on core/render and core/gl; includes no GL header.
#pragma once

#include <cstddef>
#include <vector>

#include "core/base/result.h"
#include "core/render/passes/render_target.h"
#include "core/render/planar/frame_context.h"

namespace specula {

class PlanarTracer {
 public:
  // Allocates exactly `levels` maps of width x height (RGBA16F colour + 32-bit float depth),
  // keeping the current ones when nothing changed; levels 0 frees them all.
  Status prepare(int levels, int width, int height);

  // Renders ctx.tree into `screen`: clears it to the background, draws the main view and every
  // reflection. Precondition: prepare() with at least ctx.tree.deepestLevel() levels and the
  // tree's map size.
  void render(FrameContext& ctx, RenderTarget& screen);

  std::size_t bytes() const;  // the maps' colour and depth storage
  int levels() const { return static_cast<int>(mMaps.size()); }
  // The map of level `level` (0 <= level < levels()), and the tree node of the last frame
  // render()ed that was drawn into it last (-1: none; for SceneRenderer::reflectionMaps).
  const RenderTarget& map(int level) const { return mMaps[static_cast<std::size_t>(level)]; }
  int lastNode(int level) const { return mLastNode[static_cast<std::size_t>(level)]; }

 private:
  // Draws tree node `node`'s view into `target`, which is bound and cleared inside the view's
  // scissor.
  void drawView(FrameContext& ctx, int node, RenderTarget& target);

  std::vector<RenderTarget> mMaps;  // [L]: the reflections seen in level-L views
  std::vector<int> mLastNode;       // [L]: the node last rendered into mMaps[L]
};

}  // namespace specula
