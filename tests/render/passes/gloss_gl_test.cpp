// Glossy reflections by filtering reflection maps: roughness 0 is bit-identical to
// the mirror path and costs nothing; blur grows with roughness; scene (b)'s glossy floor against
// a converged reference; the distance-aware filter against the uniform one; glossy maps inside
// reflections.
//
// Sections: helpers · perfect mirrors · blur · accuracy · recursion.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "core/metrics/metrics.h"
#include "core/reference/reference_tracer.h"
#include "core/render/scene_renderer.h"
#include "core/scene/gltf_loader.h"
#include "tests/support/curved_scenes.h"
#include "tests/support/gl_test_context.h"
#include "tests/support/gl_test_images.h"
#include "tests/support/scene_builder.h"

namespace specula {
namespace {

// ---------------------------------------------------------------------------------------------
// Helpers

constexpr int kWidth = 160;
constexpr int kHeight = 120;

RenderSettings glossSettings(int depth, bool gloss = true) {
  RenderSettings s;
  s.width = kWidth;
  s.height = kHeight;
  s.maxDepth = depth;
  s.gloss = gloss;
  return s;
}

// The reference with `samples` lobe samples per glossy hit, and a mask of the pixels whose
// primary hit is object `object` (B = 1 there), or every reflective pixel when object < 0.
struct ObjectReference {
  Image image;
  Image mask;
};

ObjectReference referenceOf(const Scene& scene, const View& view, int depth, int samples,
                            int object) {
  auto tracer = ReferenceTracer::create(scene);
  EXPECT_TRUE(tracer.ok());
  if (!tracer.ok()) return {};
  ReferenceSettings rs;
  rs.width = kWidth;
  rs.height = kHeight;
  rs.depth = depth;
  rs.glossSamples = samples;
  auto out = (*tracer)->render(view, rs);
  EXPECT_TRUE(out.ok()) << out.error().message;
  if (!out.ok()) return {};
  Image mask = out->mask.toImage();
  if (object >= 0) {
    for (std::size_t i = 0; i < mask.pixelCount(); ++i) {
      glm::vec4& m = mask.data()[i];
      m.b = out->mask.reflector[i] == object + 1 ? 1.0f : 0.0f;
    }
  }
  return {out->image, mask};
}

double maskedPsnr(const Image& raster, const ObjectReference& ref, const std::string& name) {
  auto c = compareImages(raster, ref.image, &ref.mask);
  EXPECT_TRUE(c.ok());
  if (!c.ok() || !c->masked) return 0.0;
  EXPECT_GT(c->masked->pixels, 0u) << name;
  std::printf("[ psnr     ] %-36s %6.2f dB on %zu pixels\n", name.c_str(), c->masked->psnr,
              c->masked->pixels);
  return c->masked->psnr;
}

int findObject(const Scene& scene, ReflectorClass kind) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (scene.objects[i].reflector == kind && scene.objects[i].reflectivity > 0.0f)
      return static_cast<int>(i);
  return -1;
}

// A glossy floor under a striped wall and a box standing on the floor (contact), lit.
Scene stripedRoom(float roughness) {
  Scene s;
  s.ambient = glm::vec3(0.2f);
  s.background = glm::vec3(0.1f, 0.12f, 0.2f);
  const int floor = test::addMaterial(s, glm::vec3(0.9f), 1.0f, roughness);
  const int white = test::addMaterial(s, glm::vec3(0.95f));
  const int dark = test::addMaterial(s, glm::vec3(0.05f));
  test::addQuad(s, 4.0f, 4.0f, floor, test::facing({0, 0, 0}, {0, 1, 0}));
  for (int i = 0; i < 16; ++i) {  // vertical stripes 0.25 m wide, 2 m tall, 3 m away
    const float x = -2.0f + 0.25f * static_cast<float>(i) + 0.125f;
    test::addQuad(s, 0.125f, 1.0f, i % 2 ? white : dark, test::facing({x, 1.0f, -3.0f}, {0, 0, 1}));
  }
  test::addDirectionalLight(s, {-0.2f, -1.0f, -0.5f}, 2.0f);
  test::addCamera(s, {0.0f, 1.0f, 3.0f}, {0.0f, 0.3f, -3.0f}, 0.8f, 0.01f);
  test::finish(s);
  return s;
}

// The striped room with a ball resting on its floor: a contact, sharp in the reference.
Scene ballOnStripedFloor(float roughness) {
  Scene s = stripedRoom(roughness);
  const int ball = test::addMaterial(s, glm::vec3(0.9f, 0.3f, 0.1f));
  test::addSphere(s, {0.0f, 0.4f, -0.5f}, 0.4f, ball);
  test::finish(s);
  return s;
}

// Sum of squared horizontal neighbour differences over the pixels whose primary hit is the
// floor in `mask`: the high-frequency energy a blur removes.
double floorDetail(const Image& image, const ObjectReference& ref) {
  double sum = 0.0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x + 1 < image.width(); ++x) {
      if (ref.mask.at(x, y).b < 0.5f || ref.mask.at(x + 1, y).b < 0.5f) continue;
      const glm::vec4 d = image.at(x + 1, y) - image.at(x, y);
      sum += static_cast<double>(d.r * d.r + d.g * d.g + d.b * d.b);
    }
  return sum;
}

