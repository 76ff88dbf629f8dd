// The gloss filter (see gloss_blur.h and core/render/README.md, "Glossy reflections").
#include "core/render/gloss_blur.h"

#include <algorithm>
#include <cmath>

#include "core/base/check.h"
#include "core/gl/pipeline.h"
#include "core/render/fullscreen_pass.h"

namespace specula {
namespace {

// One pass of the separable Gaussian along uDirection. The width at a texel comes from the
// map's depth there: the reflected point P in the map view's space, the distance along the ray
// from the mirror plane to P against the ray's whole length, times the lobe's sigma in texels.
// Taps stay inside uRect (the map's valid texels).
constexpr const char* kFragmentShader = R"glsl(
#version 450 core
layout(binding = 0) uniform sampler2D uSource;  // colour to blur, linear filter
layout(binding = 1) uniform sampler2D uDepth;   // the map's depth (reversed Z, 0 = infinity)
uniform mat4 uInverseProjection;
uniform vec4 uMirrorPlane;     // the mirror plane in the map view's space
uniform bool uPlanar;          // false: every texel as if at infinity (ratio 1)
uniform float uSigmaTexels;    // the lobe's sigma in texels at ratio 1
uniform vec2 uDirection;       // (1, 0) or (0, 1)
uniform vec4 uRect;            // x0, y0, x1, y1: the valid texels
uniform vec2 uSourceScale;     // 1 / the source texture's size
layout(location = 0) out vec4 outColor;

const int kTaps = 12;           // each side
const float kMaxSigma = 64.0;   // texels

float sigmaAt(ivec2 p) {
  if (!uPlanar) return min(uSigmaTexels, kMaxSigma);
  float depth = texelFetch(uDepth, p, 0).r;
  if (depth <= 0.0) return min(uSigmaTexels, kMaxSigma);  // at infinity: all of it behind
  vec2 ndc = (vec2(p) + 0.5) / vec2(textureSize(uDepth, 0)) * 2.0 - 1.0;
  vec4 v = uInverseProjection * vec4(ndc, depth, 1.0);
  vec3 point = v.xyz / v.w;
  float len = length(point);
  if (!(len > 0.0)) return 0.0;
  float along = dot(uMirrorPlane.xyz, point / len);
  float toPlane = abs(along) > 1e-12 ? -uMirrorPlane.w / along : 0.0;
  float behind = clamp(len - toPlane, 0.0, len);
  return min(uSigmaTexels * behind / len, kMaxSigma);
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float sigma = sigmaAt(p);
  if (sigma < 0.25) {  // under a quarter texel: the Gaussian is a copy
    outColor = texelFetch(uSource, p, 0);
    return;
  }
  float spacing = max(3.0 * sigma / float(kTaps), 1.0);
  vec2 lo = uRect.xy + 0.5;
  vec2 hi = uRect.zw - 0.5;
  vec4 sum = vec4(0.0);
  float weights = 0.0;
  for (int i = -kTaps; i <= kTaps; ++i) {
    float offset = float(i) * spacing;
    float w = exp(-0.5 * offset * offset / (sigma * sigma));
    vec2 q = clamp(gl_FragCoord.xy + uDirection * offset, lo, hi);
    sum += w * texture(uSource, q * uSourceScale);
    weights += w;
  }
  outColor = sum / weights;
}
)glsl";

}  // namespace

float glossLobeSigma(float roughness) {
  if (!(roughness > 0.0f)) return 0.0f;
  const float alpha = std::max(roughness * roughness, 1e-4f);
  const float s = 2.0f / (alpha * alpha) - 2.0f;
  return s > 0.0f ? 1.0f / std::sqrt(s) : 1.0f;
}

Result<GlossBlur> GlossBlur::create() {
  Result<gl::Program> program = gl::Program::build(
      "gloss filter", {{gl::ShaderStage::Vertex, kFullscreenVertexShader, "gloss.vert"},
                       {gl::ShaderStage::Fragment, kFragmentShader, "gloss.frag"}});
  if (!program) return program.error();
  GlossBlur f;
  f.mProgram = std::move(program).value();
  const gl::Program& p = f.mProgram;
  f.mLoc.inverseProjection = p.uniformLocation("uInverseProjection");
  f.mLoc.mirrorPlane = p.uniformLocation("uMirrorPlane");
  f.mLoc.planar = p.uniformLocation("uPlanar");
  f.mLoc.sigmaTexels = p.uniformLocation("uSigmaTexels");
  f.mLoc.direction = p.uniformLocation("uDirection");
  f.mLoc.rect = p.uniformLocation("uRect");
  f.mLoc.sourceScale = p.uniformLocation("uSourceScale");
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

  const gl::Program& p = mProgram;
  // Texels per unit of the image plane at its centre: the lobe's angle in texels.
  const float focalTexels = 0.5f * view.projection[1][1] * static_cast<float>(height);
  p.set(mLoc.inverseProjection, glm::inverse(view.projection));
  p.set(mLoc.mirrorPlane, view.mirrorPlane.value_or(glm::vec4(0.0f)));
  p.set(mLoc.planar, view.mirrorPlane.has_value() ? 1 : 0);
  p.set(mLoc.sigmaTexels, sigma * focalTexels);
  p.set(mLoc.rect, glm::vec4(r.x0, r.y0, r.x1, r.y1));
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
  p.set(mLoc.direction, glm::vec2(1.0f, 0.0f));
  p.set(mLoc.sourceScale, glm::vec2(1.0f / static_cast<float>(width),
                                    1.0f / static_cast<float>(height)));
  gl::drawArrays(3);

  // Vertical: the temporary -> the map's colour (alone in its framebuffer: the depth texture
  // being read is not attached).
  mOutFramebuffer.attachColor(0, color);
  gl::bindFramebuffer(mOutFramebuffer, width, height);
  gl::setScissor(r.x0, r.y0, r.width(), r.height());
  gl::bindTexture(0, mTemp);
  p.set(mLoc.direction, glm::vec2(0.0f, 1.0f));
  p.set(mLoc.sourceScale, glm::vec2(1.0f / static_cast<float>(mTemp.width()),
                                    1.0f / static_cast<float>(mTemp.height())));
  gl::drawArrays(3);

  gl::applyPipelineState({});
  ++mStats.maps;
  mStats.texels += 2LL * r.area();
}

}  // namespace specula
