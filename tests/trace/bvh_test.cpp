// The BVH of core/trace: the ray-triangle and ray-box tests on hand-made cases, the tree's
// invariants (every primitive once, containment, leaf size, depth bound), refitting, and
// traceTriangles checked against a brute-force loop over every triangle on random and
// adversarial triangle soups.
#include "core/trace/bvh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace specula {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// ---------------------------------------------------------------------------------------------
// Soups, rays and the brute-force reference

struct Soup {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;
  std::size_t size() const { return indices.size() / 3; }
  glm::vec3 vertex(std::size_t tri, std::size_t k) const { return positions[indices[3 * tri + k]]; }
  void add(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    const auto base = static_cast<std::uint32_t>(positions.size());
    positions.insert(positions.end(), {a, b, c});
    indices.insert(indices.end(), {base, base + 1, base + 2});
  }
};

struct Ray {
  glm::vec3 origin;
  glm::vec3 dir;
};

using Accept = std::function<bool(std::uint32_t)>;

float uniform(std::mt19937& rng, float lo, float hi) {
  return std::uniform_real_distribution<float>(lo, hi)(rng);
}

glm::vec3 uniformPoint(std::mt19937& rng, const glm::vec3& lo, const glm::vec3& hi) {
  return {uniform(rng, lo.x, hi.x), uniform(rng, lo.y, hi.y), uniform(rng, lo.z, hi.z)};
}

glm::vec3 randomDirection(std::mt19937& rng) {
  std::normal_distribution<float> normal;
  glm::vec3 d(normal(rng), normal(rng), normal(rng));
  return glm::length(d) > 0.0f ? glm::normalize(d) : glm::vec3(0, 0, 1);
}

// `count` triangles of size about 0.1 * scale, centres in offset + [-scale, scale]^3.
Soup randomSoup(std::mt19937& rng, int count, float scale, const glm::vec3& offset) {
  Soup soup;
  for (int i = 0; i < count; ++i) {
    const glm::vec3 centre = offset + uniformPoint(rng, glm::vec3(-scale), glm::vec3(scale));
    auto corner = [&] {
      return centre + uniformPoint(rng, glm::vec3(-0.1f * scale), glm::vec3(0.1f * scale));
    };
    const glm::vec3 a = corner(), b = corner(), c = corner();
    soup.add(a, b, c);
  }
  return soup;
}

Aabb triangleBox(const Soup& soup, std::size_t tri) {
  const glm::vec3 a = soup.vertex(tri, 0), b = soup.vertex(tri, 1), c = soup.vertex(tri, 2);
  return {glm::min(a, glm::min(b, c)), glm::max(a, glm::max(b, c))};
}

std::vector<Aabb> triangleBoxes(const Soup& soup) {
  std::vector<Aabb> boxes;
  for (std::size_t i = 0; i < soup.size(); ++i) boxes.push_back(triangleBox(soup, i));
  return boxes;
}

Aabb soupBounds(const Soup& soup) {
  Aabb box{glm::vec3(kInf), glm::vec3(-kInf)};
  for (const glm::vec3& p : soup.positions) box = {glm::min(box.min, p), glm::max(box.max, p)};
  return box;
}

std::optional<TriangleHit> hitTriangle(const Soup& soup, std::size_t tri, const Ray& ray,
                                       float tmin, float tmax) {
  return intersectTriangle(ray.origin, ray.dir, soup.vertex(tri, 0), soup.vertex(tri, 1),
                           soup.vertex(tri, 2), tmin, tmax);
}

std::optional<BvhHit> bruteForce(const Soup& soup, const Ray& ray, float tmin, float tmax,
                                 const Accept& accept) {
  std::optional<BvhHit> nearest;
  for (std::size_t i = 0; i < soup.size(); ++i) {
    const auto hit = hitTriangle(soup, i, ray, tmin, tmax);
    const auto prim = static_cast<std::uint32_t>(i);
    if (!hit || (accept && !accept(prim))) continue;
    nearest = BvhHit{hit->t, hit->u, hit->v, prim};
    tmax = hit->t;
  }
  return nearest;
}

