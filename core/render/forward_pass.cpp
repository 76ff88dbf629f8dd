// The forward shader and the pass that draws a scene with it (see forward_pass.h). The GLSL
// below is the executable form of core/SHADING.md: change both together.
//
// Sections: vertex shader · fragment shader · ForwardPass.
#include "core/render/forward_pass.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/base/check.h"

#include "core/gl/pipeline.h"

namespace specula {
namespace {

// ---------------------------------------------------------------------------------------------
// Vertex shader: world position, world normal, uvs and colour; gl_ClipDistance[0] for mirror
// views (ignored while GL_CLIP_DISTANCE0 is disabled).
constexpr const char* kVertexShader = R"glsl(
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv0;
layout(location = 3) in vec2 aUv1;
layout(location = 4) in vec4 aColor;

uniform mat4 uWorld;         // local -> world
uniform mat3 uNormalMatrix;  // inverse-transpose of mat3(uWorld)
uniform mat4 uViewProj;      // world -> clip (reversed Z)
uniform vec4 uClipPlane;     // world-space plane; keeps dot(uClipPlane, vec4(x, 1)) >= 0

out gl_PerVertex {
  vec4 gl_Position;
  float gl_ClipDistance[1];
};
out vec3 vWorldPosition;
out vec3 vWorldNormal;
out vec2 vUv0;
out vec2 vUv1;
out vec4 vColor;

void main() {
  vec4 world = uWorld * vec4(aPosition, 1.0);
  vWorldPosition = world.xyz;
  vWorldNormal = uNormalMatrix * aNormal;
  vUv0 = aUv0;
  vUv1 = aUv1;
  vColor = aColor;
  gl_Position = uViewProj * world;
  gl_ClipDistance[0] = dot(uClipPlane, world);
}
)glsl";

// ---------------------------------------------------------------------------------------------
// Fragment shader: L = E + (1 - r) * A * D + r * tint * A * R (core/SHADING.md).
// COMPOSE (the stencil reflections' variant) writes the base shading and, as a second output
// for dual-source blending, the factor r * tint * A that multiplies the R already in the
// framebuffer; otherwise R comes from the reflection map as uReflection says.
constexpr const char* kFragmentShader = R"glsl(
const float PI = 3.14159265358979;

struct GpuLight {
  vec4 position;   // xyz world position; w: 0 directional, 1 point, 2 spot
  vec4 direction;  // xyz unit travel direction; w: range (0 = infinite)
  vec4 radiance;   // rgb colour * intensity
  vec4 cone;       // x cos(outer); y max(1e-4, cos(inner) - cos(outer))
};
layout(std430, binding = 0) readonly buffer Lights { GpuLight lights[]; };
uniform int uLightCount;
uniform vec3 uAmbient;
uniform vec3 uEye;

uniform vec4 uBaseColorFactor;
uniform bool uHasBaseColorTexture;
uniform int uBaseColorTexCoord;
uniform mat3 uBaseColorUvTransform;
layout(binding = 0) uniform sampler2D uBaseColorTexture;

uniform vec3 uEmissive;  // emissiveFactor * emissiveStrength
uniform bool uHasEmissiveTexture;
uniform int uEmissiveTexCoord;
uniform mat3 uEmissiveUvTransform;
layout(binding = 1) uniform sampler2D uEmissiveTexture;

uniform bool uUnlit;
uniform bool uDoubleSided;
// R: 0 = none (R = 0); 1 = texelFetch of the map at this fragment's pixel (the map shares the
// target's pixel grid: texel for pixel); 2 = bilinear lookup at the pixel centre, normalised by
// uReflectionTexel = 1 / target size (a map smaller than the target).
uniform int uReflection;
uniform vec2 uReflectionTexel;
layout(binding = 2) uniform sampler2D uReflectionMap;
// 3 = the curved reflector's cube map in the mirror direction (core/SHADING.md: curved
// reflectors mirror about the shading normal).
layout(binding = 3) uniform samplerCube uReflectionCube;
// 4 = the view-dependent sphere map (a wide perspective render from the reflector's centre
// towards the eye): the mirror direction's clip position under uSphereViewProj, clamped to the
// map (directions behind it or outside it take the nearest border texel).
uniform mat4 uSphereViewProj;
uniform float uReflectivity;  // r = Object::reflectivity
uniform vec3 uTint;           // Object::tint

in vec3 vWorldPosition;
in vec3 vWorldNormal;
in vec2 vUv0;
in vec2 vUv1;
in vec4 vColor;
#ifdef COMPOSE
layout(location = 0, index = 0) out vec4 outColor;
layout(location = 0, index = 1) out vec4 outFactor;
#else
layout(location = 0) out vec4 outColor;
#endif

vec2 textureUv(int texCoord, mat3 transform) {
  vec2 uv = texCoord == 1 ? vUv1 : vUv0;
  return (transform * vec3(uv, 1.0)).xy;
}

// D: ambient plus the cosine-weighted irradiance / pi of every light (no shadows).
vec3 diffuseLighting(vec3 x, vec3 n) {
  vec3 d = uAmbient;
  for (int i = 0; i < uLightCount; ++i) {
    GpuLight light = lights[i];
    vec3 l;
    float att = 1.0;
    if (light.position.w == 0.0) {
      l = -light.direction.xyz;
    } else {
      vec3 toLight = light.position.xyz - x;
      float d2 = dot(toLight, toLight);
      if (d2 <= 0.0) continue;  // x at the light: no defined direction
      float dist = sqrt(d2);
      l = toLight / dist;
      att = 1.0 / max(d2, 1e-8);
      float range = light.direction.w;
      if (range > 0.0) {
        float q = dist / range;
        float window = clamp(1.0 - q * q * q * q, 0.0, 1.0);
        att *= window * window;
      }
      if (light.position.w == 2.0) {
        float t = clamp((dot(light.direction.xyz, -l) - light.cone.x) / light.cone.y, 0.0, 1.0);
        att *= t * t;
      }
    }
    d += light.radiance.rgb * att * max(0.0, dot(n, l)) / PI;
  }
  return d;
}

// ---- Environment lookups of curved reflectors (core/SHADING.md "Corrected environment
// lookups"). envFetch is the one place that reads the map for a direction from its centre.
uniform int uEnvCorrection;  // 0 off (the mirror direction), 1 distance impostor, 2 proxy box
uniform vec4 uEnvCentre;     // xyz: the map's centre (world); w: its reflector's bounding radius
uniform vec3 uEnvBoxMin;     // the proxy box (world), for 2
uniform vec3 uEnvBoxMax;
// Face rendering: w > 0 writes alpha = w / |x - xyz|, the relative inverse distance that
// distance impostors store (0 = the background, infinitely far); w = 0 writes alpha 1.
uniform vec4 uDistanceOutput;

// The alpha written for a surface point x (clamped: fp16 maps, and nothing nearer than the
// faces' near plane at 1/100 radius is drawn anyway).
float outputAlpha(vec3 x) {
  if (!(uDistanceOutput.w > 0.0)) return 1.0;
  return min(uDistanceOutput.w / max(length(x - uDistanceOutput.xyz), 1e-30), 1e4);
}

// The map's texel for a direction from its centre: rgb radiance, a = radius / distance.
vec4 envFetch(vec3 dirFromCentre) { return texture(uReflectionCube, dirFromCentre); }

// Distance impostors (Szirmay-Kalos et al. 2005). The mirror ray is p(t) = xr + t r, xr the
// shaded point relative to the centre in units of the radius. Its points are parametrised by
// s in [0, 1] with t = L s / (1 - s), L = |xr|: then 1 / |p| falls linearly in s along a radial
// ray, so the gap g(s) = 1 / |p| - stored(p / |p|) is nearly linear and the secant converges
// fast. g > 0 in front of the stored surface, g < 0 behind it; s = 1 is the direction r at
// infinity, where g = -stored(r). Returns the direction from the centre to the hit.
const int ENV_LINEAR_STEPS = 12;
const int ENV_SECANT_STEPS = 8;

float envGap(vec3 xr, vec3 r, float l, float s, out vec3 dir) {
  if (s >= 1.0) {
    dir = r;
    return -envFetch(r).a;
  }
  vec3 p = xr + r * (l * s / (1.0 - s));
  float len = length(p);
  if (len < 1e-6) {  // through the centre: no direction of its own, and nothing is that close
    dir = r;
    return 1.0;
  }
  dir = p / len;
  return 1.0 / len - envFetch(dir).a;
}

vec3 distanceCorrectedDirection(vec3 x, vec3 r) {
  float radius = max(uEnvCentre.w, 1e-30);
  vec3 xr = (x - uEnvCentre.xyz) / radius;
  float l = length(xr);
  if (!(l > 1e-4)) return r;  // at the centre the map is exact
  vec3 dir0 = xr / l;
  float g0 = 1.0 / l - envFetch(dir0).a;
  if (!(g0 > 0.0)) return dir0;  // x itself is at or behind the stored surface: the hit is x
  // Linear search for the first sample behind the stored surface...
  float a = 0.0, ga = g0, b = 1.0, gb = 0.0;
  vec3 dir = r;
  bool found = false;
  for (int i = 1; i <= ENV_LINEAR_STEPS && !found; ++i) {
    float s = float(i) / float(ENV_LINEAR_STEPS);
    float g = envGap(xr, r, l, s, dir);
    if (g < 0.0) {
      b = s;
      gb = g;
      found = true;
    } else {
      a = s;
      ga = g;
    }
  }
  if (!found) return r;  // nothing stored along the ray (the background): at infinity
  // ...then false position (Illinois) on the bracket a (in front) .. b (behind).
  int side = 0;
  for (int k = 0; k < ENV_SECANT_STEPS; ++k) {
    float s = (ga * b - gb * a) / (ga - gb);  // ga > 0 > gb: a finite point inside [a, b]
    float g = envGap(xr, r, l, s, dir);
    if (g < 0.0) {
      b = s;
      gb = g;
      if (side == -1) ga *= 0.5;
      side = -1;
    } else {
      a = s;
      ga = g;
      if (side == 1) gb *= 0.5;
      side = 1;
    }
  }
  envGap(xr, r, l, (ga * b - gb * a) / (ga - gb), dir);
  return dir;
}

// Box projection: where the ray leaves the proxy box, seen from the centre. A ray that
// leaves it behind x (x outside the box, looking away) keeps its own direction.
vec3 boxCorrectedDirection(vec3 x, vec3 r) {
  float tExit = 3.4e38;
  for (int i = 0; i < 3; ++i) {
    if (abs(r[i]) < 1e-12) continue;  // parallel to this slab: it never leaves through it
    float t1 = (uEnvBoxMin[i] - x[i]) / r[i];
    float t2 = (uEnvBoxMax[i] - x[i]) / r[i];
    tExit = min(tExit, max(t1, t2));
  }
  if (!(tExit > 0.0) || tExit >= 3.4e38) return r;
  vec3 d = x + tExit * r - uEnvCentre.xyz;
  float len = length(d);
  return len > 1e-6 * max(uEnvCentre.w, 1e-30) ? d / len : r;
}

vec3 envDirection(vec3 x, vec3 r) {
  if (uEnvCorrection == 1) return distanceCorrectedDirection(x, r);
  if (uEnvCorrection == 2) return boxCorrectedDirection(x, r);
  return r;
}

// R: radiance arriving along the mirror direction, from the reflection map of this recursion
// level. At the recursion limit it is 0, so a perfect mirror shows black there.
vec3 sphereMapRadiance(vec3 direction) {
  vec4 clip = uSphereViewProj * vec4(direction, 0.0);
  float extent = max(abs(clip.x), abs(clip.y));
  // In front of the map's eye: the perspective divide; beside or behind it: the border texel
  // in the direction's image-plane direction.
  vec2 ndc = clip.w > 1e-6 * extent ? clip.xy / clip.w : clip.xy / max(extent, 1e-30);
  vec2 uv = clamp(0.5 * ndc + 0.5, 0.0, 1.0);
  return texture(uReflectionMap, uv).rgb;
}

vec3 reflectedRadiance(vec3 x, vec3 n) {
  if (uReflection == 4) return sphereMapRadiance(reflect(normalize(x - uEye), n));
  if (uReflection == 3) return envFetch(envDirection(x, reflect(normalize(x - uEye), n))).rgb;
  if (uReflection == 1) return texelFetch(uReflectionMap, ivec2(gl_FragCoord.xy), 0).rgb;
  if (uReflection == 2) return texture(uReflectionMap, gl_FragCoord.xy * uReflectionTexel).rgb;
  return vec3(0.0);
}

void main() {
  vec4 a = uBaseColorFactor * vColor;
  if (uHasBaseColorTexture) {
    a *= texture(uBaseColorTexture, textureUv(uBaseColorTexCoord, uBaseColorUvTransform));
  }
  if (uUnlit) {
    outColor = vec4(a.rgb, outputAlpha(vWorldPosition));
#ifdef COMPOSE
    outFactor = vec4(0.0);
#endif
    return;
  }
  vec3 e = uEmissive;
  if (uHasEmissiveTexture) {
    e *= texture(uEmissiveTexture, textureUv(uEmissiveTexCoord, uEmissiveUvTransform)).rgb;
  }
  vec3 n = normalize(vWorldNormal);
  if (uDoubleSided && !gl_FrontFacing) n = -n;
  vec3 x = vWorldPosition;
  vec3 base = e + (1.0 - uReflectivity) * a.rgb * diffuseLighting(x, n);
#ifdef COMPOSE
  outColor = vec4(base, 1.0);
  outFactor = vec4(uReflectivity * uTint * a.rgb, 0.0);
#else
  outColor = vec4(base + uReflectivity * uTint * a.rgb * reflectedRadiance(x, n), outputAlpha(x));
#endif
}
)glsl";

