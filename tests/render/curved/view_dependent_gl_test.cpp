// Curved reflectors by the view-dependent method (the paper's Fig. 5): one sphere map per view
// that sees a curved reflector, in the levels' maps, against the reference ray tracer on
// reflective pixels; the ball projection against the paper's perspective; the objref rule in
// pixels; curved and planar reflections mixed; the traditional method agreeing with reflection
// tracing; memory as for planar reflections.
//
// Sections: accuracy · ball against perspective · recursion · mixing with planar reflectors ·
// memory.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/metrics/metrics.h"
#include "core/render/scene_renderer.h"
#include "core/scene/gltf_loader.h"
#include "tests/support/curved_scenes.h"
#include "tests/support/gl_test_context.h"
#include "tests/support/scene_builder.h"

namespace specula {
namespace {

constexpr int kWidth = 160;
constexpr int kHeight = 120;

RenderSettings viewDependent(int depth) {
  RenderSettings s;
  s.width = kWidth;
  s.height = kHeight;
  s.maxDepth = depth;
  s.curved = CurvedMethod::ViewDependent;
  return s;
}

int renderedSphereMaps(const FrameStats& stats) {
  int n = 0;
  for (const NodeStats& node : stats.nodes) n += node.curved && node.status == NodeStatus::Rendered;
  return n;
}

class ViewDependentGlTest : public test::GlTest {};

// ---------------------------------------------------------------------------------------------
// Accuracy

TEST_F(ViewDependentGlTest, FarSphereIsCloseToTheReferenceAndFarBetterThanNone) {
  const Scene scene = test::farSphereScene();
  const View view = scene.cameraView(0);
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const test::Reference ref = test::renderReference(scene, view, kWidth, kHeight, 1);

  auto image = (*renderer)->render(scene, view, viewDependent(1));
  ASSERT_TRUE(image.ok()) << image.error().message;
  const FrameStats& stats = (*renderer)->lastStats();
  EXPECT_EQ(stats.curved, CurvedMethod::ViewDependent);
  EXPECT_EQ(stats.curvedReflectors, 1);
  EXPECT_EQ(renderedSphereMaps(stats), 1);
  EXPECT_EQ(stats.cubeFacesRendered, 0);  // no cube maps in this method
  // The map covers sphereFov around the direction back to the eye; the rim, whose reflected
  // rays leave sideways and backwards, takes the map's border: the method's admitted error.
  // Measured 21.2 dB at the default 150 degrees (cube maps: 33 dB).
  const double psnr = test::reflectivePsnr(*image, ref, "view_dependent_far_sphere", 20.0);
  EXPECT_GE(psnr, 20.0);

  RenderSettings none = viewDependent(1);
  none.curved = CurvedMethod::None;
  auto black = (*renderer)->render(scene, view, none);
  ASSERT_TRUE(black.ok());
  EXPECT_LT(test::reflectivePsnr(*black, ref, "view_dependent_far_sphere_none", 0.0), psnr - 8.0);
  EXPECT_EQ(newGlErrors(), 0u);
}

TEST_F(ViewDependentGlTest, AWiderFieldOfViewCoversMoreOfTheRim) {
  // The sphere maps' field of view trades centre resolution for rim coverage; on a sphere
  // seen whole, 60 degrees leaves most of the rim on the border texels and 150 degrees fewer.
  const Scene scene = test::farSphereScene();
  const View view = scene.cameraView(0);
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok());
  const test::Reference ref = test::renderReference(scene, view, kWidth, kHeight, 1);
  RenderSettings narrow = viewDependent(1);
  narrow.sphereProjection = SphereProjection::Perspective;
  narrow.sphereFov = 60.0f;
  RenderSettings wide = narrow;
  wide.sphereFov = 150.0f;
  auto a = (*renderer)->render(scene, view, narrow);
  auto b = (*renderer)->render(scene, view, wide);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_GT(test::reflectivePsnr(*b, ref, "view_dependent_fov150", 0.0),
            test::reflectivePsnr(*a, ref, "view_dependent_fov60", 0.0) + 1.0);
  RenderSettings invalid = viewDependent(1);
  invalid.sphereFov = 180.0f;
  auto rejected = (*renderer)->render(scene, view, invalid);
  ASSERT_FALSE(rejected.ok());
  EXPECT_NE(rejected.error().message.find("field of view"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Ball against perspective

// A 0.5 m mirror ball at the origin seen from `radii` of its radius, the view framing it with
// room to spare, in `environment`'s surroundings.
Scene ballFrom(float radii, void (*environment)(Scene&)) {
  Scene s;
  environment(s);
  const int mirror = test::addMaterial(s, glm::vec3(0.95f), 1.0f, 0.0f);
  test::addSphere(s, {0, 0, 0}, 0.5f, mirror, 64, 128);
  const glm::vec3 eye = glm::normalize(glm::vec3(0.3f, 0.4f, 2.2f)) * (0.5f * radii);
  test::addCamera(s, eye, {0, 0, 0}, 3.0f * std::asin(1.0f / radii), 0.01f);
  test::finish(s);
  return s;
}

// Every direction from the origin has its own colour: an unlit inward sphere far away whose
// vertex colours are 0.5 + 0.5 * direction, on a magenta background no direction has.
void directionColouredEnvironment(Scene& s) {
  s.background = glm::vec3(1.0f, 0.0f, 1.0f);
  const int unlit = test::addMaterial(s, glm::vec3(1.0f), 0.0f, 1.0f, true);
  test::addSphere(s, {0, 0, 0}, 60.0f, unlit, 48, 96, true);
  Mesh& sky = s.meshes.back();
  sky.colors.clear();
  for (const glm::vec3& p : sky.positions) sky.colors.emplace_back(0.5f + 0.5f * glm::normalize(p), 1.0f);
}

RenderSettings withProjection(SphereProjection projection) {
  RenderSettings s = viewDependent(1);
  s.sphereProjection = projection;
  return s;
}

TEST_F(ViewDependentGlTest, BallMapsBeatThePerspectiveOnTheWholeBallAtEveryDistance) {
  // The perspective (150 degrees) covers the normals within 37.5 degrees of the axis to the
  // eye: 37 % of the ball's disk; the rest takes its border texels. The ball projection covers
  // the whole disk. Measured at 160x120: ball 33.5 / 33.8 / 33.8 dB, perspective 21.9 / 21.3 /
  // 20.7 dB at 2.5, 4 and 10 radii.
  for (float radii : {2.5f, 4.0f, 10.0f}) {
    const Scene scene = ballFrom(radii, test::addFarEnvironment);
    const View view = scene.cameraView(0);
    auto renderer = SceneRenderer::create(scene);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    const test::Reference ref = test::renderReference(scene, view, kWidth, kHeight, 1);
    const std::string name = "view_dependent_" + std::to_string(static_cast<int>(radii * 10));
    auto ball = (*renderer)->render(scene, view, withProjection(SphereProjection::Ball));
    auto perspective =
        (*renderer)->render(scene, view, withProjection(SphereProjection::Perspective));
    ASSERT_TRUE(ball.ok() && perspective.ok());
    const double ballPsnr = test::reflectivePsnr(*ball, ref, name + "_ball", 28.0);
    const double perspectivePsnr = test::reflectivePsnr(*perspective, ref, name + "_perspective", 0.0);
    EXPECT_GE(ballPsnr, 28.0) << radii;
    EXPECT_GT(ballPsnr, perspectivePsnr + 6.0) << radii;
  }
  EXPECT_EQ(newGlErrors(), 0u);
}

// The pixels of the reflector (the reference's mask) whose colour is more than `tolerance` off
// the reference in some channel.
int pixelsOff(const Image& raster, const test::Reference& ref, float tolerance) {
  int off = 0;
  for (int y = 0; y < raster.height(); ++y)
    for (int x = 0; x < raster.width(); ++x) {
      if (!(ref.mask.at(x, y).b > 0.5f)) continue;
      const glm::vec4 d = glm::abs(raster.at(x, y) - ref.image.at(x, y));
      off += std::max({d.r, d.g, d.b}) > tolerance;
    }
  return off;
}

TEST_F(ViewDependentGlTest, NoPixelOfTheBallLooksUpOutsideItsBallMap) {
  // In an environment where every direction has its own colour, each pixel of the ball shows
  // the colour of its own mirror direction (up to the parallax of a 60 m sky seen from 0.5 m
  // off the centre, and texel filtering): none takes a border texel or what a torn triangle
  // smeared across the disk. Left: isolated silhouette pixels (under 1 %) whose bilinear
  // footprint reaches past the drawn disk into texels no direction maps to.
  for (float radii : {2.5f, 10.0f}) {
    const Scene scene = ballFrom(radii, directionColouredEnvironment);
    const View view = scene.cameraView(0);
    auto renderer = SceneRenderer::create(scene);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    const test::Reference ref = test::renderReference(scene, view, kWidth, kHeight, 1);
    auto ball = (*renderer)->render(scene, view, withProjection(SphereProjection::Ball));
    auto perspective =
        (*renderer)->render(scene, view, withProjection(SphereProjection::Perspective));
    ASSERT_TRUE(ball.ok() && perspective.ok());
    const std::string name = "view_dependent_directions_" + std::to_string(static_cast<int>(radii * 10));
    const int ballOff = pixelsOff(*ball, ref, 0.1f);
    const int perspectiveOff = pixelsOff(*perspective, ref, 0.1f);
    if (ballOff > 0) {
      test::reflectivePsnr(*ball, ref, name + "_ball", 1e9);  // writes the images
    }
    int ballPixels = 0;
    for (int y = 0; y < ref.mask.height(); ++y)
      for (int x = 0; x < ref.mask.width(); ++x) ballPixels += ref.mask.at(x, y).b > 0.5f;
    EXPECT_LT(ballOff, ballPixels / 100) << radii;
    EXPECT_GT(perspectiveOff, 100) << radii;  // the rim of the perspective map
    EXPECT_LT(ballOff * 2, perspectiveOff) << radii;
  }
  EXPECT_EQ(newGlErrors(), 0u);
}

// ---------------------------------------------------------------------------------------------
// Recursion

TEST_F(ViewDependentGlTest, EachSphereShowsTheOtherWithItsOwnReflectionAtDepthTwo) {
  // The objref rule: a sphere is hidden in its own map, but the other sphere in it gets a map
  // of its own at level 2, in which the first sphere is visible again.
  const Scene scene = test::twoSpheresScene();
  ASSERT_EQ(test::curvedReflectorCount(scene), 2);
  const View view = scene.cameraView(0);
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok());
  const test::Reference ref = test::renderReference(scene, view, kWidth, kHeight, 3);
  double previous = 0.0;
  for (int depth = 1; depth <= 3; ++depth) {
    SCOPED_TRACE(depth);
    auto image = (*renderer)->render(scene, view, viewDependent(depth));
    ASSERT_TRUE(image.ok()) << image.error().message;
    const FrameStats& stats = (*renderer)->lastStats();
    // 2 maps at level 1, each seeing the other: 2 at level 2, 2 at level 3.
    EXPECT_EQ(renderedSphereMaps(stats), 2 * depth);
    ASSERT_EQ(stats.reflectionsPerLevel.size(), static_cast<std::size_t>(depth));
    for (int count : stats.reflectionsPerLevel) EXPECT_EQ(count, 2);
    const double psnr = test::reflectivePsnr(
        *image, ref, "view_dependent_two_spheres_depth" + std::to_string(depth), 0.0);
    // Level 2 adds the other sphere's reflection where level 1 left it black; level 3 adds
    // a few pixels of the first sphere inside that (too few to move the PSNR much).
    if (depth == 2) {
      EXPECT_GT(psnr, previous + 2.0);
    } else if (depth == 3) {
      EXPECT_GE(psnr, previous - 0.01);
    }
    previous = psnr;
    // No texture beyond the levels' maps: memory as for planar reflections.
    EXPECT_EQ(stats.textureBytes, stats.predictedTextureBytes);
    EXPECT_EQ(stats.textureBytes, static_cast<std::size_t>(depth) * kWidth * kHeight *
                                      (mapColorBytesPerTexel() + mapDepthBytesPerTexel()));
  }
  EXPECT_GE(previous, 20.0);  // measured 21.2 at the default 150 degrees
  EXPECT_EQ(newGlErrors(), 0u);
}

// ---------------------------------------------------------------------------------------------
// Mixing with planar reflectors

Scene loadAsset(const char* name) {
  auto loaded = loadScene(std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/" + name + ".gltf");
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
  return loaded.ok() ? std::move(loaded).value() : Scene{};
}

TEST_F(ViewDependentGlTest, PaperScenesCloseInOnTheReferenceAndMatchTheTraditionalMethod) {
  // Scenes (c) and (d): planar mirrors and curved reflectors seeing each other. Sphere maps are
  // made in mirrored views (towards the mirrored eye) and planar reflections inside sphere maps.
  for (const char* name : {"paper_c", "paper_d"}) {
    SCOPED_TRACE(name);
    const Scene scene = loadAsset(name);
    ASSERT_FALSE(scene.objects.empty());
    const View view = scene.cameraView(0);
    const int depth = scene.defaultDepth;
    auto renderer = SceneRenderer::create(scene);
    ASSERT_TRUE(renderer.ok());
    const test::Reference ref = test::renderReference(scene, view, kWidth, kHeight, depth);
    auto traced = (*renderer)->render(scene, view, viewDependent(depth));
    ASSERT_TRUE(traced.ok()) << traced.error().message;
    const FrameStats stats = (*renderer)->lastStats();
    EXPECT_GT(renderedSphereMaps(stats), 0);

    RenderSettings none = viewDependent(depth);
    none.curved = CurvedMethod::None;
    auto black = (*renderer)->render(scene, view, none);
    ASSERT_TRUE(black.ok());
    const std::string stem = std::string("view_dependent_") + name;
    EXPECT_GT(test::reflectivePsnr(*traced, ref, stem, 0.0),
              test::reflectivePsnr(*black, ref, stem + "_none", 0.0) + 3.0);

    // The traditional method renders the same tree into a whole texture per node: the same
    // image as whole maps up to the rounding of a different order of work.
    RenderSettings whole = viewDependent(depth);
    whole.areaScaling = false;
    auto wholeMaps = (*renderer)->render(scene, view, whole);
    ASSERT_TRUE(wholeMaps.ok()) << wholeMaps.error().message;
    RenderSettings traditional = viewDependent(depth);
    traditional.method = ReflectionMethod::Traditional;
    auto pre = (*renderer)->render(scene, view, traditional);
    ASSERT_TRUE(pre.ok()) << pre.error().message;
    EXPECT_EQ(renderedSphereMaps((*renderer)->lastStats()), renderedSphereMaps(stats));
    auto c = compareImages(*pre, *wholeMaps);
    ASSERT_TRUE(c.ok());
    EXPECT_GE(c->all.psnr, 60.0);
  }
  EXPECT_EQ(newGlErrors(), 0u);
}

TEST_F(ViewDependentGlTest, AMirrorBehindTheViewerIsTracedInsideTheSphereMap) {
  // The far sphere with a planar mirror behind the camera, facing the sphere: the main view
  // cannot see the mirror, but the sphere map (looking back towards the eye) does, and the
  // mirror's reflection is traced inside it at level 2 (texel for texel in the map's grid).
  Scene scene;
  test::addFarEnvironment(scene);
  const int mirror = test::addMaterial(scene, glm::vec3(0.95f), 1.0f, 0.0f);
  test::addSphere(scene, {0, 0, 0}, 0.5f, mirror, 64, 128);
  const int glass = test::addMaterial(scene, glm::vec3(0.9f), 1.0f, 0.0f);
  test::addQuad(scene, 3.0f, 3.0f, glass, test::facing({0.0f, 0.0f, 5.0f}, {0, 0, -1}));
  test::addCamera(scene, {0.3f, 0.4f, 2.2f}, {0, 0, 0}, 0.6f, 0.01f);
  test::finish(scene);
  const View view = scene.cameraView(0);
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok());
  const test::Reference ref = test::renderReference(scene, view, kWidth, kHeight, 2);

  auto one = (*renderer)->render(scene, view, viewDependent(1));
  ASSERT_TRUE(one.ok());
  auto two = (*renderer)->render(scene, view, viewDependent(2));
  ASSERT_TRUE(two.ok()) << two.error().message;
  const FrameStats& stats = (*renderer)->lastStats();
  ASSERT_EQ(stats.nodes.size() > 1, true);
  int planarUnderCurved = 0;
  for (const NodeStats& n : stats.nodes) {
    if (n.parent < 0 || n.curved || n.status != NodeStatus::Rendered) continue;
    planarUnderCurved += stats.nodes[static_cast<std::size_t>(n.parent)].curved;
  }
  EXPECT_EQ(planarUnderCurved, 1);
  EXPECT_EQ(stats.reflectionsPerLevel, (std::vector<int>{1, 1}));
  // The mirror shows the environment behind the camera instead of R = 0 at level 1.
  EXPECT_GT(test::reflectivePsnr(*two, ref, "view_dependent_mirror_behind_depth2", 0.0),
            test::reflectivePsnr(*one, ref, "view_dependent_mirror_behind_depth1", 0.0) + 2.0);
  EXPECT_EQ(newGlErrors(), 0u);
}

TEST_F(ViewDependentGlTest, CameraInsideAMirrorSphereRendersWithoutNan) {
  // The eye inside a concave reflector (near its centre): the sphere map still has a direction.
  const Scene scene = loadAsset("stiff_inside_sphere");
  ASSERT_FALSE(scene.objects.empty());
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok());
  auto image = (*renderer)->render(scene, scene.cameraView(0), viewDependent(3));
  ASSERT_TRUE(image.ok()) << image.error().message;
  std::size_t bad = 0;
  for (std::size_t i = 0; i < image->pixelCount(); ++i) {
    const glm::vec4& p = image->data()[i];
    bad += !(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b));
  }
  EXPECT_EQ(bad, 0u);
  EXPECT_GT(renderedSphereMaps((*renderer)->lastStats()), 0);
  EXPECT_EQ(newGlErrors(), 0u);
}

}  // namespace
}  // namespace specula
