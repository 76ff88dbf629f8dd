// PlainPass: the floor every benchmark row is divided by. The scene from one view at depth 0,
// drawn once by a minimal shader (core/render/shaders/plain.*.glsl: Lambert from the scene's
// lights and ambient times the base colour factor and one texture lookup) into an RGBA16F +
// 32-bit float depth target: what any raster method pays at least for the same pixels.
// No reflections, emission, vertex colour, spot cones or light ranges. Depends on core/gl,
// core/scene, core/image and core/render/passes/gpu_scene.h; includes no GL header.
#pragma once

#include <map>

#include "core/base/result.h"
#include "core/gl/program.h"
#include "core/gl/texture.h"
#include "core/image/image.h"
#include "core/render/passes/gpu_scene.h"
#include "core/render/passes/render_target.h"
#include "core/scene/scene.h"

namespace specula {

class PlainPass {
 public:
  // Checks that the plain program compiles (for the scene's light count, on first draw()).
  // Precondition: a current OpenGL 4.5 context.
  static Result<PlainPass> create();

  // Clears and draws every object of `scene` from `view` at width x height (projection from
  // projectionMatrix with aspect = width / height, core/render/frame/projection.h), then waits for
  // the GPU (gl::finish), so that the time of this call is the pass's. Preconditions:
  // gpu.checkMatches(scene) succeeded and gpu.updateLights(...) was called. Fails on a size
  // outside 1..GL_MAX_TEXTURE_SIZE.
  Status draw(const GpuScene& gpu, const Scene& scene, const View& view, int width, int height);

  // The last draw's colour, row 0 at the top.
  Image readColor() const { return mTarget.readColor(); }

 private:
  PlainPass() = default;
  // The program for a number of lights (LIGHT_COUNT), compiled on first use.
  struct Program {
    gl::Program program;
    int world, normalMatrix, viewProj, ambient, baseColorFactor;
    int lightPosition, lightDirection, lightRadiance;
  };
  static Result<Program> build(int lightCount);
  std::map<int, Program> mPrograms;
  RenderTarget mTarget{"plain pass", gl::TextureFormat::RGBA16F, gl::TextureFormat::Depth32F};
};

}  // namespace specula
