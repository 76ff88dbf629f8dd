// A full-viewport triangle at the far plane (see fullscreen_pass.h).
#include "core/render/passes/fullscreen_pass.h"

#include <span>
#include <string>

#include "core/render/passes/render_shaders.h"

namespace specula {

Result<FullscreenPass> FullscreenPass::create() {
  const std::span<const gl::ShaderFile> files = renderShaderFiles();
  Result<gl::Program> program =
      gl::Program::build("fullscreen", files,
                         {{gl::ShaderStage::Vertex, "fullscreen.vert.glsl", ""},
                          {gl::ShaderStage::Fragment, "fill.frag.glsl", ""}});
  if (!program) return program.error();
  FullscreenPass pass;
  pass.mProgram = std::move(program).value();
  pass.mColorLocation = pass.mProgram.uniformLocation("uColor");
  pass.mEmpty = gl::VertexArray::create("fullscreen (no attributes)");
  return pass;
}

void FullscreenPass::draw(const glm::vec4& color, const gl::StencilState& stencil,
                          bool scissor) const {
  gl::PipelineState state;
  state.depthFunc = gl::CompareFunc::Always;  // the test must be on for depth to be written
  state.cull = gl::CullMode::None;
  state.scissorTest = scissor;
  state.stencil = stencil;
  gl::applyPipelineState(state);
  mProgram.set(mColorLocation, color);
  gl::useProgram(mProgram);
  gl::bindVertexArray(mEmpty);
  gl::drawArrays(3);
}

}  // namespace specula
