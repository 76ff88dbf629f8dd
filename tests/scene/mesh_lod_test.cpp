// LOD chains (core/scene/mesh_lod.h): a dense sphere simplifies into levels with strictly fewer
// triangles, valid indices and non-decreasing bounded errors; small meshes and degenerate input
// keep their indices as the only level; the level choice follows the pixel budget.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/scene/mesh_lod.h"

namespace specula {
namespace {

struct TestMesh {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;
};

// A welded UV sphere of `radius`: rings x segments quads (minus the poles' degenerate halves).
TestMesh uvSphere(int rings, int segments, float radius) {
  TestMesh m;
  for (int r = 0; r <= rings; ++r) {
    const float theta = 3.14159265f * static_cast<float>(r) / static_cast<float>(rings);
    for (int s = 0; s < segments; ++s) {
      const float phi = 6.2831853f * static_cast<float>(s) / static_cast<float>(segments);
      m.positions.push_back(radius * glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                                               std::sin(theta) * std::sin(phi)));
    }
  }
  auto at = [&](int r, int s) { return static_cast<std::uint32_t>(r * segments + (s % segments)); };
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      if (r > 0) m.indices.insert(m.indices.end(), {at(r, s), at(r + 1, s), at(r, s + 1)});
      if (r + 1 < rings) m.indices.insert(m.indices.end(), {at(r, s + 1), at(r + 1, s), at(r + 1, s + 1)});
    }
  }
  return m;
}

void expectValidChain(const MeshLodChain& chain, const TestMesh& mesh) {
  ASSERT_FALSE(chain.levels.empty());
  EXPECT_EQ(chain.levels[0].firstIndex, 0u);
  EXPECT_EQ(chain.levels[0].indexCount, mesh.indices.size());
  EXPECT_EQ(chain.levels[0].error, 0.0f);
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) ASSERT_EQ(chain.indices[i], mesh.indices[i]);
  for (std::size_t l = 0; l < chain.levels.size(); ++l) {
    const LodLevel& level = chain.levels[l];
    EXPECT_EQ(level.indexCount % 3, 0u) << l;
    ASSERT_LE(level.firstIndex + level.indexCount, chain.indices.size()) << l;
    for (std::size_t i = level.firstIndex; i < level.firstIndex + level.indexCount; ++i)
      ASSERT_LT(chain.indices[i], mesh.positions.size()) << "level " << l;
    if (l > 0) {
      EXPECT_LT(level.triangleCount(), chain.levels[l - 1].triangleCount()) << l;
      EXPECT_GE(level.error, chain.levels[l - 1].error) << l;
      EXPECT_GT(level.indexCount, 0u) << l;
    }
  }
}

TEST(MeshLod, DenseSphereSimplifiesIntoAChainOfBoundedError) {
  const TestMesh sphere = uvSphere(48, 96, 2.0f);
  ASSERT_GT(sphere.indices.size() / 3, 8000u);
  const MeshLodChain chain = buildLodChain(sphere.positions, sphere.indices);
  expectValidChain(chain, sphere);
  ASSERT_GE(chain.levels.size(), 4u);
  // About half the triangles per level, never fewer than the minimum before the last level.
  EXPECT_LE(chain.levels[1].triangleCount(), chain.levels[0].triangleCount() * 6 / 10);
  for (std::size_t l = 1; l + 1 < chain.levels.size(); ++l) EXPECT_GE(chain.levels[l].triangleCount(), 64u);
  // Errors in local units: positive once triangles go, within 2% of the extent (diameter 4).
  EXPECT_GT(chain.levels.back().error, 0.0f);
  EXPECT_LE(chain.levels.back().error, 0.02f * 4.0f * 1.01f);
  EXPECT_LE(chain.levels.size(), 8u);  // LodChainSettings::maxLevels
}

TEST(MeshLod, ErrorsScaleWithTheMesh) {
  // The same shape 10x larger: about the same levels and 10x the errors (local units; rounding
  // moves meshoptimizer's choices a little).
  const TestMesh small = uvSphere(24, 48, 1.0f);
  const TestMesh large = uvSphere(24, 48, 10.0f);
  const MeshLodChain a = buildLodChain(small.positions, small.indices);
  const MeshLodChain b = buildLodChain(large.positions, large.indices);
  ASSERT_GE(a.levels.size(), 3u);
  ASSERT_GE(b.levels.size(), 3u);
  for (std::size_t l = 1; l < 3; ++l) {
    EXPECT_NEAR(static_cast<double>(b.levels[l].indexCount), static_cast<double>(a.levels[l].indexCount),
                0.1 * static_cast<double>(a.levels[l].indexCount)) << l;
    EXPECT_GT(b.levels[l].error, 8.0f * a.levels[l].error) << l;
    EXPECT_LT(b.levels[l].error, 12.0f * a.levels[l].error) << l;
  }
}

