// Curved reflectors with cube maps (issue 7, view-independent method) against the reference
// ray tracer on the reflective pixels: a mirror sphere far from everything, two mirror spheres
// whose interreflections converge frame by frame and then stop being regenerated, cube memory
// as counted, and the animated paper scenes free of NaN, Inf and GL errors.
//
// Sections: helpers · accuracy · convergence · memory · animated scenes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/metrics/metrics.h"
#include "core/reference/reference_tracer.h"
#include "core/render/scene_renderer.h"
#include "core/scene/gltf_loader.h"
#include "tests/support/gl_test_context.h"
#include "tests/support/gl_test_images.h"
#include "tests/support/scene_builder.h"

namespace specula {
namespace {

// ---------------------------------------------------------------------------------------------
// Helpers

constexpr int kWidth = 160;
constexpr int kHeight = 120;

RenderSettings cubeSettings(int depth, int envSize = 256) {
  RenderSettings s;
  s.width = kWidth;
  s.height = kHeight;
  s.maxDepth = depth;
  s.curved = CurvedMethod::ViewIndependent;
  s.envSize = envSize;
  return s;
}

struct Reference {
  Image image;
  Image mask;
};

Reference reference(const Scene& scene, const View& view, int depth) {
  auto tracer = ReferenceTracer::create(scene);
  EXPECT_TRUE(tracer.ok()) << tracer.error().message;
  if (!tracer.ok()) return {};
  ReferenceSettings rs;
  rs.width = kWidth;
  rs.height = kHeight;
  rs.depth = depth;
  auto out = (*tracer)->render(view, rs);
  EXPECT_TRUE(out.ok()) << out.error().message;
  if (!out.ok()) return {};
  return {out->image, out->mask.toImage()};
}

// PSNR on the reference's reflective pixels; writes both images when below `floor`.
double reflectivePsnr(const Image& raster, const Reference& ref, const std::string& name,
                      double floor) {
  auto c = compareImages(raster, ref.image, &ref.mask);
  EXPECT_TRUE(c.ok());
  if (!c.ok() || !c->masked) return 0.0;
  EXPECT_EQ(c->nonFinite, 0u) << name;
  EXPECT_GT(c->masked->pixels, 0u) << name << ": no reflective pixel";
  std::printf("[ psnr     ] %-36s %6.2f dB on %zu reflective pixels (all %.2f dB)\n", name.c_str(),
              c->masked->psnr, c->masked->pixels, c->all.psnr);
  if (c->masked->psnr < floor) {
    test::writeTestImage(raster, name + "_raster");
    test::writeTestImage(ref.image, name + "_reference");
  }
  return c->masked->psnr;
}

// An environment of smooth, distant radiance around the origin: a large inward sphere lit by
// two coloured lights, and three big coloured balls far away. Nothing is closer than ~8 m to the
// origin, so a cube map from the centre of a small reflector sees almost what its surface does.
void addFarEnvironment(Scene& s) {
  s.ambient = glm::vec3(0.05f);
  s.background = glm::vec3(0.2f, 0.3f, 0.45f);
  const int sky = test::addMaterial(s, glm::vec3(0.7f, 0.7f, 0.75f));
  const int red = test::addMaterial(s, glm::vec3(0.9f, 0.25f, 0.1f));
  const int green = test::addMaterial(s, glm::vec3(0.2f, 0.8f, 0.3f));
  const int blue = test::addMaterial(s, glm::vec3(0.2f, 0.3f, 0.9f));
  test::addSphere(s, {0, 0, 0}, 40.0f, sky, 48, 96, true);
  test::addSphere(s, {12.0f, 2.0f, -10.0f}, 5.0f, red);
  test::addSphere(s, {-14.0f, -3.0f, -6.0f}, 6.0f, green);
  test::addSphere(s, {2.0f, 9.0f, 12.0f}, 5.0f, blue);
  test::addDirectionalLight(s, {-0.3f, -1.0f, -0.4f}, 2.0f, glm::vec3(1.0f, 0.9f, 0.8f));
  test::addDirectionalLight(s, {0.6f, 0.4f, 0.5f}, 1.0f, glm::vec3(0.5f, 0.6f, 1.0f));
}

Scene farSphere() {
  Scene s;
  addFarEnvironment(s);
  const int mirror = test::addMaterial(s, glm::vec3(0.95f), 1.0f, 0.0f);
  test::addSphere(s, {0, 0, 0}, 0.5f, mirror, 64, 128);
  test::addCamera(s, {0.3f, 0.4f, 2.2f}, {0, 0, 0}, 0.6f, 0.01f);
  test::finish(s);
  return s;
}

Scene twoSpheres() {
  Scene s;
  addFarEnvironment(s);
  const int mirror = test::addMaterial(s, glm::vec3(0.95f), 1.0f, 0.0f);
  test::addSphere(s, {-0.6f, 0, 0}, 0.5f, mirror, 64, 128);
  test::addSphere(s, {0.6f, 0, 0}, 0.5f, mirror, 64, 128);
  test::addCamera(s, {0.0f, 0.5f, 2.6f}, {0, 0, 0}, 0.7f, 0.01f);
  test::finish(s);
  return s;
}

int curvedCount(const Scene& s) {
  int n = 0;
  for (const Object& o : s.objects) n += o.reflector == ReflectorClass::Curved;
  return n;
}

class CurvedReflectionsGlTest : public test::GlTest {};

// ---------------------------------------------------------------------------------------------
// Accuracy

TEST_F(CurvedReflectionsGlTest, FarSphereReaches32dBWithCubeMaps) {
  const Scene scene = farSphere();
  ASSERT_EQ(curvedCount(scene), 1);
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const View view = scene.cameraView(0);
  auto image = (*renderer)->render(scene, view, cubeSettings(1));
  ASSERT_TRUE(image.ok()) << image.error().message;
  const FrameStats& stats = (*renderer)->lastStats();
  EXPECT_EQ(stats.curvedReflectors, 1);
  EXPECT_EQ(stats.cubeFacesRendered, 6);
  const Reference ref = reference(scene, view, 1);
  EXPECT_GE(reflectivePsnr(*image, ref, "curved_far_sphere", 32.0), 32.0);

  // Without cube maps the sphere is black where it reflects: far below.
  RenderSettings none = cubeSettings(1);
  none.curved = CurvedMethod::None;
  auto black = (*renderer)->render(scene, view, none);
  ASSERT_TRUE(black.ok());
  EXPECT_EQ((*renderer)->lastStats().cubeFacesRendered, 0);
  EXPECT_LT(reflectivePsnr(*black, ref, "curved_far_sphere_none", 0.0), 20.0);
}

// ---------------------------------------------------------------------------------------------
// Convergence

TEST_F(CurvedReflectionsGlTest, InterreflectionsConvergeThenNoFacesAreRendered) {
  const Scene scene = twoSpheres();
  ASSERT_EQ(curvedCount(scene), 2);
  constexpr int kDepth = 3;
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const View view = scene.cameraView(0);
  const Reference ref = reference(scene, view, kDepth);
  std::vector<double> psnr;
  std::vector<int> faces;
  std::vector<Image> images;
  for (int frame = 0; frame < kDepth + 3; ++frame) {
    auto image = (*renderer)->render(scene, view, cubeSettings(kDepth));
    ASSERT_TRUE(image.ok()) << image.error().message;
    faces.push_back((*renderer)->lastStats().cubeFacesRendered);
    psnr.push_back(reflectivePsnr(*image, ref, "curved_two_spheres_frame" + std::to_string(frame),
                                  frame >= kDepth - 1 ? 24.0 : 0.0));
    images.push_back(std::move(image).value());
  }
  for (int frame = 0; frame < kDepth + 3; ++frame) {
    SCOPED_TRACE(frame);
    // One generation per frame until the chain of kDepth bounces is complete, then none.
    EXPECT_EQ(faces[static_cast<std::size_t>(frame)], frame < kDepth ? 12 : 0);
  }
  // The error falls frame by frame while generations are added...
  for (int frame = 1; frame < kDepth; ++frame)
    EXPECT_GT(psnr[static_cast<std::size_t>(frame)], psnr[static_cast<std::size_t>(frame) - 1] + 0.05)
        << frame;
  // ...then stops changing: the same image, frame after frame.
  for (std::size_t frame = kDepth; frame < images.size(); ++frame) {
    auto c = compareImages(images[frame], images[kDepth - 1]);
    ASSERT_TRUE(c.ok());
    EXPECT_EQ(c->all.max, 0.0) << frame;
  }
  // Measured 25.2 dB: the spheres are 0.2 radii apart, so the maps, seen from the centres, are
  // off by parallax where one sphere reflects the other (the far sphere alone reaches 33 dB).
  EXPECT_GE(psnr.back(), 24.0);

  // A change (a sphere moves) regenerates the maps again for kDepth frames.
  Scene moved = scene;
  moved.objects.back().world[3][1] += 0.1f;
  for (int frame = 0; frame < kDepth + 1; ++frame) {
    ASSERT_TRUE((*renderer)->render(moved, view, cubeSettings(kDepth)).ok());
    EXPECT_EQ((*renderer)->lastStats().cubeFacesRendered, frame < kDepth ? 12 : 0) << frame;
  }
}

// ---------------------------------------------------------------------------------------------
// Memory

TEST_F(CurvedReflectionsGlTest, CubeMemoryIsTwoMapsPerReflectorPlusTheFaceTarget) {
  const Scene scene = twoSpheres();
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok());
  constexpr int kEnv = 64;
  ASSERT_TRUE((*renderer)->render(scene, scene.cameraView(0), cubeSettings(2, kEnv)).ok());
  const FrameStats& stats = (*renderer)->lastStats();
  const std::size_t texels = kEnv * kEnv;
  // No planar reflector: no maps inside the faces.
  EXPECT_EQ(stats.cubeBytes, 2u * 2u * 6u * texels * 8u + texels * (8u + 4u));
  EXPECT_EQ(stats.envSize, kEnv);
  const std::string text = formatStatsText(stats);
  EXPECT_NE(text.find("curved      view-independent: 2 reflectors"), std::string::npos) << text;
  EXPECT_NE(formatStatsJson(stats).find("\"cubeFacesRendered\": 12"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Animated scenes

TEST_F(CurvedReflectionsGlTest, AnimatedPaperScenesHaveNoNanOrGlError) {
  for (const char* name : {"paper_a_animated", "paper_b_animated", "paper_c_animated",
                           "paper_d_animated", "stiff_inside_sphere", "stiff_close_to_curved",
                           "stiff_sphere_touching_wall"}) {
    SCOPED_TRACE(name);
    auto loaded =
        loadScene(std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/" + std::string(name) + ".gltf");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    Scene scene = std::move(loaded).value();
    auto renderer = SceneRenderer::create(scene);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    RenderSettings settings = cubeSettings(2, 32);
    settings.width = 64;
    settings.height = 48;
    for (float t : {0.0f, 0.7f, 1.9f}) {
      scene.setTime(t);
      auto image = (*renderer)->render(scene, scene.cameraView(0), settings);
      ASSERT_TRUE(image.ok()) << image.error().message;
      const Image& im = *image;
      std::size_t bad = 0;
      for (std::size_t i = 0; i < im.pixelCount(); ++i) {
        const glm::vec4& p = im.data()[i];
        bad += !(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b));
      }
      EXPECT_EQ(bad, 0u) << "t = " << t;
    }
    EXPECT_EQ(newGlErrors(), 0u);
  }
}

}  // namespace
}  // namespace specula