// Traces every ray through the tree and through the brute-force loop; the hits must agree in t
// exactly, and the tree's primitive (either of a tie) must itself hit at that t. Returns the
// number of rays that hit something, so that a test can show its rays are not all misses.
int expectSameHits(const Bvh& bvh, const Soup& soup, const std::vector<Ray>& rays,
                   float tmin = 0.0f, float tmax = kInf, const Accept& accept = {}) {
  int hits = 0, failures = 0;
  for (std::size_t i = 0; i < rays.size() && failures < 10; ++i) {
    const Ray& ray = rays[i];
    const auto expected = bruteForce(soup, ray, tmin, tmax, accept);
    const auto got =
        traceTriangles(bvh, soup.positions, soup.indices, ray.origin, ray.dir, tmin, tmax, accept);
    hits += expected ? 1 : 0;
    bool same = expected.has_value() == got.has_value();
    if (same && got) {
      const auto own = hitTriangle(soup, got->primitive, ray, tmin, tmax);
      same = got->t == expected->t && own && own->t == got->t && own->u == got->u &&
             own->v == got->v && (!accept || accept(got->primitive));
    }
    if (!same) {
      ++failures;
      ADD_FAILURE() << "ray " << i << " (" << ray.origin.x << ", " << ray.origin.y << ", "
                    << ray.origin.z << ") dir (" << ray.dir.x << ", " << ray.dir.y << ", "
                    << ray.dir.z << "): brute force "
                    << (expected ? std::to_string(expected->t) + " on " +
                                       std::to_string(expected->primitive)
                                 : std::string("misses"))
                    << ", tree "
                    << (got ? std::to_string(got->t) + " on " + std::to_string(got->primitive)
                            : std::string("misses"));
    }
  }
  return hits;
}

// Rays over a soup: a third from random origins in (a margin around) the soup's bounds in random
// directions; a third aimed at a random point of a random triangle; a third axis-aligned through
// such a point, their zero components signed at random (1/dir holds +inf and -inf).
std::vector<Ray> raysOver(std::mt19937& rng, const Soup& soup, int count) {
  const Aabb bounds = soupBounds(soup);
  const glm::vec3 margin = 0.25f * (bounds.max - bounds.min);
  const glm::vec3 lo = bounds.min - margin, hi = bounds.max + margin;
  std::vector<Ray> rays;
  for (int i = 0; i < count; ++i) {
    const std::size_t tri = std::uniform_int_distribution<std::size_t>(0, soup.size() - 1)(rng);
    const float u = uniform(rng, 0.0f, 1.0f), v = uniform(rng, 0.0f, 1.0f - u);
    const glm::vec3 a = soup.vertex(tri, 0);
    const glm::vec3 target = a + u * (soup.vertex(tri, 1) - a) + v * (soup.vertex(tri, 2) - a);
    const glm::vec3 origin = uniformPoint(rng, lo, hi);
    if (i % 3 == 0) {
      rays.push_back({origin, randomDirection(rng)});
    } else if (i % 3 == 1) {
      const glm::vec3 d = target - origin;
      rays.push_back({origin, glm::length(d) > 0.0f ? glm::normalize(d) : randomDirection(rng)});
    } else {
      const int axis = std::uniform_int_distribution<int>(0, 2)(rng);
      glm::vec3 dir;
      for (int k = 0; k < 3; ++k)
        dir[k] = std::copysign(k == axis ? 1.0f : 0.0f, uniform(rng, -1, 1));
      glm::vec3 start = target;
      start[axis] = origin[axis];  // the other coordinates stay exactly those of the target
      rays.push_back({start, dir[axis] * (target[axis] - start[axis]) >= 0.0f ? dir : -dir});
    }
  }
  return rays;
}

// ---------------------------------------------------------------------------------------------
// Tree invariants

bool contains(const glm::vec3& lo, const glm::vec3& hi, const glm::vec3& innerLo,
              const glm::vec3& innerHi) {
  return glm::all(glm::lessThanEqual(lo, innerLo)) && glm::all(glm::lessThanEqual(innerHi, hi));
}

