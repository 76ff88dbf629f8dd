// Traced curved reflections (CurvedMethod::Traced): hand-made cases whose pixels are known
// (misses give the background, a unit quad behind the eye, face culling, depth semantics), the
// statistics and the plan (nothing built where no curved reflector reflects), a moving object
// (refit top level), and the accuracy floors against the reference tracer on the committed
// scenes at depths 1 to 4.
//
// Sections: helpers · hand-made cases · statistics and plan · accuracy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>

#include "core/bench/measure.h"
#include "core/metrics/metrics.h"
#include "core/gl/program.h"
#include "core/reference/reference_tracer.h"
#include "core/render/curved/paraboloid.h"
#include "core/render/curved/traced_reflections.h"
#include "core/render/frame/render_plan.h"
#include "core/render/passes/forward_pass.h"
#include "core/render/passes/render_shaders.h"
#include "core/render/scene_renderer.h"
#include "tests/support/curved_scenes.h"
#include "tests/support/gl_test_context.h"
#include "tests/support/gl_test_images.h"
#include "tests/support/scene_builder.h"

namespace specula {
namespace {

// ---------------------------------------------------------------------------------------------
// Helpers

class TracedGlTest : public test::GlTest {};

RenderSettings tracedSettings(int width, int height, int depth) {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.maxDepth = depth;
  s.curved = CurvedMethod::Traced;
  return s;
}

Image renderOnce(const Scene& scene, const View& view, const RenderSettings& settings,
                 FrameStats* stats = nullptr) {
  auto renderer = SceneRenderer::create(scene);
  EXPECT_TRUE(renderer.ok()) << renderer.error().message;
  if (!renderer.ok()) return {};
  auto image = (*renderer)->render(scene, view, settings);
  EXPECT_TRUE(image.ok()) << image.error().message;
  if (!image.ok()) return {};
  if (stats != nullptr) *stats = (*renderer)->lastStats();
  return std::move(image).value();
}

glm::vec3 centrePixel(const Image& image) {
  return glm::vec3(image.at(image.width() / 2, image.height() / 2));
}

// A mirror ball (metallic 1: r = 1, base colour `tint`) of radius 0.5 at the origin, seen from
// +Z at 3 m, with nothing else unless the caller adds it: background (0.2, 0.3, 0.4).
Scene lonelyBall(glm::vec3 tint) {
  Scene s;
  s.background = glm::vec3(0.2f, 0.3f, 0.4f);
  s.ambient = glm::vec3(0.0f);
  const int mirror = test::addMaterial(s, tint, 1.0f, 0.0f);
  test::addSphere(s, {0, 0, 0}, 0.5f, mirror, 32, 64);
  test::addCamera(s, {0, 0, 3}, {0, 0, 0}, 0.5f);
  return s;
}

// An unlit quad of colour `colour`, 20 m square, at z = 6 facing `towards` (+Z or -Z): behind
// the camera, where the ball's centre pixel reflects straight back.
void addBackdrop(Scene& s, glm::vec3 colour, bool facingBall, bool doubleSided = false) {
  const int m = test::addMaterial(s, colour);
  s.materials[static_cast<std::size_t>(m)].unlit = true;
  s.materials[static_cast<std::size_t>(m)].doubleSided = doubleSided;
  test::addQuad(s, 10.0f, 10.0f, m,
                test::facing({0, 0, 6}, facingBall ? glm::vec3(0, 0, -1) : glm::vec3(0, 0, 1)));
}

void expectNear(glm::vec3 actual, glm::vec3 expected, float tolerance, const char* what) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], tolerance) << what << " channel " << c;
}

// ---------------------------------------------------------------------------------------------
// Hand-made cases

// Every mirror ray of a lonely ball leaves the scene: R = the background, so each ball pixel is
// base colour * background exactly (r = 1: no diffuse term).
TEST_F(TracedGlTest, RaysThatHitNothingSeeTheBackground) {
  Scene s = lonelyBall(glm::vec3(0.8f, 0.6f, 0.4f));
  test::finish(s);
  const Image image = renderOnce(s, s.cameraView(0), tracedSettings(64, 64, 2));
  expectNear(centrePixel(image), glm::vec3(0.8f, 0.6f, 0.4f) * s.background, 2e-3f, "ball centre");
}

