// The forward pass and its shader variants (see forward_pass.h). The shader is
// core/render/shaders/forward.{vert,tesc,tese,frag}.glsl, the executable form of
// core/SHADING.md: change both together.
//
// Sections: variants · ForwardPass (creation, program cache, begin, drawObject).
#include "core/render/passes/forward_pass.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>
#include <string>

#include "core/base/check.h"

#include "core/gl/pipeline.h"
#include "core/render/curved/traced_reflections.h"
#include "core/render/frame/lod_select.h"
#include "core/render/passes/render_shaders.h"

namespace specula {
namespace {

// Paraboloid tessellation (forward.tesc.glsl): an edge is split until the projections of its
// points lie within kParaboloidTolerance texels of its segments' straight images, measured
// where the projection is bounded: within 150 degrees of the half's axis (cos = -0.866). Ball
// sphere maps are split the same way; their geometry stage (forward.geom.glsl) drops the
// triangles still bent by more than kBallDropTexels where the split is capped.
constexpr float kParaboloidTolerance = 0.25f;
constexpr float kParaboloidCosFinite = -0.866f;
constexpr float kBallDropTexels = 2.0f;

// Texture unit of each material texture and of the reflection map (the layout(binding) above).
constexpr int kBaseColorUnit = 0;
constexpr int kEmissiveUnit = 1;
constexpr int kReflectionUnit = 2;
constexpr int kCubeUnit = 3;
constexpr int kParaboloidUnit = 4;
// The cube or paraboloid map again, with a nearest sampler: the distance search's linear steps.
constexpr int kEnvNearestUnit = 7;

int texCoordOf(const TextureRef& ref) {
  return ref.transform.texCoord >= 0 ? ref.transform.texCoord : ref.texCoord;
}

int lookupMacro(ReflectionLookup lookup) {
  switch (lookup) {
    case ReflectionLookup::None: return 0;
    case ReflectionLookup::TexelFetch: return 1;
    case ReflectionLookup::Scaled: return 2;
    case ReflectionLookup::CubeMap: return 3;
    case ReflectionLookup::Paraboloid: return 4;
    case ReflectionLookup::SphereMap: return 5;
    case ReflectionLookup::SphereBall: return 6;
    case ReflectionLookup::Traced: return 7;
  }
  return 0;
}

int correctionMacro(EnvCorrection correction) {
  switch (correction) {
    case EnvCorrection::Off: return 0;
    case EnvCorrection::Distance: return 1;
    case EnvCorrection::Box: return 2;
    case EnvCorrection::Auto: break;  // chooseCorrection() resolves it before any draw
  }
  SPECULA_CHECK_MSG(false, "an unresolved environment correction reached the forward pass");
  return 0;
}

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Variants

std::uint32_t lightLayoutOf(const std::vector<GpuLight>& lights) {
  if (lights.empty() || lights.size() > static_cast<std::size_t>(kMaxCompiledLights)) return 0;
  std::uint32_t layout = static_cast<std::uint32_t>(lights.size()) << 24;
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const GpuLight& light = lights[i];
    const std::uint32_t type = light.position.w == 0.0f ? 0u : light.position.w == 2.0f ? 2u : 1u;
    const std::uint32_t kind = type + (light.direction.w > 0.0f ? 3u : 0u);
    layout |= kind << (3 * i);
  }
  return layout;
}

std::uint64_t ForwardVariant::key() const {
  std::uint64_t k = static_cast<std::uint64_t>(lookupMacro(lookup));         // 3 bits
  k |= static_cast<std::uint64_t>(correctionMacro(correction)) << 3;         // 2 bits
  k |= static_cast<std::uint64_t>(lightLayout) << 32;
  const bool bits[] = {baseColorTexture, emissiveTexture, vertexColor, unlit, diffuse,
                       lights,           distanceOutput,  compose,     paraboloid,
                       ball,             traceGlossy,     traceCones};
  for (std::size_t i = 0; i < std::size(bits); ++i) {
    if (bits[i]) k |= std::uint64_t{1} << (5 + i);
  }
  return k;
}

std::string ForwardVariant::defines() const {
  std::string d;
  const auto define = [&d](const char* name, int value) {
    if (value != 0) d += std::string("#define ") + name + " " + std::to_string(value) + "\n";
  };
  define("LOOKUP", lookupMacro(lookup));
  define("ENV_CORRECTION", correctionMacro(correction));
  define("BASE_COLOR_TEXTURE", baseColorTexture);
  define("EMISSIVE_TEXTURE", emissiveTexture);
  define("VERTEX_COLOR", vertexColor);
  define("UNLIT", unlit);
  define("DIFFUSE", diffuse);
  define("LIGHTS", lights);
  if (lights && lightLayout != 0) {
    const int count = static_cast<int>(lightLayout >> 24);
    std::string kinds;
    for (int i = 0; i < count; ++i) {
      if (i > 0) kinds += ",";
      kinds += std::to_string((lightLayout >> (3 * i)) & 7u);
    }
    define("LIGHT_COUNT", count);
    d += "#define LIGHT_KINDS " + kinds + "\n";
  }
  define("DISTANCE_OUTPUT", distanceOutput);
  define("COMPOSE", compose);
  define("PARABOLOID", paraboloid);
  define("BALL", ball);
  define("TRACE_GLOSSY", traceGlossy);
  define("TRACE_CONES", traceCones);
  return d;
}

std::string ForwardVariant::name() const {
  static const char* const kLookups[] = {"none", "texel", "scaled", "cube", "paraboloid-map",
                                         "sphere", "ball", "traced"};
  std::string n = kLookups[lookupMacro(lookup)];
  if (correction != EnvCorrection::Off) n += std::string("+") + toString(correction);
  const std::pair<bool, const char*> bits[] = {
      {baseColorTexture, "base-texture"}, {emissiveTexture, "emissive-texture"},
      {vertexColor, "vertex-colour"},     {unlit, "unlit"},
      {diffuse, "diffuse"},               {lights, "lights"},
      {distanceOutput, "distance"},       {compose, "compose"},
      {paraboloid, "tessellated"},        {ball, "ball-tessellated"},
      {traceGlossy, "glossy-paths"},      {traceCones, "ray-cones"}};
  for (const auto& [on, label] : bits) {
    if (on) n += std::string(" ") + label;
  }
  return n;
}

ForwardVariant forwardVariantOf(const Scene& scene, const Object& object, ReflectionLookup lookup,
                                EnvCorrection correction, int lightCount, bool distanceOutput,
                                bool compose, bool paraboloid, bool ball) {
  const Mesh& mesh = scene.meshes[static_cast<std::size_t>(object.mesh)];
  const Material& material = scene.materialOf(mesh);
  ForwardVariant v;
  v.baseColorTexture = material.baseColorTexture.valid();
  v.vertexColor = !mesh.colors.empty();
  v.distanceOutput = distanceOutput;
  v.compose = compose;
  v.paraboloid = paraboloid;
  v.ball = ball;
  if (material.unlit) {
    v.unlit = true;
    return v;
  }
  v.emissiveTexture = material.emissiveTexture.valid();
  // A traced reflection shades its hits with the scene's lighting: always compiled in.
  const bool traced = lookup == ReflectionLookup::Traced && !compose && object.reflectivity != 0.0f;
  v.diffuse = traced || !(object.reflectivity >= 1.0f);
  v.lights = v.diffuse && lightCount > 0;
  if (!compose && object.reflectivity != 0.0f) {
    v.lookup = lookup;
    if (lookup == ReflectionLookup::CubeMap || lookup == ReflectionLookup::Paraboloid)
      v.correction = correction;
  }
  return v;
}

// ---------------------------------------------------------------------------------------------
// ForwardPass: creation and the program cache

ForwardPass::Locations ForwardPass::locationsOf(const gl::Program& p) {
  Locations loc{};
  loc.world = p.uniformLocation("uWorld");
  loc.normalMatrix = p.uniformLocation("uNormalMatrix");
  loc.viewProj = p.uniformLocation("uViewProj");
  loc.clipPlane = p.uniformLocation("uClipPlane");
  loc.eye = p.uniformLocation("uEye");
  loc.lightCount = p.uniformLocation("uLightCount");
  loc.ambient = p.uniformLocation("uAmbient");
  loc.lightPosition = p.uniformLocation("uLightPosition[0]");
  loc.lightDirection = p.uniformLocation("uLightDirection[0]");
  loc.lightRadiance = p.uniformLocation("uLightRadiance[0]");
  loc.lightCone = p.uniformLocation("uLightCone[0]");
  loc.baseColorFactor = p.uniformLocation("uBaseColorFactor");
  loc.baseColorTexCoord = p.uniformLocation("uBaseColorTexCoord");
  loc.baseColorUvTransform = p.uniformLocation("uBaseColorUvTransform");
  loc.emissive = p.uniformLocation("uEmissive");
  loc.emissiveTexCoord = p.uniformLocation("uEmissiveTexCoord");
  loc.emissiveUvTransform = p.uniformLocation("uEmissiveUvTransform");
  loc.doubleSided = p.uniformLocation("uDoubleSided");
  loc.reflectivity = p.uniformLocation("uReflectivity");
  loc.tint = p.uniformLocation("uTint");
  loc.reflectionTexel = p.uniformLocation("uReflectionTexel");
  loc.reflectionOffset = p.uniformLocation("uReflectionOffset");
  loc.sphereWindow = p.uniformLocation("uSphereWindow");
  loc.sphereViewProj = p.uniformLocation("uSphereViewProj");
  loc.envCentre = p.uniformLocation("uEnvCentre");
  loc.envBoxMin = p.uniformLocation("uEnvBoxMin");
  loc.envBoxMax = p.uniformLocation("uEnvBoxMax");
  loc.distanceOutput = p.uniformLocation("uDistanceOutput");
  loc.envLod = p.uniformLocation("uEnvLod");
  loc.view = p.uniformLocation("uView");
  loc.paraboloidExtent = p.uniformLocation("uParaboloidExtent");
  loc.tessNear = p.uniformLocation("uTessNear");
  loc.tessCosWidest = p.uniformLocation("uTessCosWidest");
  loc.tessTexelsPerUnit = p.uniformLocation("uTessTexelsPerUnit");
  loc.ballScale = p.uniformLocation("uBallScale");
  loc.traceTopNodes = p.uniformLocation("uTraceTopNodes");
  loc.traceDepth = p.uniformLocation("uTraceDepth");
  loc.traceLevel = p.uniformLocation("uTraceLevel");
  loc.traceBackground = p.uniformLocation("uTraceBackground");
  loc.traceSceneRadius = p.uniformLocation("uTraceSceneRadius");
  loc.traceSamples = p.uniformLocation("uTraceSamples");
  loc.traceRoughness = p.uniformLocation("uTraceRoughness");
  loc.traceInstance = p.uniformLocation("uTraceInstance");
  loc.traceFirstTriangle = p.uniformLocation("uTraceFirstTriangle");
  loc.traceCone = p.uniformLocation("uTraceCone");
  loc.traceConeWidth = p.uniformLocation("uTraceConeWidth");
  return loc;
}

Result<ForwardPass> ForwardPass::create(Output output) {
  ForwardPass pass;
  pass.mOutput = output;
  gl::SamplerDesc mapSampler;  // linear, clamped: a scaled lookup never wraps around the map
  mapSampler.wrapS = gl::WrapMode::ClampToEdge;
  mapSampler.wrapT = gl::WrapMode::ClampToEdge;
  pass.mMapSampler = gl::Sampler::create(mapSampler, "reflection map sampler");
  gl::SamplerDesc mipSampler = mapSampler;
  mipSampler.mipmap = gl::MipmapMode::Linear;
  pass.mMipSampler = gl::Sampler::create(mipSampler, "prefiltered map sampler");
  gl::SamplerDesc nearestSampler = mapSampler;
  nearestSampler.minFilter = gl::Filter::Nearest;
  nearestSampler.magFilter = gl::Filter::Nearest;
  pass.mNearestSampler = gl::Sampler::create(nearestSampler, "environment search sampler");
  Result<gl::CubeTexture> black = gl::CubeTexture::create(1, gl::TextureFormat::RGBA16F, "black cube");
  if (!black) return black.error();
  pass.mBlackCube = std::move(black).value();
  const float zero[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  pass.mBlackCube.clear(zero);
  return pass;
}

ForwardPass::VariantProgram* ForwardPass::programFor(const ForwardVariant& variant) {
  SPECULA_CHECK(!variant.compose || mOutput == Output::Compose);
  const std::uint64_t key = variant.key();
  if (auto found = mPrograms.find(key); found != mPrograms.end()) return found->second.get();

  const auto start = std::chrono::steady_clock::now();
  const std::span<const gl::ShaderFile> files = renderShaderFiles();
  std::string defines = variant.defines() + "#define PARABOLOID_BORDER " +
                        std::to_string(kParaboloidBorder) + ".0\n";
  const std::string name = "forward (" + variant.name() + ")";
  std::vector<gl::ShaderFileStage> stages = {
      {gl::ShaderStage::Vertex, "forward.vert.glsl", defines},
      {gl::ShaderStage::Fragment, "forward.frag.glsl", defines}};
  if (variant.paraboloid || variant.ball) {
    const std::string segment = "#define TOLERANCE " + std::to_string(kParaboloidTolerance) +
                                "\n#define COS_FINITE " + std::to_string(kParaboloidCosFinite) +
                                "\n";
    stages.push_back({gl::ShaderStage::TessControl, "forward.tesc.glsl", defines + segment});
    stages.push_back({gl::ShaderStage::TessEvaluation, "forward.tese.glsl", defines});
  }
  if (variant.ball) {
    stages.push_back({gl::ShaderStage::Geometry, "forward.geom.glsl",
                      defines + "#define DROP_TEXELS " + std::to_string(kBallDropTexels) + "\n"});
  }
  Result<gl::Program> program = gl::Program::build(name, files, stages);
  mCounts.compileMs += millisecondsSince(start);
  if (!program) {
    if (mError) mError = program.error();
    return nullptr;
  }
  auto entry = std::make_unique<VariantProgram>();
  entry->program = std::move(program).value();
  entry->loc = locationsOf(entry->program);
  entry->variantLights = variant.lights && variant.lightLayout != 0;
  ++mCounts.programsCompiled;
  return mPrograms.emplace(key, std::move(entry)).first->second.get();
}

Status ForwardPass::warm(const ForwardVariant& variant) {
  if (programFor(variant) != nullptr) return Ok{};
  return takeError();
}

Status ForwardPass::takeError() {
  Status error = std::move(mError);
  mError = Ok{};
  return error;
}

// ---------------------------------------------------------------------------------------------
// ForwardPass: passes

void ForwardPass::draw(const GpuScene& gpu, const Scene& scene, const PassView& view) {
  begin(gpu, scene, view);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) drawObject(gpu, scene, i);
}

void ForwardPass::begin(const GpuScene& gpu, const Scene& scene, const PassView& view,
                        const PassState& passState) {
  SPECULA_CHECK(mOutput == Output::Compose || !passState.composeReflection);
  SPECULA_CHECK(!(view.paraboloid && view.ball));
  mParaboloid = view.paraboloid.has_value();
  mBall = view.ball.has_value();
  mView = view;
  mLightCount = gpu.lightCount();
  mLights = &gpu.lights();
  mLightLayout = lightLayoutOf(gpu.lights());
  mAmbient = scene.ambient;
  mBackground = scene.background;
  ++mPassSerial;
  mBound = nullptr;

  gl::bindVertexArray(gpu.vertexArray());
  gl::bindStorageBuffer(kLightBufferBinding, gpu.lightBuffer());
  // A texture is always bound to the map units, so the samplers are complete even when unused.
  gl::bindTexture(kReflectionUnit, gpu.whiteTexture());
  gl::bindSampler(kReflectionUnit, mMapSampler);
  gl::bindCubeTexture(kCubeUnit, mBlackCube);  // filters with its own (clamped) parameters
  gl::bindTexture(kParaboloidUnit, gpu.whiteTexture());
  gl::bindSampler(kParaboloidUnit, mMapSampler);
  gl::bindCubeTexture(kEnvNearestUnit, mBlackCube);
  gl::bindTexture(kEnvNearestUnit, gpu.whiteTexture());
  gl::bindSampler(kEnvNearestUnit, mNearestSampler);

  gl::PipelineState state;  // reversed-Z depth test (Greater), zero-to-one clip space
  state.clipDistance0 = view.clipPlane.has_value();
  state.clipDistance1 = mParaboloid || mBall;  // the other hemisphere, the ball's rim cone
  state.scissorTest = passState.scissor;
  state.stencil = passState.stencil;
  state.colorWrite = passState.colorWrite;
  state.depthWrite = passState.depthWrite;
  state.depthFunc = passState.depthFunc;
  state.blendAddScaledDestination = passState.composeReflection;
  gl::applyPipelineState(state);
  mApplied = state;
  mMirrored = view.mirrored;
  mBegun = true;
  mLodBudget = mLod.enabled ? lodPixelBudget(mLod.pixels, view.level) : 0.0f;
  if (mLodBudget > 0.0f) gl::currentViewportSize(mGridWidth, mGridHeight);
}

void ForwardPass::usePassProgram(VariantProgram& program) {
  if (mBound != &program) {
    gl::useProgram(program.program);
    mBound = &program;
  }
  if (program.passSerial == mPassSerial) return;
  // The pass's uniforms, once per program and pass.
  program.passSerial = mPassSerial;
  const gl::Program& p = program.program;
  const Locations& loc = program.loc;
  p.set(loc.viewProj, mView.projection * mView.viewMatrix);
  if (mView.paraboloid) {
    p.set(loc.view, mView.viewMatrix);
    p.set(loc.paraboloidExtent, mView.paraboloid->extent);
    p.set(loc.tessNear, mView.paraboloid->znear);
    p.set(loc.tessCosWidest, mView.paraboloid->cosWidest);
    p.set(loc.tessTexelsPerUnit, mView.paraboloid->texelsPerUv);
  } else if (mView.ball) {
    p.set(loc.view, mView.viewMatrix);
    p.set(loc.ballScale, mView.ball->scale);
    p.set(loc.tessNear, mView.ball->znear);
    p.set(loc.tessCosWidest, mView.ball->cosWidest);
    p.set(loc.tessTexelsPerUnit, mView.ball->texelsPerUnit);
  }
  p.set(loc.clipPlane, mView.clipPlane.value_or(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  p.set(loc.eye, mView.eye);
  p.set(loc.lightCount, mLightCount);
  // The lights as uniform arrays (LIGHT_KINDS); the compiler drops an array the kinds never
  // read (a directional light's position), so each is set on its own.
  if (program.variantLights) {
    std::vector<glm::vec4> column(mLights->size());
    const auto setColumn = [&](int location, glm::vec4 GpuLight::*member) {
      for (std::size_t i = 0; i < column.size(); ++i) column[i] = (*mLights)[i].*member;
      p.set(location, std::span<const glm::vec4>(column));
    };
    setColumn(loc.lightPosition, &GpuLight::position);
    setColumn(loc.lightDirection, &GpuLight::direction);
    setColumn(loc.lightRadiance, &GpuLight::radiance);
    setColumn(loc.lightCone, &GpuLight::cone);
  }
  p.set(loc.ambient, mAmbient);
  if (mDistanceRadius) p.set(loc.distanceOutput, glm::vec4(mView.eye, *mDistanceRadius));
}

std::size_t ForwardPass::lodLevelOf(const GpuMeshRange& range, const Object& object) const {
  if (!(mLodBudget > 0.0f) || range.levels.size() < 2) return 0;
  // A planar mirror's map is traced from its full triangles and looked up texel for pixel.
  if (object.reflector == ReflectorClass::Planar) return 0;
  const float scale = maxScale(object.world);
  const glm::vec3 centre = glm::vec3(object.world * glm::vec4(range.centre, 1.0f));
  const float pixelsPerUnit =
      pixelsPerWorldUnit(mView, mGridWidth, mGridHeight, centre, range.radius * scale);
  return selectLodLevel(range.levels, pixelsPerUnit * scale, mLodBudget);
}

void ForwardPass::setEnvLookup(const VariantProgram& program, const EnvLookup& env) const {
  const gl::Program& p = program.program;
  p.set(program.loc.envCentre, glm::vec4(env.centre, env.radius));
  p.set(program.loc.envBoxMin, env.box.min);
  p.set(program.loc.envBoxMax, env.box.max);
  p.set(program.loc.envLod, env.lod);
}

// The lookup a reflection input can serve: None when its map is missing.
static ReflectionLookup usableLookup(const ReflectionInput& reflection) {
  switch (reflection.lookup) {
    case ReflectionLookup::None: return ReflectionLookup::None;
    case ReflectionLookup::CubeMap:
      return reflection.cube != nullptr ? ReflectionLookup::CubeMap : ReflectionLookup::None;
    case ReflectionLookup::Traced:
      return reflection.traced != nullptr && reflection.traced->ready() ? ReflectionLookup::Traced
                                                                        : ReflectionLookup::None;
    default:
      return reflection.map != nullptr ? reflection.lookup : ReflectionLookup::None;
  }
}

void ForwardPass::setTraceUniforms(const VariantProgram& program,
                                   const ReflectionInput& reflection, const Object& object,
                                   std::size_t index, std::size_t lodLevel) const {
  const gl::Program& p = program.program;
  const Locations& loc = program.loc;
  const TracedReflections& traced = *reflection.traced;
  traced.bind();
  p.set(loc.traceTopNodes, static_cast<int>(traced.topNodes()));
  p.set(loc.traceDepth, reflection.traceDepth);
  p.set(loc.traceLevel, reflection.traceLevel);
  p.set(loc.traceBackground, mBackground);
  p.set(loc.traceSceneRadius, traced.sceneRadius());
  p.set(loc.traceSamples, traced.samples());
  p.set(loc.traceRoughness, object.roughness);
  p.set(loc.traceInstance, traced.instanceOf(static_cast<int>(index)));
  // gl_PrimitiveID numbers the full mesh's triangles only.
  p.set(loc.traceFirstTriangle,
        lodLevel == 0 ? static_cast<int>(traced.firstTriangleOf(object.mesh)) : -1);
  // The view's forward axis in world space (a mirrored view's is mirrored with it).
  const glm::vec3 forward = -glm::normalize(glm::vec3(glm::inverse(mView.viewMatrix)[2]));
  p.set(loc.traceCone, glm::vec4(forward, mTraceSpread));
  p.set(loc.traceConeWidth, mTraceWidth);
}

void ForwardPass::setReflectionUniforms(const VariantProgram& program,
                                        const ReflectionInput& reflection, const Object& object,
                                        std::size_t index, std::size_t lodLevel) {
  const gl::Program& p = program.program;
  switch (usableLookup(reflection)) {
    case ReflectionLookup::None: break;
    case ReflectionLookup::Traced:
      setTraceUniforms(program, reflection, object, index, lodLevel);
      break;
    case ReflectionLookup::CubeMap:
      gl::bindCubeTexture(kCubeUnit, *reflection.cube);
      gl::bindCubeTexture(kEnvNearestUnit, *reflection.cube);
      setEnvLookup(program, reflection.env);
      break;
    case ReflectionLookup::SphereMap:
    case ReflectionLookup::SphereBall:
      gl::bindTexture(kReflectionUnit, *reflection.map);
      p.set(program.loc.sphereViewProj, reflection.sphereViewProj);
      p.set(program.loc.sphereWindow, reflection.sphereWindow);
      break;
    case ReflectionLookup::Paraboloid:
      gl::bindTexture(kParaboloidUnit, *reflection.map);
      gl::bindSampler(kParaboloidUnit, reflection.map->levels() > 1 ? mMipSampler : mMapSampler);
      gl::bindTexture(kEnvNearestUnit, *reflection.map);
      setEnvLookup(program, reflection.env);
      break;
    case ReflectionLookup::TexelFetch:
    case ReflectionLookup::Scaled:
      gl::bindTexture(kReflectionUnit, *reflection.map);
      p.set(program.loc.reflectionTexel,
            reflection.mapScale /
                glm::vec2(static_cast<float>(std::max(1, reflection.targetSize.x)),
                          static_cast<float>(std::max(1, reflection.targetSize.y))));
      p.set(program.loc.reflectionOffset, reflection.mapOffset);
      break;
  }
}

bool ForwardPass::drawObject(const GpuScene& gpu, const Scene& scene, std::size_t index,
                             const ReflectionInput& reflection) {
  SPECULA_CHECK(mBegun && index < scene.objects.size());
  const Object& object = scene.objects[index];
  const glm::mat3 linear(object.world);
  const float determinant = glm::determinant(linear);
  if (determinant == 0.0f || !std::isfinite(determinant)) return false;  // degenerate: invisible
  const Mesh& mesh = scene.meshes[static_cast<std::size_t>(object.mesh)];
  const Material& material = scene.materialOf(mesh);

  ForwardVariant variant = forwardVariantOf(
      scene, object, usableLookup(reflection), reflection.env.correction, mLightCount,
      mDistanceRadius.has_value() && mOutput == Output::Radiance, mOutput == Output::Compose,
      mParaboloid, mBall);
  if (variant.lights) variant.lightLayout = mLightLayout;
  if (variant.lookup == ReflectionLookup::Traced) {
    variant.traceGlossy = reflection.traced->glossy();
    variant.traceCones = reflection.traced->cones();
  }
  VariantProgram* program = programFor(variant);
  if (program == nullptr) return false;
  usePassProgram(*program);
  const gl::Program& p = program->program;
  const Locations& loc = program->loc;

  // glTF: a negative determinant flips the winding of the front face; so does a mirror view.
  gl::PipelineState state = mApplied;
  const bool flipped = (determinant < 0.0f) != mMirrored;
  state.frontFace = flipped ? gl::FrontFace::Clockwise : gl::FrontFace::CounterClockwise;
  state.cull = material.doubleSided ? gl::CullMode::None : gl::CullMode::Back;
  if (!(state == mApplied)) {  // only winding and culling change between objects
    gl::applyPipelineState(state);
    mApplied = state;
  }

  p.set(loc.world, object.world);
  p.set(loc.normalMatrix, glm::transpose(glm::inverse(linear)));
  p.set(loc.baseColorFactor, material.baseColorFactor);
  p.set(loc.emissive, material.emissiveFactor * material.emissiveStrength);
  p.set(loc.doubleSided, material.doubleSided ? 1 : 0);
  p.set(loc.reflectivity, object.reflectivity);
  p.set(loc.tint, object.tint);
  if (variant.baseColorTexture) {
    const TextureRef& base = material.baseColorTexture;
    p.set(loc.baseColorTexCoord, texCoordOf(base));
    p.set(loc.baseColorUvTransform, base.transform.matrix());
    gl::bindTexture(kBaseColorUnit, gpu.image(base.image));
    gl::bindSampler(kBaseColorUnit, gpu.sampler(base));
  }
  if (variant.emissiveTexture) {
    const TextureRef& emissive = material.emissiveTexture;
    p.set(loc.emissiveTexCoord, texCoordOf(emissive));
    p.set(loc.emissiveUvTransform, emissive.transform.matrix());
    gl::bindTexture(kEmissiveUnit, gpu.image(emissive.image));
    gl::bindSampler(kEmissiveUnit, gpu.sampler(emissive));
  }
  const GpuMeshRange& range = gpu.mesh(object.mesh);
  const std::size_t level = lodLevelOf(range, object);
  if (variant.lookup != ReflectionLookup::None)
    setReflectionUniforms(*program, reflection, object, index, level);
  const int indexCount = level == 0 ? range.indexCount
                                    : static_cast<int>(range.levels[level].indexCount);
  const std::size_t firstIndex = level == 0 ? range.firstIndex : range.levels[level].firstIndex;
  if (mParaboloid || mBall) {
    gl::drawTrianglePatches(indexCount, firstIndex, range.baseVertex);
  } else {
    gl::drawTriangles(indexCount, firstIndex, range.baseVertex);
  }
  mCounts.triangles += indexCount / 3;
  mCounts.fullTriangles += range.indexCount / 3;
  ++mCounts.objects;
  if (level > 0) ++mCounts.reducedObjects;
  return true;
}

}  // namespace specula