// Texture unit of each material texture and of the reflection map (the layout(binding) above).
constexpr int kBaseColorUnit = 0;
constexpr int kEmissiveUnit = 1;
constexpr int kReflectionUnit = 2;
constexpr int kCubeUnit = 3;

int texCoordOf(const TextureRef& ref) {
  return ref.transform.texCoord >= 0 ? ref.transform.texCoord : ref.texCoord;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// ForwardPass

Result<ForwardPass> ForwardPass::create(Output output) {
  const std::string header = output == Output::Compose ? "#version 450 core\n#define COMPOSE 1\n"
                                                       : "#version 450 core\n";
  const std::string vertex = header + kVertexShader;
  const std::string fragment = header + kFragmentShader;
  const std::string name = output == Output::Compose ? "forward compose" : "forward";
  Result<gl::Program> program =
      gl::Program::build(name, {{gl::ShaderStage::Vertex, vertex, name + ".vert"},
                                {gl::ShaderStage::Fragment, fragment, name + ".frag"}});
  if (!program) return program.error();
  ForwardPass pass;
  pass.mOutput = output;
  pass.mProgram = std::move(program).value();
  const gl::Program& p = pass.mProgram;
  Locations& loc = pass.mLoc;
  loc.world = p.uniformLocation("uWorld");
  loc.normalMatrix = p.uniformLocation("uNormalMatrix");
  loc.viewProj = p.uniformLocation("uViewProj");
  loc.clipPlane = p.uniformLocation("uClipPlane");
  loc.eye = p.uniformLocation("uEye");
  loc.lightCount = p.uniformLocation("uLightCount");
  loc.ambient = p.uniformLocation("uAmbient");
  loc.baseColorFactor = p.uniformLocation("uBaseColorFactor");
  loc.hasBaseColorTexture = p.uniformLocation("uHasBaseColorTexture");
  loc.baseColorTexCoord = p.uniformLocation("uBaseColorTexCoord");
  loc.baseColorUvTransform = p.uniformLocation("uBaseColorUvTransform");
  loc.emissive = p.uniformLocation("uEmissive");
  loc.hasEmissiveTexture = p.uniformLocation("uHasEmissiveTexture");
  loc.emissiveTexCoord = p.uniformLocation("uEmissiveTexCoord");
  loc.emissiveUvTransform = p.uniformLocation("uEmissiveUvTransform");
  loc.unlit = p.uniformLocation("uUnlit");
  loc.doubleSided = p.uniformLocation("uDoubleSided");
  loc.reflectivity = p.uniformLocation("uReflectivity");
  loc.tint = p.uniformLocation("uTint");
  loc.reflection = p.uniformLocation("uReflection");
  loc.reflectionTexel = p.uniformLocation("uReflectionTexel");
  loc.sphereViewProj = p.uniformLocation("uSphereViewProj");
  loc.envCorrection = p.uniformLocation("uEnvCorrection");
  loc.envCentre = p.uniformLocation("uEnvCentre");
  loc.envBoxMin = p.uniformLocation("uEnvBoxMin");
  loc.envBoxMax = p.uniformLocation("uEnvBoxMax");
  loc.distanceOutput = p.uniformLocation("uDistanceOutput");
  gl::SamplerDesc mapSampler;  // linear, clamped: a scaled lookup never wraps around the map
  mapSampler.wrapS = gl::WrapMode::ClampToEdge;
  mapSampler.wrapT = gl::WrapMode::ClampToEdge;
  pass.mMapSampler = gl::Sampler::create(mapSampler, "reflection map sampler");
  Result<gl::CubeTexture> black = gl::CubeTexture::create(1, gl::TextureFormat::RGBA16F, "black cube");
  if (!black) return black.error();
  pass.mBlackCube = std::move(black).value();
  const float zero[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  pass.mBlackCube.clear(zero);
  return pass;
}

void ForwardPass::draw(const GpuScene& gpu, const Scene& scene, const PassView& view) {
  begin(gpu, scene, view);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) drawObject(gpu, scene, i);
}

void ForwardPass::begin(const GpuScene& gpu, const Scene& scene, const PassView& view,
                        const PassState& passState) {
  SPECULA_CHECK(mOutput == Output::Compose || !passState.composeReflection);
  const gl::Program& p = mProgram;
  p.set(mLoc.viewProj, view.projection * view.viewMatrix);
  p.set(mLoc.clipPlane, view.clipPlane.value_or(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  p.set(mLoc.eye, view.eye);
  p.set(mLoc.lightCount, gpu.lightCount());
  p.set(mLoc.ambient, scene.ambient);
  const bool distance = mDistanceOutput.has_value() && mOutput == Output::Radiance;
  p.set(mLoc.distanceOutput, distance ? glm::vec4(mDistanceOutput->centre, mDistanceOutput->radius)
                                      : glm::vec4(0.0f));

  gl::useProgram(p);
  gl::bindVertexArray(gpu.vertexArray());
  gl::bindStorageBuffer(kLightBufferBinding, gpu.lightBuffer());
  // A texture is always bound to the map unit, so the sampler is complete even when unused.
  gl::bindTexture(kReflectionUnit, gpu.whiteTexture());
  gl::bindSampler(kReflectionUnit, mMapSampler);
  gl::bindCubeTexture(kCubeUnit, mBlackCube);  // filters with its own (clamped) parameters

  gl::PipelineState state;  // reversed-Z depth test (Greater), zero-to-one clip space
  state.clipDistance0 = view.clipPlane.has_value();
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
}

void ForwardPass::setEnvLookup(const EnvLookup& env) const {
  const int correction = env.correction == EnvCorrection::Distance ? 1
                         : env.correction == EnvCorrection::Box    ? 2
                                                                   : 0;
  mProgram.set(mLoc.envCorrection, correction);
  mProgram.set(mLoc.envCentre, glm::vec4(env.centre, env.radius));
  mProgram.set(mLoc.envBoxMin, env.box.min);
  mProgram.set(mLoc.envBoxMax, env.box.max);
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
  const gl::Program& p = mProgram;

  // glTF: a negative determinant flips the winding of the front face; so does a mirror view.
  gl::PipelineState state = mApplied;
  const bool flipped = (determinant < 0.0f) != mMirrored;
  state.frontFace = flipped ? gl::FrontFace::Clockwise : gl::FrontFace::CounterClockwise;
  state.cull = material.doubleSided ? gl::CullMode::None : gl::CullMode::Back;
  if (!(state == mApplied)) {  // only winding and culling change between objects
    gl::applyPipelineState(state);
    mApplied = state;
  }

  p.set(mLoc.world, object.world);
  p.set(mLoc.normalMatrix, glm::transpose(glm::inverse(linear)));
  p.set(mLoc.baseColorFactor, material.baseColorFactor);
  p.set(mLoc.emissive, material.emissiveFactor * material.emissiveStrength);
  p.set(mLoc.unlit, material.unlit ? 1 : 0);
  p.set(mLoc.doubleSided, material.doubleSided ? 1 : 0);
  p.set(mLoc.reflectivity, object.reflectivity);
  p.set(mLoc.tint, object.tint);

  const TextureRef& base = material.baseColorTexture;
  p.set(mLoc.hasBaseColorTexture, base.valid() ? 1 : 0);
  p.set(mLoc.baseColorTexCoord, texCoordOf(base));
  p.set(mLoc.baseColorUvTransform, base.transform.matrix());
  gl::bindTexture(kBaseColorUnit, base.valid() ? gpu.image(base.image) : gpu.whiteTexture());
  gl::bindSampler(kBaseColorUnit, gpu.sampler(base.wrapS, base.wrapT));

  const TextureRef& emissive = material.emissiveTexture;
  p.set(mLoc.hasEmissiveTexture, emissive.valid() ? 1 : 0);
  p.set(mLoc.emissiveTexCoord, texCoordOf(emissive));
  p.set(mLoc.emissiveUvTransform, emissive.transform.matrix());
  gl::bindTexture(kEmissiveUnit, emissive.valid() ? gpu.image(emissive.image) : gpu.whiteTexture());
  gl::bindSampler(kEmissiveUnit, gpu.sampler(emissive.wrapS, emissive.wrapT));

  int lookup = 0;
  if (reflection.lookup == ReflectionLookup::CubeMap) {
    if (reflection.cube != nullptr) {
      lookup = 3;
      gl::bindCubeTexture(kCubeUnit, *reflection.cube);
      setEnvLookup(reflection.env);
    }
  } else if (reflection.lookup == ReflectionLookup::SphereMap) {
    if (reflection.map != nullptr) {
      lookup = 4;
      gl::bindTexture(kReflectionUnit, *reflection.map);
      p.set(mLoc.sphereViewProj, reflection.sphereViewProj);
    }
  } else if (reflection.map != nullptr && reflection.lookup != ReflectionLookup::None) {
    lookup = reflection.lookup == ReflectionLookup::TexelFetch ? 1 : 2;
    gl::bindTexture(kReflectionUnit, *reflection.map);
    p.set(mLoc.reflectionTexel, glm::vec2(1.0f / static_cast<float>(std::max(1, reflection.targetSize.x)),
                                          1.0f / static_cast<float>(std::max(1, reflection.targetSize.y))));
  }
  p.set(mLoc.reflection, lookup);

  const GpuMeshRange& range = gpu.mesh(object.mesh);
  gl::drawTriangles(range.indexCount, range.firstIndex, range.baseVertex);
  return true;
}

}  // namespace specula
