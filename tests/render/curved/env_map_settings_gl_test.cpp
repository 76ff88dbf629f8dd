// The view-independent environment maps follow every setting: a renderer that drew settled maps
// and then gets any one field of the settings table changed regenerates its maps when the field
// is marked envMaps (and only then), and converges to the image a fresh renderer gives, so that
// a viewer screenshot's settings file reproduces it.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "core/render/frame/settings_io.h"
#include "core/render/scene_renderer.h"
#include "tests/support/gl_test_context.h"
#include "tests/support/scene_builder.h"

namespace specula {
namespace {

// A mirror sphere beside a dense diffuse sphere (16k triangles, simplified in reflections when
// LOD is on) on a floor: the mirror's map shows the dense sphere.
Scene mirrorBesideDenseSphere() {
  Scene s;
  s.background = glm::vec3(0.2f, 0.3f, 0.45f);
  s.ambient = glm::vec3(0.05f);
  const int mirror = test::addMaterial(s, glm::vec3(0.9f), 1.0f, 0.0f);
  const int orange = test::addMaterial(s, glm::vec3(0.9f, 0.45f, 0.1f));
  const int grey = test::addMaterial(s, glm::vec3(0.5f));
  test::addSphere(s, {0.0f, 0.0f, 0.0f}, 0.5f, mirror);
  test::addSphere(s, {0.75f, 0.0f, 0.45f}, 0.3f, orange, 64, 128);
  test::addQuad(s, 3.0f, 3.0f, grey, test::facing({0.0f, -0.5f, 0.0f}, {0, 1, 0}));
  test::addCamera(s, {-0.3f, 0.35f, 1.6f}, {0.0f, 0.0f, 0.0f}, 0.8f, 0.01f);
  test::addDirectionalLight(s, {-0.3f, -1.0f, -0.4f}, 3.0f);
  test::finish(s);
  return s;
}

RenderSettings baseSettings() {
  RenderSettings s;
  s.width = 48;
  s.height = 48;
  s.maxDepth = 2;
  s.curved = CurvedMethod::ViewIndependent;
  s.envSize = 16;
  s.lod = true;
  return s;
}

// Per field of the settings table (by name), a value other than baseSettings()'s. Every field
// needs one: a new field fails the test until it is given one here. "": no other value keeps
// the maps (any other curved method draws none).
const std::map<std::string, std::string>& otherValues() {
  static const std::map<std::string, std::string> kOther = {
      {"width", "40"},
      {"height", "40"},
      {"method", "traditional"},
      {"depth", "3"},
      {"map-size", "16"},
      {"culling", "off"},
      {"max-reflections", "1"},
      {"curved", ""},
      {"sphere-projection", "perspective"},
      {"sphere-fov", "90"},
      {"env", "paraboloid"},
      {"env-size", "24"},
      {"distance-correction", "distance"},
      {"env-update", "time-sliced"},  // every-frame renders faces by design
      {"gloss", "off"},
      {"gloss-filter", "uniform"},
      {"trace-samples", "4"},
      {"frame-budget", "5"},
      {"env-slice", "5"},
      {"cutoff", "1"},
      {"area-scaling", "off"},
      {"lod", "off"},
      {"lod-pixels", "50"},
  };
  return kOther;
}

Image drawSettled(SceneRenderer& renderer, const Scene& scene, const RenderSettings& settings) {
  auto frames = renderer.drawSettled(scene, scene.cameraView(0), settings);
  EXPECT_TRUE(frames.ok()) << frames.error().message;
  return renderer.readColor();
}

class EnvMapSettingsGlTest : public test::GlTest {};

TEST_F(EnvMapSettingsGlTest, EveryMapFieldRegeneratesTheMapsAndTheImageIsAFreshRenderersOne) {
  const Scene scene = mirrorBesideDenseSphere();
  const RenderSettings base = baseSettings();
  auto warm = SceneRenderer::create(scene);
  ASSERT_TRUE(warm.ok()) << warm.error().message;
  const Image baseImage = drawSettled(**warm, scene, base);
  ASSERT_EQ((*warm)->lastStats().curvedReflectors, 1);

  for (const SettingField& field : settingFields()) {
    SCOPED_TRACE(field.name);
    const auto other = otherValues().find(field.name);
    ASSERT_NE(other, otherValues().end()) << "give the new field a value in otherValues()";
    if (other->second.empty()) continue;
    RenderSettings changed = base;
    Status set = setSettingFromText(field, changed, other->second);
    ASSERT_TRUE(set) << set.error().message;
    EXPECT_EQ(envMapSettingsHash(changed) != envMapSettingsHash(base), field.envMaps);

    // From settled base maps: the change's first frame renders faces exactly when the field
    // is marked (an unmarked field that the faces read would leave them stale: the comparison
    // below finds that).
    drawSettled(**warm, scene, base);
    ASSERT_TRUE((*warm)->draw(scene, scene.cameraView(0), changed));
    const int faces = (*warm)->lastStats().cubeFacesRendered;
    if (field.envMaps) {
      EXPECT_GT(faces, 0);
    } else {
      EXPECT_EQ(faces, 0);
    }
    const Image after = drawSettled(**warm, scene, changed);

    auto fresh = SceneRenderer::create(scene);
    ASSERT_TRUE(fresh.ok()) << fresh.error().message;
    const Image expected = drawSettled(**fresh, scene, changed);
    ASSERT_EQ(after.width(), expected.width());
    ASSERT_EQ(after.height(), expected.height());
    int differing = 0;
    for (int y = 0; y < after.height(); ++y)
      for (int x = 0; x < after.width(); ++x) differing += after.at(x, y) != expected.at(x, y);
    EXPECT_EQ(differing, 0) << "pixels unlike a fresh renderer's after changing " << field.name;

    // The case that was missed: coarser LOD in the faces shows in the mirror.
    if (std::string(field.name) == "lod-pixels") {
      int changedPixels = 0;
      for (int y = 0; y < after.height(); ++y)
        for (int x = 0; x < after.width(); ++x) changedPixels += after.at(x, y) != baseImage.at(x, y);
      EXPECT_GT(changedPixels, 0) << "lod-pixels 50 should coarsen the dense sphere in the map";
    }
  }
}

}  // namespace
}  // namespace specula
