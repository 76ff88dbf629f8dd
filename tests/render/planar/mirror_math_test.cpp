// Planar reflection view geometry: reflections, the reversed-Z oblique near plane, frustum
// planes, polygon clipping and screen bounds.
#include "core/render/planar/mirror_math.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "core/render/frame/projection.h"

namespace specula {
namespace {

TEST(MirrorMath, ReflectionMatrixMirrorsPointsInThePlane) {
  const glm::vec3 n = glm::normalize(glm::vec3(1, 2, -0.5f));
  const float d = 1.5f;
  const glm::mat4 r = reflectionMatrix(n, d);
  EXPECT_NEAR(glm::determinant(r), -1.0f, 1e-5f);
  const glm::vec3 onPlane = n * d + glm::normalize(glm::cross(n, glm::vec3(0, 0, 1)));
  const glm::vec3 mapped = glm::vec3(r * glm::vec4(onPlane, 1.0f));
  EXPECT_NEAR(glm::distance(mapped, onPlane), 0.0f, 1e-5f);
  const glm::vec3 p(3, -1, 2);
  const glm::vec3 q = glm::vec3(r * glm::vec4(p, 1.0f));
  EXPECT_NEAR(glm::dot(n, p) - d, -(glm::dot(n, q) - d), 1e-5f);
  const glm::vec3 back = glm::vec3(r * glm::vec4(q, 1.0f));
  EXPECT_NEAR(glm::distance(back, p), 0.0f, 1e-5f);
}

struct ObliqueCase {
  glm::mat4 view;
  glm::mat4 projection;
  glm::vec4 worldPlane;
};

ObliqueCase mirrorCase(glm::vec3 eye, glm::vec3 target) {
  // A mirror in the plane z = 0 facing +Z; the camera in front; the mirrored view sees what
  // lies in front of the mirror (z >= 0) from the mirrored eye behind it.
  Camera lens;
  lens.yfov = 1.0f;
  lens.znear = 0.1f;
  const glm::mat4 view = glm::lookAt(eye, target, glm::vec3(0, 1, 0));
  const glm::mat4 mirrored = view * reflectionMatrix(glm::vec3(0, 0, 1), 0.0f);
  return {mirrored, projectionMatrix(lens, 1.0f), glm::vec4(0, 0, 1, 0)};
}

TEST(MirrorMath, ObliqueNearPlaneClipsBehindTheMirrorAndKeepsTheFront) {
  const ObliqueCase c = mirrorCase({0.5f, 0.3f, 4.0f}, {0, 0, 0});
  const glm::vec4 viewPlane = transformPlane(c.view, c.worldPlane);
  const float far = 50.0f;
  const auto oblique = obliqueProjection(c.projection, viewPlane, far);
  ASSERT_TRUE(oblique.has_value());
  const glm::mat4 vp = *oblique * c.view;
  auto depth = [&](glm::vec3 p) {
    const glm::vec4 clip = vp * glm::vec4(p, 1.0f);
    return clip.z / clip.w;
  };
  // On the mirror plane: depth 1, the near plane.
  EXPECT_NEAR(depth({0.2f, -0.1f, 0.0f}), 1.0f, 1e-5f);
  // In front of the mirror (seen in it): strictly inside (0, 1), farther = smaller (reversed Z).
  const float a = depth({0.0f, 0.0f, 1.0f}), b = depth({0.0f, 0.0f, 3.0f});
  EXPECT_GT(a, 0.0f);
  EXPECT_LT(a, 1.0f);
  EXPECT_LT(b, a);
  // Behind the mirror (z < 0): outside the near plane (depth > 1).
  EXPECT_GT(depth({0.0f, 0.0f, -0.5f}), 1.0f);
  // Every point of the view up to the far distance keeps depth >= 0 (the far plane's corner).
  const glm::mat4 invView = glm::inverse(c.view);
  for (float t : {1.0f, 10.0f, 49.0f}) {
    for (float sx : {-1.0f, 1.0f})
      for (float sy : {-1.0f, 1.0f}) {
        const glm::vec3 v(sx * t / c.projection[0][0], sy * t / c.projection[1][1], -t);
        const glm::vec3 w = glm::vec3(invView * glm::vec4(v, 1.0f));
        if (w.z < 0.0f) continue;  // behind the mirror, clipped anyway
        EXPECT_GE(depth(w), -1e-5f) << t;
      }
  }
}

TEST(MirrorMath, ObliqueProjectionDegeneratesWithTheEyeOnThePlane) {
  Camera lens;
  lens.znear = 0.1f;
  const glm::mat4 p = projectionMatrix(lens, 1.0f);
  // View space plane through the eye: c.w == 0.
  EXPECT_FALSE(obliqueProjection(p, glm::vec4(0, 1, 0, 0), 100.0f).has_value());
  // The kept side containing the eye is not a mirror view either.
  EXPECT_FALSE(obliqueProjection(p, glm::vec4(0, 0, -1, 1), 100.0f).has_value());
}

TEST(MirrorMath, FrustumPlanesAndNarrowing) {
  Camera lens;
  lens.znear = 0.1f;
  const glm::mat4 vp = projectionMatrix(lens, 1.0f) * glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0),
                                                                  glm::vec3(0, 1, 0));
  const auto planes = frustumPlanes(vp);
  ASSERT_EQ(planes.size(), 5u);
  EXPECT_TRUE(sphereInside({0, 0, 0}, 0.1f, planes));
  EXPECT_FALSE(sphereInside({0, 0, 6}, 0.1f, planes));   // behind the eye
  EXPECT_FALSE(sphereInside({50, 0, 0}, 1.0f, planes));  // far to the side
  const auto right = frustumPlanes(vp, glm::vec2(0.0f, -1.0f), glm::vec2(1.0f, 1.0f));
  EXPECT_TRUE(sphereInside({1, 0, 0}, 0.1f, right));
  EXPECT_FALSE(sphereInside({-1, 0, 0}, 0.1f, right));
}

