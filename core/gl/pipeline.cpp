// Fixed-function state and draw commands (see pipeline.h).
#include "core/gl/pipeline.h"

#include <algorithm>

#include <epoxy/gl.h>

#include "core/base/check.h"
#include "core/gl/buffer.h"
#include "core/gl/buffer_texture.h"
#include "core/gl/framebuffer.h"
#include "core/gl/gl_enums.h"
#include "core/gl/program.h"
#include "core/gl/texture.h"
#include "core/gl/vertex_array.h"

namespace specula::gl {
namespace {

void setEnabled(GLenum capability, bool enabled) {
  if (enabled) {
    glEnable(capability);
  } else {
    glDisable(capability);
  }
}

}  // namespace

void applyPipelineState(const PipelineState& state) {
  setEnabled(GL_DEPTH_TEST, state.depthTest);
  glDepthMask(state.depthWrite ? GL_TRUE : GL_FALSE);
  glDepthFunc(toGL(state.depthFunc));
  glClipControl(GL_LOWER_LEFT, state.zeroToOneDepth ? GL_ZERO_TO_ONE : GL_NEGATIVE_ONE_TO_ONE);
  setEnabled(GL_CULL_FACE, state.cull != CullMode::None);
  if (state.cull != CullMode::None) glCullFace(state.cull == CullMode::Back ? GL_BACK : GL_FRONT);
  glFrontFace(toGL(state.frontFace));
  setEnabled(GL_CLIP_DISTANCE0, state.clipDistance0);
  setEnabled(GL_CLIP_DISTANCE1, state.clipDistance1);
  const GLboolean write = state.colorWrite ? GL_TRUE : GL_FALSE;
  glColorMask(write, write, write, write);
  setEnabled(GL_BLEND, state.blendAlpha || state.blendAddScaledDestination);
  if (state.blendAddScaledDestination) {
    glBlendFunc(GL_ONE, GL_SRC1_COLOR);
  } else if (state.blendAlpha) {
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  }
  setEnabled(GL_SCISSOR_TEST, state.scissorTest);
  const StencilState& st = state.stencil;
  setEnabled(GL_STENCIL_TEST, st.test);
  glStencilFunc(toGL(st.func), st.ref, st.readMask);
  glStencilMask(st.writeMask);
  glStencilOp(toGL(st.stencilFail), toGL(st.depthFail), toGL(st.pass));
}

void bindFramebuffer(const Framebuffer& framebuffer, int width, int height) {
  SPECULA_CHECK(framebuffer.valid());
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer.id());
  glViewport(0, 0, width, height);
}

void setViewport(int x, int y, int width, int height) { glViewport(x, y, width, height); }
void setScissor(int x, int y, int width, int height) { glScissor(x, y, width, height); }
void currentViewportSize(int& width, int& height) {
  GLint viewport[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_VIEWPORT, viewport);
  width = viewport[2];
  height = viewport[3];
}

void useProgram(const Program& program) {
  SPECULA_CHECK(program.valid());
  glUseProgram(program.id());
}

void bindVertexArray(const VertexArray& vertexArray) {
  SPECULA_CHECK(vertexArray.valid());
  glBindVertexArray(vertexArray.id());
}

void bindTexture(int unit, const Texture& texture) {
  SPECULA_CHECK(texture.valid() && unit >= 0);
  glBindTextureUnit(static_cast<GLuint>(unit), texture.id());
}

void bindBufferTexture(int unit, const BufferTexture& view) {
  SPECULA_CHECK(view.valid() && unit >= 0);
  glBindTextureUnit(static_cast<GLuint>(unit), view.id());
}

void bindImageBuffer(int unit, const BufferTexture& view) {
  SPECULA_CHECK(view.valid() && unit >= 0);
  glBindImageTexture(static_cast<GLuint>(unit), view.id(), 0, GL_FALSE, 0, GL_READ_ONLY,
                     static_cast<GLenum>(view.glFormat()));
}

void bindSampler(int unit, const Sampler& sampler) {
  SPECULA_CHECK(sampler.valid() && unit >= 0);
  glBindSampler(static_cast<GLuint>(unit), sampler.id());
}

void bindStorageBuffer(int binding, const Buffer& buffer) {
  SPECULA_CHECK(buffer.valid() && binding >= 0);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, static_cast<GLuint>(binding), buffer.id());
}

void drawArrays(int vertexCount, int firstVertex) {
  if (vertexCount <= 0) return;
  glDrawArrays(GL_TRIANGLES, firstVertex, vertexCount);
}

namespace {

// `count` indices of the bound element buffer from its index `first`, each offset by
// `baseVertex`, drawn as `mode`.
void drawElements(GLenum mode, int count, std::size_t first, int baseVertex) {
  const auto offset = static_cast<std::uintptr_t>(first * sizeof(std::uint32_t));
  glDrawElementsBaseVertex(mode, count, GL_UNSIGNED_INT, reinterpret_cast<const void*>(offset),
                           baseVertex);
}

// Patches drawn by one call. Mesa's software tessellation (llvmpipe) grows its output buffer
// with realloc patch by patch, and under AddressSanitizer, whose realloc always moves the
// block, a draw of a whole mesh's patches costs time quadratic in their number: the test of two
// balls' view-dependent maps took 55 s there, and takes 13 s in draws of 32 patches. Without
// the sanitizer such draws are no slower than one (paper_a's and paper_c's view-dependent and
// paraboloid frames here); in draws of 8 they are 10 % slower.
constexpr int kPatchesPerDraw = 32;

}  // namespace

void drawTriangles(int indexCount, std::size_t firstIndex, int baseVertex) {
  if (indexCount <= 0) return;
  drawElements(GL_TRIANGLES, indexCount, firstIndex, baseVertex);
}

void drawTrianglePatches(int indexCount, std::size_t firstIndex, int baseVertex) {
  if (indexCount <= 0) return;
  glPatchParameteri(GL_PATCH_VERTICES, 3);
  const int chunk = 3 * kPatchesPerDraw;
  for (int first = 0; first < indexCount; first += chunk)
    drawElements(GL_PATCHES, std::min(chunk, indexCount - first),
                 firstIndex + static_cast<std::size_t>(first), baseVertex);
}

int maxTextureSize() {
  GLint size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &size);
  return size;
}

std::size_t maxBufferTexels() {
  GLint texels = 0;
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &texels);
  return texels > 0 ? static_cast<std::size_t>(texels) : 0;
}

int maxFragmentStorageBlocks() {
  GLint blocks = 0;
  glGetIntegerv(GL_MAX_FRAGMENT_SHADER_STORAGE_BLOCKS, &blocks);
  return blocks;
}

int maxFragmentTextureUnits() {
  GLint units = 0;
  glGetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &units);
  return units;
}

int maxFragmentImageUnits() {
  GLint units = 0, uniforms = 0;
  glGetIntegerv(GL_MAX_IMAGE_UNITS, &units);
  glGetIntegerv(GL_MAX_FRAGMENT_IMAGE_UNIFORMS, &uniforms);
  return std::min(units, uniforms);
}

void finish() { glFinish(); }

}  // namespace specula::gl
