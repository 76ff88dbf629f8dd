// Cube face views (core/render/curved/cube_reflections.h) against GL's cube map selection rule: the
// image a face view renders (window x, y) must be where GL samples that direction (face, s, t),
// or every cube lookup would land on the wrong texel. Also the scene state hash. No GL.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/glm.hpp>

#include "core/render/curved/cube_reflections.h"
#include "core/render/frame/projection.h"
#include "tests/support/scene_builder.h"

namespace specula {
namespace {

// GL 4.5 core, table 8.19: the face and (s, t) in [0, 1] that a direction samples.
void glCubeLookup(const glm::vec3& r, int& face, float& s, float& t) {
  const glm::vec3 a = glm::abs(r);
  float sc, tc, ma;
  if (a.x >= a.y && a.x >= a.z) {
    face = r.x > 0 ? 0 : 1;
    sc = r.x > 0 ? -r.z : r.z;
    tc = -r.y;
    ma = a.x;
  } else if (a.y >= a.z) {
    face = r.y > 0 ? 2 : 3;
    sc = r.x;
    tc = r.y > 0 ? r.z : -r.z;
    ma = a.y;
  } else {
    face = r.z > 0 ? 4 : 5;
    sc = r.z > 0 ? r.x : -r.x;
    tc = -r.y;
    ma = a.z;
  }
  s = 0.5f * (sc / ma + 1.0f);
  t = 0.5f * (tc / ma + 1.0f);
}

TEST(CubeFaceViews, EveryFaceRendersWhatGlSamplesThere) {
  const glm::vec3 centre(1.5f, -2.0f, 0.25f);
  for (int face = 0; face < 6; ++face) {
    SCOPED_TRACE(face);
    const View view = cubeFaceView(centre, face, 0.01f);
    EXPECT_EQ(view.eye, centre);
    const glm::mat4 proj = projectionMatrix(view.camera, 1.0f);
    const glm::mat4 inverse = glm::inverse(proj * view.viewMatrix);
    EXPECT_GT(glm::determinant(glm::mat3(view.viewMatrix)), 0.0f);  // not mirrored
    for (float s : {0.1f, 0.5f, 0.8f}) {
      for (float t : {0.2f, 0.5f, 0.9f}) {
        // Window x = s, y = t (row 0 at the bottom): a point on the ray through that texel.
        const glm::vec4 clip(2.0f * s - 1.0f, 2.0f * t - 1.0f, 0.5f, 1.0f);
        const glm::vec4 world = inverse * clip;
        const glm::vec3 dir = glm::normalize(glm::vec3(world) / world.w - centre);
        int sampledFace = -1;
        float ss = 0.0f, tt = 0.0f;
        glCubeLookup(dir, sampledFace, ss, tt);
        EXPECT_EQ(sampledFace, face);
        EXPECT_NEAR(ss, s, 1e-4f);
        EXPECT_NEAR(tt, t, 1e-4f);
      }
    }
  }
}

TEST(CubeFaceViews, StateHashFollowsWhatCanBeSeen) {
  Scene s;
  const int white = test::addMaterial(s, glm::vec3(0.8f));
  test::addSphere(s, {0, 0, 0}, 1.0f, white, 8, 16);
  test::addDirectionalLight(s, {0, -1, 0}, 1.0f);
  test::finish(s);
  const std::uint64_t h0 = sceneStateHash(s);
  EXPECT_EQ(sceneStateHash(s), h0);  // deterministic
  s.objects[0].world[3][0] += 0.5f;
  const std::uint64_t h1 = sceneStateHash(s);
  EXPECT_NE(h1, h0);
  s.materials[0].baseColorFactor.r = 0.1f;
  EXPECT_NE(sceneStateHash(s), h1);
  const std::uint64_t h2 = sceneStateHash(s);
  s.background = glm::vec3(1.0f);
  EXPECT_NE(sceneStateHash(s), h2);
}

}  // namespace
}  // namespace specula
