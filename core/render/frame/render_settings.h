// RenderSettings: the one settings structure shared by the CLI, the viewer and screenshots.
// A plain aggregate (designated initialisers, copies, comparisons) whose defaults work;
// depends on core/base only.
#pragma once

#include <optional>
#include <string_view>

#include "core/base/limits.h"

namespace specula {

// How planar reflections are rendered (core/render/README.md). All three give the same image
// up to rounding; they differ in speed and memory.
enum class ReflectionMethod {
  // The paper's method (Fig. 4): one reflection map per recursion level, reused through the
  // frame; each reflector's mirrored view is rendered just before the reflector is drawn.
  ReflectionTracing,
  // Nested stencil masks in the screen's own buffers: no textures at all.
  Stencil,
  // One texture per reflection of the tree, all generated before the main view is drawn.
  Traditional,
};

// "reflection-tracing", "stencil", "traditional" (the CLI's spelling).
const char* toString(ReflectionMethod method);
std::optional<ReflectionMethod> parseReflectionMethod(std::string_view text);

// How curved reflectors get R (core/render/README.md, "Curved reflectors").
enum class CurvedMethod {
  // R = 0: curved reflectors show only their base shading.
  None,
  // The paper's view-dependent method (Fig. 5): per view that sees it, one wide field-of-view
  // render from the reflector's centre towards that view's (possibly mirrored) eye, used as an
  // approximate sphere map; generated recursively like the planar maps, with the reflector
  // hidden in its own map and visible again deeper (objref).
  ViewDependent,
  // The paper's view-independent method (Fig. 6): one environment map per curved reflector
  // (RenderSettings::envMap), rendered from its bounding-sphere centre before the main view and
  // looked up with the reflected direction; double-buffered, regenerated as envUpdate says.
  ViewIndependent,
  // Beyond the paper: the mirror ray of every curved-reflector pixel is traced through the scene
  // on the GPU (a BVH in GL buffers, core/render/curved/traced_reflections.h) and its hits
  // shaded like rasterized fragments, through further reflectors up to the remaining depth: the
  // reference's image on those pixels, without maps.
  Traced,
  // The default: the render plan chooses (chooseCurved, core/render/frame/render_plan.h):
  // traced where a curved reflector can reflect and the GL can trace, else view-independent.
  Auto,
};

// "none", "view-dependent", "view-independent", "traced", "auto" (the CLI's spelling); parsing
// also accepts
// "cube", the earlier name of view-independent.
const char* toString(CurvedMethod method);
std::optional<CurvedMethod> parseCurvedMethod(std::string_view text);

// How a view-dependent sphere map is projected (core/render/README.md, "View-dependent sphere
// maps").
enum class SphereProjection {
  // The mirror-ball mapping towards the eye (core/render/curved/ball_map.h): the whole visible disk
  // of the reflector is covered, with texels spread evenly over it. Rendered tessellated.
  Ball,
  // The paper's: one wide perspective of RenderSettings::sphereFov degrees; covers the normals
  // within sphereFov / 4 of the axis to the eye only, the rim takes the border texels.
  Perspective,
};
const char* toString(SphereProjection projection);  // "ball", "perspective"

// The parameterization of the view-independent environment maps.
enum class EnvMap {
  Cube,        // six 90-degree faces (seamless cube filtering)
  Paraboloid,  // two paraboloids (front and back hemisphere): two renders per update
};
const char* toString(EnvMap map);  // "cube", "paraboloid"

// How an environment map lookup finds the texel along the reflected ray (core/SHADING.md).
enum class EnvCorrection {
  Off,       // the direction alone: exact only for an environment at infinity
  Distance,  // distance impostors: each texel keeps its distance from the map's centre and the
             // lookup walks the reflected ray to where it meets that distance
  Box,       // parallax-corrected: the ray is intersected with the reflector's proxy box
             // (extras.specula.proxyBox); reflectors without one use Distance
  Auto,      // per reflector, what its surroundings need (core/render/curved/env_correction.h): Box
             // with a proxy box, Off where the nearest geometry is under a texel of parallax
             // away, else Distance
};
const char* toString(EnvCorrection correction);  // "off", "distance", "box", "auto"

// When the view-independent maps are regenerated.
enum class EnvUpdate {
  OnChange,    // when something they can see changed, until interreflections settle
  EveryFrame,  // every map, every frame
  TimeSliced,  // RenderSettings::envSlice faces (or paraboloid halves) per frame, round robin
};
const char* toString(EnvUpdate update);  // "on-change", "every-frame", "time-sliced"

// How glossy reflectors (Object::roughness > 0) blur the reflection images (core/SHADING.md,
// "Glossy lobe"; core/render/README.md, "Glossy reflections").
enum class GlossFilter {
  // Separable Gaussian whose width follows the lobe's angle and, per texel, the distance from
  // the mirror to the reflected point: contact reflections stay sharp, far ones blur.
  Gaussian,
  // The same Gaussian at one width for the whole map (as if everything were at infinity):
  // the classic blurred mirror, for comparison.
  Uniform,
};
const char* toString(GlossFilter filter);  // "gaussian", "uniform"

// kMaxReflectionDepth and kMaxImageSize live in core/base/limits.h (the reference enforces them
// too).

struct RenderSettings {
  // maxDepth's "the scene's depth" (spelled `scene` wherever a user sees it; never -1).
  static constexpr int kSceneDepth = -1;