// The centre pixel's mirror ray goes straight back to a quad behind the eye: its colour, times
// the ball's; a single-sided quad facing away is culled (the ray passes: background), a
// double-sided one is seen from behind.
TEST_F(TracedGlTest, FacesAreCulledAsTheRasterizerCullsThem) {
  const glm::vec3 red(0.9f, 0.1f, 0.1f), tint(0.5f, 0.75f, 1.0f);
  struct Case {
    bool facingBall, doubleSided;
    glm::vec3 expected;
  };
  const Case cases[] = {{true, false, tint * red}, {false, false, tint * glm::vec3(0.2f, 0.3f, 0.4f)},
                        {false, true, tint * red}};
  for (const Case& c : cases) {
    Scene s = lonelyBall(tint);
    addBackdrop(s, red, c.facingBall, c.doubleSided);
    test::finish(s);
    const Image image = renderOnce(s, s.cameraView(0), tracedSettings(64, 64, 2));
    expectNear(centrePixel(image), c.expected, 2e-3f,
               c.facingBall ? "front face" : c.doubleSided ? "double-sided back" : "culled back");
  }
}

// A mesh with no triangles between the ball and the backdrop is never hit: its tree is empty
// and its root a leaf of one degenerate triangle (traced_reflections.cpp placeMeshTrees).
TEST_F(TracedGlTest, AMeshWithoutTrianglesIsNeverHit) {
  const glm::vec3 red(0.9f, 0.1f, 0.1f), tint(0.5f, 0.75f, 1.0f);
  Scene s = lonelyBall(tint);
  addBackdrop(s, red, /*facingBall=*/true);
  const int blue = test::addMaterial(s, glm::vec3(0.1f, 0.1f, 0.9f));
  s.materials[static_cast<std::size_t>(blue)].unlit = true;
  test::addQuad(s, 5.0f, 5.0f, blue, test::facing({0, 0, 4.5f}, glm::vec3(0, 0, -1)));
  s.meshes.back().indices.clear();
  test::finish(s);
  FrameStats stats;
  const Image image = renderOnce(s, s.cameraView(0), tracedSettings(64, 64, 2), &stats);
  expectNear(centrePixel(image), tint * red, 2e-3f, "through the empty mesh");
  EXPECT_GT(stats.tracedRays, 0u);
}

// In front of the backdrop, in its own mesh, 200 slivers (triangles a thousandth of a metre
// thin) from one side of the square to the other at random angles: their boxes cover every
// ray's way, so a ray walks down through many of them, leaving far subtrees pending (more than
// the entries held in variables, trace.glsl TRACE_HELD) and hitting nothing there; the backdrop's
// subtree, pushed first, must still be walked. The image is the plain backdrop's but for the
// few pixels whose rays meet a sliver (the same unlit red).
TEST_F(TracedGlTest, RaysThatPassManyEmptyBoxesStillFindTheBackdrop) {
  const glm::vec3 red(0.9f, 0.1f, 0.1f), tint(0.5f, 0.75f, 1.0f);
  Image images[2];
  for (int slivers = 0; slivers < 2; ++slivers) {
    Scene s = lonelyBall(tint);
    addBackdrop(s, red, /*facingBall=*/true);
    if (slivers == 1) {
      Mesh& m = s.meshes.back();  // the quad at z = 6 (local z = 0), 10 m half-size
      std::uint32_t seed = 12345u;
      auto random = [&seed] {
        seed = seed * 1664525u + 1013904223u;
        return static_cast<float>(seed >> 8) / 16777216.0f;
      };
      for (int k = 0; k < 200; ++k) {
        const float angle = 3.14159265f * random(), z = 0.5f + 0.5f * random();
        const glm::vec3 dir(std::cos(angle), std::sin(angle), 0.0f), side(-dir.y, dir.x, 0.0f);
        const glm::vec3 centre(4.0f * random() - 2.0f, 4.0f * random() - 2.0f, z);
        const auto base = static_cast<std::uint32_t>(m.positions.size());
        for (const glm::vec3& p : {centre - 10.0f * dir, centre + 10.0f * dir,
                                   centre + 10.0f * dir + 1e-3f * side}) {
          m.positions.push_back(p);
          m.normals.push_back({0, 0, 1});
          m.uv0.push_back({0, 0});
        }
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
      }
      for (const glm::vec3& p : m.positions) {
        m.boundsMin = glm::min(m.boundsMin, p);
        m.boundsMax = glm::max(m.boundsMax, p);
      }
      s.materials.back().doubleSided = true;
    }
    test::finish(s);
    images[slivers] = renderOnce(s, s.cameraView(0), tracedSettings(96, 96, 2));
  }
  ASSERT_EQ(images[0].width(), images[1].width());
  int differing = 0, pixels = 0;
  for (int y = 0; y < images[0].height(); ++y) {
    for (int x = 0; x < images[0].width(); ++x) {
      ++pixels;
      for (int c = 0; c < 3; ++c) {
        if (std::abs(images[0].at(x, y)[c] - images[1].at(x, y)[c]) > 2e-3f) {
          ++differing;
          break;
        }
      }
    }
  }
  EXPECT_LT(differing, pixels / 100) << test::writeTestImage(images[1], "slivers_actual") << " "
                                     << test::writeTestImage(images[0], "slivers_expected");
}