// Walks the tree from the root: every node is reached exactly once, every primitive appears once
// in `order` and every slot of `order` lies in exactly one leaf, leaves hold 1..kBvhMaxLeaf
// primitives, children follow their parent, every box contains its children's or primitives'
// boxes, and `depth` is the deepest leaf, at most kBvhMaxDepth.
void expectValidTree(const Bvh& bvh, std::span<const Aabb> boxes, int maxLeaf = kBvhMaxLeaf) {
  ASSERT_EQ(bvh.order.size(), boxes.size());
  std::vector<int> seen(boxes.size(), 0);
  for (std::uint32_t prim : bvh.order) {
    ASSERT_LT(prim, boxes.size());
    ++seen[prim];
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), static_cast<long>(boxes.size()));
  if (boxes.empty()) {
    EXPECT_TRUE(bvh.nodes.empty());
    EXPECT_EQ(bvh.depth, 0);
    return;
  }
  ASSERT_FALSE(bvh.nodes.empty());
  std::vector<int> reached(bvh.nodes.size(), 0), covered(bvh.order.size(), 0);
  std::vector<std::pair<std::uint32_t, int>> todo{{0u, 0}};
  int deepest = 0;
  while (!todo.empty()) {
    const auto [index, depth] = todo.back();
    todo.pop_back();
    ASSERT_LT(index, bvh.nodes.size());
    ASSERT_EQ(++reached[index], 1) << "node " << index << " reached twice";
    const BvhNode& node = bvh.nodes[index];
    if (node.count > 0) {
      EXPECT_LE(node.count, static_cast<std::uint32_t>(maxLeaf));
      ASSERT_LE(std::size_t{node.first} + node.count, bvh.order.size());
      deepest = std::max(deepest, depth);
      for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
        ++covered[k];
        const Aabb& box = boxes[bvh.order[k]];
        EXPECT_TRUE(contains(node.lo, node.hi, box.min, box.max)) << "leaf " << index;
      }
    } else {
      ASSERT_GT(node.first, index);
      ASSERT_LT(std::size_t{node.first} + 1, bvh.nodes.size());
      for (std::uint32_t child = node.first; child <= node.first + 1; ++child) {
        const BvhNode& c = bvh.nodes[child];
        EXPECT_TRUE(contains(node.lo, node.hi, c.lo, c.hi)) << "node " << index;
        todo.push_back({child, depth + 1});
      }
    }
  }
  EXPECT_EQ(std::count(reached.begin(), reached.end(), 1), static_cast<long>(reached.size()));
  EXPECT_EQ(std::count(covered.begin(), covered.end(), 1), static_cast<long>(covered.size()));
  EXPECT_EQ(bvh.depth, deepest);
  EXPECT_LE(bvh.depth, kBvhMaxDepth);
}

// ---------------------------------------------------------------------------------------------
// Ray-triangle and ray-box tests

TEST(BvhTriangle, HitGivesDistanceAndBarycentricsFromEitherSide) {
  const glm::vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  const auto front = intersectTriangle({0.25f, 0.5f, 2}, {0, 0, -1}, a, b, c, 0.0f, kInf);
  ASSERT_TRUE(front.has_value());
  EXPECT_EQ(front->t, 2.0f);
  EXPECT_EQ(front->u, 0.25f);
  EXPECT_EQ(front->v, 0.5f);
  const auto back = intersectTriangle({0.25f, 0.5f, -3}, {0, 0, 2}, a, b, c, 0.0f, kInf);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->t, 1.5f);  // in lengths of dir
  // The interval is open at both ends; the edges are inside.
  EXPECT_FALSE(intersectTriangle({0.25f, 0.5f, 2}, {0, 0, -1}, a, b, c, 0.0f, 2.0f));
  EXPECT_FALSE(intersectTriangle({0.25f, 0.5f, 2}, {0, 0, -1}, a, b, c, 2.0f, kInf));
  EXPECT_TRUE(intersectTriangle({0.5f, 0.5f, 2}, {0, 0, -1}, a, b, c, 0.0f, kInf));
  EXPECT_TRUE(intersectTriangle({0.0f, 0.25f, 2}, {0, 0, -1}, a, b, c, 0.0f, kInf));
  EXPECT_FALSE(intersectTriangle({0.5f, 0.5625f, 2}, {0, 0, -1}, a, b, c, 0.0f, kInf));
  EXPECT_FALSE(intersectTriangle({-0.0625f, 0.5f, 2}, {0, 0, -1}, a, b, c, 0.0f, kInf));
  // A ray in the triangle's plane is parallel to it: det = 0.
  EXPECT_FALSE(intersectTriangle({-1, 0.25f, 0}, {1, 0, 0}, a, b, c, 0.0f, kInf));
}

TEST(BvhTriangle, DegenerateTrianglesNeverHitFromAnyDirection) {
  std::mt19937 rng(7);
  for (int i = 0; i < 2000; ++i) {
    const glm::vec3 p = uniformPoint(rng, glm::vec3(-10), glm::vec3(10));
    const glm::vec3 q = uniformPoint(rng, glm::vec3(-10), glm::vec3(10));
    // Exactly collinear: small integers, so every product in the normal is exact.
    const glm::vec3 g(std::round(p.x), std::round(p.y), std::round(p.z));
    const glm::vec3 step(std::round(q.x / 4), std::round(q.y / 4), std::round(q.z / 4));
    const std::vector<std::array<glm::vec3, 3>> triangles = {{p, p, p},
                                                             {p, p, q},
                                                             {p, q, p},
                                                             {p, q, q},
                                                             {g, g + step, g + 3.0f * step},
                                                             {g + 2.0f * step, g, g - step}};
    for (const auto& [a, b, c] : triangles) {
      // From a random direction through a point of the segment (or the point).
      const float u = uniform(rng, 0.0f, 1.0f), v = uniform(rng, 0.0f, 1.0f - u);
      const glm::vec3 target = a + u * (b - a) + v * (c - a);
      const glm::vec3 dir = randomDirection(rng);
      EXPECT_FALSE(intersectTriangle(target - 5.0f * dir, dir, a, b, c, 0.0f, kInf)) << i;
    }
  }
}

