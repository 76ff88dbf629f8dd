// Recursive reflections through nested stencil masks (see stencil_reflections.h).
#include "core/render/planar/stencil_reflections.h"

#include "core/base/check.h"
#include "core/gl/pipeline.h"

namespace specula {
namespace {

void setScissor(const PixelRect& r) { gl::setScissor(r.x0, r.y0, r.width(), r.height()); }

// Passes where the stencil value equals `level`; `pass` says what a passing fragment does.
gl::StencilState stencilAt(int level, gl::StencilOp pass = gl::StencilOp::Keep) {
  gl::StencilState s;
  s.test = true;
  s.func = gl::CompareFunc::Equal;
  s.ref = level;
  s.pass = pass;
  return s;
}

}  // namespace

Result<StencilReflections> StencilReflections::create() {
  Result<ForwardPass> compose = ForwardPass::create(ForwardPass::Output::Compose);
  if (!compose) return compose.error();
  Result<FullscreenPass> clear = FullscreenPass::create();
  if (!clear) return clear.error();
  StencilReflections method;
  method.mCompose = std::move(compose).value();
  method.mClear = std::move(clear).value();
  return method;
}

void StencilReflections::render(FrameContext& ctx, RenderTarget& screen) {
  SPECULA_CHECK(gl::hasStencilBits(screen.depthFormat()));
  SPECULA_CHECK(ctx.tree.settings.mapWidth == screen.width() &&
                ctx.tree.settings.mapHeight == screen.height());
  screen.bindAndClear(ctx.background);  // stencil 0 everywhere: the main view's region
  drawView(ctx, 0);
}

void StencilReflections::drawView(FrameContext& ctx, int nodeIndex) {
  const ReflectionNode& node = ctx.tree.nodes[static_cast<std::size_t>(nodeIndex)];
  const TreeView& view = ctx.tree.viewOf(nodeIndex);
  const int level = node.level;
  SPECULA_CHECK(level < 255);

  // This view fills the pixels whose stencil value is its level.
  PassState state;
  state.scissor = true;
  state.stencil = stencilAt(level);
  setScissor(view.scissor);
  ctx.forward.begin(ctx.gpu, ctx.scene, view.pass, state);
  for (int object : view.plain)
    ctx.forward.drawObject(ctx.gpu, ctx.scene, static_cast<std::size_t>(object));

  for (int childIndex : node.children) {
    const ReflectionNode& child = ctx.tree.nodes[static_cast<std::size_t>(childIndex)];
    if (child.status != NodeStatus::Rendered) continue;
    const auto reflector = static_cast<std::size_t>(child.reflector);
    const int pass = ctx.timeline.beginPass(PassKind::Reflection, childIndex, child.reflector);

    // 1. Mark where the reflector is visible: stencil level -> level + 1 (each pixel once:
    //    after the increment a second fragment fails the test). No colour, no depth.
    PassState mark = state;
    mark.colorWrite = false;
    mark.depthWrite = false;
    mark.stencil = stencilAt(level, gl::StencilOp::Increment);
    setScissor(view.scissor);
    ctx.forward.begin(ctx.gpu, ctx.scene, view.pass, mark);
    ctx.forward.drawObject(ctx.gpu, ctx.scene, reflector);

    // 2. Clear that region to the background and the far depth, as a map would be cleared.
    setScissor(ctx.tree.viewOf(childIndex).scissor);
    mClear.draw(ctx.background, stencilAt(level + 1), true);

    // 3. The mirrored view inside the mask (its own reflectors nest one level deeper).
    drawView(ctx, childIndex);

    // 4. Compose the reflector over its reflection, restoring its depth (the mirrored view
    //    overwrote it) and the stencil value (level + 1 -> level) pixel by pixel.
    PassState compose;
    compose.scissor = true;
    compose.stencil = stencilAt(level + 1, gl::StencilOp::Decrement);
    compose.depthFunc = gl::CompareFunc::Always;
    compose.composeReflection = true;
    setScissor(view.scissor);
    mCompose.begin(ctx.gpu, ctx.scene, view.pass, compose);
    mCompose.drawObject(ctx.gpu, ctx.scene, reflector);
    ctx.nodeMarks[static_cast<std::size_t>(childIndex)] = ctx.timeline.endPass(pass);
  }
}

}  // namespace specula
