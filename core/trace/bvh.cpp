// Binned-SAH BVH construction and refitting, and the ray tests and traversal that the GPU ray
// tracer ports (see bvh.h). GLM and core/base only; no GL.
//
// Sections: boxes · construction · refit · ray tests · traversal.
#include "core/trace/bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include "core/base/check.h"

namespace specula {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
// Ize 2013: with the slab distances rounded, the exit scaled by 1 + 2 gamma(3) (gamma(n) =
// n u / (1 - n u), u the unit roundoff) is never before the true one.
constexpr float kUnitRoundoff = 0.5f * std::numeric_limits<float>::epsilon();
constexpr float kExitWiden = 1.0f + 2.0f * (3.0f * kUnitRoundoff / (1.0f - 3.0f * kUnitRoundoff));

// ---------------------------------------------------------------------------------------------
// Boxes

Aabb emptyBox() { return {glm::vec3(kInf), glm::vec3(-kInf)}; }

void grow(Aabb& box, const Aabb& other) {
  box.min = glm::min(box.min, other.min);
  box.max = glm::max(box.max, other.max);
}

void grow(Aabb& box, const glm::vec3& p) {
  box.min = glm::min(box.min, p);
  box.max = glm::max(box.max, p);
}

// Half the surface area: the SAH only compares areas, and an empty box counts as zero.
float halfArea(const Aabb& box) {
  const glm::vec3 e = glm::max(box.max - box.min, glm::vec3(0.0f));
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

int longestAxis(const Aabb& box) {
  const glm::vec3 e = box.max - box.min;
  return e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
}

// ---------------------------------------------------------------------------------------------
// Construction

constexpr int kBins = 16;
// The cost of visiting an inner node, in units of one primitive test.
constexpr float kTraversalCost = 1.0f;

struct Builder {
  std::span<const Aabb> boxes;
  std::vector<glm::vec3> centroids;
  std::uint32_t maxLeaf = kBvhMaxLeaf;
  Bvh bvh;
};

// An SAH split of one axis: primitives whose centroid falls in a bin below `bin` go left.
struct SahSplit {
  int axis = -1;  // -1: no axis can be binned
  int bin = 0;
  float lo = 0.0f;     // the centroid bounds' minimum on that axis
  float scale = 0.0f;  // bins per unit length
  float cost = kInf;   // sum over both sides of half area times primitive count
};

int binOf(float centroid, float lo, float scale) {
  return std::min(kBins - 1, static_cast<int>((centroid - lo) * scale));
}

// Levels of median splits a node of `count` primitives needs, each halving it (rounding up),
// before every part fits in a leaf of `maxLeaf`.
int medianLevels(std::uint64_t count, std::uint64_t maxLeaf) {
  int levels = 0;
  for (std::uint64_t fits = maxLeaf; fits < count; fits *= 2) ++levels;
  return levels;
}

SahSplit bestSahSplit(const Builder& b, std::uint32_t begin, std::uint32_t end,
                      const Aabb& centroidBounds) {
  const std::uint32_t* order = b.bvh.order.data();
  SahSplit best;
  for (int axis = 0; axis < 3; ++axis) {
    const float lo = centroidBounds.min[axis];
    // Zero extent (or one too thin to divide) gives an infinite scale: nothing to bin here.
    const float scale = static_cast<float>(kBins) / (centroidBounds.max[axis] - lo);
    if (!std::isfinite(scale)) continue;
    std::array<Aabb, kBins> bounds;
    bounds.fill(emptyBox());
    std::array<std::uint32_t, kBins> counts{};
    for (std::uint32_t i = begin; i < end; ++i) {
      const int bin = binOf(b.centroids[order[i]][axis], lo, scale);
      ++counts[bin];
      grow(bounds[bin], b.boxes[order[i]]);
    }
    // rightCost[k]: the cost of bins k and above as one child.
    std::array<float, kBins> rightCost{};
    Aabb right = emptyBox();
    std::uint32_t rightCount = 0;
    for (int k = kBins - 1; k > 0; --k) {
      grow(right, bounds[k]);
      rightCount += counts[k];
      rightCost[k] = halfArea(right) * static_cast<float>(rightCount);
    }
    Aabb left = emptyBox();
    std::uint32_t leftCount = 0;
    for (int k = 1; k < kBins; ++k) {
      grow(left, bounds[k - 1]);
      leftCount += counts[k - 1];
      if (leftCount == 0 || leftCount == end - begin) continue;
      const float cost = halfArea(left) * static_cast<float>(leftCount) + rightCost[k];
      if (cost < best.cost) best = {axis, k, lo, scale, cost};
    }
  }
  return best;
}

// Reorders order[begin, end) and returns where it is cut into the two children.
std::uint32_t splitNode(Builder& b, std::uint32_t begin, std::uint32_t end, const Aabb& bounds,
                        const Aabb& centroidBounds, int depth) {
  std::uint32_t* order = b.bvh.order.data();
  const std::uint32_t count = end - begin;
  if (depth < kBvhMaxDepth - 8) {
    const SahSplit split = bestSahSplit(b, begin, end, centroidBounds);
    // Costs times the node's half area, so that a node of zero area (all its boxes on one line)
    // never finds a split cheaper than a leaf and goes to the median split.
    const float leafCost = halfArea(bounds) * static_cast<float>(count);
    if (split.axis >= 0 && kTraversalCost * halfArea(bounds) + split.cost < leafCost) {
      const std::uint32_t* cut =
          std::partition(order + begin, order + end, [&](std::uint32_t prim) {
            return binOf(b.centroids[prim][split.axis], split.lo, split.scale) < split.bin;
          });
      const auto mid = static_cast<std::uint32_t>(cut - order);
      // SAH may peel a few primitives off a big node at every level (a long thin distribution);
      // refusing a split whose children median splits could not finish in time bounds the depth.
      const int budget = kBvhMaxDepth - depth - 1;
      if (medianLevels(mid - begin, b.maxLeaf) <= budget && medianLevels(end - mid, b.maxLeaf) <= budget)
        return mid;
    }
  }
  const int axis = longestAxis(centroidBounds);
  const std::uint32_t mid = begin + count / 2;
  std::nth_element(order + begin, order + mid, order + end, [&](std::uint32_t p, std::uint32_t q) {
    return b.centroids[p][axis] < b.centroids[q][axis];
  });
  return mid;
}

void buildNode(Builder& b, std::uint32_t node, std::uint32_t begin, std::uint32_t end, int depth) {
  Aabb bounds = emptyBox();
  Aabb centroidBounds = emptyBox();
  for (std::uint32_t i = begin; i < end; ++i) {
    grow(bounds, b.boxes[b.bvh.order[i]]);
    grow(centroidBounds, b.centroids[b.bvh.order[i]]);
  }
  b.bvh.nodes[node].lo = bounds.min;
  b.bvh.nodes[node].hi = bounds.max;
  if (end - begin <= b.maxLeaf) {
    b.bvh.nodes[node].first = begin;
    b.bvh.nodes[node].count = end - begin;
    b.bvh.depth = std::max(b.bvh.depth, depth);
    return;
  }
  const std::uint32_t mid = splitNode(b, begin, end, bounds, centroidBounds, depth);
  // Both children are appended together, after their parent: adjacent, as the GPU expects, and
  // in an order that lets refitBvh run as one backward pass.
  const auto left = static_cast<std::uint32_t>(b.bvh.nodes.size());
  b.bvh.nodes.resize(b.bvh.nodes.size() + 2);
  b.bvh.nodes[node].first = left;
  b.bvh.nodes[node].count = 0;
  buildNode(b, left, begin, mid, depth + 1);
  buildNode(b, left + 1, mid, end, depth + 1);
}

}  // namespace

Bvh buildBvh(std::span<const Aabb> boxes, int maxLeaf) {
  SPECULA_CHECK(maxLeaf >= 1 && maxLeaf <= kBvhMaxLeaf);
  if (boxes.empty()) return {};
  SPECULA_CHECK(boxes.size() < std::numeric_limits<std::uint32_t>::max());
  Builder b{boxes, {}, static_cast<std::uint32_t>(maxLeaf), {}};
  b.centroids.reserve(boxes.size());
  for (const Aabb& box : boxes) b.centroids.push_back(0.5f * (box.min + box.max));
  b.bvh.order.resize(boxes.size());
  std::iota(b.bvh.order.begin(), b.bvh.order.end(), 0u);
  b.bvh.nodes.reserve(2 * boxes.size() - 1);
  b.bvh.nodes.emplace_back();
  buildNode(b, 0, 0, static_cast<std::uint32_t>(boxes.size()), 0);
  return std::move(b.bvh);
}

Bvh buildTriangleBvh(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices) {
  SPECULA_CHECK(indices.size() % 3 == 0);
  std::vector<Aabb> boxes(indices.size() / 3);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    Aabb box = emptyBox();
    for (std::size_t k = 0; k < 3; ++k) {
      SPECULA_CHECK(indices[3 * i + k] < positions.size());
      grow(box, positions[indices[3 * i + k]]);
    }
    boxes[i] = box;
  }
  return buildBvh(boxes);
}