TEST(BvhBox, RayInAFacePlaneEntersTheBox) {
  const glm::vec3 lo(0, 0, 0), hi(1, 1, 1);
  auto inv = [](glm::vec3 d) { return 1.0f / d; };
  // Along +x in the planes y = 1 (the top face) and y = 0, z = 0 (an edge).
  EXPECT_EQ(intersectBox({-1, 1, 0.5f}, inv({1, 0, 0}), lo, hi, kInf), 1.0f);
  EXPECT_EQ(intersectBox({-1, 0, 0}, inv({1, 0, 0}), lo, hi, kInf), 1.0f);
  // Along -x with negative zeros (1/-0 = -inf).
  EXPECT_EQ(intersectBox({2, 1, 1}, inv({-1, -0.0f, -0.0f}), lo, hi, kInf), 1.0f);
  // A flat box and a ray in its plane.
  EXPECT_EQ(intersectBox({-1, 1, 0.5f}, inv({1, 0, 0}), {0, 1, 0}, {1, 1, 1}, kInf), 1.0f);
  // Just beside the face plane: missed.
  EXPECT_EQ(intersectBox({-1, 1.0625f, 0.5f}, inv({1, 0, 0}), lo, hi, kInf), kInf);
}

TEST(BvhBox, EntryIsZeroInsideAndTheSegmentEndsAtTmax) {
  const glm::vec3 lo(0, 0, 0), hi(1, 1, 1);
  const glm::vec3 inv = 1.0f / glm::vec3(1, 0.5f, 0.25f);
  EXPECT_EQ(intersectBox({0.5f, 0.5f, 0.5f}, inv, lo, hi, kInf), 0.0f);
  EXPECT_EQ(intersectBox({-2, 0.5f, 0.5f}, 1.0f / glm::vec3(1, 0, 0), lo, hi, kInf), 2.0f);
  EXPECT_EQ(intersectBox({-2, 0.5f, 0.5f}, 1.0f / glm::vec3(1, 0, 0), lo, hi, 2.0f), 2.0f);
  EXPECT_EQ(intersectBox({-2, 0.5f, 0.5f}, 1.0f / glm::vec3(1, 0, 0), lo, hi, 1.5f), kInf);
  EXPECT_EQ(intersectBox({-2, 0.5f, 0.5f}, 1.0f / glm::vec3(-1, 0, 0), lo, hi, kInf), kInf);
  EXPECT_EQ(intersectBox({-2, 0.5f, 0.5f}, 1.0f / glm::vec3(1, 1, 0), lo, hi, kInf), kInf);
}

// ---------------------------------------------------------------------------------------------
// Construction

TEST(BvhBuild, NoPrimitivesGiveAnEmptyTreeThatNothingHits) {
  const Bvh bvh = buildTriangleBvh({}, {});
  EXPECT_TRUE(bvh.nodes.empty());
  EXPECT_TRUE(bvh.order.empty());
  EXPECT_EQ(bvh.depth, 0);
  EXPECT_FALSE(traceTriangles(bvh, {}, {}, glm::vec3(0), glm::vec3(0, 0, 1), 0.0f, kInf));
  EXPECT_TRUE(buildBvh({}).nodes.empty());
  Bvh refit = buildBvh({});
  refitBvh(refit, {});
  EXPECT_TRUE(refit.nodes.empty());
}

TEST(BvhBuild, SingleTriangleIsARootLeaf) {
  Soup soup;
  soup.add({0, 0, 0}, {2, 0, 0}, {0, 2, 0});
  const Bvh bvh = buildTriangleBvh(soup.positions, soup.indices);
  ASSERT_EQ(bvh.nodes.size(), 1u);
  EXPECT_EQ(bvh.nodes[0].count, 1u);
  EXPECT_EQ(bvh.nodes[0].lo, glm::vec3(0, 0, 0));
  EXPECT_EQ(bvh.nodes[0].hi, glm::vec3(2, 2, 0));
  expectValidTree(bvh, triangleBoxes(soup));
  const auto hit =
      traceTriangles(bvh, soup.positions, soup.indices, {0.5f, 1, 4}, {0, 0, -1}, 0.0f, kInf);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->t, 4.0f);
  EXPECT_EQ(hit->u, 0.25f);
  EXPECT_EQ(hit->v, 0.5f);
  EXPECT_EQ(hit->primitive, 0u);
  EXPECT_FALSE(
      traceTriangles(bvh, soup.positions, soup.indices, {1.5f, 1, 4}, {0, 0, -1}, 0.0f, kInf));
}

