// Tests of the scene generator (assets/generator) and of the committed scenes in assets/scenes:
// the output is deterministic, the committed files equal freshly generated ones, and scenes
// (a)-(d) have Table 1's reflector counts, depth and (within 10%) triangle counts, both by the
// generator's own description and as Specula's loader classifies them. Unit tier: no GL.
//
// Sections: generator alone · geometry · committed files · through the loader.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "assets/generator/geometry.h"
#include "assets/generator/scene_defs.h"
#include "assets/generator/scenes.h"
#include "core/scene/gltf_loader.h"
#include "core/scene/plane_fit.h"

namespace specula::scenegen {
namespace {

namespace fs = std::filesystem;

const std::string kScenesDir = std::string(SPECULA_SOURCE_DIR) + "/assets/scenes";

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Generated once for the whole test program: building every scene takes a fraction of a second,
// but several tests look at the same list.
const std::vector<SceneInfo>& scenes() {
  static const std::vector<SceneInfo> kScenes = generateScenes();
  return kScenes;
}

const SceneInfo* findScene(const std::string& fileName) {
  for (const SceneInfo& s : scenes()) {
    if (s.fileName == fileName) return &s;
  }
  return nullptr;
}

bool withinTenPercent(std::size_t actual, int target) {
  return std::abs(static_cast<double>(actual) - target) <= 0.1 * target;
}

// ---------------------------------------------------------------------------------------------
// Generator alone

TEST(SceneGenerator, SameBytesOnEveryRun) {
  const std::vector<SceneInfo> again = generateScenes();
  ASSERT_EQ(again.size(), scenes().size());
  for (std::size_t i = 0; i < again.size(); ++i) {
    EXPECT_EQ(again[i].fileName, scenes()[i].fileName);
    EXPECT_TRUE(again[i].text == scenes()[i].text) << again[i].fileName << " differs between two runs";
  }
}

TEST(SceneGenerator, WritesTheSameFilesTwice) {
  const fs::path root = fs::path(SPECULA_TEST_OUTPUT_DIR) / "scenegen";
  const fs::path a = root / "run_a";
  const fs::path b = root / "run_b";
  fs::remove_all(root);
  ASSERT_TRUE(writeFiles(a.string(), generateFiles(generateScenes())).ok());
  ASSERT_TRUE(writeFiles(b.string(), generateFiles(generateScenes())).ok());
  std::size_t count = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(a)) {
    ++count;
    const fs::path other = b / e.path().filename();
    ASSERT_TRUE(fs::exists(other)) << other;
    EXPECT_TRUE(readFile(e.path()) == readFile(other)) << e.path().filename() << " differs between runs";
  }
  EXPECT_EQ(count, scenes().size() + 1);  // + README.md
}

TEST(SceneGenerator, WriteFailureNamesTheFolder) {
  const fs::path file = fs::path(SPECULA_TEST_OUTPUT_DIR) / "scenegen_not_a_folder";
  fs::create_directories(file.parent_path());
  std::ofstream(file) << "x";
  const Status status = writeFiles((file / "sub").string(), {{"a.gltf", "{}"}});
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("scenegen_not_a_folder"), std::string::npos) << status.error().message;
}

TEST(SceneGenerator, PaperScenesMatchTable1) {
  for (const PaperTarget& t : kPaperTargets) {
    for (const std::string& name : {std::string(t.fileName),
                                   std::string(t.fileName).replace(7, 5, "_animated.gltf")}) {
      SCOPED_TRACE(name);
      const SceneInfo* s = findScene(name);
      ASSERT_NE(s, nullptr);
      EXPECT_EQ(s->stats.planar, t.planar);
      EXPECT_EQ(s->stats.curved, t.curved);
      EXPECT_EQ(s->stats.depth, t.depth);
      EXPECT_TRUE(withinTenPercent(s->stats.triangles, t.triangles))
          << s->stats.triangles << " triangles, Table 1 has " << t.triangles;
      EXPECT_EQ(s->stats.animated, name.find("_animated") != std::string::npos);
    }
  }
}

TEST(SceneGenerator, EverySceneHasACameraLightsAndADepth) {
  for (const SceneInfo& s : scenes()) {
    SCOPED_TRACE(s.fileName);
    EXPECT_GT(s.stats.lights, 0);
    EXPECT_GT(s.stats.depth, 0);
    EXPECT_NE(s.text.find("\"cameras\""), std::string::npos);
    EXPECT_NE(s.text.find("KHR_lights_punctual"), std::string::npos);
    if (s.fileName.rfind("stiff_", 0) == 0) {
      EXPECT_NE(s.text.find("\"checks\""), std::string::npos);
    }
  }
}