// ---------------------------------------------------------------------------------------------
// Refit

void refitBvh(Bvh& bvh, std::span<const Aabb> boxes) {
  SPECULA_CHECK(boxes.size() == bvh.order.size());
  // Children come after their parent (buildNode appends them), so a backward pass meets every
  // child before its parent.
  for (std::size_t i = bvh.nodes.size(); i-- > 0;) {
    BvhNode& node = bvh.nodes[i];
    Aabb box = emptyBox();
    if (node.count > 0) {
      for (std::uint32_t k = 0; k < node.count; ++k) grow(box, boxes[bvh.order[node.first + k]]);
    } else {
      for (std::uint32_t child = node.first; child < node.first + 2; ++child)
        grow(box, Aabb{bvh.nodes[child].lo, bvh.nodes[child].hi});
    }
    node.lo = box.min;
    node.hi = box.max;
  }
}

// ---------------------------------------------------------------------------------------------
// Ray tests

std::optional<TriangleHit> intersectTriangle(const glm::vec3& origin, const glm::vec3& dir,
                                             const glm::vec3& a, const glm::vec3& b,
                                             const glm::vec3& c, float tmin, float tmax) {
  // Moller-Trumbore's triple products regrouped around the face normal: det = e1 . (dir x e2) =
  // -dir . n. Computed from n, det is exactly zero for a repeated vertex or exactly parallel
  // edges; the textbook grouping leaves a rounding residue there (b == c: cross(dir, e2) . e1),
  // and then u, v and t are ratios of residues that pass the tests for a few percent of rays.
  const glm::vec3 e1 = b - a;
  const glm::vec3 e2 = c - a;
  const glm::vec3 n = glm::cross(e1, e2);
  const float det = -glm::dot(dir, n);
  if (!(std::abs(det) > 0.0f)) return std::nullopt;  // also refuses a NaN det
  const float inv = 1.0f / det;
  const glm::vec3 ao = origin - a;
  const glm::vec3 dao = glm::cross(ao, dir);
  const float u = glm::dot(e2, dao) * inv;   // (ao . (dir x e2)) / det
  const float v = -glm::dot(e1, dao) * inv;  // (dir . (ao x e1)) / det
  const float t = glm::dot(ao, n) * inv;     // (e2 . (ao x e1)) / det
  if (!(u >= 0.0f && v >= 0.0f && u + v <= 1.0f && t > tmin && t < tmax)) return std::nullopt;
  return TriangleHit{t, u, v};
}

