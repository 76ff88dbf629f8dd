// Curved reflectors with cube and dual-paraboloid maps (the view-independent method)
// against the reference ray tracer on the reflective pixels: a mirror sphere far from
// everything, two mirror spheres whose interreflections converge frame by frame and then stop
// being regenerated, a planar mirror traced inside the maps, the update modes (on change,
// every frame, time-sliced), memory as counted, and the animated paper scenes free of NaN, Inf
// and GL errors.
//
// Sections: helpers · accuracy · convergence · update modes · memory · animated scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/metrics/metrics.h"
#include "core/reference/reference_tracer.h"
#include "core/render/curved/cube_reflections.h"
#include "core/render/curved/paraboloid.h"
#include "core/render/frame/render_plan.h"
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

RenderSettings cubeSettings(int depth, int envSize = 256) {
  RenderSettings s;
  s.width = kWidth;
  s.height = kHeight;
  s.maxDepth = depth;
  s.curved = CurvedMethod::ViewIndependent;
  s.envSize = envSize;
  return s;
}

RenderSettings paraboloidSettings(int depth, int envSize = 256) {
  RenderSettings s = cubeSettings(depth, envSize);
  s.envMap = EnvMap::Paraboloid;
  return s;
}

using test::Reference;
using test::reflectivePsnr;

Reference reference(const Scene& scene, const View& view, int depth) {
  return test::renderReference(scene, view, kWidth, kHeight, depth);
}

// The far sphere with a planar mirror 1.6 m behind it (facing it and the camera): the maps
// trace the mirror inside their faces (or paraboloid halves).
Scene sphereBeforeMirror() {
  Scene s;
  test::addFarEnvironment(s);
  const int mirror = test::addMaterial(s, glm::vec3(0.95f), 1.0f, 0.0f);
  test::addSphere(s, {0, 0, 0}, 0.5f, mirror, 64, 128);
  test::addQuad(s, 1.2f, 1.2f, mirror, test::facing({0.2f, 0.0f, -1.6f}, {0, 0, 1}));
  test::addCamera(s, {0.3f, 0.4f, 2.2f}, {0, 0, 0}, 0.6f, 0.01f);
  test::finish(s);
  return s;
}

class CurvedReflectionsGlTest : public test::GlTest {};

// ---------------------------------------------------------------------------------------------
// Accuracy

