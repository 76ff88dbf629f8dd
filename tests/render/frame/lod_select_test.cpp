// The LOD choice's math (core/render/frame/lod_select.h): pixels per world unit of perspective,
// orthographic, mirrored and paraboloid views at a sphere, and the budget per recursion level.
#include <cmath>

#include <gtest/gtest.h>

#include "core/render/frame/lod_select.h"
#include "core/render/frame/projection.h"

namespace specula {
namespace {

PassView perspectiveView(float yfov) {
  Camera lens;
  lens.yfov = yfov;
  lens.znear = 0.1f;
  PassView view;
  view.projection = projectionMatrix(lens, 4.0f / 3.0f);
  return view;  // eye at the origin looking down -Z
}

TEST(LodSelect, PerspectivePixelsFollowTheNearestDepthOfTheSphere) {
  const PassView view = perspectiveView(0.8f);
  // 120 rows over 2 tan(0.4) at depth 1: 60 / tan(0.4) pixels per unit there.
  const float atOne = 60.0f / std::tan(0.4f);
  EXPECT_NEAR(pixelsPerWorldUnit(view, 160, 120, {0, 0, -10}, 0.0f), atOne / 10.0f, 1e-3f);
  EXPECT_NEAR(pixelsPerWorldUnit(view, 160, 120, {0, 0, -10}, 2.0f), atOne / 8.0f, 1e-3f);
  // Off the axis the view-space depth counts, not the distance.
  EXPECT_NEAR(pixelsPerWorldUnit(view, 160, 120, {3, 0, -10}, 0.0f), atOne / 10.0f, 1e-3f);
  // Twice the grid, twice the pixels.
  EXPECT_NEAR(pixelsPerWorldUnit(view, 320, 240, {0, 0, -10}, 0.0f), 2.0f * atOne / 10.0f, 1e-3f);
  // A sphere reaching the eye's plane (or behind it) is drawn in full.
  EXPECT_TRUE(std::isinf(pixelsPerWorldUnit(view, 160, 120, {0, 0, -1}, 1.5f)));
  EXPECT_TRUE(std::isinf(pixelsPerWorldUnit(view, 160, 120, {0, 0, 5}, 1.0f)));
}

TEST(LodSelect, MirroredAndOrthographicAndParaboloidViews) {
  PassView view = perspectiveView(0.8f);
  // A mirror in the plane z = -2: the mirrored view (z -> -z - 4) sees the origin at depth 4.
  view.viewMatrix = glm::mat4(1.0f);
  view.viewMatrix[2][2] = -1.0f;
  view.viewMatrix[3][2] = -4.0f;
  view.mirrored = true;
  const float atOne = 60.0f / std::tan(0.4f);
  EXPECT_NEAR(pixelsPerWorldUnit(view, 160, 120, {0, 0, 0}, 0.0f), atOne / 4.0f, 1e-3f);

  PassView ortho;
  Camera lens;
  lens.perspective = false;
  lens.ymag = 2.0f;
  lens.zfar = 100.0f;
  ortho.projection = projectionMatrix(lens, 1.0f);
  // 100 rows over 4 units, at any distance.
  EXPECT_NEAR(pixelsPerWorldUnit(ortho, 100, 100, {0, 0, -50}, 1.0f), 25.0f, 1e-3f);

  PassView half;
  ParaboloidProjection projection;
  projection.texelsPerUv = 64.0f;
  half.paraboloid = projection;
  EXPECT_NEAR(pixelsPerWorldUnit(half, 128, 128, {0, 8, 0}, 0.0f), 8.0f, 1e-4f);
  EXPECT_NEAR(pixelsPerWorldUnit(half, 128, 128, {6, 0, 8}, 2.0f), 8.0f, 1e-4f);
  EXPECT_TRUE(std::isinf(pixelsPerWorldUnit(half, 128, 128, {0, 1, 0}, 2.0f)));
}

TEST(LodSelect, BudgetIsZeroInTheMainViewAndDoublesPerLevel) {
  EXPECT_EQ(lodPixelBudget(0.5f, 0), 0.0f);
  EXPECT_EQ(lodPixelBudget(0.5f, -1), 0.0f);
  EXPECT_EQ(lodPixelBudget(0.5f, 1), 0.5f);
  EXPECT_EQ(lodPixelBudget(0.5f, 2), 1.0f);
  EXPECT_EQ(lodPixelBudget(0.5f, 4), 4.0f);
  EXPECT_EQ(lodPixelBudget(0.0f, 3), 0.0f);
  EXPECT_TRUE(std::isfinite(lodPixelBudget(1.0f, 64)));
}

TEST(LodSelect, MaxScaleIsTheLongestAxis) {
  glm::mat4 world(1.0f);
  world[0] *= 2.0f;
  world[1] *= -3.0f;  // a mirroring scale counts by its size
  world[3] = glm::vec4(5, 6, 7, 1);
  EXPECT_FLOAT_EQ(maxScale(world), 3.0f);
}

}  // namespace
}  // namespace specula
