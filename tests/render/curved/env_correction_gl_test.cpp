// Corrected environment lookups of curved reflectors ("beyond the paper"): distance
// impostors and box-projected lookups against the reference ray tracer on the reflective
// pixels, the inverse distances stored in the maps' alpha (only when correcting), alpha 1 in
// the main view, the statistics, the band where a ball touches a pedestal, a ball's image of a
// mirror wall (unfolded distances), and no NaN where rays point inwards (camera inside a mirror
// sphere), graze or start behind the stored surface.
//
// Sections: helpers · accuracy · contacts · what the maps store · robustness.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/bench/measure.h"
#include "core/metrics/metrics.h"
#include "core/render/curved/cube_reflections.h"
#include "core/render/frame/frame_stats.h"
#include "core/render/passes/forward_pass.h"
#include "core/render/passes/gpu_scene.h"
#include "core/render/passes/gpu_timeline.h"
#include "core/render/scene_renderer.h"
#include "core/scene/gltf_loader.h"
#include "tests/support/curved_scenes.h"
#include "tests/support/gl_test_context.h"
#include "tests/support/scene_builder.h"

namespace specula {
namespace {

// ---------------------------------------------------------------------------------------------
// Helpers

constexpr int kWidth = 160;
constexpr int kHeight = 120;

RenderSettings settingsFor(EnvCorrection correction, int depth, int envSize = 256) {
  RenderSettings s;
  s.width = kWidth;
  s.height = kHeight;
  s.maxDepth = depth;
  s.curved = CurvedMethod::ViewIndependent;
  s.envSize = envSize;
  s.envCorrection = correction;
  return s;
}

Scene loadAsset(const std::string& name) {
  auto loaded = loadScene(std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/" + name + ".gltf");
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
  return loaded.ok() ? std::move(loaded).value() : Scene{};
}

// The image after `frames` frames (depth generations settle the interreflections).
Image renderFrames(SceneRenderer& renderer, const Scene& scene, const View& view,
                   const RenderSettings& settings, int frames) {
  Image last;
  for (int i = 0; i < frames; ++i) {
    auto image = renderer.render(scene, view, settings);
    EXPECT_TRUE(image.ok()) << image.error().message;
    if (!image.ok()) return {};
    last = std::move(image).value();
  }
  return last;
}

std::size_t nonFinitePixels(const Image& im) {
  std::size_t bad = 0;
  for (std::size_t i = 0; i < im.pixelCount(); ++i) {
    const glm::vec4& p = im.data()[i];
    bad += !(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b) && std::isfinite(p.a));
  }
  return bad;
}

struct Psnrs {
  double off = 0.0, distance = 0.0, box = 0.0;
};

// Reflective-pixel PSNR of the three lookups on a committed scene, at its default depth.
Psnrs measure(const std::string& name, double floor) {
  const Scene scene = loadAsset(name);
  auto renderer = SceneRenderer::create(scene);
  EXPECT_TRUE(renderer.ok()) << renderer.error().message;
  if (!renderer.ok()) return {};
  const View view = scene.cameraView(0);
  const int depth = scene.defaultDepth;
  const test::Reference ref = test::renderReference(scene, view, kWidth, kHeight, depth);
  Psnrs p;
  const auto run = [&](EnvCorrection c) {
    const Image im = renderFrames(**renderer, scene, view, settingsFor(c, depth), depth + 1);
    return test::reflectivePsnr(im, ref, name + "_" + toString(c), floor);
  };
  p.off = run(EnvCorrection::Off);
  p.distance = run(EnvCorrection::Distance);
  p.box = run(EnvCorrection::Box);
  return p;
}

class EnvCorrectionGlTest : public test::GlTest {};

// ---------------------------------------------------------------------------------------------
// Accuracy

// The paper's admitted failure case: objects 1 mm from a 0.15 m mirror ball. A map from the
// ball's centre shows them displaced; marching the ray against the stored distances puts
// their reflections back against the objects.
TEST_F(EnvCorrectionGlTest, DistanceImpostorsGainOver4dBOnAnObjectCloseToABall) {
  const Psnrs p = measure("stiff_close_to_curved", 0.0);
  EXPECT_GE(p.distance, p.off + 4.0) << "off " << p.off << " dB, distance " << p.distance << " dB";
  // No proxy box in this scene: Box falls back to distance impostors.
  EXPECT_EQ(p.box, p.distance);
}

// A ball off the centre of a box-shaped room whose box is its proxy: box projection is exact
// for the walls, distance impostors nearly so; both beat the plain lookup.
TEST_F(EnvCorrectionGlTest, BoxProjectionBeatsThePlainLookupInARoom) {
  const Psnrs p = measure("stiff_ball_in_room", 0.0);
  EXPECT_GE(p.box, p.off + 4.0) << "off " << p.off << " dB, box " << p.box << " dB";
  EXPECT_GE(p.distance, p.off + 2.0) << "off " << p.off << " dB, distance " << p.distance << " dB";
}

// The stored distances are relative to the reflector's radius: the 1 mm and the 10 km
// versions of one layout store the same values and give the same corrected image.
TEST_F(EnvCorrectionGlTest, DistanceImpostorsDoNotDependOnTheScenesScale) {
  Image images[2];
  const char* names[2] = {"stiff_scale_1mm", "stiff_scale_10km"};
  for (int i = 0; i < 2; ++i) {
    const Scene scene = loadAsset(names[i]);
    auto renderer = SceneRenderer::create(scene);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    const View view = scene.cameraView(0);
    const int depth = scene.defaultDepth;
    images[i] = renderFrames(**renderer, scene, view, settingsFor(EnvCorrection::Distance, depth), depth + 1);
    const test::Reference ref = test::renderReference(scene, view, kWidth, kHeight, depth);
    const Image off = renderFrames(**renderer, scene, view, settingsFor(EnvCorrection::Off, depth), depth + 1);
    const double pOff = test::reflectivePsnr(off, ref, std::string(names[i]) + "_off", 0.0);
    const double pDistance = test::reflectivePsnr(images[i], ref, std::string(names[i]) + "_distance", 0.0);
    EXPECT_GE(pDistance, pOff + 4.0) << names[i];
  }
  auto c = compareImages(images[0], images[1]);
  ASSERT_TRUE(c.ok());
  EXPECT_GE(c->all.psnr, 60.0);  // measured 98 dB (off: 79 dB)
}

TEST_F(EnvCorrectionGlTest, StatsSayWhichLookupWasUsed) {
  const Scene scene = loadAsset("stiff_ball_in_room");
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  ASSERT_TRUE((*renderer)->render(scene, scene.cameraView(0), settingsFor(EnvCorrection::Box, 2, 32)).ok());
  const FrameStats& stats = (*renderer)->lastStats();
  EXPECT_EQ(stats.envCorrection, EnvCorrection::Box);
  EXPECT_EQ(stats.proxyBoxReflectors, 1);
  const std::string text = formatStatsText(stats);
  EXPECT_NE(text.find("lookup box: 0 distance, 1 box, 0 off"), std::string::npos) << text;
  const std::string json = formatStatsJson(stats);
  EXPECT_NE(json.find("\"envCorrection\": \"box\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"proxyBoxReflectors\": 1"), std::string::npos) << json;

  ASSERT_TRUE((*renderer)->render(scene, scene.cameraView(0), settingsFor(EnvCorrection::Off, 2, 32)).ok());
  EXPECT_NE(formatStatsText((*renderer)->lastStats()).find("lookup off: 0 distance, 0 box, 1 off\n"),
            std::string::npos);
  EXPECT_EQ((*renderer)->lastStats().proxyBoxReflectors, 0);

  // Auto: the ball has a proxy box, so it is looked up through it.
  ASSERT_TRUE((*renderer)->render(scene, scene.cameraView(0), settingsFor(EnvCorrection::Auto, 2, 32)).ok());
  EXPECT_EQ((*renderer)->lastStats().envCorrection, EnvCorrection::Auto);
  EXPECT_EQ((*renderer)->lastStats().proxyBoxReflectors, 1);
  EXPECT_NE(formatStatsText((*renderer)->lastStats()).find("lookup auto: 0 distance, 1 box, 0 off\n"),
            std::string::npos);
}

// The maps hold distances only when correcting, and the faces look other reflectors' maps up
// with the correction (and box) in force: changing either regenerates them.
TEST_F(EnvCorrectionGlTest, ChangingTheLookupOrTheProxyBoxRegeneratesTheMaps) {
  Scene scene = loadAsset("stiff_ball_in_room");
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const View view = scene.cameraView(0);
  const auto faces = [&](EnvCorrection c) {
    EXPECT_TRUE((*renderer)->render(scene, view, settingsFor(c, 1, 16)).ok());
    return (*renderer)->lastStats().cubeFacesRendered;
  };
  EXPECT_EQ(faces(EnvCorrection::Off), 6);
  EXPECT_EQ(faces(EnvCorrection::Off), 0);
  EXPECT_EQ(faces(EnvCorrection::Distance), 6);
  EXPECT_EQ(faces(EnvCorrection::Distance), 0);
  EXPECT_EQ(faces(EnvCorrection::Box), 6);
  EXPECT_EQ(faces(EnvCorrection::Box), 0);
  for (Object& o : scene.objects)
    if (o.proxyBox) o.proxyBox->max.y += 0.5f;
  EXPECT_EQ(faces(EnvCorrection::Box), 6);
  EXPECT_EQ(faces(EnvCorrection::Box), 0);
}

// ---------------------------------------------------------------------------------------------
// Contacts

// A mirror ball (r 0.5) resting on a box pedestal (half-width 0.25) whose top is white and
// whose sides are the floor's colour; unlit, so the pedestal's sides, which the map's centre
// never sees, have exactly the floor's radiance.
Scene ballOnPedestalScene() {
  Scene s;
  s.background = glm::vec3(0.2f, 0.3f, 0.45f);
  const int floor = test::addMaterial(s, glm::vec3(0.35f, 0.2f, 0.1f), 0.0f, 1.0f, true);
  const int top = test::addMaterial(s, glm::vec3(0.9f, 0.9f, 0.85f), 0.0f, 1.0f, true);
  const int mirror = test::addMaterial(s, glm::vec3(0.95f), 1.0f, 0.0f);
  const float h = 0.6f, w = 0.25f;
  test::addQuad(s, 30.0f, 30.0f, floor, test::facing({0, 0, 0}, {0, 1, 0}));
  test::addQuad(s, w, w, top, test::facing({0, h, 0}, {0, 1, 0}));
  for (const glm::vec3 n : {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0), glm::vec3(0, 0, 1), glm::vec3(0, 0, -1)})
    test::addQuad(s, w, 0.5f * h, floor, test::facing(n * w + glm::vec3(0, 0.5f * h, 0), n));
  test::addSphere(s, {0, h + 0.5f, 0}, 0.5f, mirror, 64, 128);
  test::addCamera(s, {0.4f, 1.0f, 2.4f}, {0, h + 0.4f, 0}, 0.6f, 0.01f);
  test::finish(s);
  return s;
}

// The reference's reflective pixels (the ball alone here) in the lowest 30 % of their rows: the
// part of the ball's image around its contact with the pedestal.
Image lowerBandOf(const Image& mask) {
  int first = mask.height(), last = -1;
  for (int y = 0; y < mask.height(); ++y)
    for (int x = 0; x < mask.width(); ++x)
      if (mask.at(x, y).b > 0.5f) {
        first = std::min(first, y);
        last = std::max(last, y);
      }
  Image band = mask;
  const int from = last - (last - first) * 3 / 10;
  for (int y = 0; y < mask.height(); ++y)
    for (int x = 0; x < mask.width(); ++x)
      if (y < from) band.at(x, y).b = 0.0f;
  return band;
}

// Rays from the ball's lower part pass just under the pedestal's rim as seen from the map's
// centre: the search lands on the rim's depth discontinuity. Filtered colour there blended the
// white top into the band along the texel grid (measured 17.1 dB in the band); the far layer
// alone gives the floor's colour, which the pedestal's sides that the rays reach share
// (measured 27.1 dB).
TEST_F(EnvCorrectionGlTest, TheBandWhereABallTouchesAPedestalShowsNoNearFarBlend) {
  const Scene scene = ballOnPedestalScene();
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const View view = scene.cameraView(0);
  constexpr int kSize = 96;
  constexpr double kFloor = 24.0;
  RenderSettings settings = settingsFor(EnvCorrection::Distance, 2, 128);
  settings.width = settings.height = kSize;
  const Image image = renderFrames(**renderer, scene, view, settings, 3);
  test::Reference ref = test::renderReference(scene, view, kSize, kSize, 2);
  ref.mask = lowerBandOf(ref.mask);
  const double band = test::reflectivePsnr(image, ref, "ball_on_pedestal_band", kFloor);
  EXPECT_GE(band, kFloor);
}

// A mirror ball (r 0.4) 0.2 m in front of a mirror wall (the plane z = 0) and a red and a
// yellow ball beside it; the camera looks along the wall, so that the wall's images of the
// coloured balls take a good part of the mirror ball's image. Unlit: colours compare exactly.
Scene ballBeforeMirrorWallScene() {
  Scene s;
  s.background = glm::vec3(0.25f, 0.35f, 0.5f);
  const int floor = test::addMaterial(s, glm::vec3(0.3f, 0.2f, 0.12f), 0.0f, 1.0f, true);
  const int red = test::addMaterial(s, glm::vec3(0.9f, 0.15f, 0.1f), 0.0f, 1.0f, true);
  const int yellow = test::addMaterial(s, glm::vec3(0.9f, 0.8f, 0.1f), 0.0f, 1.0f, true);
  const int mirror = test::addMaterial(s, glm::vec3(0.95f), 1.0f, 0.0f);
  test::addQuad(s, 10.0f, 10.0f, floor, test::facing({0, 0, 0}, {0, 1, 0}));
  test::addQuad(s, 2.5f, 1.5f, mirror, test::facing({0, 1.5f, 0}, {0, 0, 1}));
  test::addSphere(s, {0, 0.8f, 0.6f}, 0.4f, mirror, 48, 96);
  test::addSphere(s, {1.2f, 0.25f, 0.45f}, 0.22f, red, 24, 48);
  test::addSphere(s, {0.6f, 0.2f, 1.4f}, 0.2f, yellow, 24, 48);
  test::addCamera(s, {2.6f, 1.1f, 0.9f}, {0, 0.8f, 0.6f}, 0.45f, 0.01f);
  test::finish(s);
  return s;
}

// Seen in the wall, the scene lies behind the wall's plane (the virtual scene). When its texels
// in the ball's map stored the distance to the glass, the search put the wall's images of the
// coloured balls on the glass, displaced towards the ball (measured 27.7 dB over the ball's
// pixels). At their unfolded distances a straight ray from the ball meets them where they
// appear (measured 31.0 dB).
TEST_F(EnvCorrectionGlTest, ABallSeesAMirrorWallsImagesWhereTheyAre) {
  const Scene scene = ballBeforeMirrorWallScene();
  ASSERT_EQ(test::curvedReflectorCount(scene), 1);
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const View view = scene.cameraView(0);
  constexpr int kSize = 96;
  constexpr int kDepth = 4;
  constexpr double kFloor = 30.0;
  RenderSettings settings = settingsFor(EnvCorrection::Distance, kDepth, 128);
  settings.width = settings.height = kSize;
  const Image image = renderFrames(**renderer, scene, view, settings, kDepth + 1);
  test::Reference ref = test::renderReference(scene, view, kSize, kSize, kDepth);
  ref.mask = bench::curvedReflectorMask(ref.mask, scene);
  const double ball = test::reflectivePsnr(image, ref, "ball_before_mirror_wall", kFloor);
  EXPECT_GE(ball, kFloor);
}

// ---------------------------------------------------------------------------------------------
// What the maps store

// Alpha of every texel of face `face` of the map of scene.objects[object].
std::vector<float> faceAlpha(const CubeReflections& cubes, std::size_t object, int face) {
  const gl::CubeTexture* cube = cubes.inputs()[object].cube;
  EXPECT_NE(cube, nullptr);
  if (cube == nullptr) return {};
  std::vector<glm::vec4> texels(static_cast<std::size_t>(cube->size() * cube->size()));
  cube->downloadFace(face, gl::PixelType::RGBA32F, texels.data(), texels.size() * sizeof(glm::vec4));
  std::vector<float> alpha;
  for (const glm::vec4& t : texels) alpha.push_back(t.a);
  return alpha;
}

// A mirror ball (r 0.5: bounding radius 0.5 sqrt 3, its box's half diagonal) at the centre of
// an inward sphere of radius 10 open at the top (+Y), with the background beyond: the map's
// alpha is radius / distance = 0.0866 towards the sphere and 0 (infinitely far) towards the
// background when correcting, and 1 everywhere with Off, the paper's maps as they were.
TEST_F(EnvCorrectionGlTest, MapsStoreInverseDistancesOnlyWhenCorrecting) {
  Scene s;
  s.background = glm::vec3(0.3f, 0.5f, 0.8f);
  s.ambient = glm::vec3(0.1f);
  const int mirror = test::addMaterial(s, glm::vec3(0.9f), 1.0f, 0.0f);
  const int wall = test::addMaterial(s, glm::vec3(0.6f));
  test::addSphere(s, {0, 0, 0}, 0.5f, mirror, 32, 64);
  // A closed inward sphere, then the -Y face of the map looks at its bottom while +Y looks at
  // a hole: remove the triangles above y = 5.
  test::addSphere(s, {0, 0, 0}, 10.0f, wall, 64, 128, true);
  Mesh& sky = s.meshes.back();
  std::vector<std::uint32_t> kept;
  for (std::size_t t = 0; t + 2 < sky.indices.size(); t += 3) {
    bool high = true;
    for (std::size_t k = 0; k < 3; ++k) high = high && sky.positions[sky.indices[t + k]].y > 5.0f;
    if (!high) kept.insert(kept.end(), sky.indices.begin() + static_cast<std::ptrdiff_t>(t),
                           sky.indices.begin() + static_cast<std::ptrdiff_t>(t + 3));
  }
  sky.indices = kept;
  test::addCamera(s, {0.3f, 0.4f, 2.2f}, {0, 0, 0}, 0.6f, 0.01f);
  test::addDirectionalLight(s, {-0.3f, -1.0f, -0.4f}, 2.0f);
  test::finish(s);
  ASSERT_EQ(s.objects[0].reflector, ReflectorClass::Curved);

  auto gpu = GpuScene::create(s);
  ASSERT_TRUE(gpu.ok()) << gpu.error().message;
  auto forward = ForwardPass::create();
  ASSERT_TRUE(forward.ok()) << forward.error().message;
  GpuTimeline timeline;
  (*gpu)->updateLights(s.placedLights());
  CubeReflections cubes;
  constexpr int kEnv = 16;
  const float radius = 0.5f * std::sqrt(3.0f);
  for (EnvCorrection c : {EnvCorrection::Distance, EnvCorrection::Off}) {
    SCOPED_TRACE(toString(c));
    timeline.beginFrame();
    CubeSettings settings{kEnv, 1, true, 4096, c};
    ASSERT_TRUE(cubes.update(s, sceneStateHash(s), **gpu, *forward, timeline, settings).ok());
    const std::vector<float> side = faceAlpha(cubes, 0, 0);   // +X: the sphere at 10 m
    const std::vector<float> bottom = faceAlpha(cubes, 0, 3); // -Y: its bottom
    const std::vector<float> top = faceAlpha(cubes, 0, 2);    // +Y: the hole, the background
    ASSERT_EQ(side.size(), static_cast<std::size_t>(kEnv * kEnv));
    const std::size_t centre = static_cast<std::size_t>(kEnv / 2 * kEnv + kEnv / 2);
    if (c == EnvCorrection::Off) {
      for (const auto* face : {&side, &bottom, &top})
        for (float a : *face) ASSERT_EQ(a, 1.0f);
      continue;
    }
    // fp16 and the tessellated sphere (64 x 128 facets): within 0.5%.
    EXPECT_NEAR(side[centre], radius / 10.0f, 0.005f * radius / 10.0f);
    EXPECT_NEAR(bottom[centre], radius / 10.0f, 0.005f * radius / 10.0f);
    EXPECT_EQ(top[centre], 0.0f);
  }
  EXPECT_EQ(newGlErrors(), 0u);
}

// A mirror ball (bounding radius 0.5 sqrt 3) at the origin, a mirror wall 2 m away at z = -2
// and a diffuse wall 3 m away at z = 3 facing it. The -Z face looks at the mirror, which shows
// the ball's image: the ball's near point (0, 0, -0.5) seen from the centre mirrored, (0, 0, -4),
// 3.5 m away, where the image appears from the centre. A faint mirror (r 0.3, its own colour
// dominating) stores its glass, 2 m away.
TEST_F(EnvCorrectionGlTest, MirrorsInAMapStoreTheUnfoldedDistanceOfWhatTheyShow) {
  Scene s;
  s.background = glm::vec3(0.3f, 0.5f, 0.8f);
  s.ambient = glm::vec3(0.2f);
  const int mirror = test::addMaterial(s, glm::vec3(0.95f), 1.0f, 0.0f);
  const int wall = test::addMaterial(s, glm::vec3(0.6f));
  test::addSphere(s, {0, 0, 0}, 0.5f, mirror, 32, 64);
  test::addQuad(s, 10.0f, 10.0f, mirror, test::facing({0, 0, -2.0f}, {0, 0, 1}));
  test::addQuad(s, 10.0f, 10.0f, wall, test::facing({0, 0, 3.0f}, {0, 0, -1}));
  test::addCamera(s, {2.0f, 0.5f, 1.0f}, {0, 0, 0}, 0.6f, 0.01f);
  test::finish(s);
  ASSERT_EQ(s.objects[0].reflector, ReflectorClass::Curved);
  ASSERT_EQ(s.objects[1].reflector, ReflectorClass::Planar);

  auto gpu = GpuScene::create(s);
  ASSERT_TRUE(gpu.ok()) << gpu.error().message;
  auto forward = ForwardPass::create();
  ASSERT_TRUE(forward.ok()) << forward.error().message;
  GpuTimeline timeline;
  (*gpu)->updateLights(s.placedLights());
  constexpr int kEnv = 15;  // odd: the middle texel looks along the axis
  const float radius = 0.5f * std::sqrt(3.0f);
  const std::size_t centre = static_cast<std::size_t>(kEnv / 2 * kEnv + kEnv / 2);
  for (const float r : {1.0f, 0.3f}) {
    SCOPED_TRACE(r);
    s.objects[1].reflectivity = r;
    CubeReflections cubes;
    timeline.beginFrame();
    CubeSettings settings{kEnv, 2, true, 4096, EnvCorrection::Distance};  // the face traces the mirror
    ASSERT_TRUE(cubes.update(s, sceneStateHash(s), **gpu, *forward, timeline, settings).ok());
    const std::vector<float> front = faceAlpha(cubes, 0, 5);  // -Z: the mirror
    ASSERT_EQ(front.size(), static_cast<std::size_t>(kEnv * kEnv));
    // fp16 and the tessellated ball: within 1%.
    const float expected = radius / (r >= 0.5f ? 3.5f : 2.0f);
    EXPECT_NEAR(front[centre], expected, 0.01f * expected);
  }
  EXPECT_EQ(newGlErrors(), 0u);
}

// The main view writes alpha 1 although the cube faces wrote distances.
TEST_F(EnvCorrectionGlTest, MainViewAlphaStaysOne) {
  const Scene scene = loadAsset("stiff_close_to_curved");
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  for (EnvCorrection c : {EnvCorrection::Off, EnvCorrection::Distance, EnvCorrection::Box}) {
    const Image im = renderFrames(**renderer, scene, scene.cameraView(0), settingsFor(c, 2, 32), 2);
    std::size_t notOne = 0;
    for (std::size_t i = 0; i < im.pixelCount(); ++i) notOne += im.data()[i].a != 1.0f;
    EXPECT_EQ(notOne, 0u) << toString(c);
  }
}

// ---------------------------------------------------------------------------------------------
// Robustness

// Inside a mirror sphere every mirror ray points inwards, past the centre; the ball that
// touches a wall and the objects 1 mm from a ball give grazing and behind-the-surface starts.
TEST_F(EnvCorrectionGlTest, NoNanWithRaysInwardsGrazingOrStartingBehindTheStoredSurface) {
  for (const char* name : {"stiff_inside_sphere", "stiff_sphere_touching_wall",
                           "stiff_close_to_curved", "stiff_scale_1mm", "stiff_scale_10km"}) {
    SCOPED_TRACE(name);
    Scene scene = loadAsset(name);
    auto renderer = SceneRenderer::create(scene);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    for (EnvCorrection c : {EnvCorrection::Distance, EnvCorrection::Box}) {
      RenderSettings settings = settingsFor(c, 2, 32);
      settings.width = 64;
      settings.height = 48;
      const Image im = renderFrames(**renderer, scene, scene.cameraView(0), settings, 2);
      EXPECT_EQ(nonFinitePixels(im), 0u) << toString(c);
    }
    EXPECT_EQ(newGlErrors(), 0u);
  }
}

// The camera inside the inward mirror sphere: the mirror rays point inwards, many pass near
// the map's centre. The lookup stays finite and sees the props' reflections at least as well
// as the plain one. The sphere encloses its map's centre, so its own map shows it (with the
// previous generation's map on it): hidden there, as convex reflectors are, its reflections
// of itself were the background and the plain lookup stayed near 5 dB.
TEST_F(EnvCorrectionGlTest, InsideASphereTheDistanceLookupIsFiniteAndNoWorse) {
  const Scene scene = loadAsset("stiff_inside_sphere");
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const View view = scene.cameraView(0);
  const test::Reference ref = test::renderReference(scene, view, kWidth, kHeight, 2);
  const Image off = renderFrames(**renderer, scene, view, settingsFor(EnvCorrection::Off, 2), 3);
  const Image distance = renderFrames(**renderer, scene, view, settingsFor(EnvCorrection::Distance, 2), 3);
  EXPECT_EQ(nonFinitePixels(distance), 0u);
  const double pOff = test::reflectivePsnr(off, ref, "inside_sphere_off", 0.0);
  const double pDistance = test::reflectivePsnr(distance, ref, "inside_sphere_distance", 0.0);
  EXPECT_GE(pDistance, pOff);
  EXPECT_GT(pOff, 12.0);
}

}  // namespace
}  // namespace specula
