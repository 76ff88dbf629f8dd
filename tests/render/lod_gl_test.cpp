// Level of detail in reflection views (RenderSettings::lod): a dense sphere between
// two facing mirrors is drawn with fewer triangles in its reflections, its reflective pixels
// stay close to the reference ray tracer and every other pixel (the main view) stays exactly as
// it was; scene (c) keeps its PSNR within 0.5 dB of full detail, environment-map faces included.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

#include "core/render/scene_renderer.h"
#include "core/scene/mesh_lod.h"
#include "core/scene/gltf_loader.h"
#include "tests/support/curved_scenes.h"
#include "tests/support/gl_test_context.h"
#include "tests/support/scene_builder.h"

namespace specula {
namespace {

constexpr int kWidth = 160;
constexpr int kHeight = 120;

// Mirrors at z = -1.2 and z = +1.2 facing each other, a 16k-triangle diffuse sphere between
// them, the camera in front of the far mirror: the sphere recedes through the levels.
Scene sphereBetweenMirrors() {
  Scene s;
  s.background = glm::vec3(0.2f, 0.3f, 0.45f);
  s.ambient = glm::vec3(0.05f);
  const int mirror = test::addMaterial(s, glm::vec3(0.9f), 1.0f, 0.0f);
  const int orange = test::addMaterial(s, glm::vec3(0.9f, 0.45f, 0.1f));
  test::addQuad(s, 1.5f, 1.0f, mirror, test::facing({0, 0, -1.2f}, {0, 0, 1}));
  test::addQuad(s, 1.5f, 1.0f, mirror, test::facing({0, 0, 1.2f}, {0, 0, -1}));
  test::addSphere(s, {0.0f, -0.1f, 0.0f}, 0.3f, orange, 64, 128);
  test::addCamera(s, {0.45f, 0.25f, 1.0f}, {0.0f, 0.0f, -1.2f}, 0.8f, 0.01f);
  test::addDirectionalLight(s, {-0.3f, -1.0f, -0.4f}, 3.0f);
  test::finish(s);
  return s;
}

RenderSettings settings(bool lod, int depth) {
  RenderSettings s;
  s.width = kWidth;
  s.height = kHeight;
  s.maxDepth = depth;
  s.lod = lod;
  return s;
}

// Pixels that differ between a and b and lie more than a pixel away from every reflective
// pixel of the reference's mask (the main view's own pixels).
int differingOutsideReflections(const Image& a, const Image& b, const Image& mask) {
  int count = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      if (a.at(x, y) == b.at(x, y)) continue;
      bool nearReflection = false;
      for (int dy = -1; dy <= 1 && !nearReflection; ++dy)
        for (int dx = -1; dx <= 1 && !nearReflection; ++dx) {
          const int u = x + dx, v = y + dy;
          nearReflection = u >= 0 && v >= 0 && u < a.width() && v < a.height() && mask.at(u, v).b > 0.5f;
        }
      count += !nearReflection;
    }
  }
  return count;
}

class LodGlTest : public test::GlTest {};

TEST_F(LodGlTest, ReflectionsOfADenseSphereDrawFewerTriangles) {
  const Scene scene = sphereBetweenMirrors();
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const GpuScene& gpu = (*renderer)->gpuScene();
  const View view = scene.cameraView(0);
  constexpr int kDepth = 4;

  auto full = (*renderer)->render(scene, view, settings(false, kDepth));
  ASSERT_TRUE(full.ok()) << full.error().message;
  const FrameStats off = (*renderer)->lastStats();
  // Built the first time a frame asks for LOD, not at upload (tests below).
  EXPECT_FALSE(gpu.lodBuilt());
  EXPECT_EQ(off.trianglesDrawn, off.trianglesFull);
  EXPECT_EQ(off.lodReducedObjects, 0);
  ASSERT_EQ(off.reflections, kDepth);  // one chain: far mirror, near mirror, ...

  auto reduced = (*renderer)->render(scene, view, settings(true, kDepth));
  ASSERT_TRUE(reduced.ok()) << reduced.error().message;
  const FrameStats on = (*renderer)->lastStats();
  ASSERT_TRUE(gpu.lodBuilt());
  ASSERT_GE(gpu.mesh(2).levels.size(), 3u);  // the sphere has a chain; the mirror quads do not
  EXPECT_EQ(gpu.mesh(0).levels.size(), 1u);
  EXPECT_EQ(on.objectsDrawn, off.objectsDrawn);
  EXPECT_EQ(on.trianglesFull, off.trianglesFull);
  EXPECT_GT(on.lodReducedObjects, 0);
  // The sphere is most of the triangles and is simplified in every reflection.
  EXPECT_LT(on.trianglesDrawn, off.trianglesDrawn * 7 / 10);

  const test::Reference ref = test::renderReference(scene, view, kWidth, kHeight, kDepth);
  const double psnrOff = test::reflectivePsnr(*full, ref, "lod_off", 25.0);
  const double psnrOn = test::reflectivePsnr(*reduced, ref, "lod_on", 45.0);
  // Planar mirrors are exact: full detail matches the reference to ~78 dB, so no relative bound
  // applies here. LOD moves the sphere's silhouette by up to the budget and every pixel whose
  // centre changes sides is a full-contrast error: 48.8 dB measured at lodPixels 0.5 with
  // locked borders (37.8 dB before they were locked); scene (c) below holds the 0.5 dB bound.
  EXPECT_GE(psnrOff, 60.0);
  EXPECT_GE(psnrOn, 45.0) << "off " << psnrOff << " dB, on " << psnrOn << " dB";
  EXPECT_EQ(differingOutsideReflections(*full, *reduced, ref.mask), 0);
  // The counts in --stats and --stats-json.
  const long long saved = on.trianglesFull - on.trianglesDrawn;
  EXPECT_NE(formatStatsText(on).find("triangles   " + std::to_string(on.trianglesDrawn) +
                                     " drawn, " + std::to_string(on.objectsDrawn) +
                                     " objects; lod on: " + std::to_string(saved) +
                                     " triangles saved"),
            std::string::npos)
      << formatStatsText(on);
  const nlohmann::json json = nlohmann::json::parse(formatStatsJson(on));
  EXPECT_EQ(json["trianglesSavedByLod"].get<long long>(), saved);
  EXPECT_EQ(json["lodReducedObjects"].get<long long>(), on.lodReducedObjects);
  // Not a no-op: the reflections did change somewhere.
  EXPECT_GT(differingOutsideReflections(*full, *reduced, Image(kWidth, kHeight)), 0);
  EXPECT_EQ(newGlErrors(), 0u);
}

