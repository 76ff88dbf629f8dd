// FrameContext: what every planar reflection method gets for one frame: the scene and its GPU
// copy, the frame's reflection tree, the forward pass, and where to record per-node GPU times.
// Depends on core/render and core/scene only; includes no GL header.
#pragma once

#include <algorithm>
#include <glm/glm.hpp>
#include <utility>
#include <vector>

#include "core/render/passes/forward_pass.h"
#include "core/render/passes/gloss_blur.h"
#include "core/render/passes/gpu_scene.h"
#include "core/render/passes/gpu_timeline.h"
#include "core/render/planar/reflection_tree.h"
#include "core/scene/scene.h"
#include "core/scene/world_box.h"

namespace specula {

struct FrameContext {
  const Scene& scene;
  const GpuScene& gpu;
  const ReflectionTree& tree;
  ForwardPass& forward;  // Output::Radiance
  GpuTimeline& timeline;
  glm::vec4 background;  // Scene::background, alpha 1
  // Per tree node: the timeline marks around its work (start, end); -1 where not timed.
  std::vector<std::pair<int, int>>& nodeMarks;
  // Per Scene::objects index, R of the curved reflectors (their cube maps) in views above the
  // depth limit; null or ReflectionLookup::None: R = 0. Used by PlanarTracer.
  const std::vector<ReflectionInput>* curved = nullptr;
  // Glossy reflections (RenderSettings::gloss): maps of reflectors with roughness > 0 are
  // blurred with this before the reflector reads them; null: every reflector a perfect mirror.
  GlossBlur* gloss = nullptr;
  GlossFilter glossFilter = GlossFilter::Gaussian;
};

// The view's scissor in its target's texels (an area-scaled view's part sits at the map's
// origin: TreeView::mapOffset).
inline PixelRect scissorInTarget(const TreeView& view) {
  const PixelRect& r = view.scissor;
  return PixelRect{r.x0 - view.mapOffset.x, r.y0 - view.mapOffset.y, r.x1 - view.mapOffset.x,
                   r.y1 - view.mapOffset.y};
}

// Blurs the map of tree node `child` (rendered into color/depth inside its view's scissor)
// when its reflector is glossy and ctx.gloss is set (core/render/passes/gloss_blur.h).
inline void filterGlossy(FrameContext& ctx, int child, const gl::Texture& color,
                         const gl::Texture& depth) {
  if (ctx.gloss == nullptr) return;
  const ReflectionNode& node = ctx.tree.nodes[static_cast<std::size_t>(child)];
  const float sigma =
      glossLobeSigma(ctx.scene.objects[static_cast<std::size_t>(node.reflector)].roughness);
  if (!(sigma > 0.0f)) return;  // a perfect mirror pays nothing
  const TreeView& view = ctx.tree.viewOf(child);
  GlossView gloss;
  gloss.projection = view.pass.projection;
  if (!node.curved && ctx.glossFilter == GlossFilter::Gaussian)
    gloss.mirrorPlane = transformPlane(view.pass.viewMatrix, view.mirrorPlane);
  gloss.gridSize = glm::ivec2(view.gridWidth, view.gridHeight);
  gloss.gridOffset = view.mapOffset;
  const int pass = ctx.timeline.beginPass(PassKind::Gloss, child, node.reflector);
  ctx.gloss->apply(color, depth, scissorInTarget(view), gloss, sigma);
  ctx.timeline.endPass(pass);
}

// Orders `objects` by the distance from `eye` to the nearest point of each one's world box.
inline void sortNearestFirst(const Scene& scene, const glm::vec3& eye, std::vector<int>& objects) {
  if (objects.size() < 2) return;
  std::vector<std::pair<float, int>> keyed;
  for (int object : objects) {
    const Object& o = scene.objects[static_cast<std::size_t>(object)];
    const Aabb box = worldBox(scene.meshes[static_cast<std::size_t>(o.mesh)], o.world);
    const glm::vec3 nearest = glm::clamp(eye, box.min, box.max);
    keyed.emplace_back(glm::dot(nearest - eye, nearest - eye), object);
  }
  std::stable_sort(keyed.begin(), keyed.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t i = 0; i < objects.size(); ++i) objects[i] = keyed[i].second;
}

// Draws the objects of node `node`'s view other than its traced children (TreeView::plain)
// with the pass already begun for that view. Curved reflectors show their environment maps
// (ctx.curved) in views that may still reflect (core/render/README.md, "Curved reflectors");
// at the depth limit R = 0 like a planar reflector's.
inline void drawPlainObjects(FrameContext& ctx, int node) {
  const int level = ctx.tree.nodes[static_cast<std::size_t>(node)].level;
  const bool curvedHere = ctx.curved != nullptr && level < ctx.tree.settings.maxDepth;
  const ReflectionInput none;
  std::vector<int> tracedObjects;
  for (int object : ctx.tree.viewOf(node).plain) {
    const std::size_t index = static_cast<std::size_t>(object);
    if (curvedHere && (*ctx.curved)[index].lookup == ReflectionLookup::Traced) {
      tracedObjects.push_back(object);
      continue;
    }
    ctx.forward.drawObject(ctx.gpu, ctx.scene, index, curvedHere ? (*ctx.curved)[index] : none);
  }
  // Traced reflectors last: what hides them is in the depth buffer already, so the early depth
  // test (forward.frag.glsl LOOKUP 7) keeps their hidden fragments from tracing; and nearest
  // first (by their world boxes' nearest points to the eye), so that one traced reflector seldom
  // traces pixels another in front of it covers later. Each ray may reflect as often as this
  // view's depth has left, and each draw is its own pass (the trace's time).
  sortNearestFirst(ctx.scene, ctx.tree.viewOf(node).pass.eye, tracedObjects);
  for (int object : tracedObjects) {
    const std::size_t index = static_cast<std::size_t>(object);
    ReflectionInput traced = (*ctx.curved)[index];
    traced.traceDepth = ctx.tree.settings.maxDepth - level - 1;
    traced.traceLevel = level;
    const int pass = ctx.timeline.beginPass(PassKind::Trace, node, object);
    ctx.forward.drawObject(ctx.gpu, ctx.scene, index, traced);
    ctx.timeline.endPass(pass);
  }
}

// How a view draws tree node `child`'s reflector with the map its view was rendered into
// (mapWidth x mapHeight texels), into a target whose grid is the parent view's
// (targetWidth x targetHeight = TreeView::gridWidth x gridHeight): texel for pixel when the
// child's grid is the target's and both sit at the origin, else a bilinear lookup through the
// child's grid and map offset (area-scaled maps), or by direction for a curved reflector's
// sphere map.
inline ReflectionInput mapInput(const ReflectionTree& tree, int child, const gl::Texture& map,
                                int mapWidth, int mapHeight, int targetWidth, int targetHeight) {
  ReflectionInput input;
  input.map = &map;
  input.targetSize = glm::ivec2(targetWidth, targetHeight);
  const ReflectionNode& node = tree.nodes[static_cast<std::size_t>(child)];
  if (node.curved) {
    const TreeView& view = tree.viewOf(child);
    if (view.pass.ball) {
      // Only the rotation matters (directions, w = 0); the rows carry the disk's scale.
      input.lookup = ReflectionLookup::SphereBall;
      glm::mat4 scale(1.0f);
      scale[0][0] = view.pass.ball->scale.x;
      scale[1][1] = view.pass.ball->scale.y;
      input.sphereViewProj = scale * view.pass.viewMatrix;
    } else {
      input.lookup = ReflectionLookup::SphereMap;
      input.sphereViewProj = view.pass.projection * view.pass.viewMatrix;
    }
    input.sphereWindow = glm::vec4(
        static_cast<float>(view.gridWidth) / static_cast<float>(mapWidth),
        static_cast<float>(view.gridHeight) / static_cast<float>(mapHeight),
        0.5f / static_cast<float>(view.gridWidth), 0.5f / static_cast<float>(view.gridHeight));
    return input;
  }
  // Window position w of the target -> the parent's grid (w + parent offset) -> the child's
  // grid (times childGrid / parentGrid) -> the map's texels (minus the child's offset).
  const TreeView& c = tree.viewOf(child);
  const TreeView& parent = tree.viewOf(node.parent);
  const glm::vec2 mapSize(static_cast<float>(mapWidth), static_cast<float>(mapHeight));
  const glm::vec2 ratio(static_cast<float>(c.gridWidth) / static_cast<float>(targetWidth),
                        static_cast<float>(c.gridHeight) / static_cast<float>(targetHeight));
  input.mapScale = glm::vec2(static_cast<float>(c.gridWidth), static_cast<float>(c.gridHeight)) /
                   mapSize;
  input.mapOffset = (glm::vec2(parent.mapOffset) * ratio - glm::vec2(c.mapOffset)) / mapSize;
  const bool samePixels = c.gridWidth == targetWidth && c.gridHeight == targetHeight &&
                          c.gridWidth == mapWidth && c.gridHeight == mapHeight &&
                          c.mapOffset == glm::ivec2(0) && parent.mapOffset == glm::ivec2(0);
  input.lookup = samePixels ? ReflectionLookup::TexelFetch : ReflectionLookup::Scaled;
  return input;
}

}  // namespace specula
