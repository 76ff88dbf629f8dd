// Fixed-function state and draw commands, on the current context. Free of GL headers.
// PipelineState is applied in full every time (no hidden caching), so a pass never inherits
// face culling, winding or depth state from the previous one: mirrored reflection views flip
// the winding and must say so explicitly.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/gl/types.h"

namespace specula::gl {

class Buffer;
class BufferTexture;
class Framebuffer;
class Program;
class Sampler;
class Texture;
class VertexArray;

// The stencil test and update (front and back faces alike).
struct StencilState {
  bool test = false;                       // GL_STENCIL_TEST
  CompareFunc func = CompareFunc::Always;  // passes when (ref & readMask) func (stencil & readMask)
  int ref = 0;
  std::uint32_t readMask = 0xFFu;
  std::uint32_t writeMask = 0xFFu;
  StencilOp stencilFail = StencilOp::Keep;
  StencilOp depthFail = StencilOp::Keep;
  StencilOp pass = StencilOp::Keep;

  bool operator==(const StencilState&) const = default;
};

struct PipelineState {
  // Depth: Specula uses reversed Z (near -> 1, far -> 0) with zero-to-one clip space, so the
  // default test is Greater and depth buffers are cleared to 0 (core/render/frame/projection.h).
  bool depthTest = true;
  bool depthWrite = true;
  CompareFunc depthFunc = CompareFunc::Greater;
  bool zeroToOneDepth = true;  // glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) vs NEGATIVE_ONE_TO_ONE
  CullMode cull = CullMode::Back;
  FrontFace frontFace = FrontFace::CounterClockwise;
  bool clipDistance0 = false;  // GL_CLIP_DISTANCE0: clip against the shader's gl_ClipDistance[0]
  bool clipDistance1 = false;  // GL_CLIP_DISTANCE1: the same for gl_ClipDistance[1]
  bool colorWrite = true;      // all four channels
  bool blendAlpha = false;     // src-alpha / one-minus-src-alpha blending (overlays)
  // Dual-source blending out = src0 + src1 * dst (glBlendFunc(GL_ONE, GL_SRC1_COLOR)): a shader
  // with a second output (location 0, index 1) scales what the framebuffer holds, as the
  // stencil reflections use to add r * tint * A * R. Wins over blendAlpha.
  bool blendAddScaledDestination = false;
  bool scissorTest = false;    // the rectangle comes from setScissor()
  StencilState stencil;

  bool operator==(const PipelineState&) const = default;
};

void applyPipelineState(const PipelineState& state);

// Binds `framebuffer` for drawing and sets the viewport to (0, 0, width, height).
void bindFramebuffer(const Framebuffer& framebuffer, int width, int height);
void setViewport(int x, int y, int width, int height);
void setScissor(int x, int y, int width, int height);
// The current viewport's width and height (GL_VIEWPORT): the pixel grid a pass draws into.
void currentViewportSize(int& width, int& height);

void useProgram(const Program& program);
void bindVertexArray(const VertexArray& vertexArray);
void bindTexture(int unit, const Texture& texture);
void bindSampler(int unit, const Sampler& sampler);
void bindStorageBuffer(int binding, const Buffer& buffer);
// A buffer texture to texture unit `unit` (a samplerBuffer or usamplerBuffer there), or
// read-only in its own format to image unit `unit` (a uimageBuffer with r32ui or rgba32ui, an
// imageBuffer with rgba16).
void bindBufferTexture(int unit, const BufferTexture& view);
void bindImageBuffer(int unit, const BufferTexture& view);

// Non-indexed triangles: `vertexCount` vertices from `firstVertex` of the bound vertex array
// (which may have no attributes: shaders can build vertices from gl_VertexID).
void drawArrays(int vertexCount, int firstVertex = 0);

// Indexed triangles from the bound vertex array: `indexCount` 32-bit indices starting at index
// `firstIndex` of the element buffer, each offset by `baseVertex`.
void drawTriangles(int indexCount, std::size_t firstIndex, int baseVertex);
// The same triangles as patches of 3 vertices, for a program with tessellation stages.
void drawTrianglePatches(int indexCount, std::size_t firstIndex, int baseVertex);

// Largest width/height of a 2D texture or renderbuffer (GL_MAX_TEXTURE_SIZE).
int maxTextureSize();
// GL_MAX_TEXTURE_BUFFER_SIZE: the most texels one buffer texture may view (GL 4.5: at least
// 65536; Mesa llvmpipe and NVIDIA: 2^27 or more).
std::size_t maxBufferTexels();
// GL_MAX_FRAGMENT_SHADER_STORAGE_BLOCKS: storage buffers one fragment shader may read (at
// least 8 in OpenGL 4.5).
int maxFragmentStorageBlocks();
// GL_MAX_TEXTURE_IMAGE_UNITS: the texture units a fragment shader may sample (GL 4.5: 16).
int maxFragmentTextureUnits();
// The image units a fragment shader may use: the least of GL_MAX_IMAGE_UNITS and
// GL_MAX_FRAGMENT_IMAGE_UNIFORMS (GL 4.5: at least 8).
int maxFragmentImageUnits();
// Waits until every command issued so far has finished (for timing and tests).
void finish();

}  // namespace specula::gl
