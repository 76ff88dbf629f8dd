// Unit tests of the shared projection (core/render/frame/projection.h): reversed Z, infinite far
// plane, aspect handling and pixel centres. No GL.
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "core/render/frame/projection.h"

namespace specula {
namespace {

float depthAt(const glm::mat4& projection, float viewZ) {
  const glm::vec4 clip = projection * glm::vec4(0.0f, 0.0f, viewZ, 1.0f);
  return clip.z / clip.w;
}

TEST(Projection, PerspectiveIsReversedZ) {
  Camera camera;
  camera.znear = 0.5f;
  camera.zfar = 100.0f;
  const glm::mat4 p = projectionMatrix(camera, 1.0f);
  EXPECT_NEAR(depthAt(p, -0.5f), 1.0f, 1e-6f);
  EXPECT_NEAR(depthAt(p, -100.0f), 0.0f, 1e-6f);
  EXPECT_GT(depthAt(p, -1.0f), depthAt(p, -2.0f));  // nearer is greater
}

TEST(Projection, ZeroFarIsInfinite) {
  Camera camera;
  camera.znear = 0.1f;
  camera.zfar = 0.0f;
  const glm::mat4 p = projectionMatrix(camera, 1.0f);
  EXPECT_NEAR(depthAt(p, -0.1f), 1.0f, 1e-6f);
  EXPECT_NEAR(depthAt(p, -1.0f), 0.1f, 1e-6f);  // depth = near / distance
  EXPECT_GT(depthAt(p, -1e6f), 0.0f);
  EXPECT_LT(depthAt(p, -1e6f), 1e-6f);
}

TEST(Projection, PerspectiveKeepsTheVerticalFieldOfView) {
  Camera camera;
  camera.yfov = 1.0f;
  camera.aspectRatio = 3.0f;  // ignored
  const glm::mat4 p = projectionMatrix(camera, 2.0f);
  const float t = std::tan(0.5f);
  // A point on the top edge of the frustum at distance 1 lands on ndc.y = 1.
  glm::vec4 clip = p * glm::vec4(0.0f, t, -1.0f, 1.0f);
  EXPECT_NEAR(clip.y / clip.w, 1.0f, 1e-6f);
  clip = p * glm::vec4(2.0f * t, 0.0f, -1.0f, 1.0f);
  EXPECT_NEAR(clip.x / clip.w, 1.0f, 1e-6f);
}

TEST(Projection, OrthographicUsesYmagAndTheAspect) {
  Camera camera;
  camera.perspective = false;
  camera.xmag = 7.0f;  // ignored: ymag * aspect
  camera.ymag = 2.0f;
  camera.znear = 1.0f;
  camera.zfar = 11.0f;
  const glm::mat4 p = projectionMatrix(camera, 1.5f);
  const glm::vec4 corner = p * glm::vec4(3.0f, 2.0f, -6.0f, 1.0f);
  EXPECT_NEAR(corner.x / corner.w, 1.0f, 1e-6f);
  EXPECT_NEAR(corner.y / corner.w, 1.0f, 1e-6f);
  EXPECT_NEAR(depthAt(p, -1.0f), 1.0f, 1e-6f);
  EXPECT_NEAR(depthAt(p, -11.0f), 0.0f, 1e-6f);
  EXPECT_NEAR(depthAt(p, -6.0f), 0.5f, 1e-6f);
  camera.zfar = 0.0f;
  EXPECT_NEAR(depthAt(projectionMatrix(camera, 1.0f), -kDefaultOrthographicFar), 0.0f, 1e-5f);
}

TEST(Projection, PixelCentres) {
  EXPECT_EQ(pixelCenterNdc(0, 0, 2, 2), glm::vec2(-0.5f, 0.5f));  // row 0 is the top
  EXPECT_EQ(pixelCenterNdc(1, 1, 2, 2), glm::vec2(0.5f, -0.5f));
  EXPECT_EQ(pixelCenterNdc(2, 1, 5, 3), glm::vec2(0.0f, 0.0f));
}

}  // namespace
}  // namespace specula