TEST(BvhBuild, ArbitraryBoxesGiveAValidTree) {
  std::mt19937 rng(11);
  std::vector<Aabb> boxes;
  for (int i = 0; i < 3000; ++i) {
    const glm::vec3 p = uniformPoint(rng, glm::vec3(-100), glm::vec3(100));
    // Points, small boxes, and a few boxes spanning most of the scene.
    const float size = i % 5 == 0 ? 0.0f : (i % 97 == 0 ? 150.0f : uniform(rng, 0.0f, 3.0f));
    boxes.push_back({p, p + size * uniformPoint(rng, glm::vec3(0), glm::vec3(1))});
  }
  const Bvh bvh = buildBvh(boxes);
  expectValidTree(bvh, boxes);
}

// The GPU's top level: a leaf per instance, so that a walk tests an instance's own box where it
// visits the leaf's parent.
TEST(BvhBuild, LeavesOfOneHoldOnePrimitiveInItsOwnBox) {
  std::mt19937 rng(17);
  std::vector<Aabb> boxes;
  for (int i = 0; i < 400; ++i) {
    const glm::vec3 p = uniformPoint(rng, glm::vec3(-10), glm::vec3(10));
    boxes.push_back({p, p + uniformPoint(rng, glm::vec3(0), glm::vec3(2))});
  }
  // Boxes with one centroid, which only a split by count separates.
  for (int i = 0; i < 24; ++i) {
    const float half = 0.5f * static_cast<float>(i);
    boxes.push_back({glm::vec3(-half), glm::vec3(half)});
  }
  const Bvh bvh = buildBvh(boxes, 1);
  expectValidTree(bvh, boxes, 1);
  EXPECT_EQ(bvh.nodes.size(), 2 * boxes.size() - 1);
  for (const BvhNode& node : bvh.nodes) {
    if (node.count == 0) continue;
    const Aabb& box = boxes[bvh.order[node.first]];
    EXPECT_EQ(node.lo, box.min);
    EXPECT_EQ(node.hi, box.max);
  }
  // 1000 identical boxes: median splits to single leaves, ceil(log2(1000)) = 10 levels.
  const std::vector<Aabb> same(1000, Aabb{glm::vec3(0), glm::vec3(1)});
  const Bvh split = buildBvh(same, 1);
  expectValidTree(split, same, 1);
  EXPECT_EQ(split.depth, 10);
}

TEST(BvhBuild, IdenticalCentroidsSplitByCount) {
  Soup soup;
  for (int i = 0; i < 1000; ++i) soup.add({0, 0, 0}, {1, 0, 0}, {0, 1, 1});
  const Bvh bvh = buildTriangleBvh(soup.positions, soup.indices);
  expectValidTree(bvh, triangleBoxes(soup));
  // Median splits of 1000 reach leaves of at most 4 after ceil(log2(1000 / 4)) = 8 levels.
  EXPECT_EQ(bvh.depth, 8);
  std::mt19937 rng(3);
  EXPECT_GT(expectSameHits(bvh, soup, raysOver(rng, soup, 300)), 100);
}

// Walls x = 1.01^i: SAH on their centroid bounds splits off the farthest few hundred at every
// level (each bin spans a sixteenth of a range that grows geometrically), which alone would go far
// deeper than the traversal's stack. So many walls are left at depth kBvhMaxDepth - 8 that median
// splits from there alone would still overrun it (depth 33): the bound needs the builder to refuse
// SAH splits that leave a child too big for the depth left.
TEST(BvhBuild, LongThinDistributionStaysWithinTheDepthBound) {
  constexpr int kWalls = 8000;
  constexpr float kRatio = 1.01f;  // 1.01^8000 = 4e34, within float
  Soup soup;
  for (int i = 0; i < kWalls; ++i) {
    const float x = std::pow(kRatio, static_cast<float>(i));
    soup.add({x, 0, 0}, {x, 1, 0}, {x, 0, 1});
  }
  const Bvh bvh = buildTriangleBvh(soup.positions, soup.indices);
  expectValidTree(bvh, triangleBoxes(soup));
  // The case is only a test of the bound if the tree does reach the median-split depth.
  EXPECT_GE(bvh.depth, kBvhMaxDepth - 8);
  std::mt19937 rng(5);
  std::vector<Ray> rays = raysOver(rng, soup, 600);
  for (int i = 0; i < 200; ++i) {
    const float x = std::pow(kRatio, uniform(rng, -1.0f, kWalls + 1.0f));
    const glm::vec3 origin(x, uniform(rng, 0, 0.5f), uniform(rng, 0, 0.5f));
    rays.push_back({origin, i % 2 == 0 ? glm::vec3(1, 0, 0) : glm::vec3(-1, 0, 0)});
  }
  EXPECT_GT(expectSameHits(bvh, soup, rays), 200);
}