class GlossGlTest : public test::GlTest {};

// ---------------------------------------------------------------------------------------------
// Perfect mirrors

TEST_F(GlossGlTest, RoughnessZeroIsBitIdenticalToTheMirrorPathAndFiltersNothing) {
  const Scene scene = stripedRoom(0.0f);
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok());
  auto off = (*renderer)->render(scene, scene.cameraView(0), glossSettings(2, false));
  ASSERT_TRUE(off.ok());
  auto on = (*renderer)->render(scene, scene.cameraView(0), glossSettings(2, true));
  ASSERT_TRUE(on.ok());
  const FrameStats& stats = (*renderer)->lastStats();
  EXPECT_FALSE(stats.gloss);
  EXPECT_EQ(stats.glossMaps, 0);
  EXPECT_EQ(stats.glossBytes, 0u);
  auto c = compareImages(*on, *off);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->all.max, 0.0);
  EXPECT_EQ(newGlErrors(), 0u);
}

// ---------------------------------------------------------------------------------------------
// Blur

TEST_F(GlossGlTest, BlurGrowsMonotonicallyWithRoughness) {
  double previous = -1.0;
  for (float roughness : {0.0f, 0.1f, 0.2f, 0.3f, 0.45f}) {
    SCOPED_TRACE(roughness);
    const Scene scene = stripedRoom(roughness);
    const int floor = findObject(scene, ReflectorClass::Planar);
    ASSERT_GE(floor, 0);
    const ObjectReference mask = referenceOf(scene, scene.cameraView(0), 1, 1, floor);
    auto renderer = SceneRenderer::create(scene);
    ASSERT_TRUE(renderer.ok());
    auto image = (*renderer)->render(scene, scene.cameraView(0), glossSettings(1));
    ASSERT_TRUE(image.ok());
    EXPECT_EQ((*renderer)->lastStats().glossMaps, roughness > 0.0f ? 1 : 0);
    const double detail = floorDetail(*image, mask);
    std::printf("[ detail   ] roughness %.2f: %.4f\n", static_cast<double>(roughness), detail);
    if (previous >= 0.0) {
      EXPECT_LT(detail, previous * 0.95);
    }
    previous = detail;
  }
  EXPECT_EQ(newGlErrors(), 0u);
}

// ---------------------------------------------------------------------------------------------
// Accuracy

Scene loadAsset(const char* name) {
  auto loaded = loadScene(std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/" + name + ".gltf");
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
  return loaded.ok() ? std::move(loaded).value() : Scene{};
}

TEST_F(GlossGlTest, PaperBGlossyFloorReaches30dBAgainstAConvergedReference) {
  const Scene scene = loadAsset("paper_b");
  ASSERT_FALSE(scene.objects.empty());
  const int floor = findObject(scene, ReflectorClass::Planar);
  ASSERT_GE(floor, 0);
  ASSERT_GT(scene.objects[static_cast<std::size_t>(floor)].roughness, 0.0f);
  const View view = scene.cameraView(0);
  const int depth = scene.defaultDepth;
  // 512 lobe samples: the reference's own noise is far under the error measured.
  const ObjectReference ref = referenceOf(scene, view, depth, 512, floor);
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok());
  RenderSettings settings = glossSettings(depth);
  settings.curved = CurvedMethod::ViewIndependent;
  double psnr[3] = {};
  int k = 0;
  for (auto [gloss, filter] : {std::pair{false, GlossFilter::Gaussian},
                               std::pair{true, GlossFilter::Uniform},
                               std::pair{true, GlossFilter::Gaussian}}) {
    settings.gloss = gloss;
    settings.glossFilter = filter;
    Image image;
    for (int frame = 0; frame <= depth; ++frame) {  // the spheres' cube maps converge
      auto rendered = (*renderer)->render(scene, view, settings);
      ASSERT_TRUE(rendered.ok()) << rendered.error().message;
      image = std::move(rendered).value();
    }
    const std::string name = std::string("gloss_paper_b_floor_") +
                             (gloss ? toString(filter) : "off");
    psnr[k++] = maskedPsnr(image, ref, name);
    if (gloss) {
      EXPECT_GE((*renderer)->lastStats().glossMaps, 1);
    }
    if (gloss && filter == GlossFilter::Gaussian && psnr[2] < 30.0) {
      test::writeTestImage(image, name + "_raster");
      test::writeTestImage(ref.image, name + "_reference");
    }
  }
  EXPECT_GT(psnr[2], psnr[0]);  // the filter brings the floor closer than a sharp mirror
  EXPECT_GE(psnr[2], 30.0);
  EXPECT_EQ(newGlErrors(), 0u);
}