// A mirror ball sees, behind the eye, a glossy mirror (roughness 0.5: its lobe is far wider
// than the rays' cones, so every hit on it samples the lobe), which sees a red backdrop beyond
// the ball. Each fragment traces its ray to the glossy mirror once (level 1: the same count
// whatever the samples) and `trace-samples` rays from there (level 2); the average of 16 is
// nearer the reference than one sample.
TEST_F(TracedGlTest, GlossyPathsShareTheirPrefixAndAverageTheirSamples) {
  Scene s = lonelyBall(glm::vec3(1.0f));
  const int glossy = test::addMaterial(s, glm::vec3(1.0f), 1.0f, 0.5f);
  test::addQuad(s, 10.0f, 10.0f, glossy, test::facing({0, 0, 6}, glm::vec3(0, 0, -1)));
  const int red = test::addMaterial(s, glm::vec3(0.9f, 0.1f, 0.1f));
  s.materials[static_cast<std::size_t>(red)].unlit = true;
  test::addQuad(s, 3.0f, 3.0f, red, test::facing({0, 0, -6}, glm::vec3(0, 0, 1)));
  test::finish(s);
  const View view = s.cameraView(0);
  constexpr int kSize = 64, kDepth = 2;
  FrameStats one, sixteen;
  RenderSettings settings = tracedSettings(kSize, kSize, kDepth);
  settings.traceSamples = 1;
  const Image single = renderOnce(s, view, settings, &one);
  settings.traceSamples = 16;
  const Image averaged = renderOnce(s, view, settings, &sixteen);
  ASSERT_GE(one.tracedRaysPerLevel.size(), 2u);
  ASSERT_GE(sixteen.tracedRaysPerLevel.size(), 2u);
  EXPECT_GT(one.tracedRaysPerLevel[1], 100u);
  EXPECT_EQ(sixteen.tracedRaysPerLevel[0], one.tracedRaysPerLevel[0]);
  EXPECT_EQ(sixteen.tracedRaysPerLevel[1], 16 * one.tracedRaysPerLevel[1]);

  const test::Reference ref = test::renderReference(s, view, kSize, kSize, kDepth);
  const double psnrOne = test::reflectivePsnr(single, ref, "glossy_prefix_1", 0.0);
  const double psnrSixteen = test::reflectivePsnr(averaged, ref, "glossy_prefix_16", 0.0);
  std::printf("[ psnr     ] glossy prefix: 1 sample %.2f dB, 16 samples %.2f dB\n", psnrOne,
              psnrSixteen);
  EXPECT_GT(psnrSixteen, psnrOne + 3.0);
  EXPECT_GE(psnrSixteen, 35.0);  // measured 39.6 dB
}

