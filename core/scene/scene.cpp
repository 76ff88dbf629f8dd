// Scene evaluation: objects and reflector classification, animation, world transforms, placed
// lights and cameras (see scene.h). Depends on GLM only; never on glTF or GL.
//
// Sections: small conversions · materials · objects and classification · animation ·
// world transforms · lights and cameras · framing.
#include "core/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/matrix_decompose.hpp>
#include <limits>

#include "core/base/check.h"
#include "core/base/log.h"
#include "core/base/message_text.h"
#include "core/scene/plane_fit.h"
#include "core/scene/world_box.h"

namespace specula {

// ---------------------------------------------------------------------------------------------
// Small conversions

const char* toString(ReflectorClass c) {
  switch (c) {
    case ReflectorClass::None: return "none";
    case ReflectorClass::Planar: return "planar";
    case ReflectorClass::Curved: return "curved";
  }
  return "none";
}

glm::mat3 TextureTransform::matrix() const {
  // KHR_texture_transform's reference GLSL: T * R * S with R = mat3(c, s, 0, -s, c, 0, 0, 0, 1)
  // (column-major, as written in the extension).
  const float c = std::cos(rotation);
  const float s = std::sin(rotation);
  const glm::mat3 t(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
  const glm::mat3 r(c, s, 0, -s, c, 0, 0, 0, 1);
  const glm::mat3 sc(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
  return t * r * sc;
}

glm::mat4 Node::localMatrix() const {
  if (hasMatrix) return matrix;
  const glm::mat4 t = glm::translate(glm::mat4(1.0f), translation);
  const glm::mat4 r = glm::mat4_cast(glm::normalize(rotation));
  const glm::mat4 s = glm::scale(glm::mat4(1.0f), scale);
  return t * r * s;
}

// ---------------------------------------------------------------------------------------------
// Materials

float Material::reflectivity() const {
  if (unlit) return 0.0f;
  if (override_.reflector && *override_.reflector == ReflectorClass::None) return 0.0f;
  if (override_.reflectivity) return std::clamp(*override_.reflectivity, 0.0f, 1.0f);
  if (glossRoughness() > kMaxReflectorRoughness) return 0.0f;
  return std::clamp(metallic, 0.0f, 1.0f);
}

float Material::glossRoughness() const {
  return std::clamp(override_.roughness.value_or(roughness), 0.0f, 1.0f);
}

const Material& Scene::materialOf(const Mesh& mesh) const {
  static const Material kDefault = [] {
    Material m;
    m.name = "default";
    m.metallic = 0.0f;  // glTF's default material is metallic 1 / rough 1: diffuse here anyway
    return m;
  }();
  if (mesh.material < 0 || mesh.material >= static_cast<int>(materials.size())) return kDefault;
  return materials[static_cast<std::size_t>(mesh.material)];
}

// ---------------------------------------------------------------------------------------------
// Objects and classification

namespace {

// The node's override merged with its ancestors', nearest first (a node wins over its parent).
ReflectorOverride nodeOverride(const Scene& scene, int node) {
  ReflectorOverride merged;
  for (int n = node; n >= 0; n = scene.nodes[static_cast<std::size_t>(n)].parent) {
    const ReflectorOverride& o = scene.nodes[static_cast<std::size_t>(n)].override_;
    if (!merged.reflector) merged.reflector = o.reflector;
    if (!merged.reflectivity) merged.reflectivity = o.reflectivity;
    if (!merged.roughness) merged.roughness = o.roughness;
    if (!merged.tint) merged.tint = o.tint;
    if (!merged.proxyBox) merged.proxyBox = o.proxyBox;
  }
  return merged;
}

void classify(const Scene& scene, Object& object) {
  const Mesh& mesh = scene.meshes[static_cast<std::size_t>(object.mesh)];
  const Material& material = scene.materialOf(mesh);
  const ReflectorOverride byNode = nodeOverride(scene, object.node);
  object.proxyBox = byNode.proxyBox;

  Material effective = material;
  if (byNode.reflector) effective.override_.reflector = byNode.reflector;
  if (byNode.reflectivity) effective.override_.reflectivity = byNode.reflectivity;
  if (byNode.roughness) effective.override_.roughness = byNode.roughness;
  if (byNode.tint) effective.override_.tint = byNode.tint;

  object.reflectivity = effective.reflectivity();
  object.roughness = effective.glossRoughness();
  object.tint = effective.override_.tint.value_or(glm::vec3(1.0f));
  object.reflector = ReflectorClass::None;
  if (object.reflectivity <= 0.0f) return;

  const PlaneFit fit = fitPlane(mesh.positions, mesh.indices);
  object.planarity = fit.relativeDeviation();
  object.localPlanePoint = fit.point;
  object.localPlaneNormal = fit.normal;
  const auto forced = effective.override_.reflector;
  if (fit.degenerate) {
    // Zero-area geometry reflects nothing; keep it diffuse rather than inventing a plane.
    logWarning(printableForMessage(mesh.name) +
               ": reflective but has no area; drawn without reflections");
    object.reflectivity = 0.0f;
    return;
  }
  if (forced && *forced != ReflectorClass::None) {
    object.reflector = *forced;
    if (*forced == ReflectorClass::Planar && !fit.planar()) {
      logWarning(printableForMessage(mesh.name) + ": forced planar but deviates " +
                 std::to_string(fit.relativeDeviation() * 100.0f) +
                 "% of its size from its best-fit plane");
    }
    return;
  }
  object.reflector = fit.planar() ? ReflectorClass::Planar : ReflectorClass::Curved;
}

}  // namespace

void Scene::buildObjects() {
  if (mRestNodes.size() != nodes.size()) mRestNodes = nodes;

  // Reachability from the roots, iteratively (the loader has rejected cycles and shared children).
  mReachable.assign(nodes.size(), false);
  std::vector<int> stack(roots.rbegin(), roots.rend());
  std::vector<int> order;
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    if (n < 0 || n >= static_cast<int>(nodes.size()) || mReachable[static_cast<std::size_t>(n)])
      continue;
    mReachable[static_cast<std::size_t>(n)] = true;
    order.push_back(n);
    const auto& children = nodes[static_cast<std::size_t>(n)].children;
    for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
  }

  std::vector<bool> animatedNode(nodes.size(), false);
  for (const Animation& a : animations)
    for (const AnimationChannel& c : a.channels)
      if (c.node >= 0 && c.node < static_cast<int>(nodes.size()))
        animatedNode[static_cast<std::size_t>(c.node)] = true;

  objects.clear();
  for (int n : order) {
    for (int m : nodes[static_cast<std::size_t>(n)].meshes) {
      if (m < 0 || m >= static_cast<int>(meshes.size())) continue;
      if (meshes[static_cast<std::size_t>(m)].indices.empty()) continue;
      Object o;
      o.node = n;
      o.mesh = m;
      for (int a = n; a >= 0; a = nodes[static_cast<std::size_t>(a)].parent)
        o.animated = o.animated || animatedNode[static_cast<std::size_t>(a)];
      classify(*this, o);
      objects.push_back(o);
    }
  }

  // A scene without lights gets one fixed directional light, stored in the Scene so that the
  // rasterizer and the reference ray tracer light it identically (core/SHADING.md).
  const bool anyLight = std::any_of(order.begin(), order.end(), [&](int n) {
    return nodes[static_cast<std::size_t>(n)].light >= 0;
  });
  if (hasDefaultLight) {
    lights.erase(std::remove_if(lights.begin(), lights.end(),
                                [](const Light& l) { return l.node < 0; }),
                 lights.end());
    hasDefaultLight = false;
  }
  if (!anyLight) {
    Light l;
    l.name = "default light";
    l.type = LightType::Directional;
    l.intensity = 2.5f;
    l.defaultDirection = glm::normalize(glm::vec3(-0.3f, -1.0f, -0.5f));
    lights.push_back(l);
    hasDefaultLight = true;
  }
  updateWorld();
}

// ---------------------------------------------------------------------------------------------
// Animation

namespace {

glm::vec4 hermite(const glm::vec4& p0, const glm::vec4& m0, const glm::vec4& p1,
                  const glm::vec4& m1, float t) {
  const float t2 = t * t;
  const float t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * p1 +
         (t3 - t2) * m1;
}

// The channel's value at `time`, clamped to its first and last keys.
glm::vec4 sampleChannel(const AnimationChannel& c, float time) {
  const std::size_t keys = c.times.size();
  const bool cubic = c.interpolation == Interpolation::CubicSpline;
  auto value = [&](std::size_t k) { return cubic ? c.values[3 * k + 1] : c.values[k]; };
  if (keys == 0) return glm::vec4(0.0f);
  if (keys == 1 || time <= c.times.front()) return value(0);
  if (time >= c.times.back()) return value(keys - 1);

  const auto upper = std::upper_bound(c.times.begin(), c.times.end(), time);
  const std::size_t k1 = static_cast<std::size_t>(upper - c.times.begin());
  const std::size_t k0 = k1 - 1;
  const float dt = c.times[k1] - c.times[k0];
  const float u = dt > 0.0f ? (time - c.times[k0]) / dt : 0.0f;
  const bool rotation = c.path == AnimationPath::Rotation;

  switch (c.interpolation) {
    case Interpolation::Step: return value(k0);
    case Interpolation::CubicSpline: {
      const glm::vec4 v = hermite(c.values[3 * k0 + 1], dt * c.values[3 * k0 + 2],
                                  c.values[3 * k1 + 1], dt * c.values[3 * k1], u);
      return rotation ? glm::normalize(v) : v;
    }
    case Interpolation::Linear: break;
  }
  if (rotation) {
    const glm::vec4 a = value(k0), b = value(k1);
    const glm::quat qa(a.w, a.x, a.y, a.z), qb(b.w, b.x, b.y, b.z);
    const glm::quat q = glm::slerp(qa, qb, u);
    return glm::vec4(q.x, q.y, q.z, q.w);
  }
  return glm::mix(value(k0), value(k1), u);
}

}  // namespace

void Scene::setTime(float seconds) {
  time = seconds;
  if (mRestNodes.size() != nodes.size()) mRestNodes = nodes;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    nodes[i].translation = mRestNodes[i].translation;
    nodes[i].rotation = mRestNodes[i].rotation;
    nodes[i].scale = mRestNodes[i].scale;
  }
  for (const Animation& a : animations) {
    for (const AnimationChannel& c : a.channels) {
      if (c.node < 0 || c.node >= static_cast<int>(nodes.size())) continue;
      Node& node = nodes[static_cast<std::size_t>(c.node)];
      const glm::vec4 v = sampleChannel(c, seconds);
      switch (c.path) {
        case AnimationPath::Translation: node.translation = glm::vec3(v); break;
        case AnimationPath::Scale: node.scale = glm::vec3(v); break;
        case AnimationPath::Rotation:
          node.rotation = glm::normalize(glm::quat(v.w, v.x, v.y, v.z));
          break;
      }
    }
  }
  updateWorld();
}

// ---------------------------------------------------------------------------------------------
// World transforms

void Scene::updateWorld() {
  mNodeWorld.assign(nodes.size(), glm::mat4(1.0f));
  if (mReachable.size() != nodes.size()) mReachable.assign(nodes.size(), false);
  std::vector<std::pair<int, glm::mat4>> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, glm::mat4(1.0f));
  std::vector<bool> visited(nodes.size(), false);
  while (!stack.empty()) {
    auto [n, parentWorld] = stack.back();
    stack.pop_back();
    if (n < 0 || n >= static_cast<int>(nodes.size()) || visited[static_cast<std::size_t>(n)])
      continue;
    visited[static_cast<std::size_t>(n)] = true;
    const Node& node = nodes[static_cast<std::size_t>(n)];
    const glm::mat4 world = parentWorld * node.localMatrix();
    mNodeWorld[static_cast<std::size_t>(n)] = world;
    for (int c : node.children) stack.emplace_back(c, world);
  }