  int width = 512;  // output pixels, 1..kMaxImageSize
  int height = 512;

  ReflectionMethod method = ReflectionMethod::ReflectionTracing;
  // Recursion depth: 0 = no reflections, 1 = reflections with R = 0 inside them, ...
  // kSceneDepth = the scene's default (Scene::defaultDepth), else kDefaultDepth. At most
  // kMaxReflectionDepth.
  int maxDepth = kSceneDepth;
  // Reflection map resolution: 0 = the screen's; else the larger map dimension in texels (the
  // map keeps the screen's aspect). Maps never exceed the screen: a larger value is clamped.
  int mapSize = 0;
  // Per-node culling: reflectors outside the (narrowed, mirrored) frustum are not traced,
  // mirrored views are narrowed to the reflector's screen bounds (scissor and frustum), and
  // objects outside a view's frustum are not drawn. Off: all of it is skipped, for comparison.
  bool culling = true;
  // Safety net against exponential trees (many reflectors, deep recursion, culling off): at most
  // this many reflections per frame, breadth first; the rest are culled as "budget".
  int maxReflections = 4096;
  // Curved reflectors (reflection tracing and traditional; the stencil method has no maps, its
  // curved reflectors keep R = 0 whatever this says). The default of every command and the
  // viewer is the plan's choice (CurvedMethod::Auto).
  CurvedMethod curved = CurvedMethod::Auto;
  // View-dependent: how each sphere map is projected, and the field of view of a perspective
  // one, degrees (1..170; the ball projection covers every direction).
  SphereProjection sphereProjection = SphereProjection::Ball;
  float sphereFov = 150.0f;
  // View-independent: parameterization, face (or paraboloid) size in texels
  // (1..GL_MAX_TEXTURE_SIZE), lookup correction, and update mode.
  EnvMap envMap = EnvMap::Cube;
  int envSize = 256;
  EnvCorrection envCorrection = EnvCorrection::Auto;
  EnvUpdate envUpdate = EnvUpdate::OnChange;
  int envSlice = 2;  // EnvUpdate::TimeSliced: faces (or paraboloid halves) per frame, >= 1
  // Glossy reflections: filter the maps of reflectors with roughness > 0 (off: every
  // reflector is a perfect mirror). Perfect mirrors are never filtered.
  bool gloss = true;
  GlossFilter glossFilter = GlossFilter::Gaussian;
  // The traced curved method (CurvedMethod::Traced) where a glossy reflector can be met: paths
  // per pixel, each sampling the lobe at every glossy hit (the reference's default samples per
  // glossy hit, 16: the same expectation). Mirror-only scenes trace one path whatever this is.
  int traceSamples = 16;
  // The default curved method (auto) where frames are shown live, the viewer (CurvedBudget,
  // core/render/frame/curved_budget.h): once traced frames take longer than this many
  // milliseconds, view-independent maps are drawn instead. 0: no budget. An image made once
  // (render, bench, stability) is not timed against it.
  float frameBudget = 50.0f;
  // Contribution cut-off (the paper's suggestion; core/render/README.md, "Contribution
  // cut-off"): a reflection branch ends when its accumulated reflectance (the product of
  // r * max(tint) * max(base colour) along its path) times an upper bound of its screen area in pixels is below
  // this. 0 = off, the default: a frame is then exactly the one without a cut-off, so images
  // only lose accuracy when asked to; 1 (a branch that can change at most about one pixel's
  // worth of radiance) is the suggested value when speed matters. Planar and view-dependent
  // curved nodes obey it; the view-independent environment maps' inner trees do not.
  float cutoff = 0.0f;
  // Area-scaled maps (core/render/README.md, "Area-scaled maps"), reflection tracing only, with
  // hysteresis across frames: view-dependent sphere maps use the part of the map their ball's
  // screen area needs (about 2 texels per pixel); with maps smaller than the screen, planar
  // reflections draw at up to screen density where their part fits the map; a glossy planar
  // reflector draws at the grid its lobe needs (3 texels per standard deviation). Memory stays
  // one map per level at mapSize. Needs culling; glossy sphere maps and the traditional method
  // keep the whole map. On by default: as accurate against the reference as the whole map
  // (paper scenes, 512x512) for a fraction of the texels.
  bool areaScaling = true;
  // Level of detail in reflection views (core/render/README.md, "LOD"): meshes are drawn from
  // chains simplified at load, at the coarsest level whose error projected into the view's
  // grid is within lodPixels at recursion level 1, twice that per further level (0.5: a
  // silhouette moved by under half a texel crosses few texel centres). The main view always
  // draws full detail. Off by default: exact planar reflections lose up to 40 dB of
  // reflective-pixel PSNR (silhouette pixels that change sides).
  bool lod = false;
  float lodPixels = 0.5f;  // > 0, pixels (texels of the view's grid)

  static constexpr int kDefaultDepth = 2;

  // The depth used for `sceneDefaultDepth` (Scene::defaultDepth, -1 = unset).
  int effectiveDepth(int sceneDefaultDepth) const {
    if (maxDepth >= 0) return maxDepth;
    return sceneDefaultDepth >= 0 ? sceneDefaultDepth : kDefaultDepth;
  }

  bool operator==(const RenderSettings&) const = default;
};

}  // namespace specula
