// Recursive planar reflections against the reference ray tracer and between methods:
// PSNR on reflective pixels at depths 1-6 and in the depth-10 corridor, the three methods and
// culling on/off giving the same image, the reflection tree (revisits, self, back faces, the
// frustum), memory as predicted, and every stiff scene free of NaN, Inf and GL errors.
// Small images (160x120 or less) keep the suite fast on a 2-core CI machine.
//
// Sections: helpers · accuracy · methods and culling · the tree · memory · the stiff suite.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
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

std::string scenePath(const std::string& name) {
  return std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/" + name + ".gltf";
}

Scene load(const std::string& name) {
  auto scene = loadScene(scenePath(name));
  EXPECT_TRUE(scene.ok()) << name << ": " << scene.error().message;
  return scene.ok() ? std::move(scene).value() : Scene();
}

// Curved reflectors carry their environment maps' own error. For a comparison of planar
// reflections alone they become plain diffuse surfaces in both renderers.
void dropCurvedReflectors(Scene& scene) {
  for (Object& o : scene.objects) {
    if (o.reflector == ReflectorClass::Curved) {
      o.reflector = ReflectorClass::None;
      o.reflectivity = 0.0f;
    }
  }
}

RenderSettings settingsFor(int depth, ReflectionMethod method = ReflectionMethod::ReflectionTracing,
                           bool culling = true, int width = kWidth, int height = kHeight) {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.maxDepth = depth;
  s.method = method;
  s.culling = culling;
  // Planar reflections alone: curved reflectors keep R = 0, as the stencil method has them.
  s.curved = CurvedMethod::None;
  return s;
}

struct Rendered {
  Image image;
  FrameStats stats;
};

class PlanarReflectionsGlTest : public test::GlTest {
 protected:
  Rendered rasterize(const Scene& scene, const View& view, const RenderSettings& settings) {
    auto renderer = SceneRenderer::create(scene);
    EXPECT_TRUE(renderer.ok()) << renderer.error().message;
    if (!renderer.ok()) return {};
    auto image = (*renderer)->render(scene, view, settings);
    EXPECT_TRUE(image.ok()) << image.error().message;
    if (!image.ok()) return {};
    return {std::move(image).value(), (*renderer)->lastStats()};
  }

  // PSNR of the rasterizer against the reference on the reflective pixels (the reference's
  // mask); writes both images when below `floor`.
  double reflectivePsnr(const Scene& scene, const View& view, int depth, const std::string& name,
                        double floor = 40.0, int width = kWidth, int height = kHeight) {
    const Rendered raster = rasterize(
        scene, view, settingsFor(depth, ReflectionMethod::ReflectionTracing, true, width, height));
    auto tracer = ReferenceTracer::create(scene);
    EXPECT_TRUE(tracer.ok()) << tracer.error().message;
    if (!tracer.ok() || raster.image.empty()) return 0.0;
    ReferenceSettings rs;
    rs.width = width;
    rs.height = height;
    rs.depth = depth;
    auto reference = (*tracer)->render(view, rs);
    EXPECT_TRUE(reference.ok()) << reference.error().message;
    if (!reference.ok()) return 0.0;
    const Image mask = reference->mask.toImage();
    auto c = compareImages(raster.image, reference->image, &mask);
    EXPECT_TRUE(c.ok());
    if (!c.ok() || !c->masked) return 0.0;
    EXPECT_EQ(c->nonFinite, 0u) << name;
    EXPECT_GT(c->masked->pixels, 0u) << name << ": no reflective pixel";
    std::printf(
        "[ psnr     ] %-40s depth %2d: %6.2f dB on %zu reflective pixels (all %.2f dB), %d "
        "reflections\n",
        name.c_str(), depth, c->masked->psnr, c->masked->pixels, c->all.psnr,
        raster.stats.reflections);
    if (c->masked->psnr < floor) {
      const std::string base = name + "_depth" + std::to_string(depth);
      test::writeTestImage(raster.image, base + "_raster");
      test::writeTestImage(reference->image, base + "_reference");
    }
    return c->masked->psnr;
  }
};