TEST(SceneGenerator, StiffSuiteCountsAreWhatEachSceneIsAbout) {
  const std::map<std::string, std::pair<int, int>> expected = {  // planar, curved
      {"stiff_corridor.gltf", {2, 0}},           {"stiff_faceted_ball.gltf", {100, 0}},
      {"stiff_corridor_axis.gltf", {2, 0}},      {"stiff_kaleidoscope.gltf", {3, 0}},
      {"stiff_bent_0p1.gltf", {1, 0}},           {"stiff_bent_5.gltf", {0, 1}},
      {"stiff_degenerate_triangles.gltf", {1, 0}}, {"stiff_inside_sphere.gltf", {0, 1}},
      {"stiff_ball_in_room.gltf", {0, 1}},
      {"stiff_no_reflectors.gltf", {0, 0}},      {"stiff_reflectors_outside_view.gltf", {2, 1}},
  };
  for (const auto& [name, counts] : expected) {
    SCOPED_TRACE(name);
    const SceneInfo* s = findScene(name);
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(s->stats.planar, counts.first);
    EXPECT_EQ(s->stats.curved, counts.second);
  }
  const SceneInfo* corridor = findScene("stiff_corridor.gltf");
  ASSERT_NE(corridor, nullptr);
  EXPECT_EQ(corridor->stats.depth, 10);
  // The deep views: depth 16, every level in view (tests/render/planar/deep_recursion_gl_test.cpp).
  for (const char* deep : {"stiff_corridor_axis.gltf", "stiff_kaleidoscope.gltf"}) {
    const SceneInfo* s = findScene(deep);
    ASSERT_NE(s, nullptr) << deep;
    EXPECT_EQ(s->stats.depth, 16) << deep;
  }
  // The axis view is the corridor's layout with another camera: the same geometry.
  EXPECT_EQ(findScene("stiff_corridor_axis.gltf")->stats.triangles, corridor->stats.triangles);
}

TEST(SceneGenerator, ScaleScenesDifferOnlyInScale) {
  const SceneInfo* small = findScene("stiff_scale_1mm.gltf");
  const SceneInfo* large = findScene("stiff_scale_10km.gltf");
  ASSERT_NE(small, nullptr);
  ASSERT_NE(large, nullptr);
  EXPECT_EQ(small->stats.triangles, large->stats.triangles);
  EXPECT_EQ(small->stats.planar, large->stats.planar);
  EXPECT_EQ(small->stats.curved, large->stats.curved);
}

TEST(SceneGenerator, AllScenesTogetherStaySmall) {
  std::size_t total = 0;
  for (const SceneInfo& s : scenes()) total += s.text.size();
  EXPECT_LT(total, 5u << 20) << "assets/scenes would hold " << total << " bytes";
}

// ---------------------------------------------------------------------------------------------
// Geometry: winding agrees with normals, and "flat" agrees with Specula's plane fit.

void expectFrontFacesFollowNormals(const MeshData& m, const std::string& what) {
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const std::uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    const glm::vec3 g = glm::cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]);
    if (glm::length(g) < 1e-12f) continue;  // zero-area triangles have no winding
    EXPECT_GT(glm::dot(g, m.normals[a] + m.normals[b] + m.normals[c]), 0.0f) << what << " triangle " << t / 3;
  }
}

TEST(SceneGeometry, WindingFollowsNormals) {
  expectFrontFacesFollowNormals(makeQuad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 3, 2), "quad");
  expectFrontFacesFollowNormals(makeBox({1, 2, 3}), "box");
  expectFrontFacesFollowNormals(makeSphere(1.0f, 12, 6), "sphere");
  expectFrontFacesFollowNormals(makeSphere(1.0f, 12, 6, true), "inward sphere");
  expectFrontFacesFollowNormals(makeCylinder(0.5f, 1.0f, 10), "cylinder");
  expectFrontFacesFollowNormals(makeTorus(1.0f, 0.3f, 12, 8), "torus");
  expectFrontFacesFollowNormals(makeBentPanel(2.0f, 0.1f, 4, 4), "bent panel");
  for (const MeshData& f : makeFacetedSphere(1.0f, 10, 10)) expectFrontFacesFollowNormals(f, "facet");
  expectFrontFacesFollowNormals(transformed(makeBox({1, 1, 1}), glm::mat4(glm::vec4(-1, 0, 0, 0), glm::vec4(0, 1, 0, 0),
                                                                          glm::vec4(0, 0, 1, 0), glm::vec4(0, 0, 0, 1))),
                                "mirrored box");
}

TEST(SceneGeometry, TriangleCountsFollowTheFormulas) {
  EXPECT_EQ(makeSphere(1.0f, 24, 12).triangleCount(), 2u * 24u * 11u);
  EXPECT_EQ(makeCylinder(1.0f, 1.0f, 16).triangleCount(), 4u * 16u);
  EXPECT_EQ(makeCylinder(1.0f, 1.0f, 16, false).triangleCount(), 2u * 16u);
  EXPECT_EQ(makeTorus(1.0f, 0.2f, 12, 8).triangleCount(), 2u * 12u * 8u);
  EXPECT_EQ(makeBox({1, 1, 1}).triangleCount(), 12u);
  EXPECT_EQ(makeFacetedSphere(1.0f, 10, 10).size(), 100u);
}