TEST_F(GlossGlTest, DistanceAwareFilterKeepsContactSharperThanAUniformBlur) {
  // A ball resting on a rough floor: its reflection touches it sharply and blurs with the
  // distance behind the mirror, as the reference's lobe does; one width everywhere cannot.
  const Scene scene = ballOnStripedFloor(0.35f);
  const int floor = findObject(scene, ReflectorClass::Planar);
  const View view = scene.cameraView(0);
  const ObjectReference ref = referenceOf(scene, view, 1, 512, floor);
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok());
  RenderSettings settings = glossSettings(1);
  settings.glossFilter = GlossFilter::Uniform;
  auto uniform = (*renderer)->render(scene, view, settings);
  settings.glossFilter = GlossFilter::Gaussian;
  auto gaussian = (*renderer)->render(scene, view, settings);
  ASSERT_TRUE(uniform.ok() && gaussian.ok());
  EXPECT_GT(maskedPsnr(*gaussian, ref, "gloss_contact_gaussian"),
            maskedPsnr(*uniform, ref, "gloss_contact_uniform") + 1.0);
  EXPECT_EQ(newGlErrors(), 0u);
}

TEST_F(GlossGlTest, AGlossyMapDrawsAtItsLobesGridWithFewerTexels) {
  // Area scaling (the default): a rough floor's map is drawn at the grid where its lobe spans 6
  // texels, fewer texels than the whole map. A ball touching the floor is the worst case (the
  // contact band is sharp in the reference): the coarser grid costs at most 3 dB there.
  const Scene scene = ballOnStripedFloor(0.4f);
  const int floor = findObject(scene, ReflectorClass::Planar);
  const View view = scene.cameraView(0);
  const ObjectReference ref = referenceOf(scene, view, 1, 512, floor);
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok());
  RenderSettings settings = glossSettings(1);
  settings.areaScaling = false;
  auto whole = (*renderer)->render(scene, view, settings);
  ASSERT_TRUE(whole.ok());
  const long long wholeTexels = (*renderer)->lastStats().glossTexels;
  settings.areaScaling = true;
  auto scaled = (*renderer)->render(scene, view, settings);
  ASSERT_TRUE(scaled.ok());
  const FrameStats& stats = (*renderer)->lastStats();
  ASSERT_EQ(stats.glossMaps, 1);
  EXPECT_LT(2 * stats.glossTexels, wholeTexels);
  int coarser = 0;
  for (const NodeStats& n : stats.nodes) coarser += n.level == 1 && n.scaleStep > 0;
  EXPECT_EQ(coarser, 1);
  EXPECT_GE(maskedPsnr(*scaled, ref, "gloss_grid_scaled"),
            maskedPsnr(*whole, ref, "gloss_grid_whole") - 3.0);
  // Without the filter a rough reflector is a mirror and keeps the map's grid.
  settings.gloss = false;
  ASSERT_TRUE((*renderer)->render(scene, view, settings).ok());
  for (const NodeStats& n : (*renderer)->lastStats().nodes) EXPECT_LT(n.scaleStep, 0);
  EXPECT_EQ(newGlErrors(), 0u);
}

// ---------------------------------------------------------------------------------------------
// Recursion