// ---------------------------------------------------------------------------------------------
// Traversal against brute force

TEST(BvhTrace, RandomSoupMatchesBruteForce) {
  std::mt19937 rng(1);
  const Soup soup = randomSoup(rng, 2000, 10.0f, glm::vec3(0));
  const Bvh bvh = buildTriangleBvh(soup.positions, soup.indices);
  expectValidTree(bvh, triangleBoxes(soup));
  EXPECT_GT(expectSameHits(bvh, soup, raysOver(rng, soup, 4000)), 2500);
}

TEST(BvhTrace, DegenerateTrianglesMixedInNeverHit) {
  std::mt19937 rng(2);
  Soup soup = randomSoup(rng, 600, 10.0f, glm::vec3(0));
  Soup degenerate;
  for (int i = 0; i < 600; ++i) {
    const glm::vec3 p = uniformPoint(rng, glm::vec3(-10), glm::vec3(10));
    const glm::vec3 q = p + uniformPoint(rng, glm::vec3(-2), glm::vec3(2));
    const glm::vec3 g(std::round(p.x), std::round(p.y), std::round(p.z));
    const glm::vec3 step(std::round(q.x - p.x), std::round(q.y - p.y), std::round(q.z - p.z));
    switch (i % 4) {
      case 0: degenerate.add(p, p, p); break;                        // zero area, a point
      case 1: degenerate.add(p, q, p); break;                        // repeated vertex
      case 2: degenerate.add(p, q, q); break;                        // repeated vertex
      default: degenerate.add(g, g + 2.0f * step, g + step); break;  // collinear
    }
  }
  const std::size_t firstDegenerate = soup.size();
  for (std::size_t i = 0; i < degenerate.size(); ++i)
    soup.add(degenerate.vertex(i, 0), degenerate.vertex(i, 1), degenerate.vertex(i, 2));
  const Bvh bvh = buildTriangleBvh(soup.positions, soup.indices);
  expectValidTree(bvh, triangleBoxes(soup));
  // Rays over the mixed soup, and as many aimed right through the degenerate ones.
  std::vector<Ray> rays = raysOver(rng, soup, 2000);
  const std::vector<Ray> atDegenerate = raysOver(rng, degenerate, 2000);
  rays.insert(rays.end(), atDegenerate.begin(), atDegenerate.end());
  EXPECT_GT(expectSameHits(bvh, soup, rays), 800);
  EXPECT_EQ(expectSameHits(buildTriangleBvh(degenerate.positions, degenerate.indices), degenerate,
                           atDegenerate),
            0);
  for (const Ray& ray : rays) {
    const auto hit =
        traceTriangles(bvh, soup.positions, soup.indices, ray.origin, ray.dir, 0.0f, kInf);
    if (hit) {
      EXPECT_LT(hit->primitive, firstDegenerate);
    }
  }
}

// A tiled floor y = 0 (every tile twice as is and once with its vertices rotated), random
// triangles overlapping it in the same plane, and a tiled wall x = 8: ties at shared vertices and
// edges, near-ties between overlapping triangles, grazing rays and rays in the floor's plane.
TEST(BvhTrace, CoplanarOverlappingTrianglesMatchBruteForce) {
  std::mt19937 rng(4);
  Soup soup;
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) {
      const auto x = static_cast<float>(i), z = static_cast<float>(j);
      const glm::vec3 p00(x, 0, z), p10(x + 1, 0, z), p11(x + 1, 0, z + 1), p01(x, 0, z + 1);
      for (int copy = 0; copy < 2; ++copy) {
        soup.add(p00, p10, p11);
        soup.add(p00, p11, p01);
      }
      soup.add(p10, p11, p00);
      soup.add(p11, p01, p00);
      soup.add({8, x / 2, z / 2}, {8, x / 2 + 0.5f, z / 2}, {8, x / 2, z / 2 + 0.5f});
    }
  for (int i = 0; i < 300; ++i) {
    auto onFloor = [&] { return glm::vec3(uniform(rng, 0, 16), 0, uniform(rng, 0, 16)); };
    const glm::vec3 a = onFloor(), b = onFloor(), c = onFloor();
    soup.add(a, b, c);
  }
  const Bvh bvh = buildTriangleBvh(soup.positions, soup.indices);
  expectValidTree(bvh, triangleBoxes(soup));
  std::vector<Ray> rays = raysOver(rng, soup, 2000);
  for (int i = 0; i < 1500; ++i) {
    const glm::vec3 target(uniform(rng, 0, 16), 0, uniform(rng, 0, 16));
    const glm::vec3 vertex(std::round(target.x), 0, std::round(target.z));
    const float height = i % 3 == 0 ? 0.01f : uniform(rng, 0.5f, 10);
    const glm::vec3 origin(uniform(rng, -2, 18), height, uniform(rng, -2, 18));
    if (i % 5 == 0)
      rays.push_back({vertex + glm::vec3(0, height, 0), {0, -1, 0}});
    else if (i % 5 == 1)
      rays.push_back({glm::vec3(origin.x, 0, origin.z), randomDirection(rng) * glm::vec3(1, 0, 1)});
    else
      rays.push_back({origin, glm::normalize((i % 5 == 2 ? vertex : target) - origin)});
  }
  EXPECT_GT(expectSameHits(bvh, soup, rays), 2000);
}

