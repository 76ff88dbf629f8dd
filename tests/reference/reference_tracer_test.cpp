// The reference ray tracer against answers known in closed form: diffuse shading, a planar
// mirror against the directly mirrored view, a mirror sphere's horizon, facing mirrors and
// depth, scale invariance, back-face culling and determinism; ray cones through a planar and
// a curved mirror.
#include "core/reference/reference_tracer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "core/metrics/metrics.h"
#include "tests/support/scene_builder.h"

namespace specula {
namespace {

constexpr float kPi = 3.14159265358979f;

ReferenceResult renderOrDie(const Scene& scene, const View& view, ReferenceSettings settings) {
  auto tracer = ReferenceTracer::create(scene);
  EXPECT_TRUE(tracer.ok());
  auto result = (*tracer)->render(view, settings);
  EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message);
  return std::move(*result);
}

TEST(ReferenceTracer, DiffuseQuadMatchesTheShadingFormula) {
  Scene s;
  s.ambient = glm::vec3(0.1f);
  const int grey = test::addMaterial(s, glm::vec3(0.5f, 0.25f, 1.0f));
  test::addQuad(s, 1.0f, 1.0f, grey, glm::mat4(1.0f));
  // Light at 60 degrees from the normal: cos = 0.5.
  test::addDirectionalLight(s, -glm::vec3(std::sin(kPi / 3), 0.0f, std::cos(kPi / 3)), 2.0f);
  test::addCamera(s, {0, 0, 3}, {0, 0, 0});
  test::finish(s);
  ReferenceSettings settings;
  settings.width = settings.height = 9;
  const auto r = renderOrDie(s, s.cameraView(0), settings);
  const glm::vec3 expected = glm::vec3(0.5f, 0.25f, 1.0f) * (0.1f + 2.0f * 0.5f / kPi);
  const glm::vec4 centre = r.image.at(4, 4);
  EXPECT_NEAR(centre.r, expected.r, 1e-5f);
  EXPECT_NEAR(centre.g, expected.g, 1e-5f);
  EXPECT_NEAR(centre.b, expected.b, 1e-5f);
  EXPECT_EQ(r.rays, 81u);
}

TEST(ReferenceTracer, BackgroundWhereNothingIsHitAndSingleSidedBackFacesCulled) {
  Scene s;
  s.background = glm::vec3(0.2f, 0.4f, 0.6f);
  const int m = test::addMaterial(s, glm::vec3(1.0f));
  // The quad faces away from the camera: culled, so the background shows.
  test::addQuad(s, 1.0f, 1.0f, m, test::facing({0, 0, 0}, {0, 0, -1}));
  test::addCamera(s, {0, 0, 3}, {0, 0, 0});
  test::finish(s);
  ReferenceSettings settings;
  settings.width = settings.height = 5;
  auto r = renderOrDie(s, s.cameraView(0), settings);
  EXPECT_NEAR(r.image.at(2, 2).b, 0.6f, 1e-6f);
  // Double-sided: visible, with the normal flipped towards the viewer.
  s.materials[0].doubleSided = true;
  r = renderOrDie(s, s.cameraView(0), settings);
  EXPECT_GT(r.image.at(2, 2).r, 0.05f);
  EXPECT_NE(r.image.at(2, 2).b, 0.6f);
}

// A textured wall at z = -2 facing +Z and a mirror in the plane x = 1 facing -X, seen from
// the left: every mirror pixel must equal the wall seen directly along the mirrored ray.
TEST(ReferenceTracer, PlanarMirrorEqualsTheDirectlyMirroredView) {
  Scene wallOnly;
  wallOnly.ambient = glm::vec3(1.0f);
  ImageData checker;
  checker.name = "checker";
  checker.width = checker.height = 8;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      const bool on = (x + y) % 2 == 0;
      checker.rgba.insert(checker.rgba.end(),
                          {std::uint8_t(on ? 230 : 20), std::uint8_t(x * 30), std::uint8_t(y * 30), 255});
    }
  wallOnly.images = {checker};
  const int wallMaterial = test::addMaterial(wallOnly, glm::vec3(1.0f), 0.0f, 1.0f, true);
  wallOnly.materials[static_cast<std::size_t>(wallMaterial)].baseColorTexture.image = 0;
  test::addQuad(wallOnly, 4.0f, 2.0f, wallMaterial, test::facing({0, 0, -2}, {0, 0, 1}));
  test::addCamera(wallOnly, {-0.5f, 0.2f, 3.0f}, {1.0f, 0.0f, -1.0f});