  for (Object& o : objects) {
    o.world = mNodeWorld[static_cast<std::size_t>(o.node)];
    if (o.reflector != ReflectorClass::Planar) continue;
    const glm::vec3 p = glm::vec3(o.world * glm::vec4(o.localPlanePoint, 1.0f));
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(o.world)));
    const glm::vec3 n = normalMatrix * o.localPlaneNormal;
    const float len = glm::length(n);
    o.planeNormal = len > 0.0f ? n / len : glm::vec3(0.0f, 1.0f, 0.0f);
    o.planeDistance = glm::dot(o.planeNormal, p);
  }
}

std::size_t Scene::triangleCount() const {
  std::size_t count = 0;
  for (const Object& o : objects) count += meshes[static_cast<std::size_t>(o.mesh)].triangleCount();
  return count;
}

void Scene::worldBounds(glm::vec3& lo, glm::vec3& hi) const {
  lo = glm::vec3(std::numeric_limits<float>::max());
  hi = glm::vec3(-std::numeric_limits<float>::max());
  for (const Object& o : objects) {
    const Aabb box = worldBox(meshes[static_cast<std::size_t>(o.mesh)], o.world);
    lo = glm::min(lo, box.min);
    hi = glm::max(hi, box.max);
  }
  if (objects.empty()) {
    lo = glm::vec3(-1.0f);
    hi = glm::vec3(1.0f);
  }
}

