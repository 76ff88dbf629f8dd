// Building the reflection tree of a frame (see reflection_tree.h and core/render/README.md).
//
// Sections: helpers · mirrored views · the tree.
#include "core/render/planar/reflection_tree.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "core/render/curved/ball_map.h"
#include "core/render/frame/projection.h"
#include "core/render/passes/gloss_blur.h"

namespace specula {

const char* toString(CullReason reason) {
  switch (reason) {
    case CullReason::None: return "rendered";
    case CullReason::Self: return "self";
    case CullReason::BackFacing: return "back-facing";
    case CullReason::OutsideFrustum: return "outside frustum";
    case CullReason::DepthLimit: return "depth limit";
    case CullReason::Budget: return "budget";
    case CullReason::Contribution: return "below cut-off";
  }
  return "unknown";
}

std::vector<int> ReflectionTree::reflectionsPerLevel() const {
  std::vector<int> counts(static_cast<std::size_t>(std::max(settings.maxDepth, 0)), 0);
  for (const ReflectionNode& n : nodes) {
    if (n.status != NodeStatus::Rendered || n.level < 1) continue;
    if (n.level <= static_cast<int>(counts.size())) ++counts[static_cast<std::size_t>(n.level - 1)];
  }
  return counts;
}

int ReflectionTree::renderedReflections() const {
  int count = 0;
  for (const ReflectionNode& n : nodes) count += n.status == NodeStatus::Rendered && n.level > 0;
  return count;
}

int ReflectionNode::culledCount() const {
  int count = 0;
  for (int c : culled) count += c;
  return count;
}

int ReflectionTree::deepestLevel() const {
  int deepest = 0;
  for (const ReflectionNode& n : nodes)
    if (n.status == NodeStatus::Rendered) deepest = std::max(deepest, n.level);
  return deepest;
}

std::size_t ReflectionTree::bytes() const {
  std::size_t total = sizeof(ReflectionTree) + nodes.capacity() * sizeof(ReflectionNode) +
                      views.capacity() * sizeof(TreeView) +
                      (planarReflectors.capacity() + curvedReflectors.capacity()) * sizeof(int);
  for (const ReflectionNode& n : nodes) total += n.children.capacity() * sizeof(int);
  for (const TreeView& v : views) {
    total += v.frustum.capacity() * sizeof(glm::vec4) + v.plain.capacity() * sizeof(int);
    if (v.lens.name.capacity() > std::string().capacity()) total += v.lens.name.capacity();
  }
  return total;
}

NodePath ReflectionTree::pathOf(int node) const {
  NodePath path;
  for (int n = node; n > 0; n = nodes[static_cast<std::size_t>(n)].parent)
    path.push_back(nodes[static_cast<std::size_t>(n)].reflector);
  std::reverse(path.begin(), path.end());
  return path;
}

ScaleHistory scaleHistoryOf(const ReflectionTree& tree) {
  ScaleHistory history;
  for (std::size_t i = 1; i < tree.nodes.size(); ++i) {
    if (tree.nodes[i].status == NodeStatus::Rendered)
      history[tree.pathOf(static_cast<int>(i))] = tree.nodes[i].scaleStep;
  }
  return history;
}

double scaleOfStep(int step) {
  return std::exp2(-static_cast<double>(std::clamp(step, 0, kMaxScaleStep)) / kScaleStepsPerOctave);
}

int chooseScaleStep(int finest, int previous) {
  if (finest < 0) return -1;
  if (previous >= finest && previous <= finest + 1) return previous;
  return finest;
}

long long fullTreeReflections(long long planar, int depth) {
  constexpr long long kCap = 1LL << 62;
  long long total = 0;
  long long levelCount = planar;  // reflections at level k + 1
  for (int k = 0; k < depth && levelCount > 0; ++k) {
    total = levelCount >= kCap - total ? kCap : total + levelCount;
    if (planar - 1 <= 0) break;
    levelCount = levelCount > kCap / (planar - 1) ? kCap : levelCount * (planar - 1);
  }
  return total;
}

PixelRect convertRect(const PixelRect& r, int fromWidth, int fromHeight, int toWidth,
                      int toHeight) {
  if (fromWidth == toWidth && fromHeight == toHeight) return r;
  if (r.empty()) return {};
  const auto scaled = [](int v, int from, int to, bool up) {
    const double x = static_cast<double>(v) * to / from;
    return static_cast<int>(up ? std::ceil(x) + 1.0 : std::floor(x) - 1.0);
  };
  PixelRect out{std::clamp(scaled(r.x0, fromWidth, toWidth, false), 0, toWidth),
                std::clamp(scaled(r.y0, fromHeight, toHeight, false), 0, toHeight),
                std::clamp(scaled(r.x1, fromWidth, toWidth, true), 0, toWidth),
                std::clamp(scaled(r.y1, fromHeight, toHeight, true), 0, toHeight)};
  if (out.empty()) out = PixelRect{};
  return out;
}

// ---------------------------------------------------------------------------------------------
// Helpers

bool degenerateTransform(const Object& o) {
  const float det = glm::determinant(glm::mat3(o.world));
  return det == 0.0f || !std::isfinite(det);
}

namespace {

// A lit reflector of class `kind` that reflects something and can be drawn.
bool traceableAs(const Scene& scene, const Object& o, ReflectorClass kind) {
  if (o.reflector != kind || !(o.reflectivity > 0.0f) || degenerateTransform(o)) return false;
  return !scene.materialOf(scene.meshes[static_cast<std::size_t>(o.mesh)]).unlit;
}

}  // namespace

bool traceablePlanar(const Scene& scene, const Object& o) {
  return traceableAs(scene, o, ReflectorClass::Planar);
}

bool traceableCurved(const Scene& scene, const Object& o) {
  return traceableAs(scene, o, ReflectorClass::Curved);
}

namespace {

struct Sphere {
  glm::vec3 centre{0.0f};
  float radius = 0.0f;
};

Sphere boundingSphere(const Scene& scene, const Object& o) {
  const Mesh& mesh = scene.meshes[static_cast<std::size_t>(o.mesh)];
  const glm::vec3 c = 0.5f * (mesh.boundsMin + mesh.boundsMax);
  const float r = 0.5f * glm::length(mesh.boundsMax - mesh.boundsMin);
  const glm::mat3 m(o.world);
  const float scale = std::max({glm::length(m[0]), glm::length(m[1]), glm::length(m[2])});
  // A little slack: the sphere test must never cull what rasterisation would still draw.
  return {glm::vec3(o.world * glm::vec4(c, 1.0f)), r * scale * 1.001f + 1e-30f};
}

// World-space triangles of a reflector, zero-area ones dropped.
std::vector<glm::vec3> worldTriangles(const Scene& scene, const Object& o) {
  const Mesh& mesh = scene.meshes[static_cast<std::size_t>(o.mesh)];
  std::vector<glm::vec3> out;
  out.reserve(mesh.indices.size());
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    glm::vec3 w[3];
    for (int k = 0; k < 3; ++k)
      w[k] = glm::vec3(
          o.world * glm::vec4(mesh.positions[mesh.indices[t + static_cast<std::size_t>(k)]], 1.0f));
    if (glm::length(glm::cross(w[1] - w[0], w[2] - w[0])) == 0.0f) continue;
    out.insert(out.end(), w, w + 3);
  }
  return out;
}

// Is the plane n . x = d seen from its front side (the side it faces) by `view`?
bool facesView(const TreeView& view, const glm::vec3& n, float d) {
  if (!view.perspective) return glm::dot(n, view.forward) < -1e-6f;
  const float side = glm::dot(n, view.pass.eye);
  // Relative to the magnitudes involved, so that 1 mm and 10 km scenes behave alike; an eye
  // in the plane (up to rounding) sees the reflector edge-on: nothing to reflect.
  const float tolerance = 1e-6f * std::max({std::abs(side), std::abs(d), 1e-30f});
  return side - d > tolerance;
}

// The reflector's visible part in `view`: its triangles clipped to the frustum, in pixels of a
// gridWidth x gridHeight grid: the bounds within the view's scissor (empty when nothing is
// left) and the clipped polygons' projected area (their sum: an upper bound of their union),
// at most the bounds' area. A ball-map view (pass.ball) projects non-linearly: whatever is left
// after the clipping is bounded by the image of the reflector's bounding sphere
// (ballSphereBounds), its area by that box's.
// In a mirrored view the mirror plane is moved forward by a margin far above float rounding
// at the reflector's coordinates (`sphere`), so that a reflector merely touching the mirror
// (sharing an edge, or coplanar) clips to nothing rather than to a sliver of rounding error.
struct ClippedShape {
  PixelRect bounds;
  double area = 0.0;
};

ClippedShape clippedShape(const std::vector<glm::vec3>& triangles, const Sphere& sphere,
                          const TreeView& view, int gridWidth, int gridHeight) {
  std::vector<glm::vec4> planes = view.frustum;
  if (view.mirror) {
    glm::vec4 plane = view.mirrorPlane;
    plane.w -= 1e-5f * (glm::length(sphere.centre) + sphere.radius);
    planes.push_back(plane);
  }
  const glm::mat4 viewProj = view.pass.projection * view.pass.viewMatrix;
  std::vector<glm::vec3> points;
  double area = 0.0;
  bool areaKnown = true;
  const bool ball = view.pass.ball.has_value();
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
    std::vector<glm::vec3> clipped =
        clipPolygon({triangles[t], triangles[t + 1], triangles[t + 2]}, planes);
    if (ball) {
      points.insert(points.end(), clipped.begin(), clipped.end());
      continue;
    }
    // Shoelace formula over the projected polygon, in grid pixels.
    double twice = 0.0;
    glm::dvec2 previous(0.0);
    for (std::size_t k = 0; k <= clipped.size() && !clipped.empty(); ++k) {
      const glm::vec4 c = viewProj * glm::vec4(clipped[k % clipped.size()], 1.0f);
      if (!(c.w > 1e-30f)) areaKnown = false;  // on the eye plane: bounded by the rectangle
      const glm::dvec2 p((c.x / c.w * 0.5 + 0.5) * gridWidth, (c.y / c.w * 0.5 + 0.5) * gridHeight);
      if (k > 0) twice += previous.x * p.y - p.x * previous.y;
      previous = p;
    }
    area += 0.5 * std::abs(twice);
    points.insert(points.end(), clipped.begin(), clipped.end());
  }
  if (points.empty()) return {};
  if (ball) {
    const glm::vec3 centre(view.pass.viewMatrix * glm::vec4(sphere.centre, 1.0f));
    const PixelRect bounds =
        ballSphereBounds(centre, sphere.radius, *view.pass.ball, gridWidth, gridHeight)
            .intersect(view.scissor);
    return {bounds, static_cast<double>(bounds.area())};
  }
  ClippedShape shape;
  shape.bounds = screenBounds(points, viewProj, gridWidth, gridHeight).intersect(view.scissor);
  const double rectArea = static_cast<double>(shape.bounds.area());
  shape.area = areaKnown && std::isfinite(area) ? std::min(area, rectArea) : rectArea;
  return shape;
}