  Scene withMirror = wallOnly;
  const int mirror = test::addMaterial(withMirror, glm::vec3(1.0f), 1.0f, 0.0f);
  test::addQuad(withMirror, 3.0f, 3.0f, mirror, test::facing({1, 0, 0}, {-1, 0, 0}));
  test::finish(wallOnly);
  test::finish(withMirror);
  ASSERT_EQ(withMirror.objects.back().reflector, ReflectorClass::Planar);

  ReferenceSettings settings;
  settings.width = 64;
  settings.height = 48;
  settings.depth = 1;
  const View view = withMirror.cameraView(0);
  const auto mirrored = renderOrDie(withMirror, view, settings);
  auto direct = ReferenceTracer::create(wallOnly);
  ASSERT_TRUE(direct.ok());

  int checked = 0;
  for (int y = 0; y < settings.height; ++y) {
    for (int x = 0; x < settings.width; ++x) {
      if (!mirrored.mask.reflective(x, y)) continue;
      glm::vec3 o, d;
      primaryRay(view, settings.width, settings.height, static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, o, d);
      // Reflect the ray's line in the plane x = 1 and trace the wall alone.
      const glm::vec3 o2(2.0f - o.x, o.y, o.z), d2(-d.x, d.y, d.z);
      const glm::vec3 expected = (*direct)->trace(o2, d2, 0);
      const glm::vec4 got = mirrored.image.at(x, y);
      EXPECT_NEAR(got.r, expected.r, 1e-4f) << x << "," << y;
      EXPECT_NEAR(got.g, expected.g, 1e-4f) << x << "," << y;
      EXPECT_NEAR(got.b, expected.b, 1e-4f) << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
}

// A mirror sphere above an unlit green ground plane under a blue background, seen straight
// on: a pixel is green exactly when the analytically reflected ray goes down to the plane.
TEST(ReferenceTracer, MirrorSphereSplitsAtTheAnalyticHorizon) {
  Scene s;
  s.background = glm::vec3(0.0f, 0.0f, 1.0f);
  const int ground = test::addMaterial(s, glm::vec3(0.0f, 1.0f, 0.0f), 0.0f, 1.0f, true);
  const float h = 1.0f;  // plane y = -h
  test::addQuad(s, 1e4f, 1e4f, ground, test::facing({0, -h, 0}, {0, 1, 0}));
  const int chrome = test::addMaterial(s, glm::vec3(1.0f), 1.0f, 0.0f);
  test::addSphere(s, {0, 0, 0}, 0.5f, chrome, 96, 192);
  test::addCamera(s, {0, 0, 4}, {0, 0, 0}, 0.4f);
  test::finish(s);

  ReferenceSettings settings;
  settings.width = settings.height = 64;
  settings.depth = 1;
  const View view = s.cameraView(0);
  const auto r = renderOrDie(s, view, settings);
  int agree = 0, total = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      glm::vec3 o, d;
      primaryRay(view, 64, 64, static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, o, d);
      // Ray-sphere intersection in closed form.
      const float b = glm::dot(o, d), c = glm::dot(o, o) - 0.25f;
      const float disc = b * b - c;
      if (disc <= 0.0f) continue;
      const float t = -b - std::sqrt(disc);
      const glm::vec3 p = o + t * d;
      const glm::vec3 n = glm::normalize(p);
      // Skip pixels near the silhouette, where the tessellated sphere departs from the ideal.
      if (glm::dot(n, -d) < 0.3f) continue;
      const glm::vec3 refl = glm::reflect(d, n);
      // The reflected ray reaches the plane y = -h when it goes down; near the horizon the
      // 1e4 plane's edge and tessellation decide, so skip the ambiguous band.
      if (std::abs(refl.y) < 0.02f) continue;
      const bool expectGreen = refl.y < 0.0f && (-h - p.y) / refl.y < 1e4f;
      const glm::vec4 got = r.image.at(x, y);
      ++total;
      agree += expectGreen ? (got.g > 0.9f && got.b < 0.1f) : (got.b > 0.9f && got.g < 0.1f);
    }
  }
  EXPECT_GT(total, 500);
  EXPECT_EQ(agree, total);
}