float intersectBox(const glm::vec3& origin, const glm::vec3& invDir, const glm::vec3& lo,
                   const glm::vec3& hi, float tmax) {
  float tEnter = 0.0f;
  float tExit = tmax;
  for (int axis = 0; axis < 3; ++axis) {
    // The near plane chosen by the direction's sign, not by min/max of the two distances, so a
    // NaN stays where it arose (1/-0 = -inf counts as negative).
    const bool negative = invDir[axis] < 0.0f;
    const float tNear = ((negative ? hi : lo)[axis] - origin[axis]) * invDir[axis];
    const float tFar = ((negative ? lo : hi)[axis] - origin[axis]) * invDir[axis];
    // A ray in this slab's face plane makes 0 * inf = NaN; a comparison with NaN is false, so
    // the running bound is kept and the slab does not cut the ray, which lies in it.
    tEnter = tNear > tEnter ? tNear : tEnter;
    tExit = tFar < tExit ? tFar : tExit;
  }
  return tEnter <= tExit * kExitWiden ? tEnter : kInf;
}

// ---------------------------------------------------------------------------------------------
// Traversal

namespace {

struct Ray {
  glm::vec3 origin;
  glm::vec3 dir;
  glm::vec3 invDir;
  float tmin;
};

struct Triangles {
  std::span<const glm::vec3> positions;
  std::span<const std::uint32_t> indices;
};

float enterNode(const Bvh& bvh, std::uint32_t node, const Ray& ray, float tmax) {
  return intersectBox(ray.origin, ray.invDir, bvh.nodes[node].lo, bvh.nodes[node].hi, tmax);
}

// Tests a leaf's triangles, keeping in `nearest` the nearest accepted hit.
void testLeaf(const Bvh& bvh, const BvhNode& leaf, const Triangles& tris, const Ray& ray,
              const std::function<bool(std::uint32_t)>& accept, std::optional<BvhHit>& nearest,
              float& tmax) {
  for (std::uint32_t k = leaf.first; k < leaf.first + leaf.count; ++k) {
    const std::uint32_t prim = bvh.order[k];
    const std::uint32_t* v = &tris.indices[3 * std::size_t{prim}];
    const auto hit = intersectTriangle(ray.origin, ray.dir, tris.positions[v[0]],
                                       tris.positions[v[1]], tris.positions[v[2]], ray.tmin, tmax);
    if (!hit || (accept && !accept(prim))) continue;
    nearest = BvhHit{hit->t, hit->u, hit->v, prim};
    tmax = hit->t;
  }
}

}  // namespace

