// Reflection tracing with one reflection map per recursion level (see planar_tracer.h and
// core/render/README.md).
#include "core/render/planar/planar_tracer.h"

#include <string>

#include "core/base/check.h"
#include "core/gl/pipeline.h"

namespace specula {
namespace {

void setScissor(const PixelRect& r) { gl::setScissor(r.x0, r.y0, r.width(), r.height()); }

// The view's grid and scissor on the bound target.
void setViewAndScissor(const TreeView& view) {
  gl::setViewport(-view.mapOffset.x, -view.mapOffset.y, view.gridWidth, view.gridHeight);
  setScissor(scissorInTarget(view));
}

// Clears colour and depth inside `rect` only: the rest of the map is never read.
void clearInside(RenderTarget& target, const PixelRect& rect, const glm::vec4& color) {
  target.bind();
  gl::PipelineState state;
  state.scissorTest = true;
  gl::applyPipelineState(state);
  setScissor(rect);
  target.framebuffer().clearColor(0, color);
  target.framebuffer().clearDepth(0.0f);
}

}  // namespace

Status PlanarTracer::prepare(int levels, int width, int height) {
  SPECULA_CHECK(levels >= 0);
  mLastNode.assign(static_cast<std::size_t>(levels), -1);
  if (levels == 0) {  // no reflections this frame: nothing kept or shown either
    mMaps.clear();
    mKept = gl::Texture();
    mKeptNode = -1;
    mShown.clear();
    mShownNode.clear();
    mShownCopied.clear();
    return Ok{};
  }
  while (static_cast<int>(mMaps.size()) > levels) mMaps.pop_back();
  while (static_cast<int>(mMaps.size()) < levels) {
    mMaps.emplace_back("reflection map " + std::to_string(mMaps.size()), gl::TextureFormat::RGBA16F,
                       gl::TextureFormat::Depth32F);
  }
  for (RenderTarget& map : mMaps) {
    Status status = map.resize(width, height);
    if (!status) return status;
  }
  return Ok{};
}

std::size_t PlanarTracer::bytes() const {
  std::size_t total = mKept.bytes();
  for (const gl::Texture& t : mShown) total += t.bytes();
  for (const RenderTarget& map : mMaps) total += map.bytes();
  return total;
}

void PlanarTracer::render(FrameContext& ctx, RenderTarget& screen) {
  mLastNode.assign(mMaps.size(), -1);
  mKeptNode = -1;
  mShownNode.assign(mMaps.size(), -1);
  mShownCopied.assign(mMaps.size(), false);
  if (mInspected) {
    for (RenderTarget& map : mMaps) map.bindAndClear(ctx.background);
    findShown(ctx.tree);
  } else {
    mShown.clear();
  }
  mShown.resize(mInspected ? mMaps.size() : 0);
  screen.bindAndClear(ctx.background);
  drawView(ctx, 0, screen);
  if (mKeptNode < 0) mKept = gl::Texture();  // nothing selected: hold no copy
}

void PlanarTracer::findShown(const ReflectionTree& tree) {
  std::vector<int> last(mMaps.size(), -1);
  // drawView's order: each view's rendered children in turn, each with its subtree.
  auto visit = [&](auto& self, int index) -> void {
    for (int child : tree.nodes[static_cast<std::size_t>(index)].children) {
      const ReflectionNode& c = tree.nodes[static_cast<std::size_t>(child)];
      if (c.status != NodeStatus::Rendered) continue;
      const auto level = static_cast<std::size_t>(c.level - 1);
      last[level] = child;
      if (c.onScreen) mShownNode[level] = child;
      self(self, child);
    }
  };
  visit(visit, 0);
  for (std::size_t level = 0; level < last.size(); ++level)
    mShownCopied[level] = mShownNode[level] >= 0 && mShownNode[level] != last[level];
}

const gl::Texture& PlanarTracer::shownMap(int level) const {
  const auto l = static_cast<std::size_t>(level);
  return l < mShownCopied.size() && mShownCopied[l] ? mShown[l] : mMaps[l].color();
}

int PlanarTracer::shownNode(int level) const {
  const auto l = static_cast<std::size_t>(level);
  return l < mShownNode.size() ? mShownNode[l] : -1;
}

bool PlanarTracer::copyMap(const gl::Texture& map, gl::Texture& copy, const char* label) {
  if (!copy.valid() || copy.width() != map.width() || copy.height() != map.height()) {
    auto created = gl::Texture::create2D({map.width(), map.height(), 1, map.format(), label});
    if (!created) return false;
    copy = std::move(created).value();
  }
  copy.copyFrom(map, 0, 0);
  return true;
}

void PlanarTracer::drawView(FrameContext& ctx, int nodeIndex, RenderTarget& target) {
  const ReflectionNode& node = ctx.tree.nodes[static_cast<std::size_t>(nodeIndex)];
  const TreeView& view = ctx.tree.viewOf(nodeIndex);
  PassState state;
  state.scissor = true;  // only what the parent's reflector can show
  // The view's grid: the whole target, or an area-scaled grid placed by its offset.
  setViewAndScissor(view);
  ctx.forward.begin(ctx.gpu, ctx.scene, view.pass, state);
  drawPlainObjects(ctx, nodeIndex);

  for (int childIndex : node.children) {
    const ReflectionNode& child = ctx.tree.nodes[static_cast<std::size_t>(childIndex)];
    if (child.status != NodeStatus::Rendered) continue;
    SPECULA_CHECK(node.level < static_cast<int>(mMaps.size()));
    RenderTarget& map = mMaps[static_cast<std::size_t>(node.level)];
    const int pass = ctx.timeline.beginPass(PassKind::Reflection, childIndex, child.reflector);
    // The mirrored view into this level's map; the deeper levels use the deeper maps, so the
    // target's colour and depth stay intact meanwhile.
    clearInside(map, scissorInTarget(ctx.tree.viewOf(childIndex)), ctx.background);
    drawView(ctx, childIndex, map);
    mLastNode[static_cast<std::size_t>(node.level)] = childIndex;
    filterGlossy(ctx, childIndex, map.color(), map.depth());
    if (childIndex == mKeepNode && copyMap(map.color(), mKept, "reflection map (kept node)"))
      mKeptNode = childIndex;
    const auto level = static_cast<std::size_t>(node.level);
    if (mInspected && mShownCopied[level] && childIndex == mShownNode[level] &&
        !copyMap(map.color(), mShown[level], "reflection map (shown)"))
      mShownCopied[level] = false;  // no copy: the map as it is
    // Then the reflector itself, reading its reflection texel for pixel (or scaled when the
    // maps or the child's part of its map are smaller than this view's grid), or by direction
    // from a curved reflector's sphere map.
    target.bind();
    setViewAndScissor(view);
    ctx.forward.begin(ctx.gpu, ctx.scene, view.pass, state);
    const ReflectionInput input =
        mapInput(ctx.tree, childIndex, map.color(), map.width(), map.height(), view.gridWidth,
                 view.gridHeight);
    ctx.forward.drawObject(ctx.gpu, ctx.scene, static_cast<std::size_t>(child.reflector), input);
    ctx.nodeMarks[static_cast<std::size_t>(childIndex)] = ctx.timeline.endPass(pass);
  }
}

}  // namespace specula
