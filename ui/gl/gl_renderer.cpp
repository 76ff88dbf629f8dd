// The overlay's OpenGL backend (see gl_renderer.h): shaders, atlas upload, texture registry,
// draw-call loop and GL state save/restore. Sections: saved state, programs, registry, render.
#include "ui/gl/gl_renderer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>

#include "core/base/check.h"
#include "core/base/log.h"
#include "core/gl/pipeline.h"
#include "core/gl/shader_file.h"
#include "ui/gl/ui_shaders.h"

namespace specula::ui {
namespace {

// ---- Saved state ---------------------------------------------------------------------------

// The GL state render() changes, captured before and put back after.
struct SavedState {
  GLint program = 0;
  GLint vertexArray = 0;
  GLint activeTexture = 0;
  GLint texture2D[2] = {0, 0};
  GLint textureCube[2] = {0, 0};
  GLint sampler[2] = {0, 0};
  GLboolean blend = GL_FALSE;
  GLint blendSrcRgb = 0, blendDstRgb = 0, blendSrcAlpha = 0, blendDstAlpha = 0;
  GLint blendEquationRgb = 0, blendEquationAlpha = 0;
  GLboolean scissorTest = GL_FALSE;
  GLint scissorBox[4] = {0, 0, 0, 0};
  GLboolean depthTest = GL_FALSE;
  GLboolean cullFace = GL_FALSE;
  GLboolean stencilTest = GL_FALSE;
  GLboolean framebufferSrgb = GL_FALSE;
  GLboolean clipDistance0 = GL_FALSE;
  GLboolean colorMask[4] = {GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE};
  GLint polygonMode[2] = {GL_FILL, GL_FILL};
  GLint clipOrigin = GL_LOWER_LEFT;
  GLint clipDepthMode = GL_NEGATIVE_ONE_TO_ONE;
  GLint viewport[4] = {0, 0, 0, 0};

  void capture() {
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertexArray);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture);
    for (GLuint unit = 0; unit < 2; ++unit) {
      glActiveTexture(GL_TEXTURE0 + unit);
      glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture2D[unit]);
      glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &textureCube[unit]);
      glGetIntegerv(GL_SAMPLER_BINDING, &sampler[unit]);
    }
    glActiveTexture(static_cast<GLenum>(activeTexture));
    blend = glIsEnabled(GL_BLEND);
    glGetIntegerv(GL_BLEND_SRC_RGB, &blendSrcRgb);
    glGetIntegerv(GL_BLEND_DST_RGB, &blendDstRgb);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &blendSrcAlpha);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &blendDstAlpha);
    glGetIntegerv(GL_BLEND_EQUATION_RGB, &blendEquationRgb);
    glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &blendEquationAlpha);
    scissorTest = glIsEnabled(GL_SCISSOR_TEST);
    glGetIntegerv(GL_SCISSOR_BOX, scissorBox);
    depthTest = glIsEnabled(GL_DEPTH_TEST);
    cullFace = glIsEnabled(GL_CULL_FACE);
    stencilTest = glIsEnabled(GL_STENCIL_TEST);
    framebufferSrgb = glIsEnabled(GL_FRAMEBUFFER_SRGB);
    clipDistance0 = glIsEnabled(GL_CLIP_DISTANCE0);
    glGetBooleanv(GL_COLOR_WRITEMASK, colorMask);
    glGetIntegerv(GL_POLYGON_MODE, polygonMode);
    glGetIntegerv(GL_CLIP_ORIGIN, &clipOrigin);
    glGetIntegerv(GL_CLIP_DEPTH_MODE, &clipDepthMode);
    glGetIntegerv(GL_VIEWPORT, viewport);
  }

  static void setEnabled(GLenum cap, GLboolean on) {
    if (on) {
      glEnable(cap);
    } else {
      glDisable(cap);
    }
  }

  void restore() const {
    glUseProgram(static_cast<GLuint>(program));
    glBindVertexArray(static_cast<GLuint>(vertexArray));
    for (GLuint unit = 0; unit < 2; ++unit) {
      glActiveTexture(GL_TEXTURE0 + unit);
      glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture2D[unit]));
      glBindTexture(GL_TEXTURE_CUBE_MAP, static_cast<GLuint>(textureCube[unit]));
      glBindSampler(unit, static_cast<GLuint>(sampler[unit]));
    }
    glActiveTexture(static_cast<GLenum>(activeTexture));
    setEnabled(GL_BLEND, blend);
    glBlendFuncSeparate(static_cast<GLenum>(blendSrcRgb), static_cast<GLenum>(blendDstRgb),
                        static_cast<GLenum>(blendSrcAlpha), static_cast<GLenum>(blendDstAlpha));
    glBlendEquationSeparate(static_cast<GLenum>(blendEquationRgb),
                            static_cast<GLenum>(blendEquationAlpha));
    setEnabled(GL_SCISSOR_TEST, scissorTest);
    glScissor(scissorBox[0], scissorBox[1], scissorBox[2], scissorBox[3]);
    setEnabled(GL_DEPTH_TEST, depthTest);
    setEnabled(GL_CULL_FACE, cullFace);
    setEnabled(GL_STENCIL_TEST, stencilTest);
    setEnabled(GL_FRAMEBUFFER_SRGB, framebufferSrgb);
    setEnabled(GL_CLIP_DISTANCE0, clipDistance0);
    glColorMask(colorMask[0], colorMask[1], colorMask[2], colorMask[3]);
    glPolygonMode(GL_FRONT_AND_BACK, static_cast<GLenum>(polygonMode[0]));
    glClipControl(static_cast<GLenum>(clipOrigin), static_cast<GLenum>(clipDepthMode));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  }
};

