// The reflection tree without GL: which reflectors are traced or culled and why, exact mirrored
// views (oblique near plane or clip-plane fallback), narrowing, budgets, and the statistics'
// text, JSON and memory predictions.
#include "core/render/reflection_tree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "core/render/frame_stats.h"
#include "core/render/projection.h"
#include "core/scene/gltf_loader.h"
#include "tests/support/scene_builder.h"

namespace specula {
namespace {

TreeSettings treeSettings(int depth, bool culling = true, int width = 160, int height = 120) {
  TreeSettings s;
  s.width = s.mapWidth = width;
  s.height = s.mapHeight = height;
  s.maxDepth = depth;
  s.culling = culling;
  return s;
}

// Two facing mirrors 3 m apart (z = -1.5 facing +z, z = +1.5 facing -z) over a floor, with a
// ball between them and one hidden behind the first (the last object); the camera between
// them looks at the first.
Scene facingMirrors(float tilt = 0.05f) {
  Scene s;
  const int floor = test::addMaterial(s, glm::vec3(0.6f));
  const int mirror = test::addMaterial(s, glm::vec3(0.9f), 1.0f, 0.0f);
  test::addQuad(s, 3.0f, 3.0f, floor, test::facing({0, -1, 0}, {0, 1, 0}));
  test::addQuad(s, 2.0f, 1.5f, mirror, test::facing({0, 0, -1.5f}, {0, 0, 1}));
  test::addQuad(s, 2.0f, 1.5f, mirror, test::facing({0, 0, 1.5f}, {0, 0, -1}));
  test::addSphere(s, {0.5f, -0.5f, 0.0f}, 0.3f, floor, 8, 16);
  test::addSphere(s, {0.0f, 0.0f, -2.5f}, 0.3f, floor, 8, 16);  // hidden behind the first mirror
  test::addDirectionalLight(s, {0, -1, 0}, 1.0f);
  test::addCamera(s, {0.0f, 0.0f, 0.5f}, {tilt, tilt, -1.5f}, 0.9f, 0.05f);
  test::finish(s);
  return s;
}

int countRendered(const ReflectionTree& tree) { return tree.renderedReflections(); }

TEST(ReflectionTree, FacingMirrorsAlternateToTheFullDepth) {
  const Scene scene = facingMirrors();
  const ReflectionTree tree = buildReflectionTree(scene, scene.cameraView(0), treeSettings(8));
  ASSERT_EQ(tree.planarReflectors.size(), 2u);
  const std::vector<int> perLevel = tree.reflectionsPerLevel();
  ASSERT_EQ(perLevel.size(), 8u);
  for (int count : perLevel) EXPECT_EQ(count, 1);
  // The chain alternates between the two mirrors; each node's parent is the previous level's.
  int node = 0;
  for (int level = 1; level <= 8; ++level) {
    int next = -1;
    for (int c : tree.nodes[static_cast<std::size_t>(node)].children)
      if (tree.nodes[static_cast<std::size_t>(c)].status == NodeStatus::Rendered) next = c;
    ASSERT_GE(next, 0) << level;
    const ReflectionNode& n = tree.nodes[static_cast<std::size_t>(next)];
    EXPECT_EQ(n.level, level);
    EXPECT_EQ(n.reflector, tree.planarReflectors[static_cast<std::size_t>((level - 1) % 2)]);
    // Odd levels mirror the winding, even levels restore it.
    EXPECT_EQ(tree.viewOf(next).pass.mirrored, level % 2 == 1);
    node = next;
  }
  // The next one would be level 9: recorded as the depth limit.
  bool limit = false;
  for (int c : tree.nodes[static_cast<std::size_t>(node)].children)
    limit |= tree.nodes[static_cast<std::size_t>(c)].reason == CullReason::DepthLimit;
  EXPECT_TRUE(limit);
}

TEST(ReflectionTree, MirroredViewsAreExact) {
  const Scene scene = facingMirrors();
  const View view = scene.cameraView(0);
  const ReflectionTree tree = buildReflectionTree(scene, view, treeSettings(2));
  int first = -1;
  for (int c : tree.nodes[0].children)
    if (tree.nodes[static_cast<std::size_t>(c)].status == NodeStatus::Rendered) first = c;
  ASSERT_GE(first, 0);
  const TreeView& mirrored = tree.viewOf(first);
  // The mirror at z = -1.5 facing +z: the eye (0, 0, 0.5) mirrors to (0, 0, -3.5).
  EXPECT_NEAR(mirrored.pass.eye.x, 0.0f, 1e-5f);
  EXPECT_NEAR(mirrored.pass.eye.z, -3.5f, 1e-5f);
  EXPECT_LT(glm::determinant(glm::mat3(mirrored.pass.viewMatrix)), 0.0f);
  EXPECT_TRUE(mirrored.oblique);
  EXPECT_FALSE(mirrored.pass.clipPlane.has_value());
  // Same x, y and w rows as the main projection: the maps share the screen's pixel grid.
  const glm::mat4 p = projectionMatrix(view.camera, 160.0f / 120.0f);
  for (int col = 0; col < 4; ++col) {
    EXPECT_FLOAT_EQ(mirrored.pass.projection[col][0], p[col][0]);
    EXPECT_FLOAT_EQ(mirrored.pass.projection[col][1], p[col][1]);
    EXPECT_FLOAT_EQ(mirrored.pass.projection[col][3], p[col][3]);
  }
  // A world point in front of the mirror lands where its mirror image lands in the main view.
  const glm::vec3 x(0.3f, -0.2f, 0.4f);
  const glm::vec3 image(0.3f, -0.2f, -3.4f);  // reflected in z = -1.5
  const glm::vec4 a = mirrored.pass.projection * mirrored.pass.viewMatrix * glm::vec4(x, 1.0f);
  const glm::vec4 b = p * view.viewMatrix * glm::vec4(image, 1.0f);
  EXPECT_NEAR(a.x / a.w, b.x / b.w, 1e-5f);
  EXPECT_NEAR(a.y / a.w, b.y / b.w, 1e-5f);
  // The oblique near plane is the mirror: depth 1 on it, beyond 1 (clipped) behind it.
  const glm::vec4 on =
      mirrored.pass.projection * mirrored.pass.viewMatrix * glm::vec4(0.2f, 0.1f, -1.5f, 1.0f);
  EXPECT_NEAR(on.z / on.w, 1.0f, 1e-5f);
  const glm::vec4 behind =
      mirrored.pass.projection * mirrored.pass.viewMatrix * glm::vec4(0.2f, 0.1f, -1.7f, 1.0f);
  EXPECT_GT(behind.z / behind.w, 1.0f);
}

TEST(ReflectionTree, EyeNearlyOnTheMirrorFallsBackToAClipPlane) {
  TreeView parent;
  parent.pass.eye = glm::vec3(0.0f, 0.0f, 1e-4f);  // 0.1 mm in front of z = 0
  parent.pass.viewMatrix =
      glm::lookAt(parent.pass.eye, glm::vec3(1.0f, 0.0f, -1.0f), glm::vec3(0, 1, 0));
  parent.lens.znear = 0.05f;
  parent.aspect = 1.0f;
  const TreeView child =
      mirrorView(parent, glm::vec3(0, 0, 1), 0.0f, glm::vec3(-10.0f), glm::vec3(10.0f));
  EXPECT_FALSE(child.oblique);
  ASSERT_TRUE(child.pass.clipPlane.has_value());
  EXPECT_NEAR(child.pass.clipPlane->z, 1.0f, 1e-6f);
  // The near plane moved in front of the mirror: a point 1 mm in front of it is not clipped.
  const glm::vec4 p =
      child.pass.projection * child.pass.viewMatrix * glm::vec4(0.001f, 0.0f, 0.001f, 1.0f);
  EXPECT_GT(p.w, 0.0f);
  EXPECT_LE(p.z / p.w, 1.0f);
  EXPECT_GE(p.z / p.w, 0.0f);
  // Far from the plane the oblique projection is kept.
  parent.pass.eye = glm::vec3(0.0f, 0.0f, 2.0f);
  parent.pass.viewMatrix = glm::lookAt(parent.pass.eye, glm::vec3(0.0f), glm::vec3(0, 1, 0));
  EXPECT_TRUE(
      mirrorView(parent, glm::vec3(0, 0, 1), 0.0f, glm::vec3(-10.0f), glm::vec3(10.0f)).oblique);
}

TEST(ReflectionTree, SphereMapViewLooksFromTheCentreAtTheEye) {
  const glm::vec3 centre(1.0f, 2.0f, 3.0f);
  const glm::vec3 eye(4.0f, 6.0f, 3.0f);
  const TreeView map = sphereMapView(centre, 0.5f, eye, glm::vec3(0, 0, -1), 150.0f, 4.0f / 3.0f);
  EXPECT_TRUE(map.sphereMap);
  EXPECT_EQ(map.pass.eye, centre);
  EXPECT_FALSE(map.pass.mirrored);
  // The eye is at the map's centre; 75 degrees off the axis is the border of the smaller (y)
  // dimension.
  const glm::mat4 viewProj = map.pass.projection * map.pass.viewMatrix;
  const glm::vec4 atEye = viewProj * glm::vec4(eye - centre, 0.0f);
  EXPECT_GT(atEye.w, 0.0f);
  EXPECT_NEAR(atEye.x / atEye.w, 0.0f, 1e-5f);
  EXPECT_NEAR(atEye.y / atEye.w, 0.0f, 1e-5f);
  const glm::vec3 axis = glm::normalize(eye - centre);
  const glm::vec3 up = glm::normalize(glm::vec3(glm::inverse(map.pass.viewMatrix) * glm::vec4(0, 1, 0, 0)));
  const float a = glm::radians(75.0f);
  const glm::vec4 edge = viewProj * glm::vec4(std::cos(a) * axis + std::sin(a) * up, 0.0f);
  EXPECT_NEAR(edge.y / edge.w, 1.0f, 1e-4f);
  // An eye at the centre looks back along the fallback direction; no NaN anywhere.
  const TreeView inside = sphereMapView(centre, 0.5f, centre, glm::vec3(0, 0, -1), 150.0f, 1.0f);
  const glm::vec4 back = inside.pass.projection * inside.pass.viewMatrix * glm::vec4(0, 0, 1, 0);
  EXPECT_GT(back.w, 0.0f);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(inside.pass.viewMatrix[c][r]));
}

TEST(ReflectionTree, ReflectorsBehindOrOutsideOrSelfAreCulledWithTheirReason) {
  Scene scene = facingMirrors();
  // Beyond the end of the corridor looking away from it (along +x): both mirrors are behind
  // the camera, front-facing but outside the frustum.
  View away = lookAt(glm::vec3(6.0f, 0.0f, 0.0f), glm::vec3(10.0f, 0.0f, 0.0f), scene.cameras[0]);
  ReflectionTree tree = buildReflectionTree(scene, away, treeSettings(2));
  EXPECT_EQ(countRendered(tree), 0);
  for (int c : tree.nodes[0].children)
    EXPECT_EQ(tree.nodes[static_cast<std::size_t>(c)].reason, CullReason::OutsideFrustum);
  // With culling off they are traced anyway (whole-screen maps), behind the camera or not.
  tree = buildReflectionTree(scene, away, treeSettings(2, false));
  EXPECT_EQ(countRendered(tree), 2 + 2);
  for (std::size_t i = 1; i < tree.nodes.size(); ++i) {
    if (tree.nodes[i].status != NodeStatus::Rendered) continue;
    EXPECT_EQ(tree.viewOf(static_cast<int>(i)).scissor, (PixelRect{0, 0, 160, 120}));
  }
  // An eye behind both mirror planes (outside the corridor): both back-facing.
  View outside = lookAt(glm::vec3(0.0f, 0.0f, 4.0f), glm::vec3(0.0f, 0.0f, 0.0f), scene.cameras[0]);
  tree = buildReflectionTree(scene, outside, treeSettings(2));
  int backFacing = 0;
  for (int c : tree.nodes[0].children)
    backFacing += tree.nodes[static_cast<std::size_t>(c)].reason == CullReason::BackFacing;
  EXPECT_EQ(backFacing, 1);  // the mirror facing -z, seen from z = 4, is front-facing
  // Every rendered reflection lists its own reflector as culled "self" and never traces it.
  tree = buildReflectionTree(scene, scene.cameraView(0), treeSettings(4));
  for (std::size_t i = 1; i < tree.nodes.size(); ++i) {
    const ReflectionNode& n = tree.nodes[i];
    if (n.parent > 0 && n.reflector == tree.nodes[static_cast<std::size_t>(n.parent)].reflector) {
      EXPECT_EQ(n.reason, CullReason::Self);
    }
  }
}

TEST(ReflectionTree, CullingNarrowsEachLevelInsideItsParent) {
  const Scene scene = facingMirrors(0.3f);
  const ReflectionTree tree = buildReflectionTree(scene, scene.cameraView(0), treeSettings(6));
  ASSERT_GT(countRendered(tree), 1);
  for (std::size_t i = 1; i < tree.nodes.size(); ++i) {
    const ReflectionNode& n = tree.nodes[i];
    if (n.status != NodeStatus::Rendered) continue;
    const PixelRect own = tree.viewOf(static_cast<int>(i)).scissor;
    const PixelRect parent = tree.viewOf(n.parent).scissor;
    EXPECT_FALSE(own.empty());
    EXPECT_EQ(own.intersect(parent), own) << "level " << n.level;
    if (n.level > 1) {
      EXPECT_LT(own.area(), parent.area());
    }
  }
  // The ball hidden behind the first mirror is in the main view's frustum (drawn, occluded)
  // but behind the mirror plane of that mirror's view: not drawn there.
  const int hidden = static_cast<int>(scene.objects.size()) - 1;
  const auto draws = [&](int node, int object) {
    const std::vector<int>& plain = tree.viewOf(node).plain;
    return std::find(plain.begin(), plain.end(), object) != plain.end();
  };
  EXPECT_TRUE(draws(0, hidden));
  int first = -1;
  for (int c : tree.nodes[0].children)
    if (tree.nodes[static_cast<std::size_t>(c)].reflector == tree.planarReflectors[0] &&
        tree.nodes[static_cast<std::size_t>(c)].status == NodeStatus::Rendered)
      first = c;
  ASSERT_GE(first, 0);
  EXPECT_FALSE(draws(first, hidden));
}

TEST(ReflectionTree, DepthZeroAndTheBudget) {
  const Scene scene = facingMirrors();
  ReflectionTree tree = buildReflectionTree(scene, scene.cameraView(0), treeSettings(0));
  EXPECT_EQ(countRendered(tree), 0);
  EXPECT_TRUE(tree.reflectionsPerLevel().empty());
  TreeSettings s = treeSettings(8);
  s.maxReflections = 3;
  tree = buildReflectionTree(scene, scene.cameraView(0), s);
  EXPECT_EQ(countRendered(tree), 3);
  bool budget = false;
  for (const ReflectionNode& n : tree.nodes) budget |= n.reason == CullReason::Budget;
  EXPECT_TRUE(budget);
}

TEST(ReflectionTree, SmallerMapsConvertRectanglesConservatively) {
  EXPECT_EQ(convertRect({10, 20, 30, 40}, 100, 100, 100, 100), (PixelRect{10, 20, 30, 40}));
  const PixelRect half = convertRect({10, 20, 31, 41}, 100, 100, 50, 50);
  EXPECT_EQ(half, (PixelRect{4, 9, 17, 22}));
  EXPECT_EQ(convertRect({0, 0, 100, 100}, 100, 100, 50, 50), (PixelRect{0, 0, 50, 50}));
  EXPECT_TRUE(convertRect({}, 100, 100, 50, 50).empty());
}

TEST(ReflectionTree, FullTreeCounts) {
  EXPECT_EQ(fullTreeReflections(6, 2), 6 + 30);
  EXPECT_EQ(fullTreeReflections(2, 10), 20);
  EXPECT_EQ(fullTreeReflections(3, 3), 3 + 6 + 12);
  EXPECT_EQ(fullTreeReflections(1, 5), 1);
  EXPECT_EQ(fullTreeReflections(0, 5), 0);
  EXPECT_EQ(fullTreeReflections(100, 0), 0);
  EXPECT_EQ(fullTreeReflections(100, 64), 1LL << 62);  // saturated, no overflow
}

TEST(FrameStats, TextJsonAndPredictions) {
  const Scene scene = facingMirrors();
  const ReflectionTree tree = buildReflectionTree(scene, scene.cameraView(0), treeSettings(3));
  FrameStats stats = statsFromTree(scene, tree, ReflectionMethod::ReflectionTracing);
  EXPECT_EQ(stats.reflections, 3);
  EXPECT_EQ(stats.reflectionsPerLevel, (std::vector<int>{1, 1, 1}));
  EXPECT_EQ(stats.predictedTextureBytes, 3u * 160u * 120u * 12u);
  EXPECT_EQ(stats.traditionalBytes, 3u * 160u * 120u * 8u + 160u * 120u * 4u);
  EXPECT_EQ(stats.traditionalWorstCaseTextures, 2 + 2 + 2);
  EXPECT_EQ(predictTextureBytes(ReflectionMethod::Stencil, tree), 0u);
  EXPECT_EQ(predictTextureBytes(ReflectionMethod::Traditional, tree), stats.traditionalBytes);
  EXPECT_GT(stats.texelsRendered, 0);
  EXPECT_EQ(stats.nodes[0].name, "main view");

  const std::string text = formatStatsText(stats);
  for (const char* expected : {"main view", "L1 ", "L2 ", "L3 ", "culled, self", "depth limit",
                               "per level", "L1 1 L2 1 L3 1", "traditional", "oblique"})
    EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;

  const nlohmann::json j = nlohmann::json::parse(formatStatsJson(stats));
  EXPECT_EQ(j["method"], "reflection-tracing");
  EXPECT_EQ(j["reflections"], 3);
  EXPECT_EQ(j["nodes"].size(), stats.nodes.size());
  EXPECT_EQ(j["nodes"][0]["parent"], -1);
  int culled = 0;
  for (const auto& node : j["nodes"]) culled += node["status"] == "culled";
  EXPECT_GT(culled, 0);
}

TEST(ReflectionTree, SceneFilesBehaveAsTheirReadmeSays) {
  const auto load = [](const char* name) {
    auto scene = loadScene(std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/" + name + ".gltf");
    EXPECT_TRUE(scene.ok()) << name;
    return scene.ok() ? std::move(scene).value() : Scene();
  };
  {
    const Scene scene = load("stiff_mirror_behind");
    EXPECT_EQ(
        countRendered(buildReflectionTree(scene, scene.cameraView(0), treeSettings(2, false))), 0);
  }
  {
    const Scene scene = load("stiff_camera_on_mirror");
    EXPECT_EQ(
        countRendered(buildReflectionTree(scene, scene.cameraView(0), treeSettings(2, false))), 0);
  }
  {
    const Scene scene = load("stiff_reflectors_outside_view");
    EXPECT_EQ(countRendered(buildReflectionTree(scene, scene.cameraView(0), treeSettings(2))), 0);
  }
  {
    const Scene scene = load("stiff_camera_near_mirror");
    const ReflectionTree tree = buildReflectionTree(scene, scene.cameraView(0), treeSettings(2));
    ASSERT_EQ(countRendered(tree), 1);
    // 0.1 mm from the plane: the oblique projection would lose depth precision.
    for (std::size_t i = 1; i < tree.nodes.size(); ++i) {
      if (tree.nodes[i].status == NodeStatus::Rendered) {
        EXPECT_FALSE(tree.viewOf(static_cast<int>(i)).oblique);
      }
    }
  }
}

}  // namespace
}  // namespace specula