TEST_F(CurvedReflectionsGlTest, FarSphereReaches32dBWithCubeMaps) {
  const Scene scene = test::farSphereScene();
  ASSERT_EQ(test::curvedReflectorCount(scene), 1);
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

TEST_F(CurvedReflectionsGlTest, FarSphereReaches30dBWithParaboloidMaps) {
  const Scene scene = test::farSphereScene();
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const View view = scene.cameraView(0);
  auto image = (*renderer)->render(scene, view, paraboloidSettings(1));
  ASSERT_TRUE(image.ok()) << image.error().message;
  const FrameStats& stats = (*renderer)->lastStats();
  EXPECT_EQ(stats.curvedReflectors, 1);
  EXPECT_EQ(stats.envMap, EnvMap::Paraboloid);
  EXPECT_EQ(stats.envFacesPerMap, 2);
  EXPECT_EQ(stats.cubeFacesRendered, 2);  // two halves, not six faces
  EXPECT_EQ(stats.envMapsCompleted, 1);
  const Reference ref = reference(scene, view, 1);
  // Measured 33.9 dB (cube maps 33.2 dB at 256^2 per face).
  EXPECT_GE(reflectivePsnr(*image, ref, "curved_far_sphere_paraboloid", 30.0), 30.0);
  EXPECT_EQ(newGlErrors(), 0u);
}

// The halves as rendered (tessellation evaluation stage) against the lookup's mapping
// (paraboloid.h, the same as the fragment shader's): unlit balls in known directions must be
// in the paraboloid texture where the lookup samples those directions, on the rim from both
// halves (the border beyond the rim is rendered too).
TEST_F(CurvedReflectionsGlTest, ParaboloidHalvesHoldEachDirectionWhereTheLookupSamplesIt) {
  Scene s;
  s.ambient = glm::vec3(0.0f);
  s.background = glm::vec3(0.0f);
  const int mirror = test::addMaterial(s, glm::vec3(0.95f), 1.0f, 0.0f);
  test::addSphere(s, {0, 0, 0}, 0.5f, mirror, 32, 64);
  const glm::vec3 directions[] = {{0, 1, 0},  {0, -1, 0},        {1, 0, 0},        {0, 0, -1},
                                  {1, 0.5f, 0.3f}, {-0.4f, -0.8f, 0.2f}, {-0.3f, 0.2f, 0.9f}};
  const glm::vec3 colours[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0},
                               {0, 1, 1}, {1, 0, 1}, {1, 1, 1}};
  for (int i = 0; i < 7; ++i) {
    const int m = test::addMaterial(s, colours[i], 0.0f, 1.0f, true);
    test::addSphere(s, 10.0f * glm::normalize(directions[i]), 1.0f, m, 16, 32);
  }
  test::addCamera(s, {0, 0, 3}, {0, 0, 0});
  test::finish(s);
  auto gpu = GpuScene::create(s);
  ASSERT_TRUE(gpu.ok()) << gpu.error().message;
  (*gpu)->updateLights(s.placedLights());
  auto forward = ForwardPass::create();
  ASSERT_TRUE(forward.ok()) << forward.error().message;
  GpuTimeline timeline;
  timeline.beginFrame();
  CubeReflections maps;
  constexpr int kSize = 96;
  CubeSettings settings;
  settings.envSize = kSize;
  settings.maxDepth = 1;
  settings.map = EnvMap::Paraboloid;
  ASSERT_TRUE(maps.update(s, sceneStateHash(s), **gpu, *forward, timeline, settings).ok());
  EXPECT_EQ(maps.facesRendered(), 2);
  const ReflectionInput& in = maps.inputs()[0];
  ASSERT_EQ(in.lookup, ReflectionLookup::Paraboloid);
  ASSERT_NE(in.map, nullptr);
  ASSERT_EQ(in.map->width(), 2 * kSize);
  ASSERT_EQ(in.map->height(), kSize);
  std::vector<glm::vec4> texels(2 * kSize * kSize);
  in.map->download(0, gl::PixelType::RGBA32F, texels.data(), texels.size() * sizeof(glm::vec4));
  const auto at = [&](const glm::vec3& d) {
    const glm::vec2 st = paraboloidTexcoord(d, kSize) * glm::vec2(2 * kSize, kSize);
    const int x = std::clamp(static_cast<int>(st.x), 0, 2 * kSize - 1);
    const int y = std::clamp(static_cast<int>(st.y), 0, kSize - 1);
    return glm::vec3(texels[static_cast<std::size_t>(y * 2 * kSize + x)]);
  };
  for (int i = 0; i < 7; ++i) {
    SCOPED_TRACE(i);
    const glm::vec3 d = glm::normalize(directions[i]);
    EXPECT_LT(glm::length(at(d) - colours[i]), 1e-3f);
    if (d.y == 0.0f) {  // on the rim: also in the other half, just below it
      EXPECT_LT(glm::length(at(glm::vec3(d.x, -1e-4f, d.z)) - colours[i]), 1e-3f);
    }
    // Beside the ball (10 degrees off): background.
    const glm::vec3 side = glm::normalize(glm::cross(d, glm::vec3(0.3f, 0.4f, 0.5f)));
    EXPECT_LT(glm::length(at(glm::normalize(d + 0.18f * side))), 1e-3f);
  }
  EXPECT_EQ(newGlErrors(), 0u);
}