std::optional<BvhHit> traceTriangles(const Bvh& bvh, std::span<const glm::vec3> positions,
                                     std::span<const std::uint32_t> indices,
                                     const glm::vec3& origin, const glm::vec3& dir, float tmin,
                                     float tmax, const std::function<bool(std::uint32_t)>& accept) {
  if (bvh.nodes.empty()) return std::nullopt;
  const Ray ray{origin, dir, 1.0f / dir, tmin};
  const Triangles tris{positions, indices};
  std::optional<BvhHit> nearest;
  if (enterNode(bvh, 0, ray, tmax) == kInf) return nearest;
  // Children still to visit, with their entry distance: once a nearer hit is found, those that
  // start beyond it are dropped when popped.
  struct Pending {
    std::uint32_t node;
    float entry;
  };
  std::array<Pending, kBvhMaxDepth> stack;
  int size = 0;
  std::uint32_t node = 0;
  for (;;) {
    const BvhNode& current = bvh.nodes[node];
    if (current.count > 0) {
      testLeaf(bvh, current, tris, ray, accept, nearest, tmax);
    } else {
      std::uint32_t nearChild = current.first;
      std::uint32_t farChild = current.first + 1;
      float nearEntry = enterNode(bvh, nearChild, ray, tmax);
      float farEntry = enterNode(bvh, farChild, ray, tmax);
      if (farEntry < nearEntry) {
        std::swap(nearChild, farChild);
        std::swap(nearEntry, farEntry);
      }
      if (nearEntry != kInf) {
        if (farEntry != kInf) {
          // At most one entry per level of the path to the current node, and no leaf is deeper
          // than kBvhMaxDepth.
          SPECULA_CHECK(size < kBvhMaxDepth);
          stack[size++] = {farChild, farEntry};
        }
        node = nearChild;
        continue;
      }
    }
    do {
      if (size == 0) return nearest;
      --size;
    } while (stack[size].entry > tmax * kExitWiden);
    node = stack[size].node;
  }
}

}  // namespace specula
