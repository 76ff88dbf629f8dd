// The choice of environment-map lookup (see env_correction.h).
#include "core/render/curved/env_correction.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>
#include <vector>

#include "core/scene/world_box.h"

namespace specula {
namespace {

// The distance from `p` to the world bounds of `o` (0 inside them): its mesh's local bounds
// through its world matrix, so a frame costs 8 points per object, whatever the mesh's size.
float distanceToBounds(const Scene& scene, const Object& o, const glm::vec3& p) {
  const Aabb box = worldBox(scene.meshes[static_cast<std::size_t>(o.mesh)], o.world);
  return glm::length(glm::max(glm::max(box.min - p, p - box.max), glm::vec3(0.0f)));
}

// The closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
glm::vec3 closestOnTriangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                            const glm::vec3& c) {
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0f && d2 <= 0.0f) return a;
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0f && d4 <= d3) return b;
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) return a + ab * (d1 / (d1 - d3));
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0f && d5 <= d6) return c;
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) return a + ac * (d2 / (d2 - d6));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const float denom = 1.0f / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// The distance from `p` to the nearest triangle of `o`, or `limit` when none is nearer.
float distanceToTriangles(const Scene& scene, const Object& o, const glm::vec3& p, float limit) {
  const Mesh& m = scene.meshes[static_cast<std::size_t>(o.mesh)];
  float best = limit;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    glm::vec3 w[3];
    for (int k = 0; k < 3; ++k)
      w[k] = glm::vec3(o.world * glm::vec4(m.positions[m.indices[t + static_cast<std::size_t>(k)]], 1.0f));
    best = std::min(best, glm::length(p - closestOnTriangle(p, w[0], w[1], w[2])));
  }
  return best;
}

std::string radiiText(float radii) {
  char text[32];
  std::snprintf(text, sizeof text, radii < 10.0f ? "%.2f" : "%.0f", static_cast<double>(radii));
  return text;
}

}  // namespace

std::string objectName(const Scene& scene, const Object& o) {
  if (o.node >= 0 && !scene.nodes[static_cast<std::size_t>(o.node)].name.empty())
    return scene.nodes[static_cast<std::size_t>(o.node)].name;
  return scene.meshes[static_cast<std::size_t>(o.mesh)].name;
}

float envTexelAngle(int envSize, EnvMap map) {
  const float n = static_cast<float>(std::max(envSize, 1));
  return map == EnvMap::Paraboloid ? 3.0f / n : 1.5707963f / n;
}

void objectBoundingSphere(const Scene& scene, const Object& o, glm::vec3& centre, float& radius) {
  const Mesh& mesh = scene.meshes[static_cast<std::size_t>(o.mesh)];
  const glm::vec3 c = 0.5f * (mesh.boundsMin + mesh.boundsMax);
  const glm::mat3 m(o.world);
  const float scale = std::max({glm::length(m[0]), glm::length(m[1]), glm::length(m[2])});
  centre = glm::vec3(o.world * glm::vec4(c, 1.0f));
  radius = 0.5f * glm::length(mesh.boundsMax - mesh.boundsMin) * scale;
}

CorrectionChoice chooseCorrection(const Scene& scene, int object, EnvCorrection requested,
                                  int envSize, EnvMap map) {
  const Object& reflector = scene.objects[static_cast<std::size_t>(object)];
  CorrectionChoice choice;
  glm::vec3 centre;
  float radius = 0.0f;
  objectBoundingSphere(scene, reflector, centre, radius);
  radius = std::max(radius, 1e-30f);
  // The nearest other surface: objects in order of their bounds' distance, each one's
  // triangles measured until the bounds are farther than the nearest surface found.
  std::vector<std::pair<float, int>> order;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (static_cast<int>(i) != object)
      order.emplace_back(distanceToBounds(scene, scene.objects[i], centre), static_cast<int>(i));
  }
  std::sort(order.begin(), order.end());
  float nearestSurface = std::numeric_limits<float>::infinity();
  int nearestObject = -1;
  for (const auto& [bound, i] : order) {
    if (bound >= nearestSurface) break;
    const float d = distanceToTriangles(scene, scene.objects[static_cast<std::size_t>(i)], centre,
                                        nearestSurface);
    if (d < nearestSurface) {
      nearestSurface = d;
      nearestObject = i;
    }
  }
  const float nearest = std::max(nearestSurface - radius, 0.0f);
  choice.nearestRadii = nearest / radius;

  if (requested != EnvCorrection::Auto) {
    choice.correction = requested;
    choice.reason = std::string("set: ") + toString(requested);
    if (requested == EnvCorrection::Box && !reflector.proxyBox) {
      choice.correction = EnvCorrection::Distance;
      choice.reason = "set: box, no proxy box: distance";
    }
    return choice;
  }
  if (reflector.proxyBox) {
    choice.correction = EnvCorrection::Box;
    choice.reason = "proxy box";
    return choice;
  }
  // What the lookup by direction misses, seen from the centre: up to radius / (radius + gap).
  const float parallax = radius / (radius + nearest);
  if (nearestObject < 0 || parallax < envTexelAngle(envSize, map)) {
    choice.correction = EnvCorrection::Off;
    choice.reason = nearestObject < 0 ? "nothing else in the scene"
                                      : "nearest geometry " + radiiText(choice.nearestRadii) +
                                            " radii away (under a texel of parallax)";
    return choice;
  }
  choice.correction = EnvCorrection::Distance;
  choice.reason = objectName(scene, scene.objects[static_cast<std::size_t>(nearestObject)]) +
                  " within " + radiiText(choice.nearestRadii) + " radii";
  return choice;
}

}  // namespace specula
