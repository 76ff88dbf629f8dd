// ForwardPass: draws the objects of a Scene with the shading of core/SHADING.md into the bound
// framebuffer, from one view: the main view and every planar reflection view (mirrored view
// matrix, oblique near plane or clip plane). R comes from a reflection map bound per object,
// or is 0. Depends on core/gl and core/scene.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>

#include <glm/glm.hpp>

#include "core/base/result.h"
#include "core/gl/cube_texture.h"
#include "core/gl/pipeline.h"
#include "core/gl/program.h"
#include "core/gl/texture.h"
#include "core/render/curved/ball_map.h"
#include "core/render/curved/paraboloid.h"
#include "core/render/frame/render_settings.h"
#include "core/render/passes/gpu_scene.h"
#include "core/scene/scene.h"

namespace specula {

// What one pass renders from.
struct PassView {
  glm::mat4 viewMatrix{1.0f};  // world -> view
  glm::mat4 projection{1.0f};  // view -> clip (core/render/frame/projection.h)
  glm::vec3 eye{0.0f};         // world-space eye position
  // World-space plane (a, b, c, d): only points with a*x + b*y + c*z + d >= 0 are drawn
  // (gl_ClipDistance[0]). Unset: no clipping.
  std::optional<glm::vec4> clipPlane;
  // True when viewMatrix mirrors (negative determinant, as in a planar reflection view): the
  // winding of every triangle flips on screen, so the front face does too.
  bool mirrored = false;
  // Set: a half of a dual-paraboloid map (core/render/curved/paraboloid.h) instead of `projection`:
  // the pass tessellates every triangle and projects it onto the paraboloid of viewMatrix's
  // -Z axis, clipping the other hemisphere. clipPlane still applies (mirror views use it as
  // their near plane: no oblique projection exists for a paraboloid).
  std::optional<ParaboloidProjection> paraboloid;
  // Set: a view-dependent ball sphere map (core/render/curved/ball_map.h) instead of `projection`,
  // tessellated like a paraboloid half, with a geometry stage that drops what is torn across
  // the disk's rim; clipPlane applies as there. Never together with `paraboloid`.
  std::optional<BallProjection> ball;
  // Recursion level of the view: 0 = the main view; L = a reflection seen in a level L-1 view
  // (a curved reflector's environment-map face counts as level 1). Level 0 always draws full
  // detail; deeper views may draw simplified meshes (ForwardPass::setLod).
  int level = 0;
};

// Level-of-detail choice of the reflection views (RenderSettings::lod, lodPixels;
// core/render/frame/lod_select.h): off by default, so a pass draws every mesh in full.
struct LodOptions {
  bool enabled = false;
  float pixels = 0.5f;  // the error budget at level 1, pixels of the view's grid
};

// Triangles a pass drew since ForwardPass::resetCounts(), and the programs it compiled.
struct DrawCounts {
  long long triangles = 0;      // drawn
  long long fullTriangles = 0;  // the same objects at full detail (triangles + those LOD saved)
  long long objects = 0;        // objects drawn
  long long reducedObjects = 0; // of them, drawn at a simplified level
  int programsCompiled = 0;     // shader variants compiled and linked (first use)
  double compileMs = 0.0;       // CPU milliseconds spent on that (the driver compiles eagerly)
};

// Where an object's R comes from (core/SHADING.md "Radiance").
enum class ReflectionLookup {
  None,        // R = 0: not a reflector, at the depth limit, or culled
  TexelFetch,  // R = the map's texel at the fragment's pixel: map and target share the pixel grid
  Scaled,      // R = bilinear lookup at the pixel centre in normalised coordinates (smaller map)
  CubeMap,     // R = the cube map in the mirror direction reflect(-v, n), n the shading normal
  SphereMap,   // R = the map at the mirror direction projected by sphereViewProj (view-dependent)
  // R = ball sphere map at the mirror direction (view-dependent, core/render/curved/ball_map.h).
  SphereBall,
  Paraboloid,  // R = the dual-paraboloid map (`map`, 2N x N) in the mirror direction
  Traced,      // R = the mirror ray traced through the scene (`traced`, shaders/trace.glsl)
};

class TracedReflections;

// How a CubeMap lookup turns the mirror ray x + t r into a direction from the map's centre
// (core/SHADING.md "Corrected environment lookups"). Off: r itself (the paper's lookup).
// Distance: the ray is marched against the distances stored in the map's alpha (distance
// impostors). Box: the ray's exit point from `box`, seen from the centre (parallax-corrected).
struct EnvLookup {
  EnvCorrection correction = EnvCorrection::Off;
  glm::vec3 centre{0.0f};  // world position the map was rendered from
  float radius = 1.0f;     // the reflector's bounding radius: the unit of the stored distances
  Aabb box;                // world space, for Box
  // Glossy reflectors: the mipmap level of the final fetch (prefiltered maps); 0 = sharp.
  float lod = 0.0f;
};

struct ReflectionInput {
  ReflectionLookup lookup = ReflectionLookup::None;
  EnvLookup env;                     // CubeMap and Paraboloid lookups
  const gl::Texture* map = nullptr;  // must stay alive until the draw is submitted (also the
                                     // Paraboloid lookup's map)
  const gl::CubeTexture* cube = nullptr;  // CubeMap lookups (instead of `map`)
  glm::ivec2 targetSize{1, 1};       // pixels of the bound target's grid (Scaled lookups)
  // Scaled lookups: uv = fragment position * mapScale / targetSize + mapOffset (area-scaled
  // maps: the reflection's grid against the map and where its part sits;
  // core/render/planar/frame_context.h mapInput). 1 and 0: the map spans the target.
  glm::vec2 mapScale{1.0f};
  glm::vec2 mapOffset{0.0f};
  // SphereMap lookups: the sphere-map view's projection * view; a direction d (w = 0) lands
  // at its clip position, directions outside the map clamp to its border. SphereBall lookups:
  // the map's view matrix with its x and y rows scaled by BallProjection::scale.
  glm::mat4 sphereViewProj{1.0f};
  // SphereMap and SphereBall lookups: the used part of `map` (xy, 1 = all of it; area-scaled maps) and half a
  // texel of that part in uv (zw): the lookup is clamped inside it.
  glm::vec4 sphereWindow{1.0f, 1.0f, 0.0f, 0.0f};
  // Traced lookups: the scene's BVH and buffers, the reflections the traced hit may still make
  // (the depth minus the view's level minus 1) and the view's level (ray counters).
  const TracedReflections* traced = nullptr;
  int traceDepth = 0;
  int traceLevel = 0;
};

// The compile-time variant of the forward shader one object is drawn with: the macros of
// core/render/shaders/forward.frag.glsl. Everything an object does not use is compiled out,
// because a software rasterizer pays for both sides of a branch on a uniform. Programs are
// compiled on first use and cached per key (ForwardPass).
struct ForwardVariant {
  ReflectionLookup lookup = ReflectionLookup::None;  // None when r = 0
  EnvCorrection correction = EnvCorrection::Off;     // CubeMap and Paraboloid lookups only
  bool baseColorTexture = false;
  bool emissiveTexture = false;
  bool vertexColor = false;     // the mesh has COLOR_0
  bool unlit = false;           // A only: every other bit is off
  bool diffuse = false;         // r < 1: (1 - r) A D
  bool lights = false;          // diffuse, and the scene has lights
  bool distanceOutput = false;  // ForwardPass::setDistanceOutput
  bool compose = false;         // ForwardPass::Output::Compose (no lookup)
  bool paraboloid = false;      // the tessellated paraboloid projection (PassView::paraboloid)
  bool ball = false;            // the tessellated ball projection (PassView::ball)
  bool traceGlossy = false;     // Traced: paths sample the lobes of glossy reflectors
  bool traceCones = false;      // Traced: rays carry cones (a texture needs a level of detail)
  // With lights: the scene's lights as constants (lightLayoutOf), 0 = read from their buffer.
  std::uint32_t lightLayout = 0;