// r * max(tint) * max(base colour factor): the most of R the reflector's shading passes on
// (r * tint * A, core/SHADING.md "Radiance"; A's texture and vertex colours are at most 1).
float reflectanceOf(const Scene& scene, const Object& o) {
  const glm::vec4 base = scene.materialOf(scene.meshes[static_cast<std::size_t>(o.mesh)]).baseColorFactor;
  return o.reflectivity * std::max({o.tint.r, o.tint.g, o.tint.b, 0.0f}) *
         std::max({base.r, base.g, base.b, 0.0f});
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Mirrored views

TreeView mirrorView(const TreeView& parent, const glm::vec3& n, float d, const glm::vec3& boundsLo,
                    const glm::vec3& boundsHi) {
  const Camera& camera = parent.lens;
  const float aspect = parent.aspect;
  const glm::mat4 reflection = reflectionMatrix(n, d);
  TreeView child;
  child.lens = parent.lens;
  child.aspect = parent.aspect;
  child.pass.viewMatrix = parent.pass.viewMatrix * reflection;
  child.pass.eye = glm::vec3(reflection * glm::vec4(parent.pass.eye, 1.0f));
  child.pass.mirrored = !parent.pass.mirrored;
  child.forward = glm::reflect(parent.forward, n);
  child.perspective = parent.perspective;
  if (parent.pass.ball) {
    // Inside a ball map the mirrored view keeps its mapping (a function of the direction from
    // the map's centre, so texel for texel with the parent); no oblique ball exists, so the
    // mirror is a clip plane, as in a paraboloid half.
    child.pass.ball = parent.pass.ball;
    child.pass.projection = parent.pass.projection;
    child.pass.clipPlane = planeFromNormalDistance(n, d);
    child.oblique = false;
    return child;
  }

  const glm::vec4 worldPlane = planeFromNormalDistance(n, d);
  const glm::vec4 viewPlane = transformPlane(child.pass.viewMatrix, worldPlane);
  // The view-space depth range of the scene's bounds: what the mirrored view must contain.
  float zLo = std::numeric_limits<float>::max();
  float zHi = -std::numeric_limits<float>::max();
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 c((corner & 1) ? boundsHi.x : boundsLo.x,
                      (corner & 2) ? boundsHi.y : boundsLo.y,
                      (corner & 4) ? boundsHi.z : boundsLo.z);
    const float z = (child.pass.viewMatrix * glm::vec4(c, 1.0f)).z;
    zLo = std::min(zLo, z);
    zHi = std::max(zHi, z);
  }

  if (!camera.perspective) {
    // Parallel rays stay parallel: an orthographic mirrored view whose depth range spans the
    // whole scene (even behind the virtual camera: the clip plane removes what lies behind the
    // mirror, and nothing else in front of the mirror may be lost).
    const float margin =
        0.01f * (zHi - zLo) + 1e-6f * std::max(std::abs(zLo), std::abs(zHi)) + 1e-30f;
    const float nearPlane = -zHi - margin;
    const float farPlane = -zLo + margin;
    child.pass.projection = projectionMatrix(camera, aspect);
    child.pass.projection[2][2] = 1.0f / (farPlane - nearPlane);
    child.pass.projection[3][2] = farPlane / (farPlane - nearPlane);
    child.pass.clipPlane = worldPlane;
    child.oblique = false;
    return child;
  }

  Camera lens = camera;
  lens.zfar = 0.0f;  // reflected rays are unbounded: an infinite far plane
  const glm::mat4 infinite = projectionMatrix(lens, aspect);
  const float farDistance = std::max(-zLo, 4.0f * camera.znear) * 1.01f;
  if (auto oblique = obliqueProjection(infinite, viewPlane, farDistance)) {
    child.pass.projection = *oblique;
    child.oblique = true;
    return child;
  }
  // Fallback: a clip plane on the mirror and a near plane closer than any point in front of
  // it. A point on the kept side is at least h (the eye's distance to the plane) from the eye,
  // so its view depth is at least h * cos(the widest angle of the frustum).
  const float h = -viewPlane.w;
  const float tanX = 1.0f / infinite[0][0];
  const float tanY = 1.0f / infinite[1][1];
  const float cosWidest = 1.0f / std::sqrt(1.0f + tanX * tanX + tanY * tanY);
  lens.znear = std::max(std::min(camera.znear, 0.5f * h * cosWidest), 1e-30f);
  child.pass.projection = projectionMatrix(lens, aspect);
  child.pass.clipPlane = worldPlane;
  child.oblique = false;
  return child;
}