// A mirror quad behind the eye, facing the ball, black itself: at depth 1 the ball's traced hit
// on it may not reflect (R = 0 there: black, as every method draws a reflector at the limit);
// at depth 2 it shows what it reflects along the reflected ray: straight back through the eye
// to the ball, which at the limit is black too, around it the background.
TEST_F(TracedGlTest, DepthLimitsTheTracedPathAsEveryMethod) {
  Scene s = lonelyBall(glm::vec3(1.0f));
  const int mirror = test::addMaterial(s, glm::vec3(1.0f), 1.0f, 0.0f);
  test::addQuad(s, 10.0f, 10.0f, mirror, test::facing({0, 0, 6}, {0, 0, -1}));
  test::finish(s);
  const View view = s.cameraView(0);
  const Image depth1 = renderOnce(s, view, tracedSettings(64, 64, 1));
  expectNear(centrePixel(depth1), glm::vec3(0.0f), 2e-3f, "depth 1: the mirror at its limit");
  // Depth 2 against the reference ray by ray: the reference's own recursion decides.
  auto tracer = ReferenceTracer::create(s);
  ASSERT_TRUE(tracer.ok());
  const Image depth2 = renderOnce(s, view, tracedSettings(64, 64, 2));
  const Image depth3 = renderOnce(s, view, tracedSettings(64, 64, 3));
  for (int depth : {2, 3}) {
    ReferenceSettings rs;
    rs.width = rs.height = 64;
    rs.depth = depth;
    auto ref = (*tracer)->render(view, rs);
    ASSERT_TRUE(ref.ok());
    const Image& mine = depth == 2 ? depth2 : depth3;
    // A ring of pixels across the ball: the centre, and rays that reach the mirror off-centre.
    for (int x = 26; x <= 38; x += 3) {
      expectNear(glm::vec3(mine.at(x, 32)), glm::vec3(ref->image.at(x, 32)), 3e-3f,
                 ("depth " + std::to_string(depth) + " x " + std::to_string(x)).c_str());
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Statistics and plan

TEST_F(TracedGlTest, StatsCountRaysPerLevelAndTheBvh) {
  Scene s = lonelyBall(glm::vec3(1.0f));
  const int mirror = test::addMaterial(s, glm::vec3(1.0f), 1.0f, 0.0f);
  test::addQuad(s, 10.0f, 10.0f, mirror, test::facing({0, 0, 6}, {0, 0, -1}));
  test::finish(s);
  FrameStats stats;
  renderOnce(s, s.cameraView(0), tracedSettings(64, 64, 3), &stats);
  EXPECT_EQ(stats.curved, CurvedMethod::Traced);
  ASSERT_GE(stats.tracedRaysPerLevel.size(), 2u);
  // Level 1: one ray per visible ball pixel (early depth test: hidden fragments trace nothing).
  const float pi = 3.14159265f;
  const double focal = 32.0 / std::tan(0.25);  // pixels per unit at distance 1
  const double diskPixels = pi * std::pow(focal * 0.5 / std::sqrt(9.0 - 0.25), 2.0);
  EXPECT_NEAR(static_cast<double>(stats.tracedRaysPerLevel[0]), diskPixels, 0.1 * diskPixels);
  // Level 2: only the rays that met the mirror quad go on.
  EXPECT_GT(stats.tracedRaysPerLevel[1], 0u);
  EXPECT_LT(stats.tracedRaysPerLevel[1], stats.tracedRaysPerLevel[0]);
  std::uint64_t sum = 0;
  for (std::uint64_t r : stats.tracedRaysPerLevel) sum += r;
  EXPECT_EQ(stats.tracedRays, sum);
  EXPECT_EQ(stats.traceInstances, 2);
  EXPECT_EQ(stats.traceTriangles, static_cast<int>(s.meshes[0].triangleCount() + s.meshes[1].triangleCount()));
  EXPECT_GE(stats.traceTopNodes, 1);  // a leaf of both instances (kBvhMaxLeaf) or more
  EXPECT_GT(stats.traceMeshNodes, 0);
  EXPECT_GT(stats.traceBytes, 0u);
  EXPECT_GE(stats.traceMs, 0.0);
  const std::string text = formatStatsText(stats);
  EXPECT_NE(text.find("curved      traced: 1 reflectors"), std::string::npos) << text;
}

// A scene without curved reflectors builds nothing for the traced method (the plan), and one
// with curved reflectors at depth 0 neither.
TEST_F(TracedGlTest, NothingIsBuiltWhereNoCurvedReflectorReflects) {
  Scene planarOnly = test::committedScene("stiff_corridor");
  RenderSettings settings = tracedSettings(48, 32, RenderSettings::kSceneDepth);
  EXPECT_FALSE(planRender(planarOnly, settings).traced);
  FrameStats stats;
  renderOnce(planarOnly, planarOnly.cameraView(0), settings, &stats);
  EXPECT_EQ(stats.traceBytes, 0u);
  EXPECT_EQ(stats.tracedRays, 0u);

  Scene ball = lonelyBall(glm::vec3(1.0f));
  test::finish(ball);
  EXPECT_TRUE(planRender(ball, tracedSettings(48, 32, 1)).traced);
  EXPECT_FALSE(planRender(ball, tracedSettings(48, 32, 0)).traced);
  const std::string plan = formatPlanText(planRender(ball, tracedSettings(48, 32, 1)));
  EXPECT_NE(plan.find("traced curved reflections: BVH over"), std::string::npos) << plan;
}

// The shader's bindings are numbers in trace.glsl and enums in traced_reflections.h, where
// TracedReflections::bind() puts the buffers: each buffer image and buffer texture of the
// traced variant must be at its enum's unit, the counters at theirs, and the units the shader
// uses within the counts that tracingSupported() checks.
TEST_F(TracedGlTest, TheShadersBindingsAreWhereTheBuffersAreBound) {
  ForwardVariant variant;
  variant.lookup = ReflectionLookup::Traced;
  variant.diffuse = variant.lights = variant.traceGlossy = variant.traceCones = true;
  variant.baseColorTexture = variant.emissiveTexture = true;
  const std::string defines =
      variant.defines() + "#define PARABOLOID_BORDER " + std::to_string(kParaboloidBorder) + ".0\n";
  auto program = gl::Program::build("traced bindings", renderShaderFiles(),
                                    {{gl::ShaderStage::Vertex, "forward.vert.glsl", defines},
                                     {gl::ShaderStage::Fragment, "forward.frag.glsl", defines}});
  ASSERT_TRUE(program.ok()) << program.error().message;
  const GLuint id = program->id();
  const struct {
    const char* uniform;
    int unit;
  } units[] = {{"uTraceNodes", kTraceNodesImage},         {"uTraceLeaves", kTraceLeavesImage},
               {"uTraceInstances", kTraceInstancesImage}, {"uTraceVertices", kTraceVerticesImage},
               {"uTraceTriangles", kTraceTrianglesImage}, {"uTraceTexels", kTraceTexelsImage},
               {"uTraceMaterials", kTraceMaterialsUnit},  {"uTraceLevels", kTraceLevelsUnit}};
  for (const auto& [uniform, unit] : units) {
    const int location = program->uniformLocation(uniform);
    ASSERT_GE(location, 0) << uniform << " is not an active uniform";
    GLint bound = -1;
    glGetUniformiv(id, location, &bound);
    EXPECT_EQ(bound, unit) << uniform;
  }
  const GLuint block = glGetProgramResourceIndex(id, GL_SHADER_STORAGE_BLOCK, "TraceCounters");
  ASSERT_NE(block, GL_INVALID_INDEX);
  const GLenum bindingProperty = GL_BUFFER_BINDING;
  GLint binding = -1;
  glGetProgramResourceiv(id, GL_SHADER_STORAGE_BLOCK, block, 1, &bindingProperty, 1, nullptr, &binding);
  EXPECT_EQ(binding, kTraceCountersBinding);
  GLint blocks = 0;
  glGetProgramInterfaceiv(id, GL_SHADER_STORAGE_BLOCK, GL_ACTIVE_RESOURCES, &blocks);
  EXPECT_LE(blocks, kTraceStorageBlocks);

  // Every image and sampler uniform, the forward shader's own included: the highest unit each
  // kind uses is within what the method asks the GL for.
  GLint uniforms = 0;
  glGetProgramInterfaceiv(id, GL_UNIFORM, GL_ACTIVE_RESOURCES, &uniforms);
  int images = 0, imageUnits = 0, textureUnits = 0;
  for (GLint u = 0; u < uniforms; ++u) {
    const GLenum properties[] = {GL_TYPE, GL_LOCATION};
    GLint values[2] = {0, -1};
    glGetProgramResourceiv(id, GL_UNIFORM, static_cast<GLuint>(u), 2, properties, 2, nullptr, values);
    const auto type = static_cast<GLenum>(values[0]);
    const bool image = type == GL_IMAGE_BUFFER || type == GL_UNSIGNED_INT_IMAGE_BUFFER ||
                       type == GL_INT_IMAGE_BUFFER;
    const bool sampler = type == GL_SAMPLER_2D || type == GL_SAMPLER_CUBE ||
                         type == GL_UNSIGNED_INT_SAMPLER_BUFFER;
    if (!image && !sampler) continue;
    GLint unit = -1;
    glGetUniformiv(id, values[1], &unit);
    if (image) {
      ++images;
      imageUnits = std::max(imageUnits, unit + 1);
    } else {
      textureUnits = std::max(textureUnits, unit + 1);
    }
  }
  EXPECT_EQ(images, 6);
  EXPECT_LE(imageUnits, kTraceImageUnits);
  EXPECT_LE(textureUnits, kTraceTextureUnits);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// An animated scene: each new time refits the top level over the moved objects, and the image
// still matches the reference at that time.
TEST_F(TracedGlTest, MovingObjectsRefitTheTopLevelAndStayExact) {
  Scene scene = test::committedScene("paper_a_animated");
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const View view = scene.cameraView(0);
  const RenderSettings settings = tracedSettings(96, 72, 2);
  for (float time : {0.0f, 0.7f, 1.3f}) {
    scene.setTime(time);
    auto image = (*renderer)->render(scene, view, settings);
    ASSERT_TRUE(image.ok()) << image.error().message;
    test::Reference ref = test::renderReference(scene, view, 96, 72, 2);
    ref.mask = bench::curvedReflectorMask(ref.mask, scene);
    const double psnr = test::reflectivePsnr(*image, ref, "traced_animated_t" + std::to_string(time), 40.0);
    EXPECT_GE(psnr, 40.0) << "time " << time;
  }
}

// ---------------------------------------------------------------------------------------------
// Accuracy: curved-reflector pixels at least 40 dB from the reference, the whole image 38 dB
// (measured at 128x96: curved pixels 45-117 dB, paper (b)'s glossy room the lowest, its 16
// paths against the reference's 16 samples per glossy hit; whole images 46-71 dB)

struct AccuracyCase {
  const char* scene;
  int depth;
};

class TracedAccuracyGlTest : public test::GlTest,
                             public ::testing::WithParamInterface<AccuracyCase> {};

TEST_P(TracedAccuracyGlTest, MatchesTheReference) {
  const AccuracyCase& c = GetParam();
  const Scene scene = test::committedScene(c.scene);
  // stiff_faceted_ball's 100 facets are planar reflectors: its reflective pixels are measured.
  const bool curved = test::curvedReflectorCount(scene) > 0;
  EXPECT_EQ(curved, std::string(c.scene) != "stiff_faceted_ball");
  const View view = scene.cameraView(0);
  constexpr int kWidth = 128, kHeight = 96;
  const Image image = renderOnce(scene, view, tracedSettings(kWidth, kHeight, c.depth));
  test::Reference ref = test::renderReference(scene, view, kWidth, kHeight, c.depth);
  auto whole = compareImages(image, ref.image, nullptr);
  ASSERT_TRUE(whole.ok());
  const std::string name = std::string("traced_") + c.scene + "_depth" + std::to_string(c.depth);
  std::printf("[ psnr     ] %-36s %6.2f dB whole image\n", name.c_str(), whole->all.psnr);
  EXPECT_GE(whole->all.psnr, 38.0) << name;
  if (curved) ref.mask = bench::curvedReflectorMask(ref.mask, scene);
  EXPECT_GE(test::reflectivePsnr(image, ref, name, 40.0), 40.0);
}

std::vector<AccuracyCase> accuracyCases() {
  std::vector<AccuracyCase> cases;
  for (const char* scene : {"default", "paper_a", "paper_b", "paper_c", "paper_d",
                            "stiff_close_to_curved", "stiff_inside_sphere",
                            "stiff_sphere_touching_wall", "stiff_faceted_ball"})
    for (int depth : {1, 2, 3, 4}) cases.push_back({scene, depth});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Scenes, TracedAccuracyGlTest, ::testing::ValuesIn(accuracyCases()),
                         [](const ::testing::TestParamInfo<AccuracyCase>& param) {
                           return std::string(param.param.scene) + "_depth" +
                                  std::to_string(param.param.depth);
                         });

}  // namespace
}  // namespace specula