TEST_F(CurvedReflectionsGlTest, FarSphereParaboloidsMatchCubesAtEqualTexelBudget) {
  const Scene scene = test::farSphereScene();
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const View view = scene.cameraView(0);
  const Reference ref = reference(scene, view, 1);
  // Equal texels per map: 6 x 128^2 = 98,304 (cube) against 2 x 222^2 = 98,568 (paraboloid),
  // and 6 x 32^2 = 6,144 against 2 x 55^2 = 6,050. Measured 33.7/33.9 and 34.0/33.8 dB: the
  // environment is smooth, so resolution hardly matters here (cube 256: 33.2 dB).
  const int sizes[2][2] = {{128, 222}, {32, 55}};
  for (const auto& size : sizes) {
    auto cube = (*renderer)->render(scene, view, cubeSettings(1, size[0]));
    ASSERT_TRUE(cube.ok()) << cube.error().message;
    const double cubePsnr =
        reflectivePsnr(*cube, ref, "curved_far_sphere_cube" + std::to_string(size[0]), 0.0);
    auto para = (*renderer)->render(scene, view, paraboloidSettings(1, size[1]));
    ASSERT_TRUE(para.ok()) << para.error().message;
    const double paraPsnr =
        reflectivePsnr(*para, ref, "curved_far_sphere_paraboloid" + std::to_string(size[1]), 0.0);
    EXPECT_GT(paraPsnr, cubePsnr - 1.0) << size[0];
  }
}

TEST_F(CurvedReflectionsGlTest, PlanarMirrorIsTracedInsideParaboloidsAsInsideCubes) {
  const Scene scene = sphereBeforeMirror();
  ASSERT_EQ(test::curvedReflectorCount(scene), 1);
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const View view = scene.cameraView(0);
  const Reference ref = reference(scene, view, 2);
  auto cube = (*renderer)->render(scene, view, cubeSettings(2, 128));
  ASSERT_TRUE(cube.ok()) << cube.error().message;
  const double cubePsnr = reflectivePsnr(*cube, ref, "curved_mirror_cube", 0.0);
  auto para = (*renderer)->render(scene, view, paraboloidSettings(2, 256));
  ASSERT_TRUE(para.ok()) << para.error().message;
  const double paraPsnr = reflectivePsnr(*para, ref, "curved_mirror_paraboloid", 0.0);
  // Without the mirror inside the maps the sphere would show the environment behind it there.
  RenderSettings flat = paraboloidSettings(1, 256);
  auto shallow = (*renderer)->render(scene, view, flat);
  ASSERT_TRUE(shallow.ok());
  const double shallowPsnr = reflectivePsnr(*shallow, ref, "curved_mirror_paraboloid_depth1", 0.0);
  EXPECT_GT(paraPsnr, shallowPsnr + 1.0);
  EXPECT_GT(paraPsnr, cubePsnr - 1.5);
  // The halves' bounding-sphere culling (scissors narrowed to the mirror's image, objects
  // outside dropped) changes nothing: the same image as tracing everything everywhere.
  RenderSettings all = paraboloidSettings(2, 256);
  all.culling = false;
  auto unculled = (*renderer)->render(scene, view, all);
  ASSERT_TRUE(unculled.ok());
  auto c = compareImages(*para, *unculled);
  ASSERT_TRUE(c.ok());
  EXPECT_LE(c->all.max, 1e-3);
  EXPECT_EQ(newGlErrors(), 0u);
}

// ---------------------------------------------------------------------------------------------
// Convergence