TreeView sphereMapView(const glm::vec3& centre, float radius, const glm::vec3& eye,
                       const glm::vec3& fallbackForward, float fovDegrees, float aspect) {
  glm::vec3 towardEye = eye - centre;
  const float distance = glm::length(towardEye);
  // An eye at the centre (up to rounding at the centre's magnitude) gives no direction.
  const float tiny = 1e-6f * (glm::length(centre) + radius) + 1e-30f;
  towardEye = distance > tiny && std::isfinite(distance) ? towardEye / distance
                                                         : -glm::normalize(fallbackForward);
  // Any up vector not parallel to the view direction: the map is looked up by direction.
  const glm::vec3 up = std::abs(towardEye.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  TreeView view;
  view.pass.viewMatrix = glm::lookAt(centre, centre + towardEye, up);
  view.pass.eye = centre;
  view.pass.mirrored = false;
  view.forward = towardEye;
  view.perspective = true;
  view.sphereMap = true;
  Camera lens;
  lens.name = "sphere map";
  lens.perspective = true;
  // fovDegrees across the smaller dimension; Camera::yfov is vertical.
  const float half = 0.5f * glm::radians(std::clamp(fovDegrees, 1.0f, 170.0f));
  lens.yfov = aspect >= 1.0f ? 2.0f * half : 2.0f * std::atan(std::tan(half) / aspect);
  // Inside the bounding sphere only the reflector itself could be seen (hidden in its own map).
  lens.znear = std::max(0.01f * radius, 1e-30f);
  lens.zfar = 0.0f;
  view.lens = lens;
  view.aspect = aspect;
  view.pass.projection = projectionMatrix(lens, aspect);
  return view;
}

TreeView ballMapView(const glm::vec3& centre, float radius, const glm::vec3& eye,
                     const glm::vec3& fallbackForward, int gridWidth, int gridHeight) {
  const float aspect = static_cast<float>(std::max(gridWidth, 1)) /
                       static_cast<float>(std::max(gridHeight, 1));
  TreeView view = sphereMapView(centre, radius, eye, fallbackForward, 90.0f, aspect);
  const float distance = glm::length(eye - centre);
  const BallProjection ball = ballProjection(gridWidth, gridHeight, radius,
                                             std::isfinite(distance) ? distance : 0.0f,
                                             view.lens.znear);
  view.pass.ball = ball;
  // The linear stand-in (TreeView::sphereMap): focal length 1/2 of the disk's radius, the
  // ball's density at its centre (|dq/dphi| = 1/2).
  view.lens.yfov = 2.0f * std::atan(2.0f / ball.scale.y);
  view.pass.projection = projectionMatrix(view.lens, aspect);
  return view;
}

// ---------------------------------------------------------------------------------------------
// The tree

namespace {

// ReflectionNode::reflectance, screenArea and screenRect of `child` (see reflection_tree.h),
// seen in `parent`'s view whose grid is gridWidth x gridHeight. A sphere map's grid is not the
// screen's: what is seen in it is bounded by the curved reflector's own screen area.
void measureContribution(const ReflectionNode& parent, const TreeView& parentView,
                         const ClippedShape& shape, float reflectance, int gridWidth,
                         int gridHeight, const TreeSettings& settings, ReflectionNode& child) {
  child.reflectance = parent.reflectance * reflectance;
  if (shape.bounds.empty()) return;
  if (parentView.sphereMap) {
    child.screenRect = parent.screenRect;
    child.screenArea = parent.screenArea;
    return;
  }
  child.screenRect = convertRect(shape.bounds, gridWidth, gridHeight, settings.width,
                                 settings.height)
                         .intersect(parent.screenRect);
  const double toScreen = static_cast<double>(settings.width) * settings.height /
                          (static_cast<double>(gridWidth) * gridHeight);
  child.screenArea = static_cast<float>(
      std::min({shape.area * toScreen, static_cast<double>(child.screenRect.area()),
                static_cast<double>(parent.screenArea)}));
}

// The grid of area-scale step `step` (a fraction of the screen) and `bounds` (in a grid of
// gridWidth x gridHeight) converted to it: the scissor it would need.
PixelRect scissorAtStep(const PixelRect& bounds, int gridWidth, int gridHeight, int step,
                        const TreeSettings& settings, int& stepWidth, int& stepHeight) {
  const double scale = scaleOfStep(step);
  stepWidth = std::max(1, static_cast<int>(std::lround(scale * settings.width)));
  stepHeight = std::max(1, static_cast<int>(std::lround(scale * settings.height)));
  return convertRect(bounds, gridWidth, gridHeight, stepWidth, stepHeight);
}

bool fitsInMap(const PixelRect& scissor, const TreeSettings& settings) {
  return scissor.width() <= settings.mapWidth && scissor.height() <= settings.mapHeight;
}

// The maps' own grid against the screen's (1 at maps of screen size, smaller with --map-size).
double mapScaleOf(const TreeSettings& settings) {
  return std::min(static_cast<double>(settings.mapWidth) / settings.width,
                  static_cast<double>(settings.mapHeight) / settings.height);
}

// Area-scaled maps: the step at which a planar child has the density of its parent's grid
// (gridHeight rows, the screen's being settings.height), when that grid is coarser than the
// map's own (a scaled sphere map, a glossy map at its lobe's grid): a finer child would hold
// detail its parent cannot show. -1 otherwise.
int parentStepFor(int gridHeight, const TreeSettings& settings) {
  const double own = mapScaleOf(settings);
  const double parent = static_cast<double>(gridHeight) / settings.height;
  if (!(parent < own * 0.9999)) return -1;
  return std::clamp(static_cast<int>(std::ceil(-std::log2(parent) * kScaleStepsPerOctave - 1e-6)),
                    0, kMaxScaleStep);
}

// Area-scaled maps: the step of planar node `child` (reflector j, seen in node `parent`'s view
// whose grid is gridWidth x gridHeight): the finest step finer than the map's own grid whose
// scissor fits in the map, with the previous frame's step kept as chooseScaleStep says.
// Glossy reflectors take glossStepFor's grid instead.
int scaleStepFor(const ReflectionTree& tree, int parent, int j, const Object& o,
                 const ReflectionNode& child, int gridWidth, int gridHeight,
                 const TreeSettings& settings) {
  if (!settings.areaScaling || !settings.culling || o.roughness > 0.0f) return -1;
  if (const int coarse = parentStepFor(gridHeight, settings); coarse >= 0) return coarse;
  // The map's own scale against the screen's: only finer steps are worth a different grid.
  const double own = mapScaleOf(settings);
  int finest = -1;
  for (int step = 0; step <= kMaxScaleStep && scaleOfStep(step) > own * 1.0001; ++step) {
    int w = 0, h = 0;
    if (fitsInMap(scissorAtStep(child.bounds, gridWidth, gridHeight, step, settings, w, h),
                  settings)) {
      finest = step;
      break;
    }
  }
  int previous = -1;
  if (settings.scaleHistory != nullptr) {
    NodePath path = tree.pathOf(parent);
    path.push_back(j);
    const auto found = settings.scaleHistory->find(path);
    if (found != settings.scaleHistory->end()) previous = found->second;
  }
  int chosen = chooseScaleStep(finest, previous);
  if (chosen >= 0 && chosen != finest) {  // the kept step must still be finer and fit
    int w = 0, h = 0;
    if (!(scaleOfStep(chosen) > own * 1.0001) ||
        !fitsInMap(scissorAtStep(child.bounds, gridWidth, gridHeight, chosen, settings, w, h),
                   settings))
      chosen = finest;
  }
  return chosen;
}

// Area-scaled maps, a glossy planar reflector (core/render/README.md, "Glossy maps at the
// lobe's resolution"): the coarsest step, relative to the screen, at which the lobe of
// something infinitely far behind the mirror still spans kGlossSigmaTexels texels (one
// standard deviation), when that is coarser than the map's own grid, and never finer than a
// coarse parent's (parentStepFor); -1 otherwise. Far from
// the mirror the blur removes what a finer grid would add; what the coarser grid loses is the
// sharp band where objects touch the mirror (6 texels: measured in core/render/README.md,
// "Glossy maps at the lobe's resolution").
// The step depends on the lens, the screen and the roughness only, so it needs no
// hysteresis. `projection`: the mirrored view's (its focal length is the parent's lens).
constexpr double kGlossSigmaTexels = 6.0;

int glossStepFor(const Object& o, const glm::mat4& projection, int gridHeight,
                 const TreeSettings& settings) {
  if (!settings.areaScaling || !settings.culling || !settings.gloss || !(o.roughness > 0.0f))
    return -1;
  const int parent = parentStepFor(gridHeight, settings);
  const double sigmaScreen = static_cast<double>(glossLobeSigma(o.roughness)) * 0.5 *
                             std::abs(static_cast<double>(projection[1][1])) * settings.height;
  if (!(sigmaScreen > kGlossSigmaTexels)) return parent;
  const double own = mapScaleOf(settings);
  const int step = std::clamp(
      static_cast<int>(std::floor(std::log2(sigmaScreen / kGlossSigmaTexels) * kScaleStepsPerOctave)),
      0, kMaxScaleStep);
  if (parent >= 0) return std::max(step, parent);
  return scaleOfStep(step) < own * 0.9999 ? step : -1;
}

// Area-scaled maps, a curved reflector's sphere map (looked up by direction, not texel for
// pixel): a fraction 2^(-step / kScaleStepsPerOctave) of the map each way, the coarsest step
// that still gives kSphereTexelsPerPixel texels per screen pixel that shows the reflector
// (`seenPixels`). Hysteresis: the previous step is kept while it is that step or
// one finer. -1: the whole map (area scaling off, or a glossy reflector).
constexpr double kSphereTexelsPerPixel = 2.0;

int sphereStepFor(const ReflectionTree& tree, int parent, int j, const Object& o,
                  double seenPixels, const TreeSettings& settings) {
  if (!settings.areaScaling || !settings.culling || o.roughness > 0.0f) return -1;
  const double needed = kSphereTexelsPerPixel * seenPixels;
  const double whole = static_cast<double>(settings.mapWidth) * settings.mapHeight;
  const double scale = std::sqrt(std::min(1.0, needed / whole));
  const int coarsest = std::clamp(
      static_cast<int>(std::floor(-std::log2(std::max(scale, 1e-30)) * kScaleStepsPerOctave)), 0,
      kMaxScaleStep);
  if (settings.scaleHistory != nullptr) {
    NodePath path = tree.pathOf(parent);
    path.push_back(j);
    const auto found = settings.scaleHistory->find(path);
    if (found != settings.scaleHistory->end() && found->second >= coarsest - 1 &&
        found->second <= coarsest)
      return found->second;
  }
  return coarsest;
}

// The sphere-map view of a curved reflector (bounding sphere `sphere`) seen in `parent`, at
// area-scale step `step` of the map (-1: the whole map): the whole grid, since it is looked up
// by direction, not texel for pixel.
TreeView curvedMapView(const Sphere& sphere, const TreeView& parent, int step,
                       const TreeSettings& settings) {
  const double scale = step >= 0 ? scaleOfStep(step) : 1.0;
  const int width = std::max(1, static_cast<int>(std::lround(scale * settings.mapWidth)));
  const int height = std::max(1, static_cast<int>(std::lround(scale * settings.mapHeight)));
  TreeView map;
  if (settings.sphereProjection == SphereProjection::Ball) {
    map = ballMapView(sphere.centre, sphere.radius, parent.pass.eye, parent.forward, width,
                      height);
    // No frustum: the map sees every direction but the cut cone behind the reflector.
  } else {
    map = sphereMapView(sphere.centre, sphere.radius, parent.pass.eye, parent.forward,
                        settings.sphereFov,
                        static_cast<float>(settings.mapWidth) /
                            static_cast<float>(settings.mapHeight));
    map.frustum = frustumPlanes(map.pass.projection * map.pass.viewMatrix, glm::vec2(-1.0f),
                                glm::vec2(1.0f), false);
  }
  map.gridWidth = width;
  map.gridHeight = height;
  map.scissor = PixelRect{0, 0, width, height};
  return map;
}

}  // namespace

ReflectionTree buildReflectionTree(const Scene& scene, const View& view,
                                   const TreeSettings& settings) {
  ReflectionTree tree;
  tree.settings = settings;
  const float aspect = static_cast<float>(settings.width) / static_cast<float>(settings.height);

  // Per frame: bounding spheres, the traceable reflectors and their world triangles.
  std::vector<Sphere> spheres;
  spheres.reserve(scene.objects.size());
  for (const Object& o : scene.objects) spheres.push_back(boundingSphere(scene, o));
  std::vector<std::vector<glm::vec3>> triangles(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (traceablePlanar(scene, scene.objects[i])) {
      tree.planarReflectors.push_back(static_cast<int>(i));
    } else if (settings.viewDependent && traceableCurved(scene, scene.objects[i])) {
      tree.curvedReflectors.push_back(static_cast<int>(i));
    } else {
      continue;
    }
    if (settings.culling || settings.measureVisibility)
      triangles[i] = worldTriangles(scene, scene.objects[i]);
  }
  // Planar reflectors first, then curved ones: the order children are visited and drawn.
  std::vector<int> reflectors = tree.planarReflectors;
  reflectors.insert(reflectors.end(), tree.curvedReflectors.begin(), tree.curvedReflectors.end());
  glm::vec3 lo, hi;
  scene.worldBounds(lo, hi);

  // The root: the main view.
  TreeView root;
  root.pass.viewMatrix = view.viewMatrix;
  root.pass.projection = projectionMatrix(view.camera, aspect);
  root.pass.eye = view.eye;
  root.lens = view.camera;
  root.aspect = aspect;
  root.perspective = view.camera.perspective;
  root.forward = glm::normalize(glm::vec3(glm::inverse(view.viewMatrix) * glm::vec4(0, 0, -1, 0)));
  root.gridWidth = settings.width;
  root.gridHeight = settings.height;
  root.scissor = PixelRect{0, 0, settings.width, settings.height};
  const bool finiteFar = !view.camera.perspective || view.camera.zfar > view.camera.znear;
  root.frustum = frustumPlanes(root.pass.projection * root.pass.viewMatrix, glm::vec2(-1.0f),
                               glm::vec2(1.0f), finiteFar);
  tree.views.push_back(std::move(root));
  ReflectionNode rootNode;
  rootNode.bounds = PixelRect{0, 0, settings.width, settings.height};
  rootNode.view = 0;
  rootNode.screenRect = rootNode.bounds;
  rootNode.screenArea = static_cast<float>(rootNode.bounds.area());
  tree.nodes.push_back(rootNode);

  int traced = 0;
  std::deque<int> queue = {0};
  while (!queue.empty()) {
    const int index = queue.front();
    queue.pop_front();
    const int level = tree.nodes[static_cast<std::size_t>(index)].level;
    const int self = tree.nodes[static_cast<std::size_t>(index)].reflector;
    const int viewIndex = tree.nodes[static_cast<std::size_t>(index)].view;
    const int gridWidth = tree.views[static_cast<std::size_t>(viewIndex)].gridWidth;
    const int gridHeight = tree.views[static_cast<std::size_t>(viewIndex)].gridHeight;
    std::vector<int> tracedHere;

    for (int j : reflectors) {
      const Object& o = scene.objects[static_cast<std::size_t>(j)];
      const TreeView& parentView = tree.views[static_cast<std::size_t>(viewIndex)];
      const bool curved = o.reflector == ReflectorClass::Curved;
      ReflectionNode child;
      child.reflector = j;
      child.curved = curved;
      child.level = level + 1;
      child.parent = index;
      child.status = NodeStatus::Culled;
      if (j == self) {
        // A planar mirror never sees itself; a curved reflector is hidden in its own sphere
        // map (the paper's objref) and seen again in its children's views.
        child.reason = CullReason::Self;
      } else if (!curved && !facesView(parentView, o.planeNormal, o.planeDistance)) {
        child.reason = CullReason::BackFacing;
      } else {
        ClippedShape shape;
        if (settings.culling) {
          shape = clippedShape(triangles[static_cast<std::size_t>(j)],
                               spheres[static_cast<std::size_t>(j)], parentView, gridWidth,
                               gridHeight);
        } else {
          if (settings.measureVisibility) {
            child.onScreen = !clippedShape(triangles[static_cast<std::size_t>(j)],
                                           spheres[static_cast<std::size_t>(j)], parentView,
                                           gridWidth, gridHeight)
                                  .bounds.empty();
          }
          shape.bounds = PixelRect{0, 0, gridWidth, gridHeight};
          shape.area = static_cast<double>(shape.bounds.area());
        }
        child.onScreen = child.onScreen && !shape.bounds.empty() &&
                         tree.nodes[static_cast<std::size_t>(index)].onScreen;
        child.bounds = shape.bounds;
        measureContribution(tree.nodes[static_cast<std::size_t>(index)], parentView, shape,
                            reflectanceOf(scene, o), gridWidth, gridHeight, settings, child);
        if (child.bounds.empty()) {
          child.reason = CullReason::OutsideFrustum;
        } else if (level >= settings.maxDepth) {
          child.reason = CullReason::DepthLimit;
        } else if (settings.cutoff > 0.0f && child.contribution() < settings.cutoff) {
          child.reason = CullReason::Contribution;
        } else if (traced >= settings.maxReflections) {
          child.reason = CullReason::Budget;
        } else if (curved) {
          // The screen pixels that show this ball: its screen area in a planar or main view;
          // inside a sphere map (whose grid is not the screen's) its share of that map times
          // the area of the ball showing the map.
          const double seenPixels =
              parentView.sphereMap
                  ? std::min(static_cast<double>(child.screenArea),
                             shape.area / (static_cast<double>(gridWidth) * gridHeight) *
                                 static_cast<double>(
                                     tree.nodes[static_cast<std::size_t>(index)].screenArea))
                  : static_cast<double>(child.screenArea);
          child.scaleStep = sphereStepFor(tree, index, j, o, seenPixels, settings);
          TreeView map = curvedMapView(spheres[static_cast<std::size_t>(j)], parentView,
                                       child.scaleStep, settings);
          map.pass.level = level + 1;  // LOD (ForwardPass::setLod)
          child.status = NodeStatus::Rendered;
          child.view = static_cast<int>(tree.views.size());
          tree.views.push_back(std::move(map));
          ++traced;
          tracedHere.push_back(j);
        } else {
          TreeView mirrored = mirrorView(parentView, o.planeNormal, o.planeDistance, lo, hi);
          mirrored.pass.level = level + 1;  // LOD (ForwardPass::setLod)
          child.scaleStep = o.roughness > 0.0f
                                ? glossStepFor(o, mirrored.pass.projection, gridHeight, settings)
                                : scaleStepFor(tree, index, j, o, child, gridWidth, gridHeight,
                                               settings);
          if (child.scaleStep >= 0) {
            mirrored.scissor = scissorAtStep(child.bounds, gridWidth, gridHeight,
                                             child.scaleStep, settings, mirrored.gridWidth,
                                             mirrored.gridHeight);
            mirrored.mapOffset = glm::ivec2(mirrored.scissor.x0, mirrored.scissor.y0);
          } else {
            mirrored.gridWidth = settings.mapWidth;
            mirrored.gridHeight = settings.mapHeight;
            mirrored.scissor = settings.culling
                                   ? convertRect(child.bounds, gridWidth, gridHeight,
                                                 settings.mapWidth, settings.mapHeight)
                                   : PixelRect{0, 0, settings.mapWidth, settings.mapHeight};
          }
          if (!mirrored.pass.ball) {  // a ball map's mirrored views are bounded by the mirror only
            glm::vec2 ndcMin, ndcMax;
            rectToNdc(mirrored.scissor, mirrored.gridWidth, mirrored.gridHeight, ndcMin, ndcMax);
            mirrored.frustum =
                frustumPlanes(mirrored.pass.projection * mirrored.pass.viewMatrix, ndcMin, ndcMax);
          }
          mirrored.mirror = true;
          mirrored.mirrorPlane = planeFromNormalDistance(o.planeNormal, o.planeDistance);
          mirrored.frustum.push_back(mirrored.mirrorPlane);
          child.status = NodeStatus::Rendered;
          child.view = static_cast<int>(tree.views.size());
          tree.views.push_back(std::move(mirrored));
          ++traced;
          tracedHere.push_back(j);
        }
      }
      const int childIndex = static_cast<int>(tree.nodes.size());
      const bool rendered = child.status == NodeStatus::Rendered;
      if (!rendered) {
        ReflectionNode& parentNode = tree.nodes[static_cast<std::size_t>(index)];
        ++parentNode.culled[static_cast<std::size_t>(child.reason)];
        // Counted, not kept: a node per culled child would make the tree rendered x reflectors.
        if (parentNode.culledCount() - parentNode.unlistedCulled > settings.listedCulled) {
          ++parentNode.unlistedCulled;
          continue;
        }
      }
      tree.nodes.push_back(std::move(child));
      tree.nodes[static_cast<std::size_t>(index)].children.push_back(childIndex);
      if (rendered) queue.push_back(childIndex);
    }

    // The objects this view draws: everything but its own reflector, culled by bounding
    // spheres; the traced children are drawn apart, each right after its map is rendered.
    TreeView& here = tree.views[static_cast<std::size_t>(viewIndex)];
    here.drawnObjects = static_cast<int>(tracedHere.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      const int object = static_cast<int>(i);
      if (object == self || degenerateTransform(scene.objects[i])) continue;
      if (std::find(tracedHere.begin(), tracedHere.end(), object) != tracedHere.end()) continue;
      if (settings.culling && !sphereInside(spheres[i].centre, spheres[i].radius, here.frustum))
        continue;
      here.plain.push_back(object);
      ++here.drawnObjects;
    }
  }
  return tree;
}

}  // namespace specula