  // A number that differs between any two variants, for the program cache.
  std::uint64_t key() const;
  // The #define lines the variant compiles with (shader_file.h, shaderSource).
  std::string defines() const;
  // Short, for program names and messages: e.g. "cube+distance base-texture lights".
  std::string name() const;
  bool operator==(const ForwardVariant&) const = default;
};

// Lights up to this many are compiled into a variant as constants (forward.frag.glsl
// LIGHT_KINDS); more are read from the light buffer in a loop.
inline constexpr int kMaxCompiledLights = 8;
// The number and kinds of `lights` packed for ForwardVariant::lightLayout: bits 24-27 the count
// (1..kMaxCompiledLights), 3 bits per light from bit 0 (0 directional, 1 point, 2 spot; + 3
// with a range). 0 when there are none or more than kMaxCompiledLights.
std::uint32_t lightLayoutOf(const std::vector<GpuLight>& lights);

// The variant `object` of `scene` is drawn with: R from `lookup` (with `correction`), in a
// pass that has `lightCount` lights and the given output options and projection.
ForwardVariant forwardVariantOf(const Scene& scene, const Object& object, ReflectionLookup lookup,
                                EnvCorrection correction, int lightCount, bool distanceOutput,
                                bool compose, bool paraboloid, bool ball = false);

// Fixed-function choices of one pass beyond the defaults (reversed-Z Greater depth test and
// write, face culling and winding per object).
struct PassState {
  bool scissor = false;  // the caller sets the rectangle with gl::setScissor
  gl::StencilState stencil;
  bool colorWrite = true;
  bool depthWrite = true;
  gl::CompareFunc depthFunc = gl::CompareFunc::Greater;
  // Dual-source blending, out = base + (r * tint * A) * framebuffer: the stencil reflections'
  // composition. Only for a pass created with Output::Compose.
  bool composeReflection = false;
};

class ForwardPass {
 public:
  // Radiance: outputs L. Compose: outputs the base shading E + (1 - r) A D and, as the second
  // dual-source output, r * tint * A (for PassState::composeReflection).
  enum class Output { Radiance, Compose };