TEST_F(CurvedReflectionsGlTest, InterreflectionsConvergeThenNoFacesAreRendered) {
  const Scene scene = test::twoSpheresScene();
  ASSERT_EQ(test::curvedReflectorCount(scene), 2);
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

TEST_F(CurvedReflectionsGlTest, ParaboloidInterreflectionsConvergeThenNothingIsRendered) {
  const Scene scene = test::twoSpheresScene();
  constexpr int kDepth = 3;
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const View view = scene.cameraView(0);
  const Reference ref = reference(scene, view, kDepth);
  std::vector<Image> images;
  double last = 0.0;
  for (int frame = 0; frame < kDepth + 2; ++frame) {
    auto image = (*renderer)->render(scene, view, paraboloidSettings(kDepth));
    ASSERT_TRUE(image.ok()) << image.error().message;
    EXPECT_EQ((*renderer)->lastStats().cubeFacesRendered, frame < kDepth ? 4 : 0) << frame;
    last = reflectivePsnr(*image, ref, "curved_two_spheres_paraboloid" + std::to_string(frame),
                          frame >= kDepth - 1 ? 24.0 : 0.0);
    images.push_back(std::move(image).value());
  }
  for (std::size_t frame = kDepth; frame < images.size(); ++frame) {
    auto c = compareImages(images[frame], images[kDepth - 1]);
    ASSERT_TRUE(c.ok());
    EXPECT_EQ(c->all.max, 0.0) << frame;
  }
  EXPECT_GE(last, 24.0);  // cube maps: 25.2 dB (parallax between the spheres dominates)
}

// ---------------------------------------------------------------------------------------------
// Update modes

TEST_F(CurvedReflectionsGlTest, TimeSlicedMapsCompleteEveryThreeFramesAndConvergeToOnChange) {
  const Scene scene = test::twoSpheresScene();
  constexpr int kDepth = 3;
  constexpr int kEnv = 64;
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const View view = scene.cameraView(0);
  // On change: the converged image after kDepth frames.
  Image onChange;
  for (int frame = 0; frame < kDepth; ++frame) {
    auto image = (*renderer)->render(scene, view, cubeSettings(kDepth, kEnv));
    ASSERT_TRUE(image.ok());
    onChange = std::move(image).value();
  }
  // Time-sliced, 2 faces per frame: 6 frames per map, the two maps one after the other, so one
  // of them completes every 3 frames; kDepth generations of 12 faces take 18 frames.
  RenderSettings sliced = cubeSettings(kDepth, kEnv);
  sliced.envUpdate = EnvUpdate::TimeSliced;
  sliced.envSlice = 2;
  auto fresh = SceneRenderer::create(scene);
  ASSERT_TRUE(fresh.ok());
  constexpr int kFrames = kDepth * 12 / 2;
  Image image;
  int faces = 0;
  for (int frame = 0; frame < kFrames + 3; ++frame) {
    SCOPED_TRACE(frame);
    auto out = (*fresh)->render(scene, view, sliced);
    ASSERT_TRUE(out.ok()) << out.error().message;
    const FrameStats& stats = (*fresh)->lastStats();
    EXPECT_LE(stats.cubeFacesRendered, 2);
    EXPECT_EQ(stats.cubeFacesRendered, frame < kFrames ? 2 : 0);
    EXPECT_EQ(stats.envMapsCompleted, frame < kFrames && frame % 3 == 2 ? 1 : 0);
    EXPECT_EQ(stats.cubeGenerations, std::min(frame + 1, kFrames) / 6);
    faces += stats.cubeFacesRendered;
    image = std::move(out).value();
  }
  EXPECT_EQ(faces, kDepth * 12);
  // Every face of a generation sees the maps complete when it began: the same renders as on
  // change, so the same converged image.
  auto c = compareImages(image, onChange);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->all.max, 0.0);

  // A change restarts the generation in progress and the count.
  Scene moved = scene;
  moved.objects.back().world[3][1] += 0.1f;
  ASSERT_TRUE((*fresh)->render(moved, view, sliced).ok());
  EXPECT_EQ((*fresh)->lastStats().cubeFacesRendered, 2);
  EXPECT_EQ((*fresh)->lastStats().cubeGenerations, 0);
}

TEST_F(CurvedReflectionsGlTest, TimeSlicedParaboloidHalvesAndEveryFrameUpdates) {
  const Scene scene = test::twoSpheresScene();
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const View view = scene.cameraView(0);
  // Paraboloid, one half per frame: each map completes every 2 frames.
  RenderSettings sliced = paraboloidSettings(2, 64);
  sliced.envUpdate = EnvUpdate::TimeSliced;
  sliced.envSlice = 1;
  for (int frame = 0; frame < 10; ++frame) {
    ASSERT_TRUE((*renderer)->render(scene, view, sliced).ok());
    const FrameStats& stats = (*renderer)->lastStats();
    EXPECT_EQ(stats.cubeFacesRendered, frame < 8 ? 1 : 0) << frame;
    EXPECT_EQ(stats.envMapsCompleted, frame < 8 && frame % 2 == 1 ? 1 : 0) << frame;
  }
  // Every frame: all 6 faces of both maps, every frame, though nothing changes.
  RenderSettings every = cubeSettings(2, 32);
  every.envUpdate = EnvUpdate::EveryFrame;
  for (int frame = 0; frame < 4; ++frame) {
    ASSERT_TRUE((*renderer)->render(scene, view, every).ok());
    EXPECT_EQ((*renderer)->lastStats().cubeFacesRendered, 12) << frame;
    EXPECT_EQ((*renderer)->lastStats().envMapsCompleted, 2) << frame;
  }
  every.envMap = EnvMap::Paraboloid;
  ASSERT_TRUE((*renderer)->render(scene, view, every).ok());
  EXPECT_EQ((*renderer)->lastStats().cubeFacesRendered, 4);
  EXPECT_EQ(newGlErrors(), 0u);
}