// A 64x64 texture of 1-texel squares (sRGB 30 and 230), sampled LINEAR_MIPMAP_LINEAR by an
// unlit material: its level 1 and below are uniform grey, so a footprint of two texels or
// more (lambda >= 1) shows grey, a smaller one shows the squares.
int addFineCheckerMaterial(Scene& s) {
  ImageData checker;
  checker.name = "fine checker";
  checker.width = checker.height = 64;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const std::uint8_t v = (x + y) % 2 == 0 ? 230 : 30;
      checker.rgba.insert(checker.rgba.end(), {v, v, v, 255});
    }
  s.images.push_back(checker);
  const int material = test::addMaterial(s, glm::vec3(1.0f), 0.0f, 1.0f, true);
  TextureRef& ref = s.materials[static_cast<std::size_t>(material)].baseColorTexture;
  ref.image = static_cast<int>(s.images.size()) - 1;
  ref.mipmap = MipmapFilter::Linear;
  return material;
}

// Ray cones at a planar mirror: the reflected cone goes on growing from the footprint on the
// mirror with the same spread, so the mirror shows the mipmapped wall exactly as a camera
// mirrored in the mirror's plane sees it directly (same pixel, same footprint, same level).
TEST(ReferenceTracer, PlanarMirrorKeepsTheRayConeOfTheMirroredView) {
  Scene wallOnly;
  const int wall = addFineCheckerMaterial(wallOnly);
  test::addQuad(wallOnly, 4.0f, 2.0f, wall, test::facing({0, 0, -2}, {0, 0, 1}));
  test::addCamera(wallOnly, {-0.5f, 0.2f, 3.0f}, {1.0f, 0.0f, -1.0f});
  Scene withMirror = wallOnly;
  const int mirror = test::addMaterial(withMirror, glm::vec3(1.0f), 1.0f, 0.0f);
  test::addQuad(withMirror, 3.0f, 3.0f, mirror, test::facing({1, 0, 0}, {-1, 0, 0}));
  test::finish(wallOnly);
  test::finish(withMirror);

  ReferenceSettings settings;
  settings.width = 64;
  settings.height = 48;
  settings.depth = 1;
  const View view = withMirror.cameraView(0);
  const auto mirrored = renderOrDie(withMirror, view, settings);
  // The camera reflected in the plane x = 1: each pixel's ray is the mirrored one's.
  View reflectedView = view;
  const glm::mat4 mirrorX = glm::translate(glm::mat4(1.0f), glm::vec3(2, 0, 0)) *
                            glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1));
  reflectedView.viewMatrix = view.viewMatrix * mirrorX;
  reflectedView.eye = glm::vec3(mirrorX * glm::vec4(view.eye, 1.0f));
  settings.depth = 0;
  const auto direct = renderOrDie(wallOnly, reflectedView, settings);

  int checked = 0, grey = 0;
  for (int y = 0; y < settings.height; ++y)
    for (int x = 0; x < settings.width; ++x) {
      if (!mirrored.mask.reflective(x, y)) continue;
      const glm::vec4 got = mirrored.image.at(x, y), expected = direct.image.at(x, y);
      // Not 1e-4 as for the unfiltered wall above: the reflected ray's offset from the mirror
      // moves it a little across texels only one pixel wide.
      EXPECT_NEAR(got.r, expected.r, 2e-3f) << x << "," << y;
      ++checked;
      grey += std::abs(got.r - got.g) < 1e-6f && got.r > 0.1f && got.r < 0.5f;
    }
  EXPECT_GT(checked, 200);
  EXPECT_GT(grey, 0);  // the far wall is minified: the mip levels matter here
}