TEST(BvhTrace, HugeAndTinyCoordinatesMatchBruteForce) {
  for (const float scale : {1e6f, 1e-6f}) {
    std::mt19937 rng(6);
    const Soup soup = randomSoup(rng, 1000, scale, glm::vec3(3, -2, 1) * scale);
    const Bvh bvh = buildTriangleBvh(soup.positions, soup.indices);
    expectValidTree(bvh, triangleBoxes(soup));
    EXPECT_GT(expectSameHits(bvh, soup, raysOver(rng, soup, 3000)), 1500) << scale;
  }
}

// Walls x = 1 .. 64 spanning y, z in [0, 1]: every node's box has faces y = 0, y = 1, z = 0 and
// z = 1, and axis-aligned rays lying in those planes (0 * inf in the slab test) hit the walls'
// edges.
TEST(BvhTrace, RaysInBoxFacePlanesFindTheHit) {
  Soup soup;
  for (int k = 1; k <= 64; ++k) {
    const auto x = static_cast<float>(k);
    soup.add({x, 0, 0}, {x, 1, 0}, {x, 1, 1});
    soup.add({x, 0, 0}, {x, 1, 1}, {x, 0, 1});
  }
  const Bvh bvh = buildTriangleBvh(soup.positions, soup.indices);
  expectValidTree(bvh, triangleBoxes(soup));
  ASSERT_GT(bvh.depth, 2);
  std::vector<Ray> rays;
  for (const float y : {0.0f, 1.0f, 0.5f})
    for (const float z : {0.0f, 1.0f, 0.25f}) {
      if (y == 0.5f && z == 0.25f) continue;  // not in a face plane
      for (int k = 0; k <= 64; k += 4) {
        const float x = static_cast<float>(k) + 0.5f;
        rays.push_back({{x, y, z}, {1, 0, 0}});
        rays.push_back({{x, y, z}, {-1, -0.0f, -0.0f}});
        const auto hit =
            traceTriangles(bvh, soup.positions, soup.indices, {x, y, z}, {1, 0, 0}, 0.0f, kInf);
        if (k == 64) {
          EXPECT_FALSE(hit);
          continue;
        }
        ASSERT_TRUE(hit) << x << " " << y << " " << z;
        EXPECT_EQ(hit->t, 0.5f);
        EXPECT_EQ(soup.vertex(hit->primitive, 0).x, x + 0.5f);
      }
    }
  EXPECT_EQ(expectSameHits(bvh, soup, rays), 2 * 8 * 16);
}

TEST(BvhTrace, RaysStartingInsideBoxesMatchBruteForce) {
  std::mt19937 rng(8);
  const Soup soup = randomSoup(rng, 1500, 5.0f, glm::vec3(1, 2, 3));
  const Bvh bvh = buildTriangleBvh(soup.positions, soup.indices);
  const Aabb bounds = soupBounds(soup);
  std::vector<Ray> rays;
  for (int i = 0; i < 3000; ++i) {
    // Inside the root and most inner boxes, or at a triangle's centroid: inside its leaf's box.
    const std::size_t tri = std::uniform_int_distribution<std::size_t>(0, soup.size() - 1)(rng);
    const glm::vec3 centroid =
        (soup.vertex(tri, 0) + soup.vertex(tri, 1) + soup.vertex(tri, 2)) / 3.0f;
    rays.push_back(
        {i % 2 == 0 ? uniformPoint(rng, bounds.min, bounds.max) : centroid, randomDirection(rng)});
  }
  EXPECT_GT(expectSameHits(bvh, soup, rays), 1200);
  // A ray interval that starts past the origin and ends before the far side.
  EXPECT_GT(expectSameHits(bvh, soup, rays, 0.5f, 4.0f), 500);
}

