// The render plan (core/render/frame/render_plan.h): which resources each scene gets, and how many
// reflection-map levels, for the paper and stiff scenes; no resources at all without reflectors.
#include "core/render/frame/render_plan.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/support/scene_builder.h"

namespace specula {
namespace {

RenderSettings cliDefaults() {  // what `specula render` uses
  RenderSettings s;
  s.width = 320;
  s.height = 240;
  s.curved = CurvedMethod::ViewIndependent;
  return s;
}

struct Expected {
  const char* scene;
  int planar, curved, glossy, levels, envMaps;
  bool gloss;
};

TEST(RenderPlan, PaperAndStiffScenesGetExactlyWhatTheyNeed) {
  // levels: the longest chain of reflectors that can see one another, capped by the depth.
  const Expected expected[] = {
      {"paper_a", 6, 1, 0, 2, 1, false},  // facing mirrors: the depth (2)
      {"paper_b", 1, 3, 1, 1, 3, true},   // one glossy floor: one level, the filter
      {"paper_c", 2, 2, 0, 2, 2, false},
      {"paper_d", 3, 1, 0, 3, 1, false},
      {"stiff_faceted_ball", 100, 0, 0, 1, 0, false},  // convex: no facet sees another
      {"stiff_bent_0p1", 1, 0, 0, 1, 0, false},        // one mirror, whatever the depth
      {"stiff_corridor", 2, 0, 0, 10, 0, false},       // two facing mirrors: all 10 levels
      {"stiff_corridor_axis", 2, 0, 0, 16, 0, false},  // the same mirrors at depth 16
      {"stiff_kaleidoscope", 3, 0, 0, 16, 0, false},   // each mirror sees the other two
      {"stiff_no_reflectors", 0, 0, 0, 0, 0, false},
      {"stiff_inside_sphere", 0, 1, 0, 0, 1, false},   // a cube map, no planar maps
      {"stiff_ball_in_room", 0, 1, 0, 0, 1, false},
      {"stiff_bent_5", 0, 1, 0, 0, 1, false},          // the bent mirror is curved
      {"stiff_close_to_curved", 0, 1, 0, 0, 1, false},
      {"stiff_camera_near_mirror", 1, 0, 0, 1, 0, false},
      {"stiff_camera_on_mirror", 1, 0, 0, 1, 0, false},
      {"stiff_degenerate_triangles", 1, 0, 0, 1, 0, false},
      {"stiff_grazing", 1, 0, 0, 1, 0, false},
      {"stiff_mirror_behind", 1, 0, 0, 1, 0, false},
      {"stiff_depth_range", 1, 1, 0, 1, 1, false},     // cube maps apart from the planar chain
      {"stiff_reflectors_outside_view", 2, 1, 0, 2, 1, false},  // two facing: the depth (2)
      {"stiff_scale_1mm", 1, 1, 0, 1, 1, false},       // depth 3, one planar mirror: 1 level
      {"stiff_scale_10km", 1, 1, 0, 1, 1, false},
      {"stiff_sphere_touching_wall", 1, 1, 0, 1, 1, false},  // depth 4, 1 level
  };
  for (const Expected& e : expected) {
    SCOPED_TRACE(e.scene);
    const Scene scene = test::committedScene(e.scene);
    ASSERT_FALSE(scene.objects.empty());
    const RenderPlan plan = planRender(scene, cliDefaults());
    EXPECT_EQ(plan.planarReflectors, e.planar);
    EXPECT_EQ(plan.curvedReflectors, e.curved);
    EXPECT_EQ(plan.glossyReflectors, e.glossy);
    EXPECT_EQ(plan.mapLevels, e.levels);
    EXPECT_EQ(plan.envMaps, e.envMaps);
    EXPECT_EQ(plan.glossFilter, e.gloss);
    EXPECT_EQ(plan.mapBytes == 0, e.levels == 0);
    EXPECT_EQ(plan.envBytes == 0, e.envMaps == 0);
    EXPECT_NE(formatPlanText(plan).find("reflection maps: " + std::to_string(e.levels)),
              std::string::npos);
  }
}

TEST(RenderPlan, OneMirrorNeedsOneLevelWhateverTheDepth) {
  Scene scene;
  const int mirror = test::addMaterial(scene, glm::vec3(0.9f), 1.0f, 0.0f);
  const int grey = test::addMaterial(scene, glm::vec3(0.5f));
  test::addQuad(scene, 1.0f, 1.0f, mirror, test::facing({0, 0, 0}, {0, 0, 1}));
  test::addSphere(scene, {0, 0, 2}, 0.3f, grey);
  test::addCamera(scene, {0, 0, 4}, {0, 0, 0});
  test::finish(scene);
  RenderSettings settings = cliDefaults();
  for (int depth : {1, 2, 5, 64}) {
    settings.maxDepth = depth;
    EXPECT_EQ(planRender(scene, settings).mapLevels, 1) << depth;
  }
  settings.maxDepth = 0;
  const RenderPlan none = planRender(scene, settings);
  EXPECT_EQ(none.mapLevels, 0);
  EXPECT_EQ(none.totalBytes(), 0u);
  // A second mirror facing the first: the chain goes on, levels follow the depth.
  test::addQuad(scene, 1.0f, 1.0f, mirror, test::facing({0, 0, 3}, {0, 0, -1}));
  test::finish(scene);
  settings.maxDepth = 5;
  EXPECT_EQ(planRender(scene, settings).mapLevels, 5);
  // A chain of L levels takes L traced reflections: the budget bounds the levels too.
  settings.maxReflections = 3;
  EXPECT_EQ(planRender(scene, settings).mapLevels, 3);
  EXPECT_EQ(planRender(scene, settings).reachableDepth, 5);
  settings.maxReflections = 4096;
  // Back to back (the second faces away): neither can see the other.
  Scene apart;
  test::addQuad(apart, 1.0f, 1.0f, test::addMaterial(apart, glm::vec3(0.9f), 1.0f, 0.0f),
                test::facing({0, 0, 0}, {0, 0, 1}));
  test::addQuad(apart, 1.0f, 1.0f, test::addMaterial(apart, glm::vec3(0.9f), 1.0f, 0.0f),
                test::facing({0, 0, -1}, {0, 0, -1}));
  test::addCamera(apart, {0, 0, 4}, {0, 0, 0});
  test::finish(apart);
  EXPECT_EQ(planRender(apart, settings).mapLevels, 1);
}

TEST(RenderPlan, MethodsAndCurvedModesChangeWhatIsAllocated) {
  const Scene scene = test::committedScene("paper_c");
  RenderSettings settings = cliDefaults();
  settings.method = ReflectionMethod::Stencil;
  RenderPlan plan = planRender(scene, settings);
  EXPECT_EQ(plan.mapLevels, 0);  // the stencil method has no maps
  EXPECT_EQ(plan.envMaps, 0);    // nor environment maps
  settings.method = ReflectionMethod::ReflectionTracing;
  settings.curved = CurvedMethod::None;
  plan = planRender(scene, settings);
  EXPECT_EQ(plan.envMaps, 0);
  settings.curved = CurvedMethod::ViewDependent;
  plan = planRender(scene, settings);
  EXPECT_EQ(plan.envMaps, 0);     // sphere maps live in the levels' maps
  EXPECT_EQ(plan.mapLevels, 2);   // the scene's depth: spheres and mirrors see one another
  settings.curved = CurvedMethod::ViewIndependent;
  settings.envMap = EnvMap::Paraboloid;
  settings.envSize = 64;
  plan = planRender(scene, settings);
  EXPECT_EQ(plan.envBytes, 2u * 2u * (2u * 64u * 64u) * 8u);  // 2 reflectors x 2 buffers
  // Besides the maps: one face target and the faces' planar maps, depth - 1 levels (paper_c
  // has planar mirrors; depth 2), colour RGBA16F + 32-bit depth.
  EXPECT_EQ(plan.envFaceBytes, 64u * 64u * 12u * (1u + 1u));
  EXPECT_EQ(plan.totalBytes(),
            plan.mapBytes + plan.envBytes + plan.envFaceBytes + plan.glossBytes + plan.traceBytes);
  settings.maxDepth = 5;
  EXPECT_EQ(planRender(scene, settings).envFaceBytes, 64u * 64u * 12u * (1u + 4u));
  settings.maxDepth = -1;
  // No planar reflector: the face target alone.
  EXPECT_EQ(planRender(test::committedScene("stiff_inside_sphere"), settings).envFaceBytes,
            64u * 64u * 12u);
  settings.gloss = false;
  EXPECT_FALSE(planRender(test::committedScene("paper_b"), settings).glossFilter);
}

// The default curved method is the plan's: traced wherever a curved reflector can reflect and
// the GL can trace; maps where it cannot, and nothing to choose without a curved reflector.
TEST(RenderPlan, AutoTracesCurvedReflectorsWhereTheGlCan) {
  const RenderSettings defaults;
  EXPECT_EQ(defaults.curved, CurvedMethod::Auto);
  const Scene paperA = test::committedScene("paper_a");
  RenderPlan plan = planRender(paperA, defaults);
  EXPECT_EQ(plan.curved.method, CurvedMethod::Traced);
  EXPECT_TRUE(plan.traced);
  EXPECT_EQ(plan.envMaps, 0);
  EXPECT_NE(formatPlanText(plan).find("curved method: traced (auto: "), std::string::npos);

  plan = planRender(paperA, defaults, /*canTrace=*/false);
  EXPECT_EQ(plan.curved.method, CurvedMethod::ViewIndependent);
  EXPECT_FALSE(plan.traced);
  EXPECT_EQ(plan.envMaps, 1);
  EXPECT_NE(plan.curved.reason.find("storage buffers"), std::string::npos);

  plan = planRender(test::committedScene("stiff_faceted_ball"), defaults);  // planar facets only
  EXPECT_FALSE(plan.traced);
  EXPECT_EQ(plan.curved.reason, "no curved reflector");

  RenderSettings flat = defaults;
  flat.maxDepth = 0;
  EXPECT_FALSE(planRender(paperA, flat).traced);
  flat.maxDepth = 2;
  flat.method = ReflectionMethod::Stencil;
  EXPECT_FALSE(planRender(paperA, flat).traced);

  // An explicit method is kept as it is, with no reason.
  RenderSettings chosen = defaults;
  chosen.curved = CurvedMethod::ViewDependent;
  const CurvedChoice kept = chooseCurved(paperA, chosen, true);
  EXPECT_EQ(kept.method, CurvedMethod::ViewDependent);
  EXPECT_TRUE(kept.reason.empty());
}

}  // namespace
}  // namespace specula