std::size_t roundUpPow2(std::size_t n) {
  std::size_t p = 4096;
  while (p < n) p *= 2;
  return p;
}

}  // namespace

// ---- Programs ------------------------------------------------------------------------------

Result<GlRenderer::OverlayProgram> GlRenderer::OverlayProgram::build(bool cube) {
  const std::span<const gl::ShaderFile> files = uiShaderFiles();
  const std::string defines = cube ? "#define CUBE_FACE 1\n" : "";
  const std::string name = cube ? "ui overlay (cube face)" : "ui overlay";
  Result<gl::Program> program =
      gl::Program::build(name, files,
                         {{gl::ShaderStage::Vertex, "ui.vert.glsl", ""},
                          {gl::ShaderStage::Fragment, "ui.frag.glsl", defines}});
  if (!program) return program.error();
  OverlayProgram o;
  o.program = std::move(program).value();
  o.transform = o.program.uniformLocation("uTransform");
  o.face = o.program.uniformLocation("uFace");
  o.ignoreAlpha = o.program.uniformLocation("uIgnoreAlpha");
  o.srgb = o.program.uniformLocation("uLinearToSrgb");
  o.alphaAsGrey = o.program.uniformLocation("uAlphaAsGrey");
  return o;
}

// ---- Registry ------------------------------------------------------------------------------

Result<std::unique_ptr<GlRenderer>> GlRenderer::create(FontAtlas& atlas) {
  std::unique_ptr<GlRenderer> r(new GlRenderer());
  for (int cube = 0; cube < 2; ++cube) {
    Result<OverlayProgram> program = OverlayProgram::build(cube == 1);
    if (!program) return program.error();
    r->mPrograms[cube] = std::move(program).value();
  }

  gl::SamplerDesc sampler;
  sampler.wrapS = sampler.wrapT = sampler.wrapR = gl::WrapMode::ClampToEdge;
  r->mSampler = gl::Sampler::create(sampler, "ui sampler");

  r->mVertexArray = gl::VertexArray::create("ui vertices");
  r->ensureCapacity(1, 1);

  if (Status uploaded = r->uploadAtlas(atlas); !uploaded) return uploaded.error();
  r->mAtlasId = r->add(Kind::Atlas, r->mAtlasTexture.id(), ImageOptions{false, false, false});
  atlas.textureId = r->mAtlasId;
  return r;
}

GlRenderer::~GlRenderer() = default;

TextureId GlRenderer::add(Kind kind, std::uint32_t name, const ImageOptions& options) {
  for (std::size_t i = 0; i < mEntries.size(); ++i) {  // reuse an unregistered slot
    if (mEntries[i].kind == Kind::None) {
      mEntries[i] = Entry{kind, name, options};
      return TextureId{static_cast<std::uint32_t>(i + 1)};
    }
  }
  mEntries.push_back(Entry{kind, name, options});
  return TextureId{static_cast<std::uint32_t>(mEntries.size())};
}