// The corridor (two facing mirrors): a view from between them straight at the first, so that
// the images A, B, A, B... recede down the middle of the screen to any depth.
View corridorAxisView(const Scene& scene) {
  std::vector<const Object*> mirrors;
  for (const Object& o : scene.objects)
    if (o.reflector == ReflectorClass::Planar) mirrors.push_back(&o);
  EXPECT_EQ(mirrors.size(), 2u);
  const Object& a = *mirrors[0];
  const Object& b = *mirrors[1];
  // Midway between the planes, above the floor, looking at mirror a along its normal with a
  // slight tilt so that the images do not sit exactly on pixel centres.
  glm::vec3 lo, hi;
  scene.worldBounds(lo, hi);
  const glm::vec3 centre = 0.5f * (lo + hi);
  const float da = glm::dot(a.planeNormal, centre) - a.planeDistance;
  const float db = glm::dot(b.planeNormal, centre) - b.planeDistance;
  const glm::vec3 onA = centre - da * a.planeNormal;
  const glm::vec3 onB = centre - db * b.planeNormal;
  const glm::vec3 eye = 0.5f * (onA + onB) + glm::vec3(0.0f, 0.1f, 0.0f);
  const glm::vec3 target = onA + glm::vec3(0.02f, 0.05f, 0.03f);
  Camera lens;
  lens.yfov = 0.9f;
  lens.znear = 0.05f;
  return lookAt(eye, target, lens);
}

// Two mirrors meeting at 60 degrees around coloured spheres, on a floor: a kaleidoscope whose
// images multiply with depth.
Scene kaleidoscope() {
  Scene s;
  s.ambient = glm::vec3(0.1f);
  s.background = glm::vec3(0.3f, 0.4f, 0.5f);
  const int floor = test::addMaterial(s, glm::vec3(0.7f, 0.6f, 0.5f));
  const int red = test::addMaterial(s, glm::vec3(0.9f, 0.2f, 0.1f));
  const int green = test::addMaterial(s, glm::vec3(0.2f, 0.8f, 0.3f));
  const int mirror = test::addMaterial(s, glm::vec3(0.9f), 1.0f, 0.0f);
  test::addQuad(s, 4.0f, 4.0f, floor, test::facing({0, 0, 0}, {0, 1, 0}));
  // Two mirror planes through the vertical line x = z = 0, their normals 30 degrees either side
  // of +z (facing the camera), each mirror extending 3 m along its plane.
  const float angle = 0.5235988f;
  const glm::vec3 n1(std::cos(angle), 0.0f, std::sin(angle));
  const glm::vec3 n2(-std::cos(angle), 0.0f, std::sin(angle));
  const glm::vec3 along1 = glm::normalize(glm::cross(n1, glm::vec3(0, 1, 0)));
  const glm::vec3 along2 = glm::normalize(glm::cross(glm::vec3(0, 1, 0), n2));
  test::addQuad(s, 1.5f, 1.0f, mirror, test::facing(1.5f * along1 + glm::vec3(0, 1, 0), n1));
  test::addQuad(s, 1.5f, 1.0f, mirror, test::facing(1.5f * along2 + glm::vec3(0, 1, 0), n2));
  test::addSphere(s, {0.0f, 0.4f, 0.9f}, 0.35f, red, 16, 32);
  test::addSphere(s, {0.35f, 0.25f, 1.6f}, 0.25f, green, 16, 32);
  test::addDirectionalLight(s, {-0.3f, -1.0f, -0.4f}, 2.0f);
  test::addCamera(s, {0.2f, 1.4f, 4.5f}, {0.0f, 0.6f, 0.0f}, 0.9f, 0.05f);
  test::finish(s);
  return s;
}

// ---------------------------------------------------------------------------------------------
// Accuracy

