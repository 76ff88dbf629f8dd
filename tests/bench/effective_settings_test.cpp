// Effective settings (core/bench/effective_settings.h): settings that give the same frame compare
// equal, settings that do not stay apart.
#include "core/bench/effective_settings.h"

#include <gtest/gtest.h>

#include "tests/support/scene_builder.h"

namespace specula::bench {
namespace {

RenderSettings with(CurvedMethod curved, EnvCorrection correction = EnvCorrection::Auto) {
  RenderSettings s;
  s.curved = curved;
  s.envCorrection = correction;
  return s;
}

TEST(BenchEffectiveSettings, AutoResolvesToTracedWhichIgnoresDistanceCorrection) {
  const Scene scene = test::committedScene("paper_a");  // one curved reflector
  const RenderSettings autoOn = effectiveSettings(scene, with(CurvedMethod::Auto));
  EXPECT_EQ(autoOn.curved, CurvedMethod::Traced);
  EXPECT_EQ(autoOn, effectiveSettings(scene, with(CurvedMethod::Auto, EnvCorrection::Off)));
  EXPECT_EQ(autoOn, effectiveSettings(scene, with(CurvedMethod::Traced, EnvCorrection::Box)));
  // View-independent maps read the correction: distinct.
  EXPECT_NE(effectiveSettings(scene, with(CurvedMethod::ViewIndependent)),
            effectiveSettings(scene, with(CurvedMethod::ViewIndependent, EnvCorrection::Off)));
  // And the sphere options only under view-dependent.
  RenderSettings vd = with(CurvedMethod::ViewDependent, EnvCorrection::Off);
  RenderSettings perspective = vd;
  perspective.sphereProjection = SphereProjection::Perspective;
  EXPECT_EQ(effectiveSettings(scene, vd), effectiveSettings(scene, with(CurvedMethod::ViewDependent)));
  EXPECT_NE(effectiveSettings(scene, vd), effectiveSettings(scene, perspective));
  RenderSettings ballFov = vd;
  ballFov.sphereFov = 90.0f;  // the ball projection has no field of view
  EXPECT_EQ(effectiveSettings(scene, vd), effectiveSettings(scene, ballFov));
  RenderSettings viProjection = with(CurvedMethod::ViewIndependent);
  viProjection.sphereProjection = SphereProjection::Perspective;
  EXPECT_EQ(effectiveSettings(scene, viProjection),
            effectiveSettings(scene, with(CurvedMethod::ViewIndependent)));
}

TEST(BenchEffectiveSettings, GlossOptionsOnlyWhereSomethingIsGlossy) {
  const Scene glossy = test::committedScene("paper_b");  // a glossy floor
  const Scene mirrors = test::committedScene("paper_a");
  RenderSettings uniform;
  uniform.glossFilter = GlossFilter::Uniform;
  RenderSettings off = uniform;
  off.gloss = false;
  RenderSettings offGaussian;
  offGaussian.gloss = false;
  EXPECT_NE(effectiveSettings(glossy, uniform), effectiveSettings(glossy, RenderSettings{}));
  EXPECT_EQ(effectiveSettings(glossy, off), effectiveSettings(glossy, offGaussian));
  EXPECT_NE(effectiveSettings(glossy, off), effectiveSettings(glossy, RenderSettings{}));
  EXPECT_EQ(effectiveSettings(mirrors, uniform), effectiveSettings(mirrors, RenderSettings{}));
  EXPECT_EQ(effectiveSettings(mirrors, off), effectiveSettings(mirrors, RenderSettings{}));
  // Trace samples: read by the traced method at glossy hits only.
  RenderSettings samples;
  samples.traceSamples = 4;
  EXPECT_NE(effectiveSettings(glossy, samples), effectiveSettings(glossy, RenderSettings{}));
  EXPECT_EQ(effectiveSettings(mirrors, samples), effectiveSettings(mirrors, RenderSettings{}));
  samples.curved = CurvedMethod::ViewIndependent;
  EXPECT_EQ(effectiveSettings(glossy, samples),
            effectiveSettings(glossy, with(CurvedMethod::ViewIndependent)));
}

TEST(BenchEffectiveSettings, StencilAndDepthZeroDropWhatTheyCannotDraw) {
  const Scene scene = test::committedScene("paper_b");
  RenderSettings stencil;
  stencil.method = ReflectionMethod::Stencil;
  RenderSettings stencilVd = stencil;
  stencilVd.curved = CurvedMethod::ViewDependent;
  stencilVd.mapSize = 160;
  stencilVd.glossFilter = GlossFilter::Uniform;
  EXPECT_EQ(effectiveSettings(scene, stencil), effectiveSettings(scene, stencilVd));
  EXPECT_EQ(effectiveSettings(scene, stencil).curved, CurvedMethod::None);
  RenderSettings stencilNoCulling = stencil;
  stencilNoCulling.culling = false;
  EXPECT_NE(effectiveSettings(scene, stencil), effectiveSettings(scene, stencilNoCulling));

  RenderSettings flat;
  flat.maxDepth = 0;
  RenderSettings flatTraditional = flat;
  flatTraditional.method = ReflectionMethod::Traditional;
  flatTraditional.curved = CurvedMethod::ViewDependent;
  EXPECT_EQ(effectiveSettings(scene, flat), effectiveSettings(scene, flatTraditional));
  RenderSettings deeper;
  deeper.maxDepth = 1;
  EXPECT_NE(effectiveSettings(scene, flat), effectiveSettings(scene, deeper));
}

TEST(BenchEffectiveSettings, DepthSceneEqualsTheScenesDepthAndMiscOptions) {
  const Scene scene = test::committedScene("paper_d");  // depth 3
  RenderSettings three;
  three.maxDepth = 3;
  EXPECT_EQ(effectiveSettings(scene, RenderSettings{}), effectiveSettings(scene, three));
  EXPECT_EQ(effectiveSettings(scene, RenderSettings{}).maxDepth, 3);
  RenderSettings budget;
  budget.frameBudget = 0.0f;
  RenderSettings lodPixels;
  lodPixels.lodPixels = 2.0f;  // lod is off
  RenderSettings traditionalScaling;
  traditionalScaling.method = ReflectionMethod::Traditional;
  RenderSettings traditionalWhole = traditionalScaling;
  traditionalWhole.areaScaling = false;
  EXPECT_EQ(effectiveSettings(scene, budget), effectiveSettings(scene, RenderSettings{}));
  EXPECT_EQ(effectiveSettings(scene, lodPixels), effectiveSettings(scene, RenderSettings{}));
  EXPECT_EQ(effectiveSettings(scene, traditionalScaling), effectiveSettings(scene, traditionalWhole));
  RenderSettings noScaling;
  noScaling.areaScaling = false;
  EXPECT_NE(effectiveSettings(scene, noScaling), effectiveSettings(scene, RenderSettings{}));
}

TEST(BenchEffectiveSettings, SameAsFirstPointsEachAtItsGroupsFirst) {
  const Scene scene = test::committedScene("paper_a");
  const std::vector<RenderSettings> all = {
      with(CurvedMethod::Auto), with(CurvedMethod::Auto, EnvCorrection::Off),
      with(CurvedMethod::ViewIndependent), with(CurvedMethod::ViewIndependent, EnvCorrection::Off)};
  EXPECT_EQ(sameAsFirst(scene, all), (std::vector<std::size_t>{0, 0, 2, 3}));
}

TEST(BenchEffectiveSettings, ASettingHasAnEffectWhereAnotherValueChangesTheFrame) {
  const Scene scene = test::committedScene("paper_b");  // planar and curved, a glossy floor
  const auto has = [&](const RenderSettings& s, const char* name) {
    return settingHasEffect(scene, s, *findSettingField(name));
  };
  const RenderSettings defaults;
  for (const char* name : {"depth", "method", "curved", "culling", "gloss", "cutoff", "lod"})
    EXPECT_TRUE(has(defaults, name)) << name;
  // Auto traces here: the maps' options are not read; lod-pixels only with lod on.
  for (const char* name : {"env-size", "distance-correction", "sphere-fov", "lod-pixels"})
    EXPECT_FALSE(has(defaults, name)) << name;
  RenderSettings lod;
  lod.lod = true;
  EXPECT_TRUE(has(lod, "lod-pixels"));
  // The stencil method draws no curved reflections and no maps, whatever they are set to.
  RenderSettings stencil;
  stencil.method = ReflectionMethod::Stencil;
  stencil.curved = CurvedMethod::ViewIndependent;
  for (const char* name : {"curved", "env-size", "map-size", "gloss-filter"})
    EXPECT_FALSE(has(stencil, name)) << name;
  EXPECT_EQ(effectiveSettings(scene, stencil).curved, CurvedMethod::None);
  RenderSettings noGloss;
  noGloss.gloss = false;
  EXPECT_FALSE(has(noGloss, "gloss-filter"));
  EXPECT_TRUE(has(RenderSettings{}, "gloss-filter"));
}

}  // namespace
}  // namespace specula::bench
