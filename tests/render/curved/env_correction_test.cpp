// The choice of environment-map lookup per curved reflector (core/render/curved/env_correction.h):
// what Auto picks from the scene around a reflector, and that the other values are kept.
#include "core/render/curved/env_correction.h"

#include <gtest/gtest.h>

#include "core/render/frame/render_plan.h"
#include "tests/support/scene_builder.h"

namespace specula {
namespace {

// A 0.5 m mirror ball at the origin and, unless `gap` is negative, a 1 m box-like quad
// `gap` metres beyond the ball's surface along +X, named "neighbour".
Scene ballWithNeighbour(float gap) {
  Scene s;
  const int mirror = test::addMaterial(s, glm::vec3(0.95f), 1.0f, 0.0f);
  const int grey = test::addMaterial(s, glm::vec3(0.5f));
  test::addSphere(s, {0, 0, 0}, 0.5f, mirror, 16, 32);
  if (gap >= 0.0f) {
    const int node = test::addQuad(s, 0.5f, 0.5f, grey,
                                   test::facing({0.5f + gap, 0, 0}, {-1, 0, 0}));
    s.nodes[static_cast<std::size_t>(node)].name = "neighbour";
  }
  test::addCamera(s, {0, 0, 3}, {0, 0, 0});
  test::finish(s);
  return s;
}

int ballIndex(const Scene& s) {
  for (std::size_t i = 0; i < s.objects.size(); ++i)
    if (s.objects[i].reflector == ReflectorClass::Curved) return static_cast<int>(i);
  ADD_FAILURE() << "no curved reflector";
  return 0;
}

CorrectionChoice autoChoice(const Scene& s, int envSize = 256) {
  return chooseCorrection(s, ballIndex(s), EnvCorrection::Auto, envSize, EnvMap::Cube);
}

TEST(EnvCorrection, AutoCorrectsByDistanceWhereGeometryIsClose) {
  const Scene touching = ballWithNeighbour(0.0f);
  const CorrectionChoice c = autoChoice(touching);
  EXPECT_EQ(c.correction, EnvCorrection::Distance);
  EXPECT_FLOAT_EQ(c.nearestRadii, 0.0f);
  EXPECT_NE(c.reason.find("neighbour"), std::string::npos) << c.reason;

  // Ten radii away is still far from a texel of parallax (1/11 rad against pi/512).
  EXPECT_EQ(autoChoice(ballWithNeighbour(2.5f)).correction, EnvCorrection::Distance);
}

TEST(EnvCorrection, AutoLooksUpByDirectionWhereEverythingIsFar) {
  EXPECT_EQ(autoChoice(ballWithNeighbour(-1.0f)).correction, EnvCorrection::Off);
  // 1000 radii: the parallax (1/1001 rad) is under a 256-texel face's texel (pi/512 rad)...
  const Scene far = ballWithNeighbour(500.0f);
  const CorrectionChoice c = autoChoice(far);
  EXPECT_EQ(c.correction, EnvCorrection::Off) << c.reason;
  EXPECT_GT(c.nearestRadii, 500.0f);  // radii of the ball's bounding sphere (its box's)
  // ...but not under a 4096-texel face's (pi/8192 rad): the finer map needs the correction.
  EXPECT_EQ(autoChoice(far, 4096).correction, EnvCorrection::Distance);
}

TEST(EnvCorrection, AutoUsesTheProxyBoxWhereThereIsOne) {
  Scene s = ballWithNeighbour(0.0f);
  s.objects[static_cast<std::size_t>(ballIndex(s))].proxyBox = Aabb{glm::vec3(-4), glm::vec3(4)};
  const CorrectionChoice c = autoChoice(s);
  EXPECT_EQ(c.correction, EnvCorrection::Box);
  EXPECT_EQ(c.reason, "proxy box");
}

TEST(EnvCorrection, OtherValuesAreKeptAndBoxWithoutAProxyBoxIsDistance) {
  const Scene s = ballWithNeighbour(0.0f);
  const int ball = ballIndex(s);
  EXPECT_EQ(chooseCorrection(s, ball, EnvCorrection::Off, 256, EnvMap::Cube).correction,
            EnvCorrection::Off);
  EXPECT_EQ(chooseCorrection(s, ball, EnvCorrection::Distance, 256, EnvMap::Cube).correction,
            EnvCorrection::Distance);
  EXPECT_EQ(chooseCorrection(s, ball, EnvCorrection::Box, 256, EnvMap::Cube).correction,
            EnvCorrection::Distance);
}

TEST(EnvCorrection, ThePlanSaysWhatEachReflectorGetsAndWhy) {
  const Scene s = ballWithNeighbour(0.0f);
  RenderSettings settings;  // the defaults but view-independent maps: auto lookups
  settings.curved = CurvedMethod::ViewIndependent;
  const RenderPlan plan = planRender(s, settings);
  ASSERT_EQ(plan.lookups.size(), 1u);
  EXPECT_EQ(plan.lookups[0].object, ballIndex(s));
  EXPECT_EQ(plan.lookups[0].choice.correction, EnvCorrection::Distance);
  const std::string text = formatPlanText(plan);
  EXPECT_NE(text.find("distance (neighbour within 0.00 radii)"), std::string::npos) << text;

  settings.curved = CurvedMethod::ViewDependent;  // no environment maps, nothing to choose
  EXPECT_TRUE(planRender(s, settings).lookups.empty());
}

TEST(EnvCorrection, AutoIsTheDefault) {
  EXPECT_EQ(RenderSettings{}.envCorrection, EnvCorrection::Auto);
}

}  // namespace
}  // namespace specula