// Scenes with curved reflectors take part with those made diffuse. Not here: paper_b (its planar
// floor is glossy, roughness 0.2: tests/render/passes/gloss_gl_test.cpp) and stiff_depth_range (its
// checker floor 80 km away aliases: even the base shading at depth 0 differs from the reference by
// 32 dB).
TEST_F(PlanarReflectionsGlTest, PlanarOnlyScenesReach40dBAtDepthsOneToSix) {
  for (const char* name :
       {"stiff_corridor", "stiff_grazing", "stiff_camera_near_mirror", "stiff_faceted_ball",
        "stiff_bent_0p1", "stiff_degenerate_triangles", "paper_a", "paper_c", "paper_d", "default",
        "stiff_scale_1mm", "stiff_scale_10km", "stiff_sphere_touching_wall"}) {
    SCOPED_TRACE(name);
    Scene scene = load(name);
    dropCurvedReflectors(scene);
    for (int depth = 1; depth <= 6; ++depth) {
      EXPECT_GE(reflectivePsnr(scene, scene.cameraView(0), depth, name), 40.0) << "depth " << depth;
    }
  }
  Scene scene = kaleidoscope();
  for (int depth = 1; depth <= 6; ++depth) {
    EXPECT_GE(reflectivePsnr(scene, scene.cameraView(0), depth, "kaleidoscope"), 40.0) << depth;
  }
}

TEST_F(PlanarReflectionsGlTest, CorridorReaches40dBAtDepthTen) {
  Scene scene = load("stiff_corridor");
  const View view = corridorAxisView(scene);
  const double psnr = reflectivePsnr(scene, view, 10, "stiff_corridor_axis");
  EXPECT_GE(psnr, 40.0);
  // The comparison can tell the depths apart: the reference one level short differs.
  const Rendered raster = rasterize(scene, view, settingsFor(10));
  EXPECT_EQ(raster.stats.reflections, 10);
  auto tracer = ReferenceTracer::create(scene);
  ASSERT_TRUE(tracer.ok());
  ReferenceSettings rs;
  rs.width = kWidth;
  rs.height = kHeight;
  rs.depth = 1;
  auto shallow = (*tracer)->render(view, rs);
  ASSERT_TRUE(shallow.ok());
  const Image mask = shallow->mask.toImage();
  auto c = compareImages(raster.image, shallow->image, &mask);
  ASSERT_TRUE(c.ok());
  EXPECT_LT(c->masked->psnr, 35.0);
}

TEST_F(PlanarReflectionsGlTest, SmallerMapsAreScaledAndStayClose) {
  Scene scene = load("paper_d");
  dropCurvedReflectors(scene);
  RenderSettings settings = settingsFor(3);
  const Rendered full = rasterize(scene, scene.cameraView(0), settings);
  settings.mapSize = 80;  // half the screen's 160
  const Rendered half = rasterize(scene, scene.cameraView(0), settings);
  EXPECT_EQ(half.stats.mapWidth, 80);
  EXPECT_EQ(half.stats.mapHeight, 60);
  EXPECT_EQ(half.stats.textureBytes, 3u * 80u * 60u * 12u);
  auto c = compareImages(half.image, full.image);
  ASSERT_TRUE(c.ok());
  EXPECT_GT(c->all.psnr, 25.0);  // blurrier reflections, same scene
  EXPECT_LT(c->all.psnr, 60.0);  // but not the same image: the maps really are smaller
  // A map size of at least the screen's is the screen's: texel for pixel.
  settings.mapSize = 4096;
  const Rendered big = rasterize(scene, scene.cameraView(0), settings);
  EXPECT_EQ(big.stats.mapWidth, kWidth);
  EXPECT_EQ(big.stats.mapHeight, kHeight);
  auto same = compareImages(big.image, full.image);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same->all.max, 0.0);
}

// ---------------------------------------------------------------------------------------------
// Methods and culling

