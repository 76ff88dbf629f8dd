// FullscreenPass: one triangle covering the viewport at depth 0 (the far plane of reversed Z)
// in a flat colour, drawn under a stencil test: how the stencil reflections clear colour and
// depth inside a mask, which glClear cannot do. Depends on core/gl; includes no GL header.
#pragma once

#include <glm/glm.hpp>

#include "core/base/result.h"
#include "core/gl/pipeline.h"
#include "core/gl/program.h"
#include "core/gl/vertex_array.h"

namespace specula {

class FullscreenPass {
 public:
  static Result<FullscreenPass> create();

  // Writes `color` and depth 0 to every pixel that passes `stencil` (and the scissor when
  // `scissor` is set; the caller sets the rectangle). Leaves the stencil values as `stencil`
  // says.
  void draw(const glm::vec4& color, const gl::StencilState& stencil, bool scissor) const;

 private:
  gl::Program mProgram;
  gl::VertexArray mEmpty;  // core profile draws need a vertex array, even with no attributes
  int mColorLocation = -1;
};

}  // namespace specula