TEST_F(LodGlTest, PaperSceneCKeepsItsPsnrWithFewerTriangles) {
  // Scene (c): a 1520-triangle mirror sphere and a 1920-triangle mirror torus seen in two planar
  // mirrors and in each other's environment maps (whose faces are reflection views too).
  auto loaded = loadScene(std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/paper_c.gltf");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& scene = *loaded;
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const View view = scene.cameraView(0);
  constexpr int kDepth = 2;
  RenderSettings s = settings(false, kDepth);
  s.curved = CurvedMethod::ViewIndependent;
  s.envSize = 64;
  auto full = (*renderer)->render(scene, view, s);
  ASSERT_TRUE(full.ok()) << full.error().message;
  const FrameStats off = (*renderer)->lastStats();
  EXPECT_EQ(off.trianglesDrawn, off.trianglesFull);
  s.lod = true;
  auto reduced = (*renderer)->render(scene, view, s);
  ASSERT_TRUE(reduced.ok()) << reduced.error().message;
  const FrameStats on = (*renderer)->lastStats();
  ASSERT_EQ(on.cubeFacesRendered, 12);  // the settings changed: both maps regenerated
  EXPECT_GT(on.lodReducedObjects, 0);
  EXPECT_LT(on.trianglesDrawn, off.trianglesDrawn * 9 / 10);

  const test::Reference ref = test::renderReference(scene, view, kWidth, kHeight, kDepth);
  const double psnrOff = test::reflectivePsnr(*full, ref, "lod_paper_c_off", 15.0);
  const double psnrOn = test::reflectivePsnr(*reduced, ref, "lod_paper_c_on", 15.0);
  EXPECT_GE(psnrOn, psnrOff - 0.5) << "off " << psnrOff << " dB, on " << psnrOn << " dB";
  EXPECT_EQ(differingOutsideReflections(*full, *reduced, ref.mask), 0);
  EXPECT_EQ(newGlErrors(), 0u);
}

// LOD chains cost most of a dense mesh's upload: a renderer that never draws with LOD never
// builds one; the first frame with LOD builds them all, once, and draws as before.
TEST_F(LodGlTest, ChainsAreBuiltTheFirstTimeLodIsUsed) {
  const Scene scene = sphereBetweenMirrors();
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const GpuScene& gpu = (*renderer)->gpuScene();
  EXPECT_FALSE(gpu.lodBuilt());
  EXPECT_EQ(gpu.lodLevelCount(), 0u);
  for (std::size_t m = 0; m < gpu.meshCount(); ++m)
    EXPECT_EQ(gpu.mesh(static_cast<int>(m)).levels.size(), 1u);
  const View view = scene.cameraView(0);
  for (int frame = 0; frame < 2; ++frame)
    ASSERT_TRUE((*renderer)->render(scene, view, settings(false, 4)).ok());
  EXPECT_FALSE(gpu.lodBuilt());
  EXPECT_EQ(gpu.lodLevelCount(), 0u);

  auto first = (*renderer)->render(scene, view, settings(true, 4));
  ASSERT_TRUE(first.ok()) << first.error().message;
  EXPECT_TRUE(gpu.lodBuilt());
  const std::size_t levels = gpu.lodLevelCount();
  // The sphere's chain, exactly what buildLodChain makes of it; the quads have none.
  const Mesh& sphere = scene.meshes[2];
  EXPECT_EQ(levels, buildLodChain(sphere.positions, sphere.indices).levels.size() - 1);
  EXPECT_GE(levels, 2u);
  EXPECT_GT((*renderer)->lastStats().lodReducedObjects, 0);
  // Built once: a later frame, with LOD or without, neither rebuilds nor drops the chains, and
  // draws the same image.
  auto second = (*renderer)->render(scene, view, settings(true, 4));
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(gpu.lodLevelCount(), levels);
  int differing = 0;
  for (std::size_t i = 0; i < first->pixelCount(); ++i)
    differing += first->data()[i] != second->data()[i];
  EXPECT_EQ(differing, 0);
  ASSERT_TRUE((*renderer)->render(scene, view, settings(false, 4)).ok());
  EXPECT_EQ(gpu.lodLevelCount(), levels);
  EXPECT_EQ((*renderer)->lastStats().lodReducedObjects, 0);
  EXPECT_EQ(newGlErrors(), 0u);
}

}  // namespace
}  // namespace specula
