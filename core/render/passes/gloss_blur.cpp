// The gloss filter (see gloss_blur.h and core/render/README.md, "Glossy reflections").
#include "core/render/passes/gloss_blur.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>

#include "core/base/check.h"
#include "core/gl/pipeline.h"
#include "core/render/passes/render_shaders.h"

namespace specula {
namespace {


}  // namespace

float glossLobeSigma(float roughness) {
  if (!(roughness > 0.0f)) return 0.0f;
  const float alpha = std::max(roughness * roughness, 1e-4f);
  const float s = 2.0f / (alpha * alpha) - 2.0f;
  return s > 0.0f ? 1.0f / std::sqrt(s) : 1.0f;
}

Result<GlossBlur::FilterProgram> GlossBlur::buildProgram(bool planar) {
  const std::span<const gl::ShaderFile> files = renderShaderFiles();
  const std::string name = planar ? "gloss filter (planar)" : "gloss filter";
  Result<gl::Program> program = gl::Program::build(
      name, files,
      {{gl::ShaderStage::Vertex, "fullscreen.vert.glsl", ""},
       {gl::ShaderStage::Fragment, "gloss_blur.frag.glsl", planar ? "#define PLANAR 1\n" : ""}});
  if (!program) return program.error();
  FilterProgram f;
  f.program = std::move(program).value();
  const gl::Program& p = f.program;
  f.loc.inverseProjection = p.uniformLocation("uInverseProjection");
  f.loc.mirrorPlane = p.uniformLocation("uMirrorPlane");
  f.loc.sigmaTexels = p.uniformLocation("uSigmaTexels");
  f.loc.direction = p.uniformLocation("uDirection");
  f.loc.rect = p.uniformLocation("uRect");
  f.loc.sourceScale = p.uniformLocation("uSourceScale");
  f.loc.grid = p.uniformLocation("uGrid");
  return f;
}

Result<GlossBlur> GlossBlur::create() {
  GlossBlur f;
  for (int planar = 0; planar < 2; ++planar) {
    Result<FilterProgram> program = buildProgram(planar == 1);
    if (!program) return program.error();
    f.mPrograms[planar] = std::move(program).value();
  }
  f.mEmpty = gl::VertexArray::create("gloss filter (no attributes)");
  gl::SamplerDesc linear;
  linear.wrapS = gl::WrapMode::ClampToEdge;
  linear.wrapT = gl::WrapMode::ClampToEdge;
  f.mLinear = gl::Sampler::create(linear, "gloss filter sampler");
  f.mTempFramebuffer = gl::Framebuffer::create("gloss filter (horizontal)");
  f.mOutFramebuffer = gl::Framebuffer::create("gloss filter (vertical)");
  return f;
}

std::size_t GlossBlur::bytes() const {
  if (!mTemp.valid()) return 0;
  return static_cast<std::size_t>(mTemp.width()) * static_cast<std::size_t>(mTemp.height()) *
         static_cast<std::size_t>(gl::bytesPerTexel(mTemp.format()));
}

void GlossBlur::release() {
  mTemp = gl::Texture{};
  mStats = {};
}

Status GlossBlur::prepare(int width, int height) {
  if (mTemp.valid() && mTemp.width() >= width && mTemp.height() >= height) return Ok{};
  Result<gl::Texture> temp = gl::Texture::create2D(
      {std::max(width, mTemp.valid() ? mTemp.width() : 0),
       std::max(height, mTemp.valid() ? mTemp.height() : 0), 1, gl::TextureFormat::RGBA16F,
       "gloss filter temporary"});
  if (!temp) return temp.error();
  mTemp = std::move(temp).value();
  mTempFramebuffer.attachColor(0, mTemp);
  return mTempFramebuffer.checkComplete();
}

void GlossBlur::apply(const gl::Texture& color, const gl::Texture& depth, const PixelRect& rect,
                      const GlossView& view, float sigma) {
  const int width = color.width();
  const int height = color.height();
  SPECULA_CHECK(mTemp.valid() && mTemp.width() >= width && mTemp.height() >= height);
  SPECULA_CHECK(depth.width() == width && depth.height() == height);
  const PixelRect r = rect.intersect(PixelRect{0, 0, width, height});
  if (r.empty() || !(sigma > 0.0f)) return;

  const FilterProgram& filter = mPrograms[view.mirrorPlane.has_value() ? 1 : 0];
  const gl::Program& p = filter.program;
  const Locations& loc = filter.loc;
  const glm::ivec2 grid = view.gridSize.x > 0 ? view.gridSize : glm::ivec2(width, height);
  // Texels per unit of the image plane at its centre: the lobe's angle in texels.
  const float focalTexels = 0.5f * view.projection[1][1] * static_cast<float>(grid.y);
  p.set(loc.inverseProjection, glm::inverse(view.projection));
  p.set(loc.mirrorPlane, view.mirrorPlane.value_or(glm::vec4(0.0f)));
  p.set(loc.sigmaTexels, sigma * focalTexels);
  p.set(loc.rect, glm::vec4(r.x0, r.y0, r.x1, r.y1));
  p.set(loc.grid, glm::vec4(glm::vec2(view.gridOffset), glm::vec2(grid)));
  gl::PipelineState state;
  state.depthTest = false;
  state.depthWrite = false;
  state.cull = gl::CullMode::None;
  state.scissorTest = true;
  gl::applyPipelineState(state);
  gl::useProgram(p);
  gl::bindVertexArray(mEmpty);
  gl::bindTexture(1, depth);

  // Horizontal: the map's colour -> the temporary, same texel coordinates.
  gl::bindFramebuffer(mTempFramebuffer, width, height);
  gl::setScissor(r.x0, r.y0, r.width(), r.height());
  gl::bindTexture(0, color);
  gl::bindSampler(0, mLinear);
  p.set(loc.direction, glm::vec2(1.0f, 0.0f));
  p.set(loc.sourceScale, glm::vec2(1.0f / static_cast<float>(width),
                                    1.0f / static_cast<float>(height)));
  gl::drawArrays(3);

  // Vertical: the temporary -> the map's colour (alone in its framebuffer: the depth texture
  // being read is not attached).
  mOutFramebuffer.attachColor(0, color);
  gl::bindFramebuffer(mOutFramebuffer, width, height);
  gl::setScissor(r.x0, r.y0, r.width(), r.height());
  gl::bindTexture(0, mTemp);
  p.set(loc.direction, glm::vec2(0.0f, 1.0f));
  p.set(loc.sourceScale, glm::vec2(1.0f / static_cast<float>(mTemp.width()),
                                    1.0f / static_cast<float>(mTemp.height())));
  gl::drawArrays(3);

  gl::applyPipelineState({});
  ++mStats.maps;
  mStats.texels += 2LL * r.area();
}

}  // namespace specula
