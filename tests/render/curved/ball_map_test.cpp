// The ball parameterization of view-dependent sphere maps (core/render/curved/ball_map.h): the
// mapping and its inverse, the mirror-ball property it is chosen for, the cut cone and the
// bounds of a sphere's image. Pure math; no GL.
#include "core/render/curved/ball_map.h"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/constants.hpp>

namespace specula {
namespace {

TEST(BallMap, DiskRadiusIsTheSineOfHalfTheAngleFromTheEye) {
  EXPECT_NEAR(glm::length(ballDisk({0.0f, 0.0f, -3.0f})), 0.0f, 1e-6f);  // towards the eye
  // (Next to the rim, 1 - d.z and the inverse lose float digits: 179 degrees is checked alone.)
  for (float degrees : {10.0f, 45.0f, 90.0f, 135.0f, 170.0f}) {
    const float phi = glm::radians(degrees);
    const glm::vec3 d(std::sin(phi) * 0.6f, std::sin(phi) * 0.8f, -std::cos(phi));
    const glm::vec2 q = ballDisk(2.5f * d);  // any length
    EXPECT_NEAR(glm::length(q), std::sin(0.5f * phi), 1e-5f) << degrees;
    EXPECT_NEAR(q.y / q.x, 0.8f / 0.6f, 1e-4f) << degrees;  // the azimuth is kept
    const glm::vec3 back = ballDirection(q);
    EXPECT_NEAR(glm::length(back - d), 0.0f, 2e-4f) << degrees;
  }
  EXPECT_NEAR(glm::length(ballDisk({0.0175f, 0.0f, 1.0f})), std::sin(0.5f * glm::radians(179.0f)),
              1e-4f);
  // Straight away from the eye: some point of the rim, never NaN.
  const glm::vec2 rim = ballDisk({0.0f, 0.0f, 1.0f});
  EXPECT_NEAR(glm::length(rim), 1.0f, 1e-6f);
}

TEST(BallMap, AMirrorBallSeenOrthographicallyShowsRadiusForRadius) {
  // In the map's view space the eye is far along -Z, looking along +Z: at radius s of a unit
  // ball's image the normal makes asin(s) with -Z, and the mirror direction of the view ray
  // lands at map radius s.
  const glm::vec3 ray(0.0f, 0.0f, 1.0f);  // from the eye towards the ball
  for (float s : {0.0f, 0.2f, 0.5f, 0.8f, 0.95f, 0.999f}) {
    const glm::vec3 n(s, 0.0f, -std::sqrt(1.0f - s * s));
    const glm::vec3 m = glm::reflect(ray, n);
    EXPECT_NEAR(glm::length(ballDisk(m)), s, 2e-4f) << s;
  }
}

TEST(BallMap, TheCutConeIsHalfOfWhatTheReflectorNeverShows) {
  EXPECT_NEAR(ballCutAngle(1.0f, 2.5f), 0.5f * std::asin(0.4f), 1e-6f);
  EXPECT_NEAR(ballCutAngle(1.0f, 10.0f), 0.5f * std::asin(0.1f), 1e-6f);
  EXPECT_EQ(ballCutAngle(1.0f, 0.5f), kMinBallCut);  // the eye inside: every direction
  EXPECT_EQ(ballCutAngle(1.0f, 1e9f), kMinBallCut);
  const BallProjection p = ballProjection(640, 480, 1.0f, 4.0f, 0.01f);
  EXPECT_FLOAT_EQ(p.scale.x, 0.75f);  // the disk fits the smaller dimension
  EXPECT_FLOAT_EQ(p.scale.y, 1.0f);
  EXPECT_FLOAT_EQ(p.texelsPerUnit, 240.0f);
  EXPECT_NEAR(p.cosWidest, -std::cos(0.5f * std::asin(0.25f)), 1e-6f);
}

TEST(BallMap, SphereBoundsHoldEveryDirectionOfTheSphere) {
  const BallProjection p = ballProjection(200, 100, 1.0f, 3.0f, 0.01f);
  for (const glm::vec3 centre : {glm::vec3(0.0f, 0.0f, -3.0f), glm::vec3(2.0f, 1.0f, -1.0f),
                                 glm::vec3(-1.0f, -2.0f, 1.5f), glm::vec3(0.3f, 3.0f, 0.0f)}) {
    const float radius = 0.4f;
    const PixelRect r = ballSphereBounds(centre, radius, p, 200, 100);
    ASSERT_FALSE(r.empty());
    EXPECT_LT(r.area(), 200 * 100 / 2) << centre.x;  // far smaller than the map
    for (int i = 0; i < 400; ++i) {
      // Points on the sphere (a spiral): their texels lie inside the bounds.
      const float z = 1.0f - 2.0f * (static_cast<float>(i) + 0.5f) / 400.0f;
      const float a = 2.39996f * static_cast<float>(i);
      const float s = std::sqrt(1.0f - z * z);
      const glm::vec3 point = centre + radius * glm::vec3(s * std::cos(a), s * std::sin(a), z);
      const glm::vec2 texel = (ballDisk(point) * p.scale * 0.5f + 0.5f) * glm::vec2(200, 100);
      EXPECT_GE(texel.x, static_cast<float>(r.x0));
      EXPECT_LE(texel.x, static_cast<float>(r.x1));
      EXPECT_GE(texel.y, static_cast<float>(r.y0));
      EXPECT_LE(texel.y, static_cast<float>(r.y1));
    }
  }
  // The eye inside, or the sphere over the singular direction: the whole map.
  EXPECT_EQ(ballSphereBounds({0, 0, -0.2f}, 0.4f, p, 200, 100), (PixelRect{0, 0, 200, 100}));
  EXPECT_EQ(ballSphereBounds({0, 0, 3.0f}, 0.4f, p, 200, 100), (PixelRect{0, 0, 200, 100}));
}

}  // namespace
}  // namespace specula