const GlRenderer::Entry* GlRenderer::find(TextureId id) const {
  if (!id.valid() || id.value > mEntries.size()) return nullptr;
  const Entry& entry = mEntries[id.value - 1];
  return entry.kind == Kind::None ? nullptr : &entry;
}

TextureId GlRenderer::registerTexture2D(std::uint32_t glName, const ImageOptions& options) {
  return add(Kind::Texture2D, glName, options);
}

TextureId GlRenderer::registerTexture(const gl::Texture& texture, const ImageOptions& options) {
  return add(Kind::Texture2D, texture.id(), options);
}

TextureId GlRenderer::registerCubeMap(std::uint32_t glName, const ImageOptions& options) {
  return add(Kind::CubeMap, glName, options);
}

void GlRenderer::updateTexture(TextureId id, std::uint32_t glName) {
  SPECULA_CHECK_MSG(find(id) != nullptr && id != mAtlasId, "updateTexture: unknown texture id");
  mEntries[id.value - 1].name = glName;
}

void GlRenderer::unregisterTexture(TextureId id) {
  SPECULA_CHECK_MSG(find(id) != nullptr && id != mAtlasId, "unregisterTexture: unknown texture id");
  mEntries[id.value - 1] = Entry{};
}

Status GlRenderer::uploadAtlas(const FontAtlas& atlas) {
  SPECULA_CHECK(atlas.width > 0 && atlas.height > 0 &&
                atlas.alpha.size() ==
                    static_cast<std::size_t>(atlas.width) * static_cast<std::size_t>(atlas.height));
  if (!mAtlasTexture.valid() || mAtlasTexture.width() != atlas.width ||
      mAtlasTexture.height() != atlas.height) {
    gl::TextureDesc desc;
    desc.width = atlas.width;
    desc.height = atlas.height;
    desc.format = gl::TextureFormat::RGBA8;
    desc.label = "ui font atlas";
    Result<gl::Texture> texture = gl::Texture::create2D(desc);
    if (!texture) return texture.error();
    mAtlasTexture = std::move(texture).value();
    if (mAtlasId.valid()) mEntries[mAtlasId.value - 1].name = mAtlasTexture.id();
  }
  // White texels carrying the coverage in alpha: text and solid shapes then both come out as
  // vertex colour times texel, with no special case in the shader.
  std::vector<std::uint8_t> rgba(atlas.alpha.size() * 4, 255);
  for (std::size_t i = 0; i < atlas.alpha.size(); ++i) rgba[i * 4 + 3] = atlas.alpha[i];
  mAtlasTexture.upload(0, 0, 0, atlas.width, atlas.height, gl::PixelType::RGBA8, rgba.data());
  mAtlasRevision = atlas.revision;
  return Ok{};
}

void GlRenderer::ensureCapacity(std::size_t vertexBytes, std::size_t indexBytes) {
  bool rebind = false;
  if (!mVertexBuffer.valid() || mVertexBuffer.size() < vertexBytes) {
    mVertexBuffer = gl::Buffer::create(roundUpPow2(vertexBytes), nullptr, gl::BufferUsage::Dynamic,
                                       "ui vertices");
    rebind = true;
  }
  if (!mIndexBuffer.valid() || mIndexBuffer.size() < indexBytes) {
    mIndexBuffer = gl::Buffer::create(roundUpPow2(indexBytes), nullptr, gl::BufferUsage::Dynamic,
                                      "ui indices");
    rebind = true;
  }
  if (!rebind) return;
  mVertexArray.setVertexBuffer(0, mVertexBuffer, 0, static_cast<int>(sizeof(Vertex)));
  mVertexArray.setAttribute(0, 0, gl::VertexFormat::Float2,
                            static_cast<std::uint32_t>(offsetof(Vertex, pos)));
  mVertexArray.setAttribute(1, 0, gl::VertexFormat::Float2,
                            static_cast<std::uint32_t>(offsetof(Vertex, uv)));
  // The colour is four normalised bytes, a format VertexArray::setAttribute does not offer.
  const GLuint vao = mVertexArray.id();
  glEnableVertexArrayAttrib(vao, 2);
  glVertexArrayAttribFormat(vao, 2, 4, GL_UNSIGNED_BYTE, GL_TRUE,
                            static_cast<GLuint>(offsetof(Vertex, color)));
  glVertexArrayAttribBinding(vao, 2, 0);
  mVertexArray.setIndexBuffer(mIndexBuffer);
}

