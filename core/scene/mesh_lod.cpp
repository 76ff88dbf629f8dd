// Level-of-detail chains with meshoptimizer (see mesh_lod.h).
#include "core/scene/mesh_lod.h"

#include <algorithm>
#include <cmath>

#include <meshoptimizer.h>

namespace specula {
namespace {

bool validInput(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices) {
  if (indices.empty() || indices.size() % 3 != 0) return false;
  for (std::uint32_t i : indices)
    if (i >= positions.size()) return false;
  for (const glm::vec3& p : positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
  return true;
}

}  // namespace

MeshLodChain buildLodChain(const std::vector<glm::vec3>& positions,
                           const std::vector<std::uint32_t>& indices,
                           const LodChainSettings& settings) {
  MeshLodChain chain;
  chain.indices = indices;
  chain.levels.push_back(LodLevel{0, indices.size(), 0.0f});
  const std::size_t triangles = indices.size() / 3;
  if (triangles < settings.minTriangles || settings.maxLevels < 2 || !validInput(positions, indices))
    return chain;
  const float* xyz = &positions[0].x;
  const float scale = meshopt_simplifyScale(xyz, positions.size(), sizeof(glm::vec3));
  if (!(scale > 0.0f) || !std::isfinite(scale)) return chain;  // every vertex at one point

  // Each level from the full mesh (not from the previous level), so its error is against the
  // full mesh and errors do not accumulate along the chain. Borders stay where they are: the two
  // sides of an attribute seam (duplicated vertices) or of two meshes that meet would otherwise
  // be simplified apart and open cracks.
  std::vector<std::uint32_t> level(indices.size());
  std::size_t previous = indices.size();
  float previousError = 0.0f;
  while (static_cast<int>(chain.levels.size()) < settings.maxLevels &&
         previous / 3 >= settings.minTriangles) {
    const std::size_t target = previous / 6 * 3;  // half the triangles
    float relativeError = 0.0f;
    const std::size_t count =
        meshopt_simplify(level.data(), indices.data(), indices.size(), xyz, positions.size(),
                         sizeof(glm::vec3), target, settings.maxRelativeError,
                         meshopt_SimplifyLockBorder, &relativeError);
    if (count == 0 || count % 3 != 0 ||
        static_cast<float>(count) > settings.stallFraction * static_cast<float>(previous))
      break;
    // meshoptimizer's error is relative to the mesh's extent; the chain keeps local units, and
    // never lets a coarser level claim less error than a finer one.
    previousError = std::max(previousError, relativeError * scale);
    chain.levels.push_back(LodLevel{chain.indices.size(), count, previousError});
    chain.indices.insert(chain.indices.end(), level.begin(),
                         level.begin() + static_cast<std::ptrdiff_t>(count));
    previous = count;
  }
  return chain;
}

std::size_t selectLodLevel(const std::vector<LodLevel>& levels, float unitsToPixels,
                           float maxPixels) {
  if (!(maxPixels > 0.0f)) return 0;
  for (std::size_t i = levels.size(); i-- > 1;)
    if (levels[i].error * unitsToPixels <= maxPixels) return i;
  return 0;
}

}  // namespace specula