TEST_F(PlanarReflectionsGlTest, StencilAndTraditionalGiveTheReflectionTracingImage) {
  struct Case {
    const char* name;
    int depth;
    bool axis;
  };
  for (const Case& c : {Case{"paper_a", 2, false}, Case{"paper_d", 3, false},
                        Case{"stiff_corridor", 10, true}, Case{"stiff_faceted_ball", 2, false}}) {
    SCOPED_TRACE(c.name);
    Scene scene = load(c.name);
    const View view = c.axis ? corridorAxisView(scene) : scene.cameraView(0);
    const Rendered traced = rasterize(scene, view, settingsFor(c.depth));
    for (ReflectionMethod method : {ReflectionMethod::Stencil, ReflectionMethod::Traditional}) {
      SCOPED_TRACE(toString(method));
      const Rendered other = rasterize(scene, view, settingsFor(c.depth, method));
      EXPECT_EQ(other.stats.reflections, traced.stats.reflections);
      auto cmp = compareImages(other.image, traced.image);
      ASSERT_TRUE(cmp.ok());
      // Reflection tracing rounds R to half floats in its maps; nothing else differs.
      std::printf("[ methods  ] %-20s %-12s vs reflection tracing: %6.2f dB, max %.2g\n", c.name,
                  toString(method), cmp->all.psnr, cmp->all.max);
      EXPECT_GE(cmp->all.psnr, 60.0);
      EXPECT_LE(cmp->all.max, 4e-3);
      if (cmp->all.psnr < 60.0) {
        test::writeTestImage(other.image, std::string(c.name) + "_" + toString(method));
        test::writeTestImage(traced.image, std::string(c.name) + "_reflection_tracing");
      }
    }
  }
}

