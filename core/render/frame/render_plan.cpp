// The render plan (see render_plan.h).
#include "core/render/frame/render_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/render/curved/traced_reflections.h"
#include "core/render/frame/frame_stats.h"
#include "core/render/planar/reflection_tree.h"
#include "core/render/scene_renderer.h"

namespace specula {
namespace {

// Does any vertex of `o` lie in front of the plane n . x = d, beyond a rounding margin?
bool reachesInFront(const Scene& scene, const Object& o, const glm::vec3& n, float d) {
  const Mesh& mesh = scene.meshes[static_cast<std::size_t>(o.mesh)];
  for (const glm::vec3& p : mesh.positions) {
    const glm::vec3 w(o.world * glm::vec4(p, 1.0f));
    const float side = glm::dot(n, w) - d;
    if (side > 1e-5f * (glm::length(w) + std::abs(d)) + 1e-30f) return true;
  }
  return false;
}

// The traced method's buffers: every mesh once (its vertices, triangles, leaf records and a
// tree of at most 2n nodes), the objects' instances and top level (one leaf each: at most 2n
// nodes), every image's texels (8 bytes each, decoded) with a third more for a mip chain
// (core/render/curved/traced_reflections.cpp).
void planTrace(const Scene& scene, RenderPlan& plan) {
  plan.traced = true;
  constexpr std::size_t kTriangleBytes = sizeof(glm::uvec4);  // its vertex indices
  constexpr std::size_t kLeafBytes = 3 * sizeof(glm::uvec4);  // its triangle's corners
  std::size_t bytes = scene.objects.size() * (sizeof(TraceInstanceRecord) + 2 * sizeof(BvhNode)) +
                      (scene.materials.size() + 1) * sizeof(TraceMaterialRecord);
  for (const Mesh& mesh : scene.meshes) {
    const std::size_t triangles = mesh.triangleCount();
    plan.traceTriangles += static_cast<int>(triangles);
    bytes += mesh.positions.size() * sizeof(TraceVertexRecord) +
             triangles * (kTriangleBytes + kLeafBytes + 2 * sizeof(BvhNode));
  }
  for (const ImageData& image : scene.images)
    bytes += static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 8 * 4 / 3;
  plan.traceBytes = bytes;
}

}  // namespace

CurvedChoice chooseCurved(const Scene& scene, const RenderSettings& settings, bool canTrace) {
  if (settings.curved != CurvedMethod::Auto) return {settings.curved, {}};
  const bool reflects = std::any_of(scene.objects.begin(), scene.objects.end(),
                                    [&](const Object& o) { return traceableCurved(scene, o); });
  if (settings.method == ReflectionMethod::Stencil)
    return {CurvedMethod::ViewIndependent, "the stencil method draws no curved reflections"};
  if (!reflects) return {CurvedMethod::ViewIndependent, "no curved reflector"};
  if (settings.effectiveDepth(scene.defaultDepth) <= 0)
    return {CurvedMethod::ViewIndependent, "depth 0: nothing is reflected"};
  if (!canTrace)
    return {CurvedMethod::ViewIndependent,
            "this GL has too few fragment storage buffers, texture or image units to trace; maps instead"};
  return {CurvedMethod::Traced, "the reference's image on curved reflectors, and this GL can trace"};
}

RenderPlan planRender(const Scene& scene, const RenderSettings& settings, bool canTrace) {
  RenderPlan plan;
  plan.depth = settings.effectiveDepth(scene.defaultDepth);
  plan.animated = !scene.animations.empty();
  plan.curved = chooseCurved(scene, settings, canTrace);
  const CurvedMethod curved = plan.curved.method;
  const bool stencil = settings.method == ReflectionMethod::Stencil;
  const bool tracing = settings.method == ReflectionMethod::ReflectionTracing;
  const bool viewDependent = curved == CurvedMethod::ViewDependent && !stencil;
  const bool viewIndependent = curved == CurvedMethod::ViewIndependent && !stencil;

  std::vector<int> chain;  // reflectors that take part in the recursion
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    if (traceablePlanar(scene, o)) {
      ++plan.planarReflectors;
      chain.push_back(static_cast<int>(i));
      if (o.roughness > 0.0f) ++plan.glossyReflectors;
    } else if (traceableCurved(scene, o)) {
      ++plan.curvedReflectors;
      if (viewDependent) {
        chain.push_back(static_cast<int>(i));
        if (o.roughness > 0.0f) ++plan.glossyReflectors;
      }
    }
  }
  if (plan.depth <= 0) plan.glossyReflectors = 0;