// Ray cones at a curved mirror: a convex mirror sphere turns neighbouring rays apart, so the
// wall behind the camera, whose squares the camera would resolve, shows grey in the sphere
// (the cone's spread grows by 2 |W| / r). Without mipmaps the same reflection aliases.
TEST(ReferenceTracer, CurvedMirrorWidensTheRayCone) {
  Scene s;
  s.background = glm::vec3(0.0f, 1.0f, 0.0f);
  const int wall = addFineCheckerMaterial(s);
  test::addQuad(s, 6.0f, 6.0f, wall, test::facing({0, 0, 6}, {0, 0, -1}));  // behind the camera
  const int chrome = test::addMaterial(s, glm::vec3(1.0f), 1.0f, 0.0f);
  test::addSphere(s, {0, 0, 0}, 0.5f, chrome, 96, 192);
  test::addCamera(s, {0, 0, 2}, {0, 0, 0}, 0.8f);
  test::finish(s);
  ReferenceSettings settings;
  settings.width = 64;
  settings.height = 48;
  settings.depth = 1;
  const auto spread = [&](const Scene& scene, int& wallPixels) {
    const auto r = renderOrDie(scene, scene.cameraView(0), settings);
    float lo = 1.0f, hi = 0.0f;
    wallPixels = 0;
    for (int y = 0; y < settings.height; ++y)
      for (int x = 0; x < settings.width; ++x) {
        const glm::vec4 p = r.image.at(x, y);
        if (!r.mask.reflective(x, y) || p.g > p.r + 0.5f) continue;  // the sphere, not the sky
        lo = std::min(lo, p.r);
        hi = std::max(hi, p.r);
        ++wallPixels;
      }
    return hi - lo;
  };
  int wallPixels = 0;
  EXPECT_LT(spread(s, wallPixels), 0.02f);
  EXPECT_GT(wallPixels, 100);
  Scene aliased = s;
  aliased.materials[static_cast<std::size_t>(wall)].baseColorTexture.mipmap = MipmapFilter::None;
  EXPECT_GT(spread(aliased, wallPixels), 0.3f);
}

// Two emissive, partly reflective mirrors facing each other with the camera between them:
// along the axis each bounce adds one term of a geometric series, so the k-th nested
// reflection appears exactly when depth >= k.
TEST(ReferenceTracer, FacingMirrorsAddOneReflectionPerDepth) {
  Scene s;
  s.ambient = glm::vec3(0.0f);
  const int m = test::addMaterial(s, glm::vec3(1.0f), 0.5f, 0.0f);
  s.materials[static_cast<std::size_t>(m)].emissiveFactor = glm::vec3(1.0f);
  test::addQuad(s, 50.0f, 50.0f, m, test::facing({0, 0, -1}, {0, 0, 1}));
  test::addQuad(s, 50.0f, 50.0f, m, test::facing({0, 0, 1}, {0, 0, -1}));
  // No light: radiance = E + r * A * R with A = 1, r = 0.5 and no diffuse term.
  test::addDirectionalLight(s, {0, 0, -1}, 0.0f);
  test::finish(s);
  ASSERT_EQ(s.objects[0].reflector, ReflectorClass::Planar);
  auto tracer = ReferenceTracer::create(s);
  ASSERT_TRUE(tracer.ok());
  for (int depth = 0; depth <= 10; ++depth) {
    // L_D = 1 + 0.5 + ... + 0.5^D (the diffuse part (1 - r) * A * D is zero without light).
    const float expected = (1.0f - std::pow(0.5f, static_cast<float>(depth + 1))) / 0.5f;
    const glm::vec3 l = (*tracer)->trace({0, 0, 0}, {0, 0, -1}, depth);
    EXPECT_NEAR(l.r, expected, 1e-5f) << "depth " << depth;
  }
  // The mask records how deep the path went.
  Scene withCamera = s;
  test::addCamera(withCamera, {0, 0, 0}, {0, 0, -1}, 0.2f, 1e-3f);
  test::finish(withCamera);
  ReferenceSettings settings;
  settings.width = settings.height = 3;
  settings.depth = 10;
  const auto r = renderOrDie(withCamera, withCamera.cameraView(0), settings);
  EXPECT_EQ(r.mask.pathDepth[4], 10);
  EXPECT_TRUE(r.mask.reflective(1, 1));
}

