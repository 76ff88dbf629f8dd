// Level-of-detail chains of triangle meshes: simplified index lists of one mesh made
// with meshoptimizer, all sharing the mesh's vertices, and the choice of a level from an error
// budget. Pure geometry on GLM and meshoptimizer; no GL (core/render/passes/gpu_scene.cpp uploads
// the chains, core/render/passes/forward_pass.cpp picks a level per draw).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace specula {

// One level of a chain: indices [firstIndex, firstIndex + indexCount) of MeshLodChain::indices
// (3 per triangle, indexing the mesh's own vertices).
struct LodLevel {
  std::size_t firstIndex = 0;
  std::size_t indexCount = 0;
  // How far the level's surface may lie from the full mesh, in the mesh's local units
  // (meshoptimizer's estimate); 0 for level 0. Non-decreasing along the chain.
  float error = 0.0f;

  std::size_t triangleCount() const { return indexCount / 3; }
};

struct MeshLodChain {
  // Level 0 (the mesh's indices, unchanged) followed by every simplified level.
  std::vector<std::uint32_t> indices;
  // levels[0] is the full mesh; each further level has strictly fewer triangles than the one
  // before. A mesh that is not simplified has levels[0] only.
  std::vector<LodLevel> levels;
};

struct LodChainSettings {
  // Meshes with fewer triangles are not simplified (a mirror quad, a box: nothing to gain), and
  // the chain stops at the first level with fewer.
  std::size_t minTriangles = 64;
  int maxLevels = 8;  // including level 0
  // Each level aims at half the triangles of the one before, within this error relative to the
  // mesh's extent (meshoptimizer's scale): a level that would need more is not made coarser.
  float maxRelativeError = 0.02f;
  // The chain stops when a level keeps more than this fraction of the previous level's
  // triangles: simplification has stalled (borders and attribute seams are locked, so a
  // flat-shaded mesh, whose every edge is a border, stops at once).
  float stallFraction = 0.85f;
};

// Builds the chain of a mesh with these local-space positions and indices. Degenerate input is
// safe: no indices, a count not a multiple of 3, an index out of range or a non-finite position
// give the indices unchanged as the only level (the caller's validation reports the error).
MeshLodChain buildLodChain(const std::vector<glm::vec3>& positions,
                           const std::vector<std::uint32_t>& indices,
                           const LodChainSettings& settings = {});

// The coarsest level whose error times `unitsToPixels` (pixels per local unit where the mesh is
// seen, >= 0) is at most `maxPixels`; 0 (full detail) when maxPixels <= 0 or no level fits (a
// NaN scale fits none). Precondition: levels is non-empty.
std::size_t selectLodLevel(const std::vector<LodLevel>& levels, float unitsToPixels,
                           float maxPixels);

}  // namespace specula