TEST_F(CurvedReflectionsGlTest, TooSmallParaboloidsAreAnError) {
  const Scene scene = test::farSphereScene();
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok());
  auto image = (*renderer)->render(scene, scene.cameraView(0), paraboloidSettings(1, 4));
  ASSERT_FALSE(image.ok());
  EXPECT_EQ(image.error().message, "paraboloid map size 4 is too small: use at least 8 texels");
}

// ---------------------------------------------------------------------------------------------
// Memory

TEST_F(CurvedReflectionsGlTest, CubeMemoryIsTwoMapsPerReflectorPlusTheFaceTarget) {
  const Scene scene = test::twoSpheresScene();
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
  EXPECT_NE(text.find("curved      view-independent, cube maps (on-change): 2 reflectors, 6 faces"),
            std::string::npos)
      << text;
  EXPECT_NE(formatStatsJson(stats).find("\"cubeFacesRendered\": 12"), std::string::npos);

  // Paraboloids: two 2N x N maps per reflector, the same N x N face target.
  RenderSettings para = paraboloidSettings(2, kEnv);
  ASSERT_TRUE((*renderer)->render(scene, scene.cameraView(0), para).ok());
  const FrameStats& p = (*renderer)->lastStats();
  EXPECT_EQ(p.cubeBytes, 2u * 2u * 2u * texels * 8u + texels * (8u + 4u));
  EXPECT_NE(formatStatsText(p).find("paraboloid maps (on-change): 2 reflectors, 2 faces of 64x64"),
            std::string::npos)
      << formatStatsText(p);
  const std::string json = formatStatsJson(p);
  EXPECT_NE(json.find("\"envMap\": \"paraboloid\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"cubeFacesRendered\": 4"), std::string::npos) << json;
  EXPECT_NE(json.find("\"envMapsCompleted\": 2"), std::string::npos) << json;
}

// The render plan's environment-map figures hold what the frame allocates: the maps exactly
// (envBytes), the face target and the faces' planar maps within envFaceBytes, which they reach
// when a face sees a planar mirror (stiff_scale_1mm: one planar, one curved reflector).
TEST_F(CurvedReflectionsGlTest, EnvMemoryIsTheRenderPlansMapsAndFaceBound) {
  auto loaded = loadScene(std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/stiff_scale_1mm.gltf");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene scene = std::move(loaded).value();
  for (EnvMap map : {EnvMap::Cube, EnvMap::Paraboloid}) {
    for (int depth : {1, 4, 8}) {
      SCOPED_TRACE(std::string(toString(map)) + " depth " + std::to_string(depth));
      auto renderer = SceneRenderer::create(scene);
      ASSERT_TRUE(renderer.ok());
      RenderSettings settings = cubeSettings(depth, 64);
      settings.envMap = map;
      ASSERT_TRUE((*renderer)->render(scene, scene.cameraView(0), settings).ok());
      const RenderPlan plan = planRender(scene, settings);
      const std::size_t texels = 64u * 64u;
      EXPECT_EQ(plan.envFaceBytes, texels * 12u * static_cast<std::size_t>(depth));
      EXPECT_EQ((*renderer)->lastStats().cubeBytes, plan.envBytes + plan.envFaceBytes);
    }
  }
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
      // Alternating parameterizations: paraboloid halves with planar reflectors traced in them.
      settings.envMap = t == 0.7f ? EnvMap::Paraboloid : EnvMap::Cube;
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
