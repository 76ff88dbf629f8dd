// ReflectionTree: the reflection tree of one frame (the paper's Fig. 4 recursion, unrolled),
// built on the CPU before anything is drawn: for every view (the main view, then each mirrored
// view) which planar reflectors are traced and which are culled and why, the exact mirrored
// view of each traced one, its screen bounds and narrowed frustum, and the objects each view
// draws. With view-dependent curved reflections (Fig. 5) curved reflectors are nodes too: each
// gets a wide field-of-view view from its centre towards the viewing eye (an approximate sphere
// map), hidden in its own view and traced again deeper. The methods render the same tree. Pure
// math on core/scene and core/render/planar/mirror_math.h; no GL.
//
// Grids: the main view draws into the screen (width x height pixels); every mirrored view draws
// into a reflection map (mapWidth x mapHeight texels). All views share one projection for x, y
// and w, so a texel of a map at screen size is exactly a pixel of the screen at every level.
// Pixel rectangles are GL window coordinates (y up) of the grid they are in.
#pragma once

#include <array>
#include <cstddef>
#include <glm/glm.hpp>
#include <map>
#include <vector>

#include "core/render/passes/forward_pass.h"
#include "core/render/planar/mirror_math.h"
#include "core/scene/scene.h"

namespace specula {

enum class NodeStatus { Rendered, Culled };

// Why a node was not rendered.
enum class CullReason {
  None,            // rendered
  Self,            // the reflector whose mirror view this is: never in its own view
  BackFacing,      // the view's eye is behind (or in) the reflector's plane
  OutsideFrustum,  // its polygon clipped to the view's (narrowed) frustum is empty
  DepthLimit,      // visible, but the view is already at the maximum depth (R = 0 there)
  Budget,          // visible, but RenderSettings::maxReflections were already traced
  Contribution,    // visible, but ReflectionNode::contribution() < TreeSettings::cutoff
};
inline constexpr int kCullReasonCount = 7;  // None .. Contribution, for arrays indexed by reason
// "self", "back-facing", "outside frustum", "depth limit", "budget", "below cut-off".
const char* toString(CullReason reason);

// Area-scaled maps (RenderSettings::areaScaling; core/render/README.md, "Area-scaled maps"):
// with maps smaller than the screen, a planar reflection may draw at a finer grid than the
// map's own, 2^(-step / kScaleStepsPerOctave) of the screen's size each way, as long as its
// scissor still fits in the map (it is placed at the map's origin, TreeView::mapOffset): a
// small reflection then gets up to one texel per screen pixel. Step -1 = the map's own grid.
inline constexpr int kScaleStepsPerOctave = 4;
inline constexpr int kMaxScaleStep = 16;  // a sixteenth of the screen each way
double scaleOfStep(int step);  // step >= 0
// The step of a node whose finest fitting step this frame is `finest` (-1: none finer than the
// map's own grid), given the step it had in the previous frame (-1: none or the map's own).
// Hysteresis: the previous step is kept while it is at most one step coarser than the finest,
// so that a camera moving across a boundary does not flip the size every frame; else the
// finest. (A finer step than the finest does not fit; the caller never passes one.)
int chooseScaleStep(int finest, int previous);
// A node's identity across frames: the reflector indices on its path from the main view.
using NodePath = std::vector<int>;
// The steps of the previous frame's rendered reflections, by path.
using ScaleHistory = std::map<NodePath, int>;

struct TreeSettings {
  int width = 1;  // the screen (the main view's grid)
  int height = 1;
  int mapWidth = 1;  // the reflection maps (every mirrored view's grid)
  int mapHeight = 1;
  int maxDepth = 2;  // 0 = no reflections
  bool culling = true;
  // Without culling, still clip each child's reflector to its parent's view, only to set
  // ReflectionNode::onScreen (a viewer inspecting the maps); costs the clipping culling costs.
  bool measureVisibility = false;
  int maxReflections = 4096;
  // View-dependent curved reflections (RenderSettings::curved == ViewDependent): curved
  // reflectors are traced with sphere-map views, ball maps (ballMapView) or perspectives of
  // sphereFov degrees across the smaller map dimension (sphereMapView).
  bool viewDependent = false;
  SphereProjection sphereProjection = SphereProjection::Ball;
  float sphereFov = 150.0f;
  // The contribution cut-off (RenderSettings::cutoff): a reflection whose
  // ReflectionNode::contribution() is below this many pixels is culled with its subtree
  // (CullReason::Contribution); 0 = off (the tree is exactly the one without a cut-off).
  float cutoff = 0.0f;
  // Area-scaled maps (needs culling: the scale follows the clipped bounds). scaleHistory: the
  // previous frame's steps (scaleHistoryOf), may be null.
  bool areaScaling = false;
  const ScaleHistory* scaleHistory = nullptr;
  // Glossy reflections are filtered (RenderSettings::gloss): with area scaling, a glossy planar
  // reflector's map is drawn at the grid its lobe needs; without, it is a mirror's.
  bool gloss = true;
  // Culled children kept as nodes per view (ReflectionNode::culled counts them all): a view that
  // sees thousands of reflectors would otherwise hold a node for each of them, and the tree would
  // grow with rendered reflections times reflectors. The first ones in reflector order are kept.
  static constexpr int kListedCulledChildren = 64;
  int listedCulled = kListedCulledChildren;
};

// A view of the tree: the main view (node 0) or a mirrored view (a rendered reflection).
struct TreeView {
  PassView pass;                // world -> view, projection (oblique or not), eye, clip plane
  // The lens of this view and of its mirrored children (far plane unused by them): the main
  // view's camera, or a sphere map's wide lens.
  Camera lens;
  float aspect = 1.0f;  // of the grid it draws into
  // The grid it draws into, in texels: the screen for the main view; for a mirrored view its
  // grid: the map's, or with area scaling a finer one (its scissor part stored in the map,
  // mapOffset), with the same NDC extent. scissor is in this grid.
  int gridWidth = 1;
  int gridHeight = 1;
  // Grid coordinates minus map texel coordinates: area-scaled views sit at the map's origin
  // (their scissor's corner), others at (0, 0).
  glm::ivec2 mapOffset{0};
  glm::vec3 forward{0, 0, -1};  // world direction of the view's -Z (orthographic facing test)
  bool perspective = true;
  bool oblique = false;            // near plane = the mirror's plane; else pass.clipPlane is set
  PixelRect scissor;               // the part of this view's grid it renders
  std::vector<glm::vec4> frustum;  // world planes, inside positive, narrowed to `scissor`
  // Mirrored views: the mirror's world plane (also the last of `frustum`). A reflector that
  // only touches it (a neighbouring facet of a convex ball) reflects nothing into this view.
  bool mirror = false;
  glm::vec4 mirrorPlane{0.0f};
  // A curved reflector's sphere-map view (view-dependent method): the reflector is looked up
  // with pass.projection * pass.viewMatrix applied to the reflected direction (w = 0), or
  // with pass.ball's mapping after pass.viewMatrix (a ball map).
  // Views with pass.ball (ball maps and the mirrored views inside them) have no linear
  // projection: their frustum is empty (nothing culled but by mirror planes), and what they
  // see is bounded by its bounding sphere's image (ballSphereBounds). pass.projection is a
  // perspective of the
  // ball's density at its centre, for what measures a map linearly (the gloss filter).
  bool sphereMap = false;
  std::vector<int> plain;  // objects drawn with R = 0 (everything visible but traced children)
  int drawnObjects = 0;    // plain plus traced children
};

struct ReflectionNode {
  int reflector = -1;  // Scene::objects index; -1 for the root (the main view)
  bool curved = false;  // a curved reflector's sphere-map node (view-dependent method)
  int level = 0;       // 0 = the main view; L = a reflection seen in a level L-1 view
  int parent = -1;     // node index; -1 for the root
  NodeStatus status = NodeStatus::Rendered;
  CullReason reason = CullReason::None;
  // The reflector's screen bounds in the parent's grid (the whole grid with culling off);
  // empty when culled before they were known.
  PixelRect bounds;
  // The reflection shows on the screen: its reflector covers texels of its parent's view and
  // the parent shows (the root does). With culling every rendered node does; without, only
  // measured with TreeSettings::measureVisibility (else true).
  bool onScreen = true;
  int view = -1;              // index into ReflectionTree::views; rendered nodes only
  // Node indices in drawing order: every rendered child and the first TreeSettings::listedCulled
  // culled ones.
  std::vector<int> children;
  // Culled children by CullReason (index: the reason's value), those in `children` and those
  // only counted.
  std::array<int, kCullReasonCount> culled{};
  int unlistedCulled = 0;  // culled children not in `children` (counted in `culled` only)
  int culledCount() const;  // all culled children: the sum of `culled`
  // The contribution cut-off's measure (the paper's "accumulated specular contribution"):
  // reflectance = the product of r * max(tint) * max(base colour factor) of every reflector on
  // the path from the main view to this node, this one included (the factor r * tint * A the
  // shading applies to R, core/SHADING.md "Radiance"; A's texture and vertex colours, at most
  // 1, are left out so that the bound stays honest). screenArea = an upper bound of the screen pixels that show this
  // reflection: its clipped polygon's area in the parent's grid, converted to screen pixels, and
  // never more than its parent's (a reflection is only seen through its ancestors) nor than its
  // bounds converted to the screen and intersected with the ancestors'. Without culling the
  // polygon is not clipped: the area is the parent's. Root: 1 and the whole screen. Both 0 for
  // nodes culled before their bounds were known (self, back-facing).
  float reflectance = 1.0f;
  float screenArea = 0.0f;
  PixelRect screenRect;  // the bounds in screen pixels, intersected with the ancestors'
  float contribution() const { return reflectance * screenArea; }
  // Area-scaled maps: the step of this node's grid (TreeView::gridWidth); -1 = the map's own.
  // Planar nodes: a fraction of the screen's size; sphere maps: of the map's.
  int scaleStep = -1;
};

struct ReflectionTree {
  TreeSettings settings;
  std::vector<ReflectionNode> nodes;  // nodes[0] = the main view; parents before children
  std::vector<TreeView> views;        // views[nodes[i].view]
  std::vector<int> planarReflectors;  // objects that can be traced (planar, r > 0, lit)
  std::vector<int> curvedReflectors;  // curved ones, when TreeSettings::viewDependent