TEST(MirrorMath, ClipPolygonAndScreenBounds) {
  Camera lens;
  lens.znear = 0.1f;
  lens.yfov = 1.5707963f;  // 90 degrees: the screen edge at |x| = |z|
  const glm::mat4 vp = projectionMatrix(lens, 1.0f);  // view = identity, looking down -Z
  const std::vector<glm::vec3> quad = {{-1, -1, -2}, {1, -1, -2}, {1, 1, -2}, {-1, 1, -2}};
  auto clipped = clipPolygon(quad, frustumPlanes(vp));
  ASSERT_EQ(clipped.size(), 4u);
  // x in [-0.5, 0.5] of the NDC square at z = -2: pixels [25, 75) of 100, grown by one
  // (one more where rounding puts an edge a hair below 25).
  const PixelRect r = screenBounds(clipped, vp, 100, 100);
  for (int edge : {r.x0, r.y0}) {
    EXPECT_GE(edge, 23);
    EXPECT_LE(edge, 24);
  }
  for (int edge : {r.x1, r.y1}) {
    EXPECT_GE(edge, 76);
    EXPECT_LE(edge, 77);
  }
  // A quad entirely behind the eye clips to nothing.
  const std::vector<glm::vec3> behind = {{-1, -1, 2}, {1, -1, 2}, {1, 1, 2}, {-1, 1, 2}};
  EXPECT_TRUE(clipPolygon(behind, frustumPlanes(vp)).empty());
  // A huge quad crossing the near plane clips to the frustum and covers the screen.
  const std::vector<glm::vec3> floor = {{-100, -1, 50}, {100, -1, 50}, {100, -1, -100}, {-100, -1, -100}};
  const auto part = clipPolygon(floor, frustumPlanes(vp));
  ASSERT_FALSE(part.empty());
  const PixelRect lower = screenBounds(part, vp, 100, 100);
  EXPECT_EQ(lower.x0, 0);
  EXPECT_EQ(lower.x1, 100);
  EXPECT_EQ(lower.y0, 0);
  EXPECT_LE(lower.y1, 52);
}

}  // namespace
}  // namespace specula
