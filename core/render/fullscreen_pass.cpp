// A full-viewport triangle at the far plane (see fullscreen_pass.h).
#include "core/render/fullscreen_pass.h"

namespace specula {

const char* const kFullscreenVertexShader = R"glsl(
#version 450 core
void main() {
  // One triangle whose clipped part is the whole viewport; z = 0 is depth 0, the far plane.
  const vec2 corners[3] = vec2[](vec2(-1.0, -1.0), vec2(3.0, -1.0), vec2(-1.0, 3.0));
  gl_Position = vec4(corners[gl_VertexID], 0.0, 1.0);
}
)glsl";

namespace {

constexpr const char* kFragmentShader = R"glsl(
#version 450 core
uniform vec4 uColor;
layout(location = 0) out vec4 outColor;
void main() { outColor = uColor; }
)glsl";

}  // namespace

Result<FullscreenPass> FullscreenPass::create() {
  Result<gl::Program> program = gl::Program::build(
      "fullscreen", {{gl::ShaderStage::Vertex, kFullscreenVertexShader, "fullscreen.vert"},
                     {gl::ShaderStage::Fragment, kFragmentShader, "fullscreen.frag"}});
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