Scene scaledLayout(float scale) {
  Scene s;
  s.ambient = glm::vec3(0.05f);
  const int red = test::addMaterial(s, glm::vec3(0.8f, 0.1f, 0.1f));
  const int white = test::addMaterial(s, glm::vec3(0.9f));
  const int chrome = test::addMaterial(s, glm::vec3(0.95f), 1.0f, 0.0f);
  const glm::mat4 sc = glm::scale(glm::mat4(1.0f), glm::vec3(scale));
  test::addQuad(s, 2.0f, 2.0f, white, sc * test::facing({0, -1, 0}, {0, 1, 0}));
  test::addQuad(s, 1.0f, 1.0f, chrome, sc * test::facing({0, 0, -1.5f}, {0, 0.2f, 1}));
  test::addSphere(s, glm::vec3(0.5f, -0.5f, 0.0f) * scale, 0.4f * scale, red);
  test::addSphere(s, glm::vec3(-0.6f, -0.4f, -0.3f) * scale, 0.3f * scale, chrome);
  test::addDirectionalLight(s, {-0.3f, -1.0f, -0.4f}, 3.0f);
  test::addCamera(s, glm::vec3(0.3f, 0.4f, 3.0f) * scale, glm::vec3(0.0f), 0.8f, 0.01f * scale);
  test::finish(s);
  return s;
}

TEST(ReferenceTracer, MillimetreAndKilometreScenesGiveTheSameImage) {
  ReferenceSettings settings;
  settings.width = settings.height = 96;
  settings.depth = 4;
  const Scene unit = scaledLayout(1.0f);
  const auto base = renderOrDie(unit, unit.cameraView(0), settings);
  for (float scale : {1e-3f, 1e4f}) {
    const Scene scaled = scaledLayout(scale);
    const auto r = renderOrDie(scaled, scaled.cameraView(0), settings);
    auto c = compareImages(base.image, r.image);
    ASSERT_TRUE(c.ok());
    EXPECT_GT(c->all.psnr, 45.0) << "scale " << scale;
    for (std::size_t i = 0; i < r.image.pixelCount(); ++i)
      ASSERT_TRUE(std::isfinite(r.image.data()[i].r)) << "NaN at scale " << scale;
  }
}

TEST(ReferenceTracer, GrazingRaysGiveNoAcneOrNaN) {
  Scene s;
  s.background = glm::vec3(1.0f, 0.0f, 1.0f);
  const int chrome = test::addMaterial(s, glm::vec3(1.0f), 1.0f, 0.0f);
  test::addQuad(s, 100.0f, 100.0f, chrome, test::facing({0, 0, 0}, {0, 1, 0}));
  // Eye just above the plane: most rays graze it at under a degree.
  test::addCamera(s, {0, 0.01f, 5}, {0, 0.0f, -100}, 0.8f, 1e-4f);
  test::finish(s);
  ReferenceSettings settings;
  settings.width = settings.height = 64;
  settings.depth = 3;
  const auto r = renderOrDie(s, s.cameraView(0), settings);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const glm::vec4 p = r.image.at(x, y);
      ASSERT_TRUE(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b));
      // Every ray ends in the background, directly or through the mirror: acne would show
      // as dark pixels where a reflected ray hit its own mirror.
      EXPECT_NEAR(p.r, 1.0f, 1e-5f) << x << "," << y;
      EXPECT_NEAR(p.b, 1.0f, 1e-5f) << x << "," << y;
    }
}

TEST(ReferenceTracer, IsDeterministicWithSupersamplingAndGloss) {
  Scene s = scaledLayout(1.0f);
  s.materials[2].roughness = 0.3f;
  s.buildObjects();
  s.setTime(0.0f);
  ReferenceSettings settings;
  settings.width = settings.height = 32;
  settings.samplesPerPixel = 4;
  settings.glossSamples = 8;
  const auto a = renderOrDie(s, s.cameraView(0), settings);
  const auto b = renderOrDie(s, s.cameraView(0), settings);
  for (std::size_t i = 0; i < a.image.pixelCount(); ++i) ASSERT_EQ(a.image.data()[i], b.image.data()[i]);
}

TEST(ReferenceTracer, RejectsBadSettings) {
  Scene s = scaledLayout(1.0f);
  auto tracer = ReferenceTracer::create(s);
  ASSERT_TRUE(tracer.ok());
  ReferenceSettings settings;
  settings.width = 0;
  EXPECT_FALSE((*tracer)->render(s.cameraView(0), settings).ok());
  settings.width = 8;
  settings.depth = -1;
  EXPECT_FALSE((*tracer)->render(s.cameraView(0), settings).ok());
}

}  // namespace
}  // namespace specula