  const TreeView& viewOf(int node) const {
    return views[static_cast<std::size_t>(nodes[static_cast<std::size_t>(node)].view)];
  }
  // Rendered reflections per level: [L - 1] for level L = 1..maxDepth.
  std::vector<int> reflectionsPerLevel() const;
  int renderedReflections() const;  // rendered nodes except the root
  // The deepest level of a rendered reflection (0: none): the reflection maps reflection
  // tracing draws this tree with, one per level 0..deepestLevel() - 1.
  int deepestLevel() const;
  NodePath pathOf(int node) const;  // the reflectors from the main view to `node`
  // Bytes the tree holds on the heap (capacities of its nodes, views and their lists): what a
  // frame's tree costs in CPU memory, for FrameStats::treeBytes and tests.
  std::size_t bytes() const;
};

// The steps of `tree`'s rendered reflections, for the next frame's TreeSettings::scaleHistory.
ScaleHistory scaleHistoryOf(const ReflectionTree& tree);

// An object whose world matrix is singular or not finite: never drawn, never traced.
bool degenerateTransform(const Object& object);
// Lit reflectors of the class with r > 0 and a drawable transform: what the renderer traces
// (planar: mirrored views; curved: sphere maps or environment maps).
bool traceablePlanar(const Scene& scene, const Object& object);
bool traceableCurved(const Scene& scene, const Object& object);

// Builds the tree of `scene` (at its current time) seen from `view`, breadth first (so the
// budget goes to the shallowest reflections). Preconditions: sizes >= 1, maxDepth >= 0.
ReflectionTree buildReflectionTree(const Scene& scene, const View& view,
                                   const TreeSettings& settings);

// The mirrored view of `parent` in the plane n . x = d (n unit, parent eye on its front side):
// view matrix parent * reflection, the eye mirrored, winding flipped, and a near plane on the
// mirror: oblique when obliqueProjection() accepts it, else an infinite reversed-Z projection
// with a near plane small enough to keep everything in front of the mirror plus a clip plane.
// parent.lens gives the lens (its far plane does not apply: reflected rays are unbounded);
// `boundsLo`/`boundsHi` (world) bound what the view must contain.
TreeView mirrorView(const TreeView& parent, const glm::vec3& n, float d, const glm::vec3& boundsLo,
                    const glm::vec3& boundsHi);

// The sphere-map view of a curved reflector with bounding sphere (centre, radius) seen from
// `eye` (the parent view's, possibly mirrored): from the centre towards the eye, fovDegrees
// across the smaller dimension of a grid of this aspect, infinite far plane, near plane inside
// the bounding sphere. An eye at the centre looks along `fallbackForward`'s reverse.
TreeView sphereMapView(const glm::vec3& centre, float radius, const glm::vec3& eye,
                       const glm::vec3& fallbackForward, float fovDegrees, float aspect);

// The ball-map view of the same reflector (RenderSettings::sphereProjection == Ball;
// core/render/curved/ball_map.h) for a grid of gridWidth x gridHeight texels: the same view matrix
// and near plane as sphereMapView's, pass.ball set, its cut cone from the eye's distance.
TreeView ballMapView(const glm::vec3& centre, float radius, const glm::vec3& eye,
                     const glm::vec3& fallbackForward, int gridWidth, int gridHeight);

// The worst-case reflection count of `planar` reflectors to `depth` with no culling (every
// reflector sees every other): planar * sum_{k < depth} (planar - 1)^k, saturated at 2^62.
long long fullTreeReflections(long long planar, int depth);

// A rectangle of one grid in another of the same NDC extent, grown to whole texels (plus one
// for bilinear lookups when the grids differ) and clamped.
PixelRect convertRect(const PixelRect& r, int fromWidth, int fromHeight, int toWidth, int toHeight);

}  // namespace specula
