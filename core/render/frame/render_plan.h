// RenderPlan: what a scene needs from the renderer under given settings, decided before
// anything is allocated (what a given scene does not need is left out). Reflection
// map levels are bounded by the longest chain of reflectors that can see one another (one
// mirror needs one level whatever the depth), environment maps exist only for curved
// reflectors under the view-independent method, the gloss filter only for glossy reflectors,
// and nothing at all for a scene without reflectors. `specula info` prints it; SceneRenderer
// allocates by it, and the frame statistics report what was allocated. Pure CPU, no GL.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/render/curved/env_correction.h"
#include "core/render/frame/render_settings.h"
#include "core/scene/scene.h"

namespace specula {

// How a curved reflector's environment map is looked up, and why
// (core/render/curved/env_correction.h).
struct CurvedLookup {
  int object = -1;  // index into Scene::objects
  std::string name;
  CorrectionChoice choice;
};

// The curved method a frame uses, and why: RenderSettings::curved unless that is Auto.
struct CurvedChoice {
  CurvedMethod method = CurvedMethod::ViewIndependent;
  std::string reason;  // empty unless the method was chosen (auto)
};

// CurvedMethod::Auto, the default: the traced method, the one that matches the reference
// (docs/curved-reflections.md), wherever a curved reflector can reflect and the GL can trace
// (`canTrace`: enough fragment image, texture and storage units, tracingSupported()); otherwise
// view-independent maps, whose lookups choose their own correction (CorrectionChoice). Any
// other value is returned as it is.
CurvedChoice chooseCurved(const Scene& scene, const RenderSettings& settings, bool canTrace);

struct RenderPlan {
  int depth = 0;         // the effective recursion depth
  CurvedChoice curved;   // the curved method in effect (settings.curved resolved)
  int planarReflectors = 0;
  int curvedReflectors = 0;   // lit curved reflectors with r > 0
  int glossyReflectors = 0;   // reflectors with roughness > 0 (planar or traced curved)
  // Longest sequence of reflectors, each able to see the next (planar: the next reaches in front
  // of its plane; curved: any other), capped at `depth`: the deepest reflection any path can
  // reach. With view-independent maps curved reflectors are not part of the chain (their maps
  // are made apart); with view-dependent ones they are.
  int reachableDepth = 0;
  // Reflection-map levels the planar method may allocate: reachableDepth (at most
  // RenderSettings::maxReflections) with reflection tracing, else 0. An upper bound: the
  // renderer holds one map per level the frame's reflection tree renders into
  // (ReflectionTree::deepestLevel()), which culling, the budget and the cut-off may keep far
  // below it. The stencil and traditional methods allocate per frame.
  int mapLevels = 0;
  int mapWidth = 0, mapHeight = 0;
  // View-independent environment maps: one (double-buffered) per curved reflector, each looked
  // up as `lookups` says.
  int envMaps = 0;
  std::vector<CurvedLookup> lookups;
  bool glossFilter = false;  // a glossy reflector is traced: the filter's intermediate exists
  // The traced curved method (CurvedMethod::Traced) has a curved reflector to trace from, at a
  // depth above 0: the BVH and the scene's buffers exist (core/render/curved/traced_reflections.h);
  // estimated at `traceBytes` (vertices, triangles, nodes, texels, every mesh counted once).
  bool traced = false;
  int traceTriangles = 0;
  std::size_t traceBytes = 0;
  bool animated = false;     // the scene has animations: maps may regenerate every frame
  // Bytes (upper bounds, as mapLevels): planar maps (colour + depth per level), environment maps (estimate: two buffers of
  // six faces, or two paraboloids, at envSize), the gloss intermediate (one map's colour).
  std::size_t mapBytes = 0;
  std::size_t envBytes = 0;
  // What rendering the faces needs besides the maps (an upper bound): the face render target
  // (RGBA16F colour + 32-bit depth at envSize) and, when the scene has a planar reflector, the
  // planar maps of the faces' reflection trees (depth - 1 levels at envSize; a face's tree may
  // see none of them, and then holds none).
  std::size_t envFaceBytes = 0;
  std::size_t glossBytes = 0;
  std::size_t totalBytes() const {
    return mapBytes + envBytes + envFaceBytes + glossBytes + traceBytes;
  }
};

// The plan for `scene` at its current time with `settings` (width, height, method, depth,
// curved method, env map, gloss). The scene's default depth applies when settings.maxDepth < 0;
// `canTrace` as for chooseCurved (true where no GL is asked, as in `specula info`).
RenderPlan planRender(const Scene& scene, const RenderSettings& settings, bool canTrace = true);

// One line per resource, for `specula info` and the viewer.
std::string formatPlanText(const RenderPlan& plan);

}  // namespace specula
