// The benchmarks' floor: one minimal pass over the scene (see plain_pass.h).
#include "core/render/passes/plain_pass.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/gl/pipeline.h"
#include "core/render/frame/projection.h"
#include "core/render/passes/render_shaders.h"

namespace specula {

Result<PlainPass::Program> PlainPass::build(int lightCount) {
  const std::span<const gl::ShaderFile> files = renderShaderFiles();
  const std::string defines = "#define LIGHT_COUNT " + std::to_string(lightCount) + "\n";
  Result<gl::Program> built =
      gl::Program::build("plain", files,
                         {{gl::ShaderStage::Vertex, "plain.vert.glsl", ""},
                          {gl::ShaderStage::Fragment, "plain.frag.glsl", defines}});
  if (!built) return built.error();
  Program program;
  program.program = std::move(built).value();
  const gl::Program& p = program.program;
  program.world = p.uniformLocation("uWorld");
  program.normalMatrix = p.uniformLocation("uNormalMatrix");
  program.viewProj = p.uniformLocation("uViewProj");
  program.ambient = p.uniformLocation("uAmbient");
  program.baseColorFactor = p.uniformLocation("uBaseColorFactor");
  program.lightPosition = p.uniformLocation("uLightPosition[0]");
  program.lightDirection = p.uniformLocation("uLightDirection[0]");
  program.lightRadiance = p.uniformLocation("uLightRadiance[0]");
  return program;
}

Result<PlainPass> PlainPass::create() {
  Result<Program> program = build(0);
  if (!program) return program.error();
  PlainPass pass;
  pass.mPrograms.emplace(0, std::move(program).value());
  return pass;
}

Status PlainPass::draw(const GpuScene& gpu, const Scene& scene, const View& view, int width,
                       int height) {
  Status status = mTarget.resize(width, height);
  if (!status) return status;
  // At most kMaxLights (uniform arrays have a size limit): a scene with more gets a floor that
  // is a little cheaper than its lights would cost.
  constexpr std::size_t kMaxLights = 64;
  const std::vector<GpuLight> lights(
      gpu.lights().begin(),
      gpu.lights().begin() + static_cast<std::ptrdiff_t>(std::min(gpu.lights().size(), kMaxLights)));
  const int lightCount = static_cast<int>(lights.size());
  auto found = mPrograms.find(lightCount);
  if (found == mPrograms.end()) {
    Result<Program> program = build(lightCount);
    if (!program) return program.error();
    found = mPrograms.emplace(lightCount, std::move(program).value()).first;
  }
  const Program& program = found->second;
  const gl::Program& p = program.program;
  mTarget.bindAndClear(glm::vec4(scene.background, 1.0f));
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  p.set(program.viewProj, projectionMatrix(view.camera, aspect) * view.viewMatrix);
  p.set(program.ambient, scene.ambient);
  std::vector<glm::vec4> column(lights.size());
  const auto setColumn = [&](int location, glm::vec4 GpuLight::*member) {
    for (std::size_t i = 0; i < lights.size(); ++i) column[i] = lights[i].*member;
    p.set(location, std::span<const glm::vec4>(column));
  };
  setColumn(program.lightPosition, &GpuLight::position);
  setColumn(program.lightDirection, &GpuLight::direction);
  setColumn(program.lightRadiance, &GpuLight::radiance);
  gl::PipelineState state;  // reversed-Z depth test, back faces culled
  state.cull = gl::CullMode::Back;
  gl::applyPipelineState(state);
  gl::useProgram(p);
  gl::bindVertexArray(gpu.vertexArray());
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
    p.set(program.world, object.world);
    p.set(program.normalMatrix, glm::transpose(glm::inverse(linear)));
    p.set(program.baseColorFactor, material.baseColorFactor);
    gl::bindTexture(0, base.valid() ? gpu.image(base.image) : gpu.whiteTexture());
    gl::bindSampler(0, gpu.sampler(base));
    const GpuMeshRange& range = gpu.mesh(object.mesh);
    gl::drawTriangles(range.indexCount, range.firstIndex, range.baseVertex);
  }
  gl::applyPipelineState({});
  gl::finish();
  return Ok{};
}

}  // namespace specula
