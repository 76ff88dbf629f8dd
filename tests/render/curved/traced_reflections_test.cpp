// The traced method's CPU side: which meshes count as convex (a ray leaving one cannot hit it
// again, so the shader skips its tree) and the plan's traced line.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/render/curved/traced_reflections.h"
#include "core/render/frame/render_plan.h"
#include "tests/support/scene_builder.h"

namespace specula {
namespace {

const Mesh& onlyMesh(const Scene& s) { return s.meshes.back(); }

TEST(TracedReflections, ASphereOutwardsIsConvexInwardsIsNot) {
  Scene s;
  const int m = test::addMaterial(s, glm::vec3(1.0f), 1.0f, 0.0f);
  test::addSphere(s, {0, 0, 0}, 0.5f, m, 16, 32);
  EXPECT_TRUE(meshConvex(onlyMesh(s)));
  test::addSphere(s, {0, 0, 0}, 10.0f, m, 16, 32, true);
  EXPECT_FALSE(meshConvex(onlyMesh(s)));  // faces inwards: every other vertex is in front
}

// A torus is the shape a ball's reflection can see itself in: never convex.
TEST(TracedReflections, ATorusAndAnLShapeAreNotConvex) {
  Mesh torus;
  constexpr int kRings = 24, kSides = 12;
  for (int i = 0; i < kRings; ++i)
    for (int j = 0; j < kSides; ++j) {
      const float u = 2.0f * 3.14159265f * static_cast<float>(i) / kRings;
      const float v = 2.0f * 3.14159265f * static_cast<float>(j) / kSides;
      const float r = 1.0f + 0.3f * std::cos(v);
      torus.positions.emplace_back(r * std::cos(u), 0.3f * std::sin(v), r * std::sin(u));
    }
  for (int i = 0; i < kRings; ++i)
    for (int j = 0; j < kSides; ++j) {
      const auto at = [&](int a, int b) {
        return static_cast<std::uint32_t>((a % kRings) * kSides + (b % kSides));
      };
      torus.indices.insert(torus.indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j)});
      torus.indices.insert(torus.indices.end(), {at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)});
    }
  torus.boundsMin = glm::vec3(-1.3f, -0.3f, -1.3f);
  torus.boundsMax = glm::vec3(1.3f, 0.3f, 1.3f);
  EXPECT_FALSE(meshConvex(torus));

  // Two quads at a right angle, both facing into the corner they make.
  Mesh corner;
  corner.positions = {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}, {0, 1, 0}, {0, 1, 1}};
  corner.indices = {0, 3, 2, 0, 2, 1, 0, 4, 5, 0, 5, 3};
  corner.boundsMin = glm::vec3(0.0f);
  corner.boundsMax = glm::vec3(1.0f);
  EXPECT_FALSE(meshConvex(corner));
}

// A single triangle (a flat mirror) and an open hemisphere shell facing out are convex; an empty
// mesh and one over the work bound are not treated as convex.
TEST(TracedReflections, OpenConvexSurfacesCountTooButNotUnchecked) {
  Mesh triangle;
  triangle.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  triangle.indices = {0, 1, 2};
  triangle.boundsMax = glm::vec3(1.0f, 1.0f, 0.0f);
  EXPECT_TRUE(meshConvex(triangle));
  EXPECT_FALSE(meshConvex(Mesh{}));
  Scene s;
  const int m = test::addMaterial(s, glm::vec3(1.0f), 1.0f, 0.0f);
  test::addSphere(s, {0, 0, 0}, 0.5f, m, 16, 32);
  Mesh hemisphere = onlyMesh(s);
  std::vector<std::uint32_t> upper;
  for (std::size_t t = 0; t + 2 < hemisphere.indices.size(); t += 3) {
    bool above = true;
    for (int k = 0; k < 3; ++k) above = above && hemisphere.positions[hemisphere.indices[t + k]].y >= -1e-6f;
    if (above) upper.insert(upper.end(), hemisphere.indices.begin() + static_cast<std::ptrdiff_t>(t),
                            hemisphere.indices.begin() + static_cast<std::ptrdiff_t>(t + 3));
  }
  hemisphere.indices = upper;
  ASSERT_FALSE(hemisphere.indices.empty());
  EXPECT_TRUE(meshConvex(hemisphere));
  EXPECT_FALSE(meshConvex(onlyMesh(s), 100));  // more work than allowed: not known convex
}

// The committed scenes' mirror balls are convex, so their rays skip their own trees; paper (c)'s
// torus is not (it sees itself).
TEST(TracedReflections, TheCommittedBallsAreConvex) {
  for (const char* name : {"paper_a", "paper_c", "default"}) {
    const Scene scene = test::committedScene(name);
    int balls = 0;
    for (const Object& o : scene.objects) {
      if (o.reflector != ReflectorClass::Curved) continue;
      const Mesh& mesh = scene.meshes[static_cast<std::size_t>(o.mesh)];
      const bool torus = mesh.name.find("torus") != std::string::npos;  // paper (c)'s ring
      EXPECT_EQ(meshConvex(mesh), !torus) << name << ": " << mesh.name;
      ++balls;
    }
    EXPECT_GT(balls, 0) << name;
  }
}

}  // namespace
}  // namespace specula