  // Creates the pass's samplers and fallback textures. The programs are compiled on first use,
  // one per ForwardVariant; warm() compiles ahead.
  static Result<ForwardPass> create(Output output = Output::Radiance);

  // Compiles the variant's program now unless cached; fails with the driver's log.
  Status warm(const ForwardVariant& variant);
  // Programs compiled so far (the cache's size).
  std::size_t programCount() const { return mPrograms.size(); }
  // The first failure to compile a variant since the last call, and clears it: drawObject()
  // skips an object whose program fails (a driver bug; the build checks every file).
  Status takeError();

  // Draws every object of scene.objects (their current world matrices) with R = 0 into the
  // bound framebuffer; the caller has bound and cleared it (colour = background, depth = 0).
  // Preconditions: gpu.checkMatches(scene) succeeded and gpu.updateLights(...) was called.
  void draw(const GpuScene& gpu, const Scene& scene, const PassView& view);

  // The same in steps: begin() binds the program and applies `state` for `view`; drawObject()
  // then draws scene.objects[index] (false when its world matrix is degenerate: not drawn).
  // Any other pass's begin() in between invalidates this one (state, uniforms).
  void begin(const GpuScene& gpu, const Scene& scene, const PassView& view,
             const PassState& state = {});
  bool drawObject(const GpuScene& gpu, const Scene& scene, std::size_t index,
                  const ReflectionInput& reflection = {});

  Output output() const { return mOutput; }

  // While set, every pass writes alpha = radius / |x - eye| (world units; eye = the pass's
  // PassView::eye) instead of 1: the stored inverse distance of a distance impostor, 0 =
  // infinitely far; for rendering environment-map faces. In a face's own view the eye is the
  // map's centre; in its mirrored views it is the centre mirrored on their path, so what a
  // mirror shows is stored at its unfolded distance, where it appears from the centre. A
  // planar mirror whose reflection dominates its colour writes that stored alpha, read from
  // its reflection map, instead of its own (core/SHADING.md "Corrected environment lookups").
  // Persists across begin() calls until reset. Compose passes ignore it.
  void setDistanceOutput(std::optional<float> radius) { mDistanceRadius = radius; }

  // Level of detail in views with PassView::level >= 1: each object is drawn at the coarsest
  // level of its mesh's chain (GpuScene) whose error, projected into the view's grid, is within
  // lodPixelBudget(options.pixels, level). Planar reflectors are always drawn in full (their
  // maps are traced from their full triangles). Persists across begin() calls.
  void setLod(const LodOptions& options) { mLod = options; }

