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

  // Tree node whose map the next render() copies into keptMap() right after drawing it and
  // its gloss filter, i.e. what its reflector then samples (-1: none, and the copy is freed).
  // A level's map is overwritten by the level's later reflections; a viewer showing a selected
  // node's reflection needs this copy. Costs one map-sized copy per frame.
  void keepNode(int node) { mKeepNode = node; }
  // After render(): the node copied (-1: none, or it was not rendered) and its copy, the
  // level map's size and RGBA16F format.
  int keptNode() const { return mKeptNode; }
  const gl::Texture& keptMap() const { return mKept; }

  // Inspected maps (a viewer showing them): render() clears every level map first, so that it
  // holds this frame's reflections only, and shownMap(level) holds the level's last reflection
  // that shows on the screen (ReflectionNode::onScreen, node shownNode(level), -1: none): the
  // level map itself when that reflection was drawn into it last, else a copy taken right
  // after it. Without culling every reflection is drawn over the whole map, and the last may
  // be one no pixel shows (a mirror behind the eye: background only).
  void setInspected(bool on) { mInspected = on; }
  const gl::Texture& shownMap(int level) const;
  int shownNode(int level) const;

 private:
  // Draws tree node `node`'s view into `target`, which is bound and cleared inside the view's
  // scissor.
  void drawView(FrameContext& ctx, int node, RenderTarget& target);
  // Copies `map` into `copy`, (re)created at its size and format.
  static bool copyMap(const gl::Texture& map, gl::Texture& copy, const char* label);
  // Inspected: the nodes each level's map gets last and last on the screen, in drawing order.
  void findShown(const ReflectionTree& tree);


  std::vector<RenderTarget> mMaps;  // [L]: the reflections seen in level-L views
  std::vector<int> mLastNode;       // [L]: the node last rendered into mMaps[L]
  int mKeepNode = -1;               // keepNode()
  int mKeptNode = -1;               // the node mKept holds this frame
  gl::Texture mKept;
  bool mInspected = false;
  std::vector<int> mShownNode;       // [L]: shownNode(L)
  std::vector<gl::Texture> mShown;   // [L]: its copy where it is not mLastNode[L]
  std::vector<bool> mShownCopied;    // [L]: shownMap(L) is mShown[L]
};

}  // namespace specula
