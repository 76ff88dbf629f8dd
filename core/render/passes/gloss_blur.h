// GlossBlur: glossy reflections by filtering reflection images (the paper's point 2). A
// reflector with gloss roughness rho > 0 averages R over a Phong lobe of angular standard
// deviation sigma (core/SHADING.md, "Glossy lobe"); seen from the (mirrored) eye, that lobe
// spreads the reflected point P over sigma * (distance from the mirror to P) / (distance from
// the eye to P) radians. The filter blurs the map of that reflection in place, before the
// reflector reads it, with a separable Gaussian of that width per texel (read from the map's
// depth), so contact reflections stay sharp and far ones blur. Perfect mirrors are never
// filtered. Depends on core/gl and core/render; includes no GL header.
#pragma once

#include <cstddef>
#include <optional>

#include <glm/glm.hpp>

#include "core/base/result.h"
#include "core/gl/framebuffer.h"
#include "core/gl/program.h"
#include "core/gl/texture.h"
#include "core/gl/vertex_array.h"
#include "core/render/frame/render_settings.h"
#include "core/render/planar/mirror_math.h"

namespace specula {

// The Phong lobe's angular standard deviation per axis for gloss roughness rho (radians):
// 1 / sqrt(s) with s the lobe exponent of core/SHADING.md; 0 for rho <= 0.
float glossLobeSigma(float roughness);

// What one filtered map shows.
struct GlossView {
  glm::mat4 projection{1.0f};  // the map view's projection (any invertible one: oblique too)
  // The mirror plane in the map view's space, for planar reflections; unset: every texel is
  // treated as infinitely far behind the reflector (sphere maps, the Uniform filter).
  std::optional<glm::vec4> mirrorPlane;
  // The grid the view was drawn in (TreeView::gridWidth, gridHeight) and its offset from the
  // map's texels (TreeView::mapOffset): an area-scaled view's part sits at the map's origin.
  // Zero size: the map's own grid.
  glm::ivec2 gridSize{0};
  glm::ivec2 gridOffset{0};
};

struct GlossStats {
  int maps = 0;          // maps filtered
  long long texels = 0;  // texels written, both passes
};

class GlossBlur {
 public:
  static Result<GlossBlur> create();

  // Makes room for maps up to width x height (the intermediate texture, RGBA16F).
  Status prepare(int width, int height);

  // Blurs the map `color` (with its `depth`, same size) inside `rect` (its valid texels, in map
  // texels) for a
  // lobe of `sigma` radians: the colour is replaced, the depth read. Precondition: prepare()
  // with at least the map's size; `color` is RGBA16F. Leaves a default pipeline state and no
  // framebuffer the caller relies on: rebind the target afterwards.
  void apply(const gl::Texture& color, const gl::Texture& depth, const PixelRect& rect,
             const GlossView& view, float sigma);

  const GlossStats& stats() const { return mStats; }
  void resetStats() { mStats = {}; }
  std::size_t bytes() const;  // the intermediate target
  void release();

 private:
  // The filter's program for curved reflectors' maps ([0]: every texel at infinity) and planar
  // ones ([1]: widths from the depth), core/render/shaders/gloss_blur.frag.glsl.
  struct Locations {
    int inverseProjection, mirrorPlane, sigmaTexels, direction, rect, sourceScale, grid;
  };
  struct FilterProgram {
    gl::Program program;
    Locations loc{};
  };
  static Result<FilterProgram> buildProgram(bool planar);
  FilterProgram mPrograms[2];
  gl::VertexArray mEmpty;
  gl::Sampler mLinear;
  gl::Texture mTemp;  // the horizontal pass's output, at the largest map size seen
  gl::Framebuffer mTempFramebuffer;
  gl::Framebuffer mOutFramebuffer;  // the map's colour alone (its depth is being read)
  GlossStats mStats;
};

}  // namespace specula
