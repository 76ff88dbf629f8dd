// A small CPU bounding volume hierarchy for the GPU ray tracer: binned-SAH construction over
// boxes or triangles, refitting, and the ray-box test, ray-triangle test and stack traversal that
// the GLSL traversal ports line for line. Depends on GLM, core/base and Aabb (core/scene/scene.h)
// only; no GL, no Embree.
//
// Conventions: one space for everything (world space for the top level, mesh space for a bottom
// level), in the positions' unit. A ray is origin + t * dir; dir need not be unit length, and t
// counts in lengths of dir. Ray intervals start at t = 0 or later (0 <= tmin).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/scene/scene.h"

namespace specula {

// One node, 32 bytes, laid out as two std430 vec4s so the array uploads to a GL storage buffer
// as is. lo, hi: its bounds, in the primitives' space.
struct BvhNode {
  glm::vec3 lo{0.0f};
  // Inner node: index of its left child; the right child is first + 1. Leaf: first index into
  // Bvh::order.
  std::uint32_t first = 0;
  glm::vec3 hi{0.0f};
  // 0: inner node; > 0: a leaf of `count` primitives, order[first .. first + count).
  std::uint32_t count = 0;
};
static_assert(sizeof(BvhNode) == 32);
// No leaf deeper than this (root = depth 0): the GPU traversal's stack size.
inline constexpr int kBvhMaxDepth = 32;
// Primitives per leaf, always at most this: a node SAH cannot split is split by count.
inline constexpr int kBvhMaxLeaf = 4;

struct Bvh {
  std::vector<BvhNode> nodes;        // nodes[0] is the root; empty when there are no primitives
  std::vector<std::uint32_t> order;  // primitive indices in leaf order
  int depth = 0;                     // deepest leaf
};

// Binned SAH (16 bins per axis, on the centroid bounds) over arbitrary primitive boxes, with
// leaves of at most `maxLeaf` (1 to kBvhMaxLeaf) primitives; a node whose centroids all
// coincide, or whose best SAH split is no cheaper than a leaf while it holds more than `maxLeaf`
// primitives, splits by count at the median along the longest axis of its centroid bounds; past
// depth kBvhMaxDepth - 8 every split is a median split, and an SAH split is also refused where a
// child could not be finished by median splits within kBvhMaxDepth, so depth stays bounded.
// Children of a node are adjacent and come after it in `nodes`. Precondition: finite boxes with
// min <= max.
Bvh buildBvh(std::span<const Aabb> boxes, int maxLeaf = kBvhMaxLeaf);
// Bottom level: one primitive per triangle (indices[3i..3i+2] into positions). Degenerate
// triangles (zero area, collinear, repeated vertices) are kept (their boxes are thin); they never
// report a hit (see intersectTriangle for what counts as degenerate in float).
Bvh buildTriangleBvh(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices);
// Recomputes every node's bounds bottom-up from new primitive boxes, keeping the topology (the top
// level over moving rigid instances is refit each frame). Precondition: boxes.size() is what the
// tree was built over.
void refitBvh(Bvh& bvh, std::span<const Aabb> boxes);

// The ray-triangle test of the GPU traversal (written to be ported line for line to GLSL):
// Moller-Trumbore, double-sided (face culling is the caller's), accepts tmin < t < tmax, u >= 0,
// v >= 0, u + v <= 1; a triangle with |det| <= 0 (exactly degenerate) never hits. u, v:
// barycentrics of vertices 1 and 2 (b and c). The determinant is taken from the face normal
// n = cross(b - a, c - a), which is exactly zero for a repeated vertex and for vertices whose edge
// vectors come out exactly parallel (say, collinear grid points); three points collinear only
// before rounding make a sliver of nonzero area, which may hit. In GLSL declare n `precise`: a
// cross product fused into FMAs leaves a residue where b == c.
struct TriangleHit { float t; float u; float v; };
std::optional<TriangleHit> intersectTriangle(const glm::vec3& origin, const glm::vec3& dir,
                                             const glm::vec3& a, const glm::vec3& b,
                                             const glm::vec3& c, float tmin, float tmax);
// Ray-box slab test as the GPU does it, with the precomputed inverse direction (1/0 = inf allowed;
// a ray lying in a box's face plane gives 0 * inf = NaN there, which the robust min/max form of
// Ize 2013 drops, so the ray is not lost; the exit is widened by a few ulps). Tests the segment
// [0, tmax]; returns the entry distance (0 for an origin inside the box) or +inf when missed.
float intersectBox(const glm::vec3& origin, const glm::vec3& invDir, const glm::vec3& lo,
                   const glm::vec3& hi, float tmax);

// Nearest hit through the tree, a stack traversal (kBvhMaxDepth entries) that visits the nearer
// child first and skips nodes beyond the current nearest hit. `accept(prim)` lets the caller reject
// primitives (back faces); it is asked only about primitives the ray hits nearer than the nearest
// hit so far. It finds the hit that testing every triangle with intersectTriangle finds (at equal
// t, either one): the box tests are conservative by the few ulps they are widened by.
struct BvhHit { float t; float u; float v; std::uint32_t primitive; };
std::optional<BvhHit> traceTriangles(const Bvh& bvh, std::span<const glm::vec3> positions,
                                     std::span<const std::uint32_t> indices,
                                     const glm::vec3& origin, const glm::vec3& dir, float tmin,
                                     float tmax,
                                     const std::function<bool(std::uint32_t)>& accept = {});

}  // namespace specula