// ---- Render --------------------------------------------------------------------------------

void GlRenderer::render(const DrawList& list) {
  mDrawCalls = 0;
  mSkipped = 0;
  if (list.fontAtlas != nullptr && list.fontAtlas->textureId == mAtlasId &&
      list.fontAtlas->revision != mAtlasRevision) {
    if (Status uploaded = uploadAtlas(*list.fontAtlas); !uploaded) {
      logError(uploaded.error().message);
    }
  }
  const float scale = list.framebufferScale;
  const int fbWidth = static_cast<int>(std::lround(list.displaySize.x * scale));
  const int fbHeight = static_cast<int>(std::lround(list.displaySize.y * scale));
  if (list.commands().empty() || fbWidth <= 0 || fbHeight <= 0) return;

  const std::size_t vertexBytes = list.vertices().size() * sizeof(Vertex);
  const std::size_t indexBytes = list.indices().size() * sizeof(std::uint32_t);
  ensureCapacity(vertexBytes, indexBytes);
  mVertexBuffer.update(0, vertexBytes, list.vertices().data());
  mIndexBuffer.update(0, indexBytes, list.indices().data());

  SavedState saved;
  saved.capture();
  glEnable(GL_BLEND);
  glBlendEquationSeparate(GL_FUNC_ADD, GL_FUNC_ADD);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_FRAMEBUFFER_SRGB);
  glDisable(GL_CLIP_DISTANCE0);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
  glViewport(0, 0, fbWidth, fbHeight);

  gl::bindVertexArray(mVertexArray);
  gl::bindSampler(0, mSampler);
  gl::bindSampler(1, mSampler);
  const glm::vec4 transform(2.0f / list.displaySize.x, -2.0f / list.displaySize.y, -1.0f, 1.0f);
  for (const OverlayProgram& program : mPrograms) program.program.set(program.transform, transform);
  const OverlayProgram* current = nullptr;
  bool blending = true;

  const Entry* bound = nullptr;
  int boundFace = -1;
  for (const DrawCommand& command : list.commands()) {
    const Entry* entry = find(command.texture.id);
    if (entry == nullptr) {
      ++mSkipped;
      continue;
    }
    // Scissor: the clip rect in framebuffer pixels, GL's origin at the bottom-left.
    const int x0 =
        std::clamp(static_cast<int>(std::floor(command.clipRect.min.x * scale)), 0, fbWidth);
    const int y0 =
        std::clamp(static_cast<int>(std::floor(command.clipRect.min.y * scale)), 0, fbHeight);
    const int x1 =
        std::clamp(static_cast<int>(std::ceil(command.clipRect.max.x * scale)), 0, fbWidth);
    const int y1 =
        std::clamp(static_cast<int>(std::ceil(command.clipRect.max.y * scale)), 0, fbHeight);
    if (x1 <= x0 || y1 <= y0) continue;
    glScissor(x0, fbHeight - y1, x1 - x0, y1 - y0);

    if (entry != bound || (entry->kind == Kind::CubeMap && boundFace != command.texture.layer)) {
      const bool cube = entry->kind == Kind::CubeMap;
      const OverlayProgram& program = mPrograms[cube ? 1 : 0];
      if (current != &program) {
        gl::useProgram(program.program);
        current = &program;
      }
      glBindTextureUnit(cube ? 1u : 0u, entry->name);
      if (blending == entry->options.opaque) {
        blending = !entry->options.opaque;
        if (blending) {
          glEnable(GL_BLEND);
        } else {
          glDisable(GL_BLEND);
        }
      }
      const gl::Program& p = program.program;
      p.set(program.face, std::clamp(command.texture.layer, 0, 5));
      p.set(program.ignoreAlpha, entry->options.ignoreAlpha ? 1 : 0);
      p.set(program.srgb, entry->options.linearToSrgb ? 1 : 0);
      p.set(program.alphaAsGrey, entry->options.alphaAsGrey ? 1 : 0);
      bound = entry;
      boundFace = command.texture.layer;
    }
    gl::drawTriangles(static_cast<int>(command.indexCount), command.indexOffset, 0);
    ++mDrawCalls;
  }
  saved.restore();
}

}  // namespace specula::ui