  // The primary rays' cone for traced lookups (core/SHADING.md "Texture filtering"): the spread
  // of one pixel on the view axis, atan(2 tan(yfov / 2) / height), or for orthographic cameras
  // (spread 0) the constant width of one pixel. Persists across begin() calls.
  void setTraceCone(float spread, float width) {
    mTraceSpread = spread;
    mTraceWidth = width;
  }
  const DrawCounts& counts() const { return mCounts; }
  void resetCounts() { mCounts = {}; }

 private:
  struct Locations {
    int world, normalMatrix, viewProj, clipPlane, eye;
    int lightCount, ambient, lightPosition, lightDirection, lightRadiance, lightCone;
    int baseColorFactor, baseColorTexCoord, baseColorUvTransform;
    int emissive, emissiveTexCoord, emissiveUvTransform;
    int doubleSided, reflectivity, tint;
    int reflectionTexel, reflectionOffset, sphereViewProj, sphereWindow;
    int envCentre, envBoxMin, envBoxMax, distanceOutput, envLod;
    int view, paraboloidExtent, tessNear, tessCosWidest, tessTexelsPerUnit, ballScale;
    int traceTopNodes, traceDepth, traceLevel, traceBackground, traceSceneRadius, traceSamples;
    int traceRoughness, traceInstance, traceFirstTriangle, traceCone, traceConeWidth;
  };
  // One compiled variant and the pass whose uniforms it holds (ForwardPass::mPassSerial).
  struct VariantProgram {
    gl::Program program;
    Locations loc{};
    bool variantLights = false;  // the lights are compiled in (uniform arrays)
    std::uint64_t passSerial = 0;
  };
  static Locations locationsOf(const gl::Program& p);
  // The cached program of `variant`, compiled if new; null when that failed (mError).
  VariantProgram* programFor(const ForwardVariant& variant);
  // Binds `program` and gives it this pass's uniforms unless it holds them already.
  void usePassProgram(VariantProgram& program);
  void setEnvLookup(const VariantProgram& program, const EnvLookup& env) const;
  // `lodLevel`: the level of its mesh's chain the object is drawn at (0 = full).
  void setReflectionUniforms(const VariantProgram& program, const ReflectionInput& reflection,
                             const Object& object, std::size_t index, std::size_t lodLevel);
  void setTraceUniforms(const VariantProgram& program, const ReflectionInput& reflection,
                        const Object& object, std::size_t index, std::size_t lodLevel) const;
  // The LOD level of `range`'s chain to draw `object` at in the current view (0 = full).
  std::size_t lodLevelOf(const GpuMeshRange& range, const Object& object) const;

  std::unordered_map<std::uint64_t, std::unique_ptr<VariantProgram>> mPrograms;
  Status mError = Ok{};
  gl::Sampler mMapSampler;
  gl::Sampler mMipSampler;  // trilinear: prefiltered paraboloid maps of glossy reflectors
  gl::Sampler mNearestSampler;  // the distance search's linear steps (kEnvNearestUnit)
  gl::CubeTexture mBlackCube;  // bound when no cube map is used, so the unit is never empty
  Output mOutput = Output::Radiance;
  std::optional<float> mDistanceRadius;  // setDistanceOutput
  LodOptions mLod;
  DrawCounts mCounts;
  // Between begin() and the next begin(): the view's grid for the LOD choice, and the view's
  // error budget (0: full detail).
  int mGridWidth = 1, mGridHeight = 1;
  float mLodBudget = 0.0f;
  // Between begin() and the next begin(): the pass's view and the program bound last.
  PassView mView;
  std::uint64_t mPassSerial = 0;  // counts begin() calls
  int mLightCount = 0;
  std::uint32_t mLightLayout = 0;
  const std::vector<GpuLight>* mLights = nullptr;
  glm::vec3 mAmbient{0.0f};
  glm::vec3 mBackground{0.0f};
  float mTraceSpread = 0.0f, mTraceWidth = 0.0f;  // setTraceCone
  const VariantProgram* mBound = nullptr;
  bool mParaboloid = false;  // a paraboloid half: tessellated
  bool mBall = false;        // a ball sphere map: tessellated, with the geometry stage
  gl::PipelineState mApplied;
  bool mMirrored = false;
  bool mBegun = false;
};

}  // namespace specula
