// glTF sampler filters in the rasterizer, and the rasterizer against the reference tracer:
// a 2x2 NEAREST checker stays crisp (every pixel one of its two colours) where LINEAR blurs
// it, and a minified LINEAR_MIPMAP_LINEAR floor receding to the horizon is smooth in both
// renderers and agrees between them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <string>

#include "core/metrics/metrics.h"
#include "core/reference/reference_tracer.h"
#include "core/render/scene_renderer.h"
#include "tests/support/gl_test_context.h"
#include "tests/support/gl_test_images.h"
#include "tests/support/scene_builder.h"

namespace specula {
namespace {

constexpr int kSize = 96;
// sRGB 255 and 0 decode to linear 1 and 0: the checker's two colours are exactly these.
const glm::vec3 kRed(1.0f, 0.0f, 0.0f);
const glm::vec3 kBlue(0.0f, 0.0f, 1.0f);

// An unlit quad filling the view, textured with a 2x2 red/blue checker under `filter` (for
// both magnification and minification, no mipmaps). The camera looks at it straight on from
// slightly off-centre, so that no pixel centre lies on a checker edge.
Scene checkerScene(TextureFilter filter) {
  Scene s;
  ImageData checker;
  checker.name = "checker";
  checker.width = checker.height = 2;
  checker.rgba = {255, 0, 0, 255, 0, 0, 255, 255, 0, 0, 255, 255, 255, 0, 0, 255};
  s.images = {checker};
  const int material = test::addMaterial(s, glm::vec3(1.0f), 0.0f, 1.0f, true);
  TextureRef& ref = s.materials[static_cast<std::size_t>(material)].baseColorTexture;
  ref.image = 0;
  ref.magFilter = ref.minFilter = filter;
  test::addQuad(s, 1.0f, 1.0f, material, test::facing({0, 0, 0}, {0, 0, 1}));
  test::addCamera(s, {0.013f, -0.021f, 2.0f}, {0.013f, -0.021f, 0.0f});
  test::finish(s);
  return s;
}

Image renderRaster(const Scene& scene, int width, int height) {
  auto renderer = SceneRenderer::create(scene);
  EXPECT_TRUE(renderer.ok()) << renderer.error().message;
  if (!renderer) return Image();
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.maxDepth = 0;
  auto image = (*renderer)->render(scene, scene.cameraView(0), settings);
  EXPECT_TRUE(image.ok()) << image.error().message;
  return image ? std::move(image).value() : Image();
}

Image renderReference(const Scene& scene, int width, int height) {
  auto tracer = ReferenceTracer::create(scene);
  EXPECT_TRUE(tracer.ok()) << tracer.error().message;
  if (!tracer) return Image();
  ReferenceSettings settings;
  settings.width = width;
  settings.height = height;
  settings.depth = 0;
  auto result = (*tracer)->render(scene.cameraView(0), settings);
  EXPECT_TRUE(result.ok()) << result.error().message;
  return result ? std::move(result->image) : Image();
}

float distance(const glm::vec4& a, const glm::vec3& b) {
  return glm::length(glm::vec3(a) - b);
}

// The pixel columns and rows where the checker's vertical and horizontal edges (u, v = 0.5)
// are, from where the quad's centre projects: the camera is off-centre by (0.013, -0.021).
struct Edges {
  float x, y;
};
Edges checkerEdges(int size) {
  const float pixelsPerUnit = static_cast<float>(size) / (2.0f * 2.0f * std::tan(0.4f));
  return {0.5f * static_cast<float>(size) - 0.013f * pixelsPerUnit,
          0.5f * static_cast<float>(size) - 0.021f * pixelsPerUnit};
}

class TextureFilterGl : public test::GlTest {};

TEST_F(TextureFilterGl, NearestCheckerIsCrispAndLinearIsBlurred) {
  const Edges edges = checkerEdges(kSize);
  const Image nearest = renderRaster(checkerScene(TextureFilter::Nearest), kSize, kSize);
  const Image linear = renderRaster(checkerScene(TextureFilter::Linear), kSize, kSize);
  ASSERT_EQ(nearest.width(), kSize);
  ASSERT_EQ(linear.width(), kSize);
  int checked = 0, nearEdges = 0, blurred = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const float dx = std::abs(static_cast<float>(x) + 0.5f - edges.x);
      const float dy = std::abs(static_cast<float>(y) + 0.5f - edges.y);
      if (dx < 1.5f || dy < 1.5f) continue;  // allow for where exactly the edge falls
      const glm::vec4 p = nearest.at(x, y);
      // Texel (0, 0) is red at the quad's top-left (uv 0, 0 there): red top-left and
      // bottom-right, blue elsewhere.
      const bool left = static_cast<float>(x) + 0.5f < edges.x;
      const bool top = static_cast<float>(y) + 0.5f < edges.y;
      const glm::vec3 expected = left == top ? kRed : kBlue;
      EXPECT_LT(distance(p, expected), 2e-3f) << x << "," << y << ": " << p.r << " " << p.g << " " << p.b;
      ++checked;
      // LINEAR: a pixel within 8 pixels of an edge is a visible mix of red and blue.
      if (dx < 8.0f || dy < 8.0f) {
        ++nearEdges;
        const glm::vec4 q = linear.at(x, y);
        if (distance(q, kRed) > 0.05f && distance(q, kBlue) > 0.05f) ++blurred;
      }
    }
  }
  EXPECT_GT(checked, kSize * kSize * 9 / 10);
  // Every pixel near an edge, on both sides of both edges, is blurred under LINEAR (the texel
  // centres are 28 pixels from the edges, and LINEAR ramps between them).
  EXPECT_GT(nearEdges, 2000);
  EXPECT_EQ(blurred, nearEdges);
  if (HasFailure()) {
    test::writeTestImage(nearest, "texture_filter_nearest");
    test::writeTestImage(linear, "texture_filter_linear");
  }
}