  // Longest chain, breadth first over path lengths: reach[j] = a path of k reflectors ends at j.
  // Each step asks only until one reflector of the path's ends sees j, so a scene of many mirrors
  // that see each other costs about n tests a level instead of n^2.
  const std::size_t n = chain.size();
  const auto sees = [&](std::size_t a, std::size_t b) {
    if (a == b) return false;  // no reflector sees itself (planar: its plane; curved: objref)
    const Object& from = scene.objects[static_cast<std::size_t>(chain[a])];
    const Object& to = scene.objects[static_cast<std::size_t>(chain[b])];
    return from.reflector == ReflectorClass::Curved ||
           reachesInFront(scene, to, from.planeNormal, from.planeDistance);
  };
  std::vector<char> reach(n, 1);
  for (int k = 1; k <= plan.depth && std::find(reach.begin(), reach.end(), 1) != reach.end(); ++k) {
    plan.reachableDepth = k;
    std::vector<char> next(n, 0);
    for (std::size_t b = 0; b < n; ++b)
      for (std::size_t a = 0; a < n && !next[b]; ++a) next[b] = reach[a] && sees(a, b);
    reach = std::move(next);
  }

  SceneRenderer::mapSizeFor(settings.width, settings.height, settings.mapSize, plan.mapWidth,
                            plan.mapHeight);
  const std::size_t texels =
      static_cast<std::size_t>(plan.mapWidth) * static_cast<std::size_t>(plan.mapHeight);
  if (tracing) {
    // A chain of L levels takes L traced reflections: never more levels than the budget.
    plan.mapLevels = std::min(plan.reachableDepth, std::max(settings.maxReflections, 0));
    plan.mapBytes = static_cast<std::size_t>(plan.mapLevels) * texels *
                    (mapColorBytesPerTexel() + mapDepthBytesPerTexel());
  }
  if (viewIndependent && plan.depth > 0) {
    plan.envMaps = plan.curvedReflectors;
    const std::size_t face =
        static_cast<std::size_t>(settings.envSize) * static_cast<std::size_t>(settings.envSize);
    const std::size_t perMap = (settings.envMap == EnvMap::Cube ? 6 : 2) * face * 8;  // RGBA16F
    plan.envBytes = static_cast<std::size_t>(plan.envMaps) * 2 * perMap;
    // One face target and one planar tracer serve every map (CubeReflections::renderFace); the
    // face itself is the first bounce, so its trees go depth - 1 levels deeper.
    if (plan.envMaps > 0) {
      const std::size_t levels =
          plan.planarReflectors > 0 ? static_cast<std::size_t>(plan.depth - 1) : 0;
      plan.envFaceBytes =
          face * (mapColorBytesPerTexel() + mapDepthBytesPerTexel()) * (1 + levels);
    }
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      const Object& o = scene.objects[i];
      if (!traceableCurved(scene, o)) continue;
      const int object = static_cast<int>(i);
      plan.lookups.push_back({object, objectName(scene, o),
                              chooseCorrection(scene, object, settings.envCorrection,
                                               settings.envSize, settings.envMap)});
    }
  }
  if (curved == CurvedMethod::Traced && !stencil && plan.depth > 0 &&
      plan.curvedReflectors > 0)
    planTrace(scene, plan);
  if (settings.gloss && plan.glossyReflectors > 0 && !stencil) {
    plan.glossFilter = true;
    plan.glossBytes = texels * 8;  // one RGBA16F intermediate at map size
  }
  return plan;
}

std::string formatPlanText(const RenderPlan& plan) {
  char line[256];
  std::string out;
  std::snprintf(line, sizeof line,
                "plan        depth %d, reachable %d (%d planar, %d curved, %d glossy reflectors)\n",
                plan.depth, plan.reachableDepth, plan.planarReflectors, plan.curvedReflectors,
                plan.glossyReflectors);
  out += line;
  out += std::string("            curved method: ") + toString(plan.curved.method);
  out += plan.curved.reason.empty() ? "\n" : " (auto: " + plan.curved.reason + ")\n";
  std::snprintf(line, sizeof line, "            reflection maps: %d levels at %dx%d, %zu bytes\n",
                plan.mapLevels, plan.mapWidth, plan.mapHeight, plan.mapBytes);
  out += line;
  std::snprintf(line, sizeof line,
                "            environment maps: %d, %zu bytes (+ at most %zu for the face target "
                "and the planar maps inside faces)\n",
                plan.envMaps, plan.envBytes, plan.envFaceBytes);
  out += line;
  for (const CurvedLookup& l : plan.lookups) {
    out += "            lookup [" + std::to_string(l.object) + "] " + l.name + ": " +
           toString(l.choice.correction) + " (" + l.choice.reason + ")\n";
  }
  if (plan.traced) {
    std::snprintf(line, sizeof line,
                  "            traced curved reflections: BVH over %d triangles, %zu bytes\n",
                  plan.traceTriangles, plan.traceBytes);
    out += line;
  }
  std::snprintf(line, sizeof line, "            gloss filter: %s, %zu bytes\n",
                plan.glossFilter ? "yes" : "no", plan.glossBytes);
  out += line;
  std::snprintf(line, sizeof line, "            total %zu bytes; %s\n", plan.totalBytes(),
                plan.animated ? "animated: maps may regenerate every frame"
                              : "static: maps regenerate only on change");
  out += line;
  return out;
}

}  // namespace specula
