// One pre-generated texture per reflection (see traditional_reflections.h).
#include "core/render/planar/traditional_reflections.h"

#include <string>

#include "core/base/check.h"
#include "core/gl/pipeline.h"
#include "core/render/frame/frame_stats.h"

namespace specula {

Status TraditionalReflections::render(FrameContext& ctx, RenderTarget& screen) {
  const TreeSettings& s = ctx.tree.settings;
  const int count = ctx.tree.renderedReflections();
  if (s.mapWidth != mWidth || s.mapHeight != mHeight) {
    mTextures.clear();
    mDepth = gl::Texture{};
    mWidth = s.mapWidth;
    mHeight = s.mapHeight;
  }
  // Exactly the textures this frame needs: what the method costs, frame by frame.
  while (static_cast<int>(mTextures.size()) > count) mTextures.pop_back();
  while (static_cast<int>(mTextures.size()) < count) {
    Result<gl::Texture> texture =
        gl::Texture::create2D({mWidth, mHeight, 1, gl::TextureFormat::RGBA16F,
                               "traditional reflection " + std::to_string(mTextures.size())});
    if (!texture) return texture.error();
    mTextures.push_back(std::move(texture).value());
  }
  if (count == 0) {
    mDepth = gl::Texture{};
  } else if (!mDepth.valid()) {
    Result<gl::Texture> depth = gl::Texture::create2D(
        {mWidth, mHeight, 1, gl::TextureFormat::Depth32F, "traditional depth"});
    if (!depth) return depth.error();
    mDepth = std::move(depth).value();
  }
  if (count > 0 && !mFramebuffer.valid())  // nothing at all for a frame without reflections
    mFramebuffer = gl::Framebuffer::create("traditional reflections");

  mTextureOf.assign(ctx.tree.nodes.size(), -1);
  int next = 0;
  for (std::size_t i = 1; i < ctx.tree.nodes.size(); ++i) {
    if (ctx.tree.nodes[i].status == NodeStatus::Rendered) mTextureOf[i] = next++;
  }

  // Every texture first, deepest first; then the main view.
  for (int child : ctx.tree.nodes[0].children) {
    if (ctx.tree.nodes[static_cast<std::size_t>(child)].status == NodeStatus::Rendered)
      generate(ctx, child);
  }
  screen.bindAndClear(ctx.background);
  drawView(ctx, 0, screen.width(), screen.height());
  return Ok{};
}

void TraditionalReflections::release() {
  mTextures.clear();
  mDepth = gl::Texture{};
  mTextureOf.clear();
}

int TraditionalReflections::nodeOf(int i) const {
  for (std::size_t n = 0; n < mTextureOf.size(); ++n)
    if (mTextureOf[n] == i) return static_cast<int>(n);
  return -1;
}

std::size_t TraditionalReflections::bytes() const {
  const std::size_t texels = static_cast<std::size_t>(mWidth) * static_cast<std::size_t>(mHeight);
  std::size_t total = mTextures.size() * texels * mapColorBytesPerTexel();
  if (mDepth.valid()) total += texels * mapDepthBytesPerTexel();
  return total;
}

void TraditionalReflections::generate(FrameContext& ctx, int nodeIndex) {
  const ReflectionNode& node = ctx.tree.nodes[static_cast<std::size_t>(nodeIndex)];
  const int pass = ctx.timeline.beginPass(PassKind::Reflection, nodeIndex, node.reflector);
  for (int child : node.children) {
    if (ctx.tree.nodes[static_cast<std::size_t>(child)].status == NodeStatus::Rendered)
      generate(ctx, child);
  }
  const int texture = mTextureOf[static_cast<std::size_t>(nodeIndex)];
  SPECULA_CHECK(texture >= 0);
  mFramebuffer.attachColor(0, mTextures[static_cast<std::size_t>(texture)]);
  mFramebuffer.attachDepth(mDepth);
  gl::bindFramebuffer(mFramebuffer, mWidth, mHeight);
  gl::applyPipelineState({});  // the whole texture: clears obey no scissor
  mFramebuffer.clearColor(0, ctx.background);
  mFramebuffer.clearDepth(0.0f);
  drawView(ctx, nodeIndex, mWidth, mHeight);
  filterGlossy(ctx, nodeIndex, mTextures[static_cast<std::size_t>(texture)], mDepth);
  ctx.nodeMarks[static_cast<std::size_t>(nodeIndex)] = ctx.timeline.endPass(pass);
}

void TraditionalReflections::drawView(FrameContext& ctx, int nodeIndex, int targetWidth,
                                      int targetHeight) {
  const ReflectionNode& node = ctx.tree.nodes[static_cast<std::size_t>(nodeIndex)];
  const TreeView& view = ctx.tree.viewOf(nodeIndex);
  ctx.forward.begin(ctx.gpu, ctx.scene, view.pass);
  drawPlainObjects(ctx, nodeIndex);
  for (int childIndex : node.children) {
    const ReflectionNode& child = ctx.tree.nodes[static_cast<std::size_t>(childIndex)];
    if (child.status != NodeStatus::Rendered) continue;
    const gl::Texture& texture =
        mTextures[static_cast<std::size_t>(mTextureOf[static_cast<std::size_t>(childIndex)])];
    const ReflectionInput input =
        mapInput(ctx.tree, childIndex, texture, mWidth, mHeight, targetWidth, targetHeight);
    ctx.forward.drawObject(ctx.gpu, ctx.scene, static_cast<std::size_t>(child.reflector), input);
  }
}

}  // namespace specula