TEST_F(TextureFilterGl, NearestCheckerAgreesWithTheReferenceTracer) {
  for (TextureFilter filter : {TextureFilter::Nearest, TextureFilter::Linear}) {
    SCOPED_TRACE(filter == TextureFilter::Nearest ? "nearest" : "linear");
    const Scene scene = checkerScene(filter);
    const Image raster = renderRaster(scene, kSize, kSize);
    const Image reference = renderReference(scene, kSize, kSize);
    auto c = compareImages(raster, reference);
    ASSERT_TRUE(c.ok()) << c.error().message;
    std::printf("checker %s: raster vs reference %.1f dB\n",
                filter == TextureFilter::Nearest ? "nearest" : "linear", c->all.psnr);
    EXPECT_GE(c->all.psnr, 45.0);
    if (HasFailure()) {
      test::writeTestImage(raster, "texture_filter_checker_raster");
      test::writeTestImage(reference, "texture_filter_checker_reference");
    }
  }
}

// A floor receding to the horizon, 128 units square, its 64x64 checker (8x8-texel squares)
// repeated 64 x 64 times through KHR_texture_transform: far away many texels fall in a pixel, and the mip chain
// averages them to grey.
Scene floorScene(MipmapFilter mipmap) {
  Scene s;
  s.background = glm::vec3(0.2f, 0.3f, 0.5f);
  ImageData checker;
  checker.name = "floor checker";
  checker.width = checker.height = 64;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const std::uint8_t on = ((x / 8 + y / 8) % 2 == 0) ? 230 : 30;
      checker.rgba.insert(checker.rgba.end(), {on, on, on, 255});
    }
  s.images = {checker};
  const int material = test::addMaterial(s, glm::vec3(1.0f), 0.0f, 1.0f, true);
  TextureRef& ref = s.materials[static_cast<std::size_t>(material)].baseColorTexture;
  ref.image = 0;
  ref.minFilter = TextureFilter::Linear;
  ref.mipmap = mipmap;
  // facing() puts the quad's local x (and u) along world +Z, its y (v) along +X.
  ref.transform.scale = glm::vec2(64.0f, 64.0f);
  test::addQuad(s, 64.0f, 64.0f, material, test::facing({0, 0, -63.0f}, {0, 1, 0}));
  test::addCamera(s, {0.0f, 1.0f, 0.5f}, {0.0f, 0.0f, -6.0f});
  test::finish(s);
  return s;
}

// The spread of the red values of the far floor, from the horizon (about row 0.32 h) down to
// row 0.4 h, about 15 units away, where a pixel covers more than 32 texels (lambda > 5): small
// when minification is filtered, large when it aliases.
float farSpread(const Image& image, const Scene& scene) {
  float lo = 1e9f, hi = -1e9f;
  for (int y = 0; y < image.height() * 2 / 5; ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const glm::vec4 p = image.at(x, y);
      if (distance(p, scene.background) < 1e-3f) continue;
      lo = std::min(lo, p.r);
      hi = std::max(hi, p.r);
    }
  }
  return hi > lo ? hi - lo : 0.0f;
}

TEST_F(TextureFilterGl, MinifiedMipmappedFloorIsSmoothAndAgreesWithTheReferenceTracer) {
  const int w = 128, h = 96;
  const Scene scene = floorScene(MipmapFilter::Linear);
  const Image raster = renderRaster(scene, w, h);
  const Image reference = renderReference(scene, w, h);
  auto c = compareImages(raster, reference);
  ASSERT_TRUE(c.ok()) << c.error().message;
  std::printf("floor linear_mipmap_linear: raster vs reference %.1f dB\n", c->all.psnr);
  EXPECT_GE(c->all.psnr, 40.0);
  // Without mipmaps the far floor aliases: its checker's 30 and 230 survive as pixel values.
  EXPECT_LT(farSpread(raster, scene), 0.25f);
  EXPECT_LT(farSpread(reference, scene), 0.25f);
  const Image aliased = renderRaster(floorScene(MipmapFilter::None), w, h);
  EXPECT_GT(farSpread(aliased, scene), 0.4f);
  if (HasFailure()) {
    test::writeTestImage(raster, "texture_filter_floor_raster");
    test::writeTestImage(reference, "texture_filter_floor_reference");
  }
}

}  // namespace
}  // namespace specula