// ---------------------------------------------------------------------------------------------
// Lights and cameras

namespace {

// The node's world transform without scale or shear: cameras and lights ignore scale (glTF).
glm::mat4 rigid(const glm::mat4& world) {
  glm::vec3 x = glm::vec3(world[0]), y = glm::vec3(world[1]);
  if (glm::length(x) == 0.0f || glm::length(y) == 0.0f) return glm::mat4(1.0f);
  x = glm::normalize(x);
  y = glm::normalize(y - glm::dot(y, x) * x);
  const glm::vec3 z = glm::cross(x, y);
  glm::mat4 r(1.0f);
  r[0] = glm::vec4(x, 0.0f);
  r[1] = glm::vec4(y, 0.0f);
  r[2] = glm::vec4(z, 0.0f);
  r[3] = world[3];
  return r;
}

}  // namespace

std::vector<PlacedLight> Scene::placedLights() const {
  std::vector<PlacedLight> placed;
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    const int li = nodes[n].light;
    if (li < 0 || li >= static_cast<int>(lights.size())) continue;
    if (n >= mReachable.size() || !mReachable[n]) continue;
    const glm::mat4 r = rigid(mNodeWorld[n]);
    PlacedLight p;
    p.light = lights[static_cast<std::size_t>(li)];
    p.position = glm::vec3(r[3]);
    p.direction = -glm::normalize(glm::vec3(r[2]));
    placed.push_back(p);
  }
  for (const Light& l : lights) {
    if (l.node >= 0) continue;
    PlacedLight p;
    p.light = l;
    p.direction = glm::normalize(l.defaultDirection);
    placed.push_back(p);
  }
  return placed;
}