TEST_F(GlossGlTest, GlossyFloorSeenInAMirrorIsFilteredAtLevelTwo) {
  // A perfect mirror wall beside the rough floor: the main view sees the floor (level 1,
  // filtered) and the mirror (level 1, not filtered), the mirror sees the floor (level 2,
  // filtered) and the floor sees the mirror (level 2, not filtered).
  Scene scene = stripedRoom(0.25f);
  const int mirror = test::addMaterial(scene, glm::vec3(0.95f), 1.0f, 0.0f);
  test::addQuad(scene, 3.0f, 1.5f, mirror, test::facing({-2.2f, 1.5f, 0.0f}, {1, 0, 0}));
  test::finish(scene);
  const View view = scene.cameraView(0);
  const ObjectReference ref = referenceOf(scene, view, 2, 256, -1);
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok());
  auto sharp = (*renderer)->render(scene, view, glossSettings(2, false));
  auto glossy = (*renderer)->render(scene, view, glossSettings(2, true));
  ASSERT_TRUE(sharp.ok() && glossy.ok());
  const FrameStats& stats = (*renderer)->lastStats();
  int floorNodes = 0;
  for (const NodeStats& n : stats.nodes)
    floorNodes += n.level > 0 && n.status == NodeStatus::Rendered &&
                  scene.objects[static_cast<std::size_t>(n.reflector)].roughness > 0.0f;
  EXPECT_GE(floorNodes, 2);
  EXPECT_EQ(stats.glossMaps, floorNodes);  // every glossy node filtered, no mirror filtered
  EXPECT_GT(maskedPsnr(*glossy, ref, "gloss_in_mirror_on"),
            maskedPsnr(*sharp, ref, "gloss_in_mirror_off"));
  // The traditional method filters the same nodes and gives the same image as whole maps.
  RenderSettings whole = glossSettings(2, true);
  whole.areaScaling = false;
  auto wholeMaps = (*renderer)->render(scene, view, whole);
  ASSERT_TRUE(wholeMaps.ok());
  RenderSettings traditional = glossSettings(2, true);
  traditional.method = ReflectionMethod::Traditional;
  auto pre = (*renderer)->render(scene, view, traditional);
  ASSERT_TRUE(pre.ok());
  EXPECT_EQ((*renderer)->lastStats().glossMaps, floorNodes);
  auto c = compareImages(*pre, *wholeMaps);
  ASSERT_TRUE(c.ok());
  EXPECT_GE(c->all.psnr, 50.0);
  EXPECT_EQ(newGlErrors(), 0u);
}

// ---------------------------------------------------------------------------------------------
// Curved reflectors

TEST_F(GlossGlTest, GlossyCurvedReflectorsReadPrefilteredEnvironmentMaps) {
  // A rough metal ball in the smooth far environment: its cube or paraboloid map gets a mipmap
  // chain and the lookup reads the level matching the lobe; sharp lookups are noisy next to
  // the reference's average over the lobe.
  Scene scene;
  test::addFarEnvironment(scene);
  const int rough = test::addMaterial(scene, glm::vec3(0.95f), 1.0f, 0.35f);
  test::addSphere(scene, {0, 0, 0}, 0.5f, rough, 64, 128);
  test::addCamera(scene, {0.3f, 0.4f, 2.2f}, {0, 0, 0}, 0.6f, 0.01f);
  test::finish(scene);
  const int ball = findObject(scene, ReflectorClass::Curved);
  ASSERT_GE(ball, 0);
  const View view = scene.cameraView(0);
  const ObjectReference ref = referenceOf(scene, view, 1, 512, ball);
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok());
  for (EnvMap map : {EnvMap::Cube, EnvMap::Paraboloid}) {
    SCOPED_TRACE(toString(map));
    RenderSettings settings = glossSettings(1);
    settings.curved = CurvedMethod::ViewIndependent;
    settings.envMap = map;
    settings.envSize = 128;
    settings.gloss = false;
    auto sharp = (*renderer)->render(scene, view, settings);
    ASSERT_TRUE(sharp.ok()) << sharp.error().message;
    EXPECT_EQ((*renderer)->lastStats().envMipsGenerated, 0);
    settings.gloss = true;
    auto glossy = (*renderer)->render(scene, view, settings);
    ASSERT_TRUE(glossy.ok()) << glossy.error().message;
    EXPECT_EQ((*renderer)->lastStats().envMipsGenerated, 1);  // the new map, prefiltered
    const std::string stem = std::string("gloss_curved_") + toString(map);
    EXPECT_GT(maskedPsnr(*glossy, ref, stem + "_on"), maskedPsnr(*sharp, ref, stem + "_off") + 1.0);
  }
  EXPECT_EQ(newGlErrors(), 0u);
}

}  // namespace
}  // namespace specula
