// FrameStats: what one frame's planar reflections cost: the reflection tree (every node with its
// reflector, level, parent, rendered or culled and why, texels rendered and time), the
// reflections generated per level, texture memory in use against what the traditional
// method would need (the paper's Table 1), the time of every pass (environment-map faces and
// mips, main view, reflections, gloss filters) and the shaders compiled. Text and JSON forms
// for `specula render --stats`. Depends on core/render/planar/reflection_tree.h, render_settings.h
// and core/render/passes/pass_timing.h, and on core/gl/types.h for the maps' texel sizes; no GL
// header.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/render/frame/render_settings.h"
#include "core/render/passes/pass_timing.h"
#include "core/render/planar/reflection_tree.h"

namespace specula {

struct NodeStats {
  int reflector = -1;  // Scene::objects index; -1 = the main view
  bool curved = false;  // a curved reflector's sphere map (view-dependent method)
  std::string name;    // node name (the mesh's where the node has several), else
                       // "objects[i]"; "main view" for the root
  int level = 0;       // 0 = main view; L = a reflection seen in a level L-1 view
  int parent = -1;     // index into FrameStats::nodes; -1 for the root
  NodeStatus status = NodeStatus::Rendered;
  CullReason reason = CullReason::None;
  // The reflector's bounds in the parent's grid (see core/render/planar/reflection_tree.h).
  PixelRect bounds;
  long long texels = 0;  // texels this node rendered: its scissor area (traditional: the
                         // whole texture)
  bool oblique = false;  // near plane on the mirror (else a clip plane); rendered nodes
  int objectsDrawn = 0;  // objects drawn in the node's view; rendered nodes
  // Milliseconds of the node and its subtree (map clear, view, gloss filter, the reflector
  // drawn with it), measured as FrameStats::passTiming says. The root: the whole frame.
  double gpuMs = 0.0;
  // The contribution cut-off's measure and the area-scale step
  // (core/render/planar/reflection_tree.h).
  float contribution = 0.0f;
  int scaleStep = -1;
  // Culled children by CullReason, and those of them not in `nodes` (ReflectionNode::culled,
  // unlistedCulled: a view keeps TreeSettings::listedCulled culled children as nodes).
  std::array<int, kCullReasonCount> culled{};
  int unlistedCulled = 0;
};

// One timed pass of the frame (core/render/passes/gpu_timeline.h), in the order it began.
struct PassStats {
  PassKind kind = PassKind::MainView;
  int parent = -1;  // index into FrameStats::passes of the pass it is nested in; -1: none
  // MainView, Reflection, Gloss: the node drawn, a FrameStats::nodes index; for passes inside
  // an EnvFace (inEnvFace) a node of that face's own tree, which FrameStats does not hold.
  int node = -1;
  bool inEnvFace = false;
  int object = -1;   // Reflection, Gloss: the reflector; EnvFace, EnvMips: the curved reflector
  int face = -1;     // EnvFace: cube face 0..5 (+X, -X, +Y, -Y, +Z, -Z) or paraboloid half 0..1
  std::string name;  // the object's, as NodeStats::name; "main view"
  double ms = 0.0;   // with the passes nested in it, measured as FrameStats::passTiming says
};

struct FrameStats {
  ReflectionMethod method = ReflectionMethod::ReflectionTracing;
  int width = 0, height = 0;        // the screen
  int mapWidth = 0, mapHeight = 0;  // each reflection map (the screen's for the stencil method)
  int maxDepth = 0;                 // effective depth
  bool culling = true;
  int planarReflectors = 0;              // traceable planar reflectors in the scene
  std::vector<NodeStats> nodes;          // nodes[0] = the main view; parents before children
  std::vector<int> reflectionsPerLevel;  // [L - 1]: rendered reflections at level L
  int reflections = 0;                   // rendered reflections, all levels
  long long texelsRendered = 0;  // map texels of every rendered reflection (main view not counted)
  // Reflection texture memory (colour + depth attachments, bytesPerTexel of their formats):
  std::size_t textureBytes = 0;           // allocated by the method after this frame
  std::size_t predictedTextureBytes = 0;  // what the method's rule predicts (core/render/README.md)
  // The traditional method (a texture for every reflection, generated before the main view):
  // one colour texture per rendered reflection of this frame's tree plus one shared depth
  // buffer, at map size; and the same for the worst-case tree (no culling, every reflector
  // seeing every other: planar * sum_{k<depth} (planar-1)^k textures).
  std::size_t traditionalBytes = 0;
  long long traditionalWorstCaseTextures = 0;
  double traditionalWorstCaseBytes = 0.0;  // double: it overflows 64 bits for large trees
  // Curved reflectors (RenderSettings::curved; core/render/README.md, "Curved reflectors"):
  CurvedMethod curved = CurvedMethod::None;
  // Why the render plan chose `curved` (RenderPlan::curved); empty unless it was auto.
  std::string curvedChoice;
  // The cube* names count either kind of environment map (whichever RenderSettings::envMap is).
  int curvedReflectors = 0;    // curved reflectors with an environment map (view-dependent: traceable)
  // View-dependent: the sphere maps' projection and, for a perspective one, its field of view
  // in degrees.
  SphereProjection sphereProjection = SphereProjection::Ball;
  float sphereFov = 0.0f;
  EnvMap envMap = EnvMap::Cube;
  EnvUpdate envUpdate = EnvUpdate::OnChange;
  int envSize = 0;             // cube map face (paraboloid half) size
  int envFacesPerMap = 0;      // 6 cube faces or 2 paraboloid halves
  int cubeFacesRendered = 0;   // faces (or halves) rendered this frame (0 once the maps settled)
  int envMapsCompleted = 0;    // maps whose generation completed (double buffer swapped) this frame
  int cubeGenerations = 0;     // generations completed since the scene last changed
  // Two RGBA16F maps per curved reflector (double-buffered; cube 6 N^2 texels, paraboloid
  // 2N x N), the face target and the planar maps used inside faces; not part of textureBytes.
  std::size_t cubeBytes = 0;
  double cubeGpuMs = 0.0;                  // time generating faces this frame (passTiming)
  // Environment maps prefiltered (mipmaps regenerated) this frame for glossy curved reflectors.
  int envMipsGenerated = 0;
  // The traced method (CurvedMethod::Traced; core/render/curved/traced_reflections.h): rays traced
  // this frame per level (index 0 = level 1: rays leaving a curved reflector of the main view; the
  // last counts every deeper one too), the BVH (top level over instances and the meshes'
  // trees), every buffer, and the time of the traced reflectors' draws (passTiming).
  std::vector<std::uint64_t> tracedRaysPerLevel;
  std::uint64_t tracedRays = 0;
  int traceInstances = 0;
  int traceTriangles = 0;
  int traceTopNodes = 0;
  int traceMeshNodes = 0;
  std::size_t traceBytes = 0;
  double traceMs = 0.0;
  // Glossy reflections (core/render/passes/gloss_blur.h): whether a map was filtered this frame, by
  // which filter, how many maps, texels written (both passes) and the intermediate's bytes.
  bool gloss = false;
  GlossFilter glossFilter = GlossFilter::Gaussian;
  int glossMaps = 0;
  long long glossTexels = 0;
  std::size_t glossBytes = 0;
  EnvCorrection envCorrection = EnvCorrection::Off;  // the lookup asked for (may be Auto)
  // What each reflector's lookup became (core/render/curved/env_correction.h): through its proxy
  // box, through distance impostors, by direction alone.
  int proxyBoxReflectors = 0;
  int distanceReflectors = 0;
  int directionReflectors = 0;
  // Reflection-map levels the render plan allows (core/render/frame/render_plan.h: an upper
  // bound) and those the reflection tracer holds after this frame: the levels this frame's tree
  // renders into (0 for the other methods).
  int plannedLevels = 0;
  int mapLevels = 0;
  // Triangles the forward pass drew this frame, every view and environment-map face included
  // (the stencil method's composition of mirrors aside), and what the same draws would have
  // cost at full detail; objects drawn, and those drawn at a simplified LOD level
  // (RenderSettings::lod, core/render/README.md "LOD").
  bool lod = false;
  float lodPixels = 0.0f;
  long long trianglesDrawn = 0;
  long long trianglesFull = 0;
  long long objectsDrawn = 0;
  long long lodReducedObjects = 0;
  // How gpuMs, cubeGpuMs, the nodes' and the passes' times were measured.
  PassTiming passTiming = PassTiming::GpuTimestamps;
  std::vector<PassStats> passes;  // every timed pass, parents before children
  // Shader programs the forward pass compiled this frame (first use of a variant) and the CPU
  // milliseconds that took: the first frame's, 0 once every variant it needs exists.
  int programsCompiled = 0;
  double compileMs = 0.0;
  double gpuMs = 0.0;                      // time of the whole frame (passTiming)
  double treeMs = 0.0;                     // CPU time building the reflection tree
  std::size_t treeBytes = 0;  // CPU memory of the frame's reflection tree (ReflectionTree::bytes)
  double cpuMs = 0.0;  // CPU time of the whole frame, the GPU finished, read-back excluded
};

// Bytes of one map colour texel and one depth texel (the formats the methods allocate).
std::size_t mapColorBytesPerTexel();
std::size_t mapDepthBytesPerTexel();

// The method's texture memory for a frame with this tree (the figure a test compares with what
// was allocated): reflection tracing: one map (colour + depth) per level the tree renders into,
// ReflectionTree::deepestLevel(), whatever the depth setting or the render plan allow; stencil:
// none; traditional: one colour texture per rendered reflection plus one depth buffer.
std::size_t predictTextureBytes(ReflectionMethod method, const ReflectionTree& tree);

// The name statistics give Scene::objects[object]: its node's (its mesh's where the node has
// several), else "objects[i]".
std::string statsObjectName(const Scene& scene, int object);

// Everything but the times and the allocation, filled from the tree.
FrameStats statsFromTree(const Scene& scene, const ReflectionTree& tree, ReflectionMethod method);

// The tree indented by level with a summary (reflections per level, texels, memory, times).
// Culled nodes are counted under their parent by reason, with the first names.
std::string formatStatsText(const FrameStats& stats);
// How the view-dependent sphere maps are projected, for the text outputs: "ball" or
// "perspective, 150 degrees".
std::string sphereProjectionText(const FrameStats& stats);
// The same as JSON (every node), for --stats-json.
std::string formatStatsJson(const FrameStats& stats);

// Bytes the frame's reflections hold on the GPU: planar maps (textureBytes), environment maps
// (cubeBytes), the gloss intermediate (glossBytes) and the traced method's buffers
// (traceBytes). The memory figure of `specula bench` rows and of the viewer's live bench.
std::size_t reflectionBytes(const FrameStats& stats);
// The traced method's rays this frame by level, "L1 346, L2 12"; "none" when none was traced.
std::string tracedRaysText(const FrameStats& stats);
// The traced method's frame in short lines (at most about 30 characters) for the viewer's maps
// panel: that it has no maps, the rays in all and by level (two levels a line), the BVH, the
// buffers' memory and the trace time. Empty unless stats.curved is CurvedMethod::Traced.
std::vector<std::string> tracedSummaryLines(const FrameStats& stats);

}  // namespace specula