View Scene::cameraView(int index) const {
  SPECULA_CHECK(index >= 0 && index < static_cast<int>(cameras.size()));
  View v;
  v.camera = cameras[static_cast<std::size_t>(index)];
  glm::mat4 world(1.0f);
  // The camera's node: the one named in Camera::node, else the first reachable node using it.
  int node = v.camera.node;
  if (node < 0) {
    for (std::size_t n = 0; n < nodes.size(); ++n)
      if (nodes[n].camera == index && n < mReachable.size() && mReachable[n]) {
        node = static_cast<int>(n);
        break;
      }
  }
  if (node >= 0 && node < static_cast<int>(mNodeWorld.size()))
    world = rigid(mNodeWorld[static_cast<std::size_t>(node)]);
  v.eye = glm::vec3(world[3]);
  v.viewMatrix = glm::inverse(world);
  return v;
}

// ---------------------------------------------------------------------------------------------
// Framing

View lookAt(const glm::vec3& eye, const glm::vec3& target, const Camera& lens) {
  View v;
  v.camera = lens;
  v.eye = eye;
  glm::vec3 dir = target - eye;
  if (glm::length(dir) == 0.0f) dir = glm::vec3(0.0f, 0.0f, -1.0f);
  dir = glm::normalize(dir);
  const glm::vec3 up = std::abs(dir.y) > 0.999f ? glm::vec3(0.0f, 0.0f, -1.0f) : glm::vec3(0, 1, 0);
  v.viewMatrix = glm::lookAt(eye, eye + dir, up);
  return v;
}

View frameBounds(const Scene& scene, float aspect) {
  glm::vec3 lo, hi;
  scene.worldBounds(lo, hi);
  const glm::vec3 centre = 0.5f * (lo + hi);
  const float radius = std::max(0.5f * glm::length(hi - lo), 1e-6f);
  Camera lens;
  lens.name = "framing camera";
  lens.yfov = 0.8f;
  // Fit the bounding sphere in the narrower of the two fields of view.
  const float halfFov = 0.5f * lens.yfov;
  const float halfFovX = std::atan(std::tan(halfFov) * std::max(aspect, 1e-3f));
  const float distance = 1.1f * radius / std::sin(std::min(halfFov, halfFovX));
  lens.znear = std::max(distance - radius, distance * 1e-3f) * 0.5f;
  lens.zfar = 0.0f;
  const glm::vec3 direction = glm::normalize(glm::vec3(0.0f, 0.35f, 1.0f));
  return lookAt(centre + direction * distance, centre, lens);
}

}  // namespace specula