TEST(BvhTrace, AcceptRejectsBackFaces) {
  std::mt19937 rng(9);
  const Soup soup = randomSoup(rng, 1500, 10.0f, glm::vec3(0));
  const Bvh bvh = buildTriangleBvh(soup.positions, soup.indices);
  const std::vector<Ray> rays = raysOver(rng, soup, 3000);
  int changed = 0;
  for (const Ray& ray : rays) {
    const Accept front = [&](std::uint32_t prim) {
      const glm::vec3 a = soup.vertex(prim, 0);
      return glm::dot(glm::cross(soup.vertex(prim, 1) - a, soup.vertex(prim, 2) - a), ray.dir) <
             0.0f;
    };
    const auto all =
        traceTriangles(bvh, soup.positions, soup.indices, ray.origin, ray.dir, 0.0f, kInf);
    const auto culled =
        traceTriangles(bvh, soup.positions, soup.indices, ray.origin, ray.dir, 0.0f, kInf, front);
    if (culled) {
      EXPECT_TRUE(front(culled->primitive));
    }
    if (all.has_value() != culled.has_value() || (all && all->primitive != culled->primitive))
      ++changed;
    expectSameHits(bvh, soup, {ray}, 0.0f, kInf, front);
  }
  EXPECT_GT(changed, 500);  // the filter did reject the nearest hit of many rays
}

// ---------------------------------------------------------------------------------------------
// Refit

// The bounds of node `index` computed afresh from the leaves up, into `out`.
Aabb bottomUp(const Bvh& bvh, std::span<const Aabb> boxes, std::uint32_t index,
              std::vector<Aabb>& out) {
  const BvhNode& node = bvh.nodes[index];
  Aabb box{glm::vec3(kInf), glm::vec3(-kInf)};
  auto grow = [&](const Aabb& b) { box = {glm::min(box.min, b.min), glm::max(box.max, b.max)}; };
  if (node.count > 0) {
    for (std::uint32_t k = node.first; k < node.first + node.count; ++k) grow(boxes[bvh.order[k]]);
  } else {
    grow(bottomUp(bvh, boxes, node.first, out));
    grow(bottomUp(bvh, boxes, node.first + 1, out));
  }
  out[index] = box;
  return box;
}

TEST(BvhRefit, MovedBoxesGiveTheBottomUpBoundsAndKeepTheTopology) {
  std::mt19937 rng(10);
  std::vector<Aabb> boxes;
  for (int i = 0; i < 2000; ++i) {
    const glm::vec3 p = uniformPoint(rng, glm::vec3(-50), glm::vec3(50));
    boxes.push_back({p, p + uniformPoint(rng, glm::vec3(0), glm::vec3(2))});
  }
  Bvh bvh = buildBvh(boxes);
  const Bvh built = bvh;
  // Rigid instances moving each its own way, some far.
  for (Aabb& box : boxes) {
    const glm::vec3 move = uniformPoint(rng, glm::vec3(-5), glm::vec3(5)) *
                           (uniform(rng, 0, 1) < 0.05f ? 20.0f : 1.0f);
    box = {box.min + move, box.max + move};
  }
  refitBvh(bvh, boxes);
  std::vector<Aabb> expected(bvh.nodes.size());
  bottomUp(bvh, boxes, 0, expected);
  int moved = 0;
  for (std::size_t i = 0; i < bvh.nodes.size(); ++i) {
    EXPECT_EQ(bvh.nodes[i].lo, expected[i].min) << i;
    EXPECT_EQ(bvh.nodes[i].hi, expected[i].max) << i;
    EXPECT_EQ(bvh.nodes[i].first, built.nodes[i].first);
    EXPECT_EQ(bvh.nodes[i].count, built.nodes[i].count);
    moved += bvh.nodes[i].lo != built.nodes[i].lo ? 1 : 0;
  }
  EXPECT_EQ(bvh.order, built.order);
  EXPECT_EQ(bvh.depth, built.depth);
  EXPECT_GT(moved, static_cast<int>(bvh.nodes.size()) / 2);
  expectValidTree(bvh, boxes);
}

TEST(BvhRefit, MovedTrianglesStillMatchBruteForce) {
  std::mt19937 rng(12);
  Soup soup = randomSoup(rng, 1500, 10.0f, glm::vec3(0));
  Bvh bvh = buildTriangleBvh(soup.positions, soup.indices);
  for (std::size_t tri = 0; tri < soup.size(); ++tri) {
    const glm::vec3 move = uniformPoint(rng, glm::vec3(-3), glm::vec3(3));
    for (std::size_t k = 0; k < 3; ++k) soup.positions[soup.indices[3 * tri + k]] += move;
  }
  const std::vector<Aabb> boxes = triangleBoxes(soup);
  refitBvh(bvh, boxes);
  expectValidTree(bvh, boxes);
  EXPECT_GT(expectSameHits(bvh, soup, raysOver(rng, soup, 3000)), 1500);
}

}  // namespace
}  // namespace specula