// Every reflector the generator calls planar is planar by plane_fit, and every one it calls
// curved is not: the generator's counts and the loader's classification cannot drift apart.
TEST(SceneGeometry, IntendedClassesAgreeWithPlaneFit) {
  std::vector<BuiltScene> built = buildPaperScenes();
  for (BuiltScene& s : buildStiffScenes()) built.push_back(std::move(s));
  for (const BuiltScene& s : built) {
    for (const DrawnPrimitive& d : s.doc.drawnPrimitives()) {
      if (d.intended == Intended::None) continue;
      const MeshData& m = d.primitive->mesh;
      const PlaneFit fit = fitPlane(m.positions, m.indices);
      EXPECT_EQ(fit.planar(), d.intended == Intended::Planar)
          << s.fileName << " node " << d.nodeName << ": relative deviation " << fit.relativeDeviation();
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Committed files: nobody edits them by hand, and nothing stale lies beside them.

TEST(CommittedScenes, EqualFreshlyGeneratedOnes) {
  const std::vector<GeneratedFile> files = generateFiles(scenes());
  std::set<std::string> generated;
  for (const GeneratedFile& f : files) {
    generated.insert(f.fileName);
    const fs::path path = fs::path(kScenesDir) / f.fileName;
    ASSERT_TRUE(fs::exists(path)) << path << " is missing; run `specula_scenegen assets/scenes`";
    EXPECT_TRUE(readFile(path) == f.text)
        << path << " differs from the generator's output; regenerate with `specula_scenegen assets/scenes` "
                   "instead of editing it";
  }
  for (const fs::directory_entry& e : fs::directory_iterator(kScenesDir)) {
    EXPECT_TRUE(generated.count(e.path().filename().string()))
        << e.path() << " is not produced by specula_scenegen (stale or hand-made)";
  }
}

// ---------------------------------------------------------------------------------------------
// Through the loader: what Specula itself sees in the committed files.

struct LoadedCounts {
  int planar = 0;
  int curved = 0;
  std::size_t triangles = 0;
  int depth = -1;
  int movingReflectors = 0;
};

LoadedCounts countLoaded(const std::string& fileName) {
  LoadedCounts c;
  Result<Scene> scene = loadScene(kScenesDir + "/" + fileName);
  EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().message);
  if (!scene.ok()) return c;
  c.triangles = scene->triangleCount();
  c.depth = scene->defaultDepth;
  for (const Object& o : scene->objects) {
    if (o.reflector == ReflectorClass::Planar) ++c.planar;
    if (o.reflector == ReflectorClass::Curved) ++c.curved;
    if (o.reflector != ReflectorClass::None && o.animated) ++c.movingReflectors;
  }
  return c;
}

TEST(CommittedScenes, PaperScenesMatchTable1ThroughTheLoader) {
  for (const PaperTarget& t : kPaperTargets) {
    for (const std::string& name : {std::string(t.fileName),
                                   std::string(t.fileName).replace(7, 5, "_animated.gltf")}) {
      SCOPED_TRACE(name);
      const LoadedCounts c = countLoaded(name);
      EXPECT_EQ(c.planar, t.planar);
      EXPECT_EQ(c.curved, t.curved);
      EXPECT_EQ(c.depth, t.depth);
      EXPECT_TRUE(withinTenPercent(c.triangles, t.triangles))
          << c.triangles << " triangles, Table 1 has " << t.triangles;
      if (name.find("_animated") != std::string::npos) {
        EXPECT_GE(c.movingReflectors, 1);
      }
    }
  }
}

// The animations start where the static scenes stand, so time 0 of a variant is the paper's scene.
TEST(CommittedScenes, AnimatedVariantsStartAsTheStaticScene) {
  for (const PaperTarget& t : kPaperTargets) {
    const std::string animatedName = std::string(t.fileName).replace(7, 5, "_animated.gltf");
    SCOPED_TRACE(animatedName);
    Result<Scene> still = loadScene(kScenesDir + "/" + t.fileName);
    Result<Scene> moving = loadScene(kScenesDir + "/" + animatedName);
    ASSERT_TRUE(still.ok() && moving.ok());
    ASSERT_EQ(still->objects.size(), moving->objects.size());
    EXPECT_FALSE(moving->animations.empty());
    for (std::size_t i = 0; i < still->objects.size(); ++i) {
      for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
          EXPECT_NEAR(still->objects[i].world[c][r], moving->objects[i].world[c][r], 1e-5f) << "object " << i;
        }
      }
    }
  }
}

TEST(CommittedScenes, LoaderAgreesWithTheGeneratorOnEveryScene) {
  for (const SceneInfo& s : scenes()) {
    SCOPED_TRACE(s.fileName);
    const LoadedCounts c = countLoaded(s.fileName);
    EXPECT_EQ(c.planar, s.stats.planar);
    EXPECT_EQ(c.curved, s.stats.curved);
    EXPECT_EQ(c.triangles, s.stats.triangles);
    EXPECT_EQ(c.depth, s.stats.depth);
  }
}

}  // namespace
}  // namespace specula::scenegen