TEST_F(PlanarReflectionsGlTest, CullingOnAndOffGiveTheSameImage) {
  for (const char* name : {"paper_a", "paper_d", "stiff_corridor", "stiff_faceted_ball",
                           "stiff_reflectors_outside_view"}) {
    SCOPED_TRACE(name);
    Scene scene = load(name);
    const int depth = std::string(name) == "stiff_corridor" ? 10 : 2;
    for (ReflectionMethod method :
         {ReflectionMethod::ReflectionTracing, ReflectionMethod::Stencil}) {
      const Rendered on = rasterize(scene, scene.cameraView(0), settingsFor(depth, method, true));
      const Rendered off = rasterize(scene, scene.cameraView(0), settingsFor(depth, method, false));
      EXPECT_GE(off.stats.reflections, on.stats.reflections);
      EXPECT_GE(off.stats.texelsRendered, on.stats.texelsRendered);
      auto cmp = compareImages(on.image, off.image);
      ASSERT_TRUE(cmp.ok());
      EXPECT_LE(cmp->all.max, 1e-6) << toString(method);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The tree, as rendered

TEST_F(PlanarReflectionsGlTest, CorridorRevisitsEachMirrorToTheFullDepth) {
  Scene scene = load("stiff_corridor");
  const Rendered r = rasterize(scene, corridorAxisView(scene), settingsFor(10));
  ASSERT_EQ(r.stats.reflectionsPerLevel.size(), 10u);
  for (int count : r.stats.reflectionsPerLevel) EXPECT_EQ(count, 1);
  // Follow the chain: A, B, A, B, ... each the child of the one before.
  int node = 0;
  int previous = -1, beforePrevious = -1;
  for (int level = 1; level <= 10; ++level) {
    int next = -1;
    for (std::size_t i = 0; i < r.stats.nodes.size(); ++i) {
      const NodeStats& n = r.stats.nodes[i];
      if (n.parent == node && n.status == NodeStatus::Rendered) next = static_cast<int>(i);
    }
    ASSERT_GE(next, 0) << "level " << level;
    const int reflector = r.stats.nodes[static_cast<std::size_t>(next)].reflector;
    EXPECT_NE(reflector, previous);
    if (beforePrevious >= 0) {
      EXPECT_EQ(reflector, beforePrevious);
    }
    beforePrevious = previous;
    previous = reflector;
    node = next;
  }
  // Memory depends on the depth only: ten maps at screen size.
  EXPECT_EQ(r.stats.textureBytes, 10u * kWidth * kHeight * 12u);
  EXPECT_EQ(r.stats.textureBytes, r.stats.predictedTextureBytes);
}

TEST_F(PlanarReflectionsGlTest, MirrorSeenFromBehindReflectsNothing) {
  Scene scene = load("stiff_mirror_behind");
  for (ReflectionMethod method : {ReflectionMethod::ReflectionTracing, ReflectionMethod::Stencil,
                                  ReflectionMethod::Traditional}) {
    for (bool culling : {true, false}) {
      const Rendered r = rasterize(scene, scene.cameraView(0), settingsFor(2, method, culling));
      EXPECT_EQ(r.stats.reflections, 0) << toString(method);
      bool backFacing = false;
      for (const NodeStats& n : r.stats.nodes) backFacing |= n.reason == CullReason::BackFacing;
      EXPECT_TRUE(backFacing);
    }
  }
}

TEST_F(PlanarReflectionsGlTest, ReflectorsOutsideTheViewAreCulled) {
  Scene scene = load("stiff_reflectors_outside_view");
  const Rendered on = rasterize(scene, scene.cameraView(0), settingsFor(2));
  EXPECT_EQ(on.stats.reflections, 0);
  EXPECT_EQ(on.stats.texelsRendered, 0);
  // The image equals the scene without its reflectors (degenerate world matrices: not drawn).
  Scene without = scene;
  for (Object& o : without.objects)
    if (o.reflector != ReflectorClass::None) o.world = glm::mat4(0.0f);
  const Rendered plain = rasterize(without, without.cameraView(0), settingsFor(2));
  auto cmp = compareImages(on.image, plain.image);
  ASSERT_TRUE(cmp.ok());
  EXPECT_EQ(cmp->all.max, 0.0);
}

TEST_F(PlanarReflectionsGlTest, NoReflectorIsEverInItsOwnView) {
  for (const char* name : {"paper_a", "paper_d", "stiff_faceted_ball"}) {
    Scene scene = load(name);
    const Rendered r = rasterize(scene, scene.cameraView(0), settingsFor(3));
    int selfNodes = 0;
    for (const NodeStats& n : r.stats.nodes) {
      if (n.parent <= 0) continue;
      const NodeStats& parent = r.stats.nodes[static_cast<std::size_t>(n.parent)];
      if (n.reflector == parent.reflector) {
        EXPECT_EQ(n.reason, CullReason::Self) << name;
        ++selfNodes;
      }
    }
    EXPECT_GT(selfNodes, 0) << name;
  }
}

TEST_F(PlanarReflectionsGlTest, ConvexFacetedBallCullsEveryLevelTwoReflection) {
  Scene scene = load("stiff_faceted_ball");
  const Rendered r = rasterize(scene, scene.cameraView(0), settingsFor(2));
  EXPECT_EQ(r.stats.planarReflectors, 100);
  ASSERT_EQ(r.stats.reflectionsPerLevel.size(), 2u);
  EXPECT_GT(r.stats.reflectionsPerLevel[0], 0);
  EXPECT_EQ(r.stats.reflectionsPerLevel[1], 0);
}

// ---------------------------------------------------------------------------------------------
// Memory and the stiff suite

TEST_F(PlanarReflectionsGlTest, EveryStiffSceneRendersCleanlyWithMemoryAsPredicted) {
  for (const char* name :
       {"stiff_corridor", "stiff_corridor_axis", "stiff_kaleidoscope", "stiff_grazing",
        "stiff_camera_near_mirror", "stiff_camera_on_mirror",
        "stiff_mirror_behind", "stiff_scale_1mm", "stiff_scale_10km", "stiff_depth_range",
        "stiff_sphere_touching_wall", "stiff_inside_sphere", "stiff_close_to_curved",
        "stiff_faceted_ball", "stiff_bent_0p1", "stiff_bent_5", "stiff_degenerate_triangles",
        "stiff_reflectors_outside_view", "stiff_no_reflectors"}) {
    SCOPED_TRACE(name);
    Scene scene = load(name);
    for (ReflectionMethod method : {ReflectionMethod::ReflectionTracing, ReflectionMethod::Stencil,
                                    ReflectionMethod::Traditional}) {
      SCOPED_TRACE(toString(method));
      const Rendered r =
          rasterize(scene, scene.cameraView(0), settingsFor(-1, method, true, 96, 72));
      ASSERT_FALSE(r.image.empty());
      int bad = 0;
      for (std::size_t i = 0; i < r.image.pixelCount(); ++i) {
        const glm::vec4 p = r.image.data()[i];
        bad +=
            !(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b) && std::isfinite(p.a));
      }
      EXPECT_EQ(bad, 0);
      EXPECT_EQ(r.stats.textureBytes, r.stats.predictedTextureBytes);
      const std::size_t texels = static_cast<std::size_t>(r.stats.mapWidth) * r.stats.mapHeight;
      if (method == ReflectionMethod::ReflectionTracing) {
        // The levels the frame's tree renders into, within the render plan's bound (the
        // longest chain of mirrors that see one another, at most the depth: one mirror, one
        // level), none without planar reflectors.
        const auto maps = static_cast<std::size_t>(r.stats.mapLevels);
        EXPECT_LE(r.stats.mapLevels, r.stats.plannedLevels);
        EXPECT_LE(r.stats.mapLevels, r.stats.maxDepth);
        if (r.stats.planarReflectors == 0) {
          EXPECT_EQ(maps, 0u);
        }
        EXPECT_EQ(r.stats.textureBytes, maps * texels * 12u);
      } else if (method == ReflectionMethod::Traditional) {
        const auto n = static_cast<std::size_t>(r.stats.reflections);
        EXPECT_EQ(r.stats.textureBytes, n == 0 ? 0u : n * texels * 8u + texels * 4u);
        EXPECT_EQ(r.stats.textureBytes, r.stats.traditionalBytes);
      } else {
        EXPECT_EQ(r.stats.textureBytes, 0u);
      }
    }
  }
}

TEST_F(PlanarReflectionsGlTest, CameraOnTheMirrorPlaneDrawsNoReflection) {
  Scene scene = load("stiff_camera_on_mirror");
  const Rendered r = rasterize(scene, scene.cameraView(0), settingsFor(2));
  EXPECT_EQ(r.stats.reflections, 0);
}

TEST_F(PlanarReflectionsGlTest, MemoryFollowsTheDepthAndIsFreedAtDepthZero) {
  Scene scene = load("paper_a");
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok());
  for (int depth : {1, 4, 2, 0, 3}) {
    auto image = (*renderer)->render(scene, scene.cameraView(0), settingsFor(depth));
    ASSERT_TRUE(image.ok());
    const FrameStats& s = (*renderer)->lastStats();
    EXPECT_EQ(s.textureBytes, static_cast<std::size_t>(depth) * kWidth * kHeight * 12u) << depth;
    EXPECT_EQ(s.textureBytes, s.predictedTextureBytes);
  }
  // Switching method frees the other method's textures.
  auto image =
      (*renderer)->render(scene, scene.cameraView(0), settingsFor(2, ReflectionMethod::Stencil));
  ASSERT_TRUE(image.ok());
  EXPECT_EQ((*renderer)->lastStats().textureBytes, 0u);
}

TEST_F(PlanarReflectionsGlTest, BudgetLimitsTheReflectionsPerFrame) {
  Scene scene = load("paper_a");
  RenderSettings settings = settingsFor(3);
  settings.maxReflections = 2;
  const Rendered r = rasterize(scene, scene.cameraView(0), settings);
  EXPECT_EQ(r.stats.reflections, 2);
  bool budget = false;
  for (const NodeStats& n : r.stats.nodes) budget |= n.reason == CullReason::Budget;
  EXPECT_TRUE(budget);
}

TEST_F(PlanarReflectionsGlTest, InvalidDepthAndMapSizeAreErrors) {
  Scene scene = load("paper_a");
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok());
  auto image = (*renderer)->render(scene, scene.cameraView(0), settingsFor(65));
  ASSERT_FALSE(image.ok());
  EXPECT_NE(image.error().message.find("reflection depth 65 is invalid"), std::string::npos);
  RenderSettings settings = settingsFor(2);
  settings.mapSize = -3;
  image = (*renderer)->render(scene, scene.cameraView(0), settings);
  ASSERT_FALSE(image.ok());
  EXPECT_NE(image.error().message.find("map size"), std::string::npos);
}

}  // namespace
}  // namespace specula
