// The benchmarks' floor: one minimal pass over the scene (see plain_pass.h).
#include "core/render/plain_pass.h"

#include <cmath>
#include <span>
#include <string>

#include "core/gl/pipeline.h"
#include "core/render/projection.h"
#include "core/render/render_shaders.h"

namespace specula {

Result<PlainPass> PlainPass::create() {
  const std::span<const gl::ShaderFile> files = renderShaderFiles();
  const std::string vertex = gl::shaderSource(gl::findShaderFile(files, "plain.vert.glsl"), "");
  const std::string fragment = gl::shaderSource(gl::findShaderFile(files, "plain.frag.glsl"), "");
  Result<gl::Program> program =
      gl::Program::build("plain", {{gl::ShaderStage::Vertex, vertex, "plain.vert.glsl"},
                                   {gl::ShaderStage::Fragment, fragment, "plain.frag.glsl"}});
  if (!program) return program.error();
  PlainPass pass;
  pass.mProgram = std::move(program).value();
  const gl::Program& p = pass.mProgram;
  pass.mLoc.world = p.uniformLocation("uWorld");
  pass.mLoc.normalMatrix = p.uniformLocation("uNormalMatrix");
  pass.mLoc.viewProj = p.uniformLocation("uViewProj");
  pass.mLoc.lightCount = p.uniformLocation("uLightCount");
  pass.mLoc.ambient = p.uniformLocation("uAmbient");
  pass.mLoc.baseColorFactor = p.uniformLocation("uBaseColorFactor");
  return pass;
}

Status PlainPass::draw(const GpuScene& gpu, const Scene& scene, const View& view, int width,
                       int height) {
  Status status = mTarget.resize(width, height);
  if (!status) return status;
  mTarget.bindAndClear(glm::vec4(scene.background, 1.0f));
  const gl::Program& p = mProgram;
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  p.set(mLoc.viewProj, projectionMatrix(view.camera, aspect) * view.viewMatrix);
  p.set(mLoc.lightCount, gpu.lightCount());
  p.set(mLoc.ambient, scene.ambient);
  gl::PipelineState state;  // reversed-Z depth test, back faces culled
  state.cull = gl::CullMode::Back;
  gl::applyPipelineState(state);
  gl::useProgram(p);
  gl::bindVertexArray(gpu.vertexArray());
  gl::bindStorageBuffer(kLightBufferBinding, gpu.lightBuffer());
  for (const Object& object : scene.objects) {
    const glm::mat3 linear(object.world);
    const float determinant = glm::determinant(linear);
    if (determinant == 0.0f || !std::isfinite(determinant)) continue;
    const Mesh& mesh = scene.meshes[static_cast<std::size_t>(object.mesh)];
    const Material& material = scene.materialOf(mesh);
    const TextureRef& base = material.baseColorTexture;
    // glTF: a negative determinant flips the winding of the front face.
    gl::PipelineState objectState = state;
    objectState.frontFace = determinant < 0.0f ? gl::FrontFace::Clockwise
                                               : gl::FrontFace::CounterClockwise;
    objectState.cull = material.doubleSided ? gl::CullMode::None : gl::CullMode::Back;
    if (!(objectState == state)) {
      gl::applyPipelineState(objectState);
      state = objectState;
    }
    p.set(mLoc.world, object.world);
    p.set(mLoc.normalMatrix, glm::transpose(glm::inverse(linear)));
    p.set(mLoc.baseColorFactor, material.baseColorFactor);
    gl::bindTexture(0, base.valid() ? gpu.image(base.image) : gpu.whiteTexture());
    gl::bindSampler(0, gpu.sampler(base.wrapS, base.wrapT));
    const GpuMeshRange& range = gpu.mesh(object.mesh);
    gl::drawTriangles(range.indexCount, range.firstIndex, range.baseVertex);
  }
  gl::applyPipelineState({});
  gl::finish();
  return Ok{};
}

}  // namespace specula
