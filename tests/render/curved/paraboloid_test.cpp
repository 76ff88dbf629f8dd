// The dual-paraboloid mapping (core/render/curved/paraboloid.h): direction -> texel -> direction
// round trips, the halves and their rim, the border that keeps bilinear lookups inside their half,
// and the view matrices the halves are rendered with agreeing with the lookup. No GL.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/glm.hpp>

#include "core/render/curved/paraboloid.h"

namespace specula {
namespace {

glm::vec3 sphereDirection(int i, int n) {
  // A Fibonacci spiral: directions all over the sphere, poles and equator included.
  const float golden = 2.39996323f;
  const float y = 1.0f - 2.0f * (static_cast<float>(i) + 0.5f) / static_cast<float>(n);
  const float r = std::sqrt(std::max(0.0f, 1.0f - y * y));
  const float phi = golden * static_cast<float>(i);
  return {r * std::cos(phi), y, r * std::sin(phi)};
}

TEST(Paraboloid, DirectionTexelDirectionRoundTrips) {
  for (int size : {8, 64, 256}) {
    for (int i = 0; i < 2000; ++i) {
      const glm::vec3 d = sphereDirection(i, 2000);
      const glm::vec2 st = paraboloidTexcoord(d, size);
      ASSERT_GE(st.x, 0.0f);
      ASSERT_LE(st.x, 1.0f);
      ASSERT_GE(st.y, 0.0f);
      ASSERT_LE(st.y, 1.0f);
      const glm::vec3 back = paraboloidDirection(st, size);
      EXPECT_NEAR(glm::length(back), 1.0f, 1e-5f);
      EXPECT_GT(glm::dot(back, d), 1.0f - 1e-6f) << size << " " << i;
    }
  }
}

TEST(Paraboloid, TheRimLiesTheBorderInsideEachHalf) {
  constexpr int kSize = 64;
  // Every direction, rim included, samples at least kParaboloidBorder texels inside its half:
  // bilinear filtering (one texel's reach) never reads the other half or the texture's edge.
  for (int i = 0; i < 4000; ++i) {
    glm::vec3 d = sphereDirection(i, 4000);
    if (i % 2 == 0) d.y = 0.0f;  // exactly on the rim
    const int half = paraboloidHalf(d);
    const glm::vec2 texel = paraboloidTexcoord(d, kSize) * glm::vec2(2 * kSize, kSize);
    const float x = texel.x - static_cast<float>(half * kSize);
    EXPECT_GE(x, kParaboloidBorder - 1e-3f) << i;
    EXPECT_LE(x, kSize - kParaboloidBorder + 1e-3f) << i;
    EXPECT_GE(texel.y, kParaboloidBorder - 1e-3f) << i;
    EXPECT_LE(texel.y, kSize - kParaboloidBorder + 1e-3f) << i;
  }
  // The rim is |uv| = 1, the axis uv = 0.
  EXPECT_NEAR(glm::length(paraboloidUv({1, 0, 0}, 0)), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::length(paraboloidUv({0.3f, 0, -0.7f}, 1)), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::length(paraboloidUv({0, 1, 0}, 0)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(paraboloidUv({0, -1, 0}, 1)), 0.0f, 1e-6f);
  EXPECT_EQ(paraboloidHalf({0, 0.1f, 0}), 0);
  EXPECT_EQ(paraboloidHalf({0, -0.1f, 0}), 1);
}

TEST(Paraboloid, HalfViewsRenderWhereTheLookupSamples) {
  constexpr int kSize = 128;
  const glm::vec3 centre(1.5f, -2.0f, 0.25f);
  const ParaboloidProjection projection = paraboloidProjection(kSize, 0.01f);
  for (int i = 0; i < 500; ++i) {
    const glm::vec3 d = sphereDirection(i, 500);
    const int half = paraboloidHalf(d);
    // What the tessellation evaluation shader does with a point along d at distance 3.
    const glm::vec3 p = glm::vec3(paraboloidViewMatrix(centre, half) * glm::vec4(centre + 3.0f * d, 1.0f));
    ASSERT_GE(-p.z - projection.cosWidest * glm::length(p), 0.0f) << i;  // not clipped
    const glm::vec2 ndc = glm::vec2(p.x, p.y) / (glm::length(p) - p.z) / projection.extent;
    const glm::vec2 window = 0.5f + 0.5f * ndc;  // [0, 1] across the half's viewport
    const glm::vec2 st = paraboloidTexcoord(d, kSize);
    EXPECT_NEAR((window.x + static_cast<float>(half)) * 0.5f, st.x, 1e-5f) << i;
    EXPECT_NEAR(window.y, st.y, 1e-5f) << i;
    // The view is right-handed (no mirror): culling and winding as in any view.
    EXPECT_GT(glm::determinant(glm::mat3(paraboloidViewMatrix(centre, half))), 0.0f);
  }
  // The other pole is clipped.
  const glm::vec3 below = glm::vec3(paraboloidViewMatrix(centre, 0) * glm::vec4(centre - glm::vec3(0, 1, 0), 1.0f));
  EXPECT_LT(-below.z - projection.cosWidest * glm::length(below), 0.0f);
}

TEST(Paraboloid, SphereBoundsContainEveryPointOfTheSphere) {
  constexpr int kSize = 64;
  const ParaboloidProjection projection = paraboloidProjection(kSize, 0.01f);
  int bounded = 0;
  for (int s = 0; s < 200; ++s) {
    // Spheres all around the eye, some across the rim or the axis, some behind.
    const glm::vec3 centre = sphereDirection(s, 200) * (1.0f + 0.05f * static_cast<float>(s % 7));
    const float radius = 0.05f + 0.1f * static_cast<float>(s % 5);
    const PixelRect bounds = paraboloidSphereBounds(centre, radius, kSize);
    bounded += bounds.area() < kSize * kSize;
    for (int i = 0; i < 300; ++i) {
      const glm::vec3 p = centre + radius * sphereDirection(i, 300);
      if (-p.z - projection.cosWidest * glm::length(p) < 0.0f) continue;  // clipped
      const glm::vec2 uv = glm::vec2(p.x, p.y) / (glm::length(p) - p.z);
      const glm::vec2 texel = (0.5f + 0.5f * uv / projection.extent) * static_cast<float>(kSize);
      if (texel.x < 0 || texel.y < 0 || texel.x >= kSize || texel.y >= kSize) continue;  // off the half
      const glm::vec2 lo(static_cast<float>(bounds.x0), static_cast<float>(bounds.y0));
      const glm::vec2 hi(static_cast<float>(bounds.x1), static_cast<float>(bounds.y1));
      EXPECT_TRUE(texel.x >= lo.x && texel.x <= hi.x && texel.y >= lo.y && texel.y <= hi.y)
          << "sphere " << s << " point " << i;
    }
  }
  EXPECT_GT(bounded, 50);  // most spheres get a real bound, not the whole half
  // The eye inside the sphere: unbounded.
  EXPECT_EQ(paraboloidSphereBounds({0, 0, -0.1f}, 0.5f, kSize), (PixelRect{0, 0, kSize, kSize}));
}

}  // namespace
}  // namespace specula