TEST(MeshLod, SmallMeshesAndQuadsAreNotSimplified) {
  TestMesh quad;
  quad.positions = {{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}};
  quad.indices = {0, 1, 2, 0, 2, 3};
  const MeshLodChain chain = buildLodChain(quad.positions, quad.indices);
  ASSERT_EQ(chain.levels.size(), 1u);
  EXPECT_EQ(chain.indices, quad.indices);

  // 60 triangles: still below the 64-triangle minimum.
  const TestMesh few = uvSphere(4, 8, 1.0f);
  ASSERT_LT(few.indices.size() / 3, 64u);
  EXPECT_EQ(buildLodChain(few.positions, few.indices).levels.size(), 1u);
  // maxLevels 1: nothing but the mesh.
  const TestMesh dense = uvSphere(24, 48, 1.0f);
  LodChainSettings one;
  one.maxLevels = 1;
  EXPECT_EQ(buildLodChain(dense.positions, dense.indices, one).levels.size(), 1u);
}

TEST(MeshLod, DegenerateInputKeepsItsIndicesAsTheOnlyLevel) {
  const TestMesh sphere = uvSphere(24, 48, 1.0f);
  EXPECT_EQ(buildLodChain({}, {}).levels.size(), 1u);
  EXPECT_EQ(buildLodChain(sphere.positions, {}).levels.size(), 1u);

  std::vector<std::uint32_t> ragged = sphere.indices;
  ragged.pop_back();
  const MeshLodChain raggedChain = buildLodChain(sphere.positions, ragged);
  ASSERT_EQ(raggedChain.levels.size(), 1u);
  EXPECT_EQ(raggedChain.indices, ragged);

  std::vector<std::uint32_t> outOfRange = sphere.indices;
  outOfRange[7] = static_cast<std::uint32_t>(sphere.positions.size());
  EXPECT_EQ(buildLodChain(sphere.positions, outOfRange).levels.size(), 1u);

  std::vector<glm::vec3> nan = sphere.positions;
  nan[3].y = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(buildLodChain(nan, sphere.indices).levels.size(), 1u);

  // Every vertex at one point: zero extent, nothing to measure errors against.
  const std::vector<glm::vec3> point(sphere.positions.size(), glm::vec3(1.0f));
  EXPECT_EQ(buildLodChain(point, sphere.indices).levels.size(), 1u);

  // Unwelded triangles (every edge a border): whatever meshoptimizer manages, the chain is valid.
  TestMesh soup;
  for (std::uint32_t i : sphere.indices) {
    soup.indices.push_back(static_cast<std::uint32_t>(soup.positions.size()));
    soup.positions.push_back(sphere.positions[i]);
  }
  expectValidChain(buildLodChain(soup.positions, soup.indices), soup);
}

TEST(MeshLod, SelectionTakesTheCoarsestLevelWithinThePixelBudget) {
  const std::vector<LodLevel> levels = {
      {0, 3000, 0.0f}, {3000, 1500, 0.01f}, {4500, 750, 0.02f}, {5250, 375, 0.08f}};
  EXPECT_EQ(selectLodLevel(levels, 100.0f, 1.0f), 1u);  // 0.01 * 100 = 1 pixel
  EXPECT_EQ(selectLodLevel(levels, 50.0f, 1.0f), 2u);
  EXPECT_EQ(selectLodLevel(levels, 10.0f, 1.0f), 3u);
  EXPECT_EQ(selectLodLevel(levels, 1000.0f, 1.0f), 0u);  // close: full detail
  EXPECT_EQ(selectLodLevel(levels, 0.0f, 1.0f), 3u);     // infinitely far
  EXPECT_EQ(selectLodLevel(levels, 10.0f, 0.0f), 0u);    // no budget
  EXPECT_EQ(selectLodLevel(levels, std::numeric_limits<float>::quiet_NaN(), 1.0f), 0u);
  EXPECT_EQ(selectLodLevel(levels, std::numeric_limits<float>::infinity(), 1.0f), 0u);
  EXPECT_EQ(selectLodLevel({levels[0]}, 0.0f, 1.0f), 0u);
}

}  // namespace
}  // namespace specula
