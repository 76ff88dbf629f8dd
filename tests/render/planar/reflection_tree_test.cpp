// The reflection tree without GL: which reflectors are traced or culled and why, exact mirrored
// views (oblique near plane or clip-plane fallback), narrowing, budgets, and the statistics'
// text, JSON and memory predictions.
#include "core/render/planar/reflection_tree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>
#include <random>

#include "core/render/frame/frame_stats.h"
#include "core/render/frame/projection.h"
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

// ---------------------------------------------------------------------------------------------
// The contribution cut-off

// The reflector indices from the main view to `node`: a node's identity across trees.
std::vector<int> pathOf(const ReflectionTree& tree, int node) {
  std::vector<int> path;
  for (int n = node; n > 0; n = tree.nodes[static_cast<std::size_t>(n)].parent)
    path.push_back(tree.nodes[static_cast<std::size_t>(n)].reflector);
  std::reverse(path.begin(), path.end());
  return path;
}

// Four mirror walls of different reflectance and tint around two balls, and a tilted mirror
// on the floor: many paths, contributions spread over orders of magnitude.
Scene mirrorRoom() {
  Scene s;
  const int floor = test::addMaterial(s, glm::vec3(0.6f));
  const int grey = test::addMaterial(s, glm::vec3(0.9f), 1.0f, 0.0f);
  const int red = test::addMaterial(s, glm::vec3(0.9f, 0.3f, 0.2f), 0.6f, 0.0f);
  const int dark = test::addMaterial(s, glm::vec3(0.3f), 0.3f, 0.0f);
  test::addQuad(s, 3.0f, 3.0f, floor, test::facing({0, -1, 0}, {0, 1, 0}));
  test::addQuad(s, 2.0f, 1.0f, grey, test::facing({0, 0, -2}, {0, 0, 1}));
  test::addQuad(s, 2.0f, 1.0f, red, test::facing({0, 0, 2}, {0, 0, -1}));
  test::addQuad(s, 2.0f, 1.0f, dark, test::facing({-2, 0, 0}, {1, 0, 0}));
  test::addQuad(s, 2.0f, 1.0f, grey, test::facing({2, 0, 0}, {-1, 0, 0}));
  test::addQuad(s, 0.5f, 0.5f, red, test::facing({0.5f, -0.9f, 0.5f}, glm::normalize(glm::vec3(0.2f, 1, 0.1f))));
  test::addSphere(s, {0.6f, -0.5f, -0.4f}, 0.3f, floor, 8, 16);
  test::addSphere(s, {-0.7f, -0.6f, 0.5f}, 0.25f, floor, 8, 16);
  test::addDirectionalLight(s, {0, -1, 0}, 1.0f);
  test::addCamera(s, {0.0f, 0.0f, 1.0f}, {0.3f, -0.1f, -1.5f}, 0.9f, 0.05f);
  test::finish(s);
  return s;
}

TEST(ReflectionTree, ContributionIsReflectanceTimesAnAreaThatOnlyShrinks) {
  const Scene scene = facingMirrors();
  const ReflectionTree tree = buildReflectionTree(scene, scene.cameraView(0), treeSettings(4));
  EXPECT_FLOAT_EQ(tree.nodes[0].contribution(), 160.0f * 120.0f);
  for (std::size_t i = 1; i < tree.nodes.size(); ++i) {
    const ReflectionNode& n = tree.nodes[i];
    if (n.status != NodeStatus::Rendered) continue;
    const ReflectionNode& parent = tree.nodes[static_cast<std::size_t>(n.parent)];
    // The mirrors: r = 1, base colour 0.9.
    EXPECT_NEAR(n.reflectance, std::pow(0.9f, static_cast<float>(n.level)), 1e-5f);
    EXPECT_GT(n.screenArea, 0.0f);
    EXPECT_LE(n.screenArea, parent.screenArea);
    EXPECT_LE(n.screenArea, static_cast<float>(n.screenRect.area()));
  }
  // The first mirror (2 x 1.5 m, 2 m ahead, nearly frontal) covers its projected rectangle:
  // the polygon's area, not the bounding rectangle's (which has a texel of slack each side).
  int first = -1;
  for (int c : tree.nodes[0].children)
    if (tree.nodes[static_cast<std::size_t>(c)].status == NodeStatus::Rendered) first = c;
  ASSERT_GE(first, 0);
  const ReflectionNode& n = tree.nodes[static_cast<std::size_t>(first)];
  EXPECT_LT(n.screenArea, static_cast<float>(n.bounds.area()));
  EXPECT_GT(n.screenArea, 0.8f * static_cast<float>(n.bounds.area()));
}

TEST(ReflectionTree, CutoffZeroLeavesTheTreeAsItWas) {
  const Scene scene = mirrorRoom();
  TreeSettings off = treeSettings(3);
  TreeSettings tiny = off;
  tiny.cutoff = 1e-30f;  // on, but below every visible reflection's contribution
  const ReflectionTree a = buildReflectionTree(scene, scene.cameraView(0), off);
  const ReflectionTree b = buildReflectionTree(scene, scene.cameraView(0), tiny);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  ASSERT_EQ(a.views.size(), b.views.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    EXPECT_EQ(a.nodes[i].reflector, b.nodes[i].reflector);
    EXPECT_EQ(a.nodes[i].status, b.nodes[i].status);
    EXPECT_EQ(a.nodes[i].reason, b.nodes[i].reason);
    EXPECT_EQ(a.nodes[i].bounds, b.nodes[i].bounds);
    EXPECT_EQ(a.nodes[i].children, b.nodes[i].children);
    EXPECT_NE(a.nodes[i].reason, CullReason::Contribution);
  }
  for (std::size_t i = 0; i < a.views.size(); ++i) {
    EXPECT_EQ(a.views[i].scissor, b.views[i].scissor);
    EXPECT_EQ(a.views[i].plain, b.views[i].plain);
  }
  EXPECT_GT(a.renderedReflections(), 10);
}

// The cut-off never removes a branch above the threshold: over many random views and several
// thresholds, every node culled by it is below it, every rendered reflection is at or above
// it, and every node of the uncut tree whose path stays at or above it is still rendered.
TEST(ReflectionTree, CutoffRemovesOnlyBranchesBelowTheThreshold) {
  const Scene scene = mirrorRoom();
  std::mt19937 random(9);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  int culledByCutoff = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const glm::vec3 eye(1.6f * unit(random), 0.6f * unit(random), 1.6f * unit(random));
    const glm::vec3 target(2.0f * unit(random), 0.5f * unit(random), 2.0f * unit(random));
    if (glm::length(target - eye) < 0.1f) continue;
    const View view = lookAt(eye, target, scene.cameraView(0).camera);
    const ReflectionTree full = buildReflectionTree(scene, view, treeSettings(3));
    for (float cutoff : {0.5f, 20.0f, 300.0f}) {
      TreeSettings s = treeSettings(3);
      s.cutoff = cutoff;
      const ReflectionTree cut = buildReflectionTree(scene, view, s);
      std::vector<std::vector<int>> renderedPaths;
      for (std::size_t i = 1; i < cut.nodes.size(); ++i) {
        const ReflectionNode& n = cut.nodes[i];
        if (n.reason == CullReason::Contribution) {
          EXPECT_LT(n.contribution(), cutoff);
          ++culledByCutoff;
        }
        if (n.status == NodeStatus::Rendered) {
          EXPECT_GE(n.contribution(), cutoff);
          renderedPaths.push_back(pathOf(cut, static_cast<int>(i)));
        }
      }
      for (std::size_t i = 1; i < full.nodes.size(); ++i) {
        if (full.nodes[i].status != NodeStatus::Rendered) continue;
        bool above = true;
        for (int n = static_cast<int>(i); n > 0; n = full.nodes[static_cast<std::size_t>(n)].parent)
          above &= full.nodes[static_cast<std::size_t>(n)].contribution() >= cutoff;
        if (!above) continue;
        const std::vector<int> path = pathOf(full, static_cast<int>(i));
        EXPECT_NE(std::find(renderedPaths.begin(), renderedPaths.end(), path), renderedPaths.end())
            << "trial " << trial << " cut-off " << cutoff << " level " << full.nodes[i].level;
      }
    }
  }
  EXPECT_GT(culledByCutoff, 40);  // the thresholds did cut
}

TEST(ReflectionTree, CutoffEndsTheCorridorWhereItGrowsDimAndSmall) {
  auto loaded =
      loadScene(std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/stiff_corridor.gltf");
  ASSERT_TRUE(loaded.ok());
  const Scene& scene = *loaded;
  TreeSettings s = treeSettings(10);
  const ReflectionTree full = buildReflectionTree(scene, scene.cameraView(0), s);
  s.cutoff = 500.0f;
  const ReflectionTree cut = buildReflectionTree(scene, scene.cameraView(0), s);
  const auto deepest = [](const ReflectionTree& tree) {
    const std::vector<int> levels = tree.reflectionsPerLevel();
    int last = 0;
    for (std::size_t k = 0; k < levels.size(); ++k)
      if (levels[k] > 0) last = static_cast<int>(k) + 1;
    return last;
  };
  // At 160x120 the images recede out of the side of the view after 5 levels.
  EXPECT_GE(deepest(full), 5);
  EXPECT_GE(deepest(cut), 2);               // the near, bright images stay
  EXPECT_LT(deepest(cut), deepest(full));   // the far, dim, small ones go
  EXPECT_EQ(cut.reflectionsPerLevel()[0], full.reflectionsPerLevel()[0]);
  int reasons = 0;
  for (const ReflectionNode& n : cut.nodes) reasons += n.reason == CullReason::Contribution;
  EXPECT_GT(reasons, 0);
  // The statistics list them under their reason.
  const std::string text = formatStatsText(statsFromTree(scene, cut, ReflectionMethod::ReflectionTracing));
  EXPECT_NE(text.find("culled, below cut-off: "), std::string::npos) << text;
}

// ---------------------------------------------------------------------------------------------
// Area-scaled maps

TEST(ReflectionTree, ScaleStepsHaveHysteresis) {
  EXPECT_DOUBLE_EQ(scaleOfStep(0), 1.0);
  EXPECT_DOUBLE_EQ(scaleOfStep(4), 0.5);
  EXPECT_DOUBLE_EQ(scaleOfStep(8), 0.25);
  EXPECT_EQ(chooseScaleStep(-1, 3), -1);  // nothing finer than the map's own grid fits
  EXPECT_EQ(chooseScaleStep(2, -1), 2);   // no previous frame: the finest that fits
  // The finest fitting step wavering between 2 and 3 keeps the coarser one (3) once it was
  // chosen; it only changes when the previous one no longer fits or is two steps off.
  EXPECT_EQ(chooseScaleStep(2, 3), 3);
  EXPECT_EQ(chooseScaleStep(3, 3), 3);
  EXPECT_EQ(chooseScaleStep(2, 2), 2);
  EXPECT_EQ(chooseScaleStep(3, 2), 3);  // 2 no longer fits
  EXPECT_EQ(chooseScaleStep(2, 4), 2);  // two steps coarser than it could be: follows
}

// A mirror seen at a grazing angle: its polygon fills little of its bounding rectangle, so
// its map (and the deeper ones) can be coarser.
Scene grazingMirrors() {
  Scene s;
  const int floor = test::addMaterial(s, glm::vec3(0.6f));
  const int mirror = test::addMaterial(s, glm::vec3(0.9f), 1.0f, 0.0f);
  test::addQuad(s, 3.0f, 3.0f, floor, test::facing({0, -1, 0}, {0, 1, 0}));
  test::addQuad(s, 1.5f, 1.0f, mirror,
                test::facing({0, 0, -1.5f}, glm::normalize(glm::vec3(0.5f, 0.3f, 1))));
  test::addQuad(s, 1.5f, 1.0f, mirror,
                test::facing({0, 0, 1.5f}, glm::normalize(glm::vec3(0.3f, -0.2f, -1))));
  test::addSphere(s, {0.5f, -0.5f, 0.0f}, 0.3f, floor, 8, 16);
  test::addDirectionalLight(s, {0, -1, 0}, 1.0f);
  test::addCamera(s, {-0.8f, 0.4f, 0.5f}, {0.2f, -0.2f, -1.5f}, 0.9f, 0.05f);
  test::finish(s);
  return s;
}

// With maps of half the screen's size, small reflections draw at up to one texel per screen
// pixel, placed at the map's origin: finer than the map's own grid, never outside the map.
TEST(ReflectionTree, AreaScalingRefinesSmallReflectionsWithinTheMap) {
  const Scene scene = grazingMirrors();
  TreeSettings s = treeSettings(4);
  s.mapWidth = 80;
  s.mapHeight = 60;
  const ReflectionTree uniform = buildReflectionTree(scene, scene.cameraView(0), s);
  s.areaScaling = true;
  const ReflectionTree scaled = buildReflectionTree(scene, scene.cameraView(0), s);
  const ReflectionTree screen =
      buildReflectionTree(scene, scene.cameraView(0), treeSettings(4));
  ASSERT_EQ(uniform.nodes.size(), scaled.nodes.size());  // the same reflections
  long long uniformTexels = 0, scaledTexels = 0, screenTexels = 0;
  int finer = 0;
  for (std::size_t i = 1; i < scaled.nodes.size(); ++i) {
    const ReflectionNode& n = scaled.nodes[i];
    EXPECT_EQ(n.status, uniform.nodes[i].status);
    if (n.status != NodeStatus::Rendered) continue;
    const TreeView& v = scaled.viewOf(static_cast<int>(i));
    if (n.scaleStep >= 0) {
      ++finer;
      EXPECT_GT(scaleOfStep(n.scaleStep), 0.5);
      EXPECT_NEAR(v.gridWidth, scaleOfStep(n.scaleStep) * 160, 0.5);
      EXPECT_EQ(v.mapOffset, glm::ivec2(v.scissor.x0, v.scissor.y0));
    } else {
      EXPECT_EQ(v.gridWidth, 80);
      EXPECT_EQ(v.mapOffset, glm::ivec2(0));
    }
    // Its part of the map lies inside the map.
    EXPECT_LE(v.scissor.width(), 80);
    EXPECT_LE(v.scissor.height(), 60);
    EXPECT_GE(v.scissor.x0 - v.mapOffset.x, 0);
    EXPECT_LE(v.scissor.x1 - v.mapOffset.x, 80);
    uniformTexels += uniform.viewOf(static_cast<int>(i)).scissor.area();
    scaledTexels += v.scissor.area();
    screenTexels += screen.viewOf(static_cast<int>(i)).scissor.area();
  }
  EXPECT_GT(finer, 0);
  EXPECT_GT(scaledTexels, uniformTexels);  // more detail than the small maps alone
  EXPECT_LE(scaledTexels, screenTexels + 4 * static_cast<long long>(scaled.nodes.size()) * 80);
  // At map size = screen size there is nothing finer: the tree is the one without scaling.
  TreeSettings full = treeSettings(4);
  full.areaScaling = true;
  const ReflectionTree same = buildReflectionTree(scene, scene.cameraView(0), full);
  for (std::size_t i = 0; i < same.views.size(); ++i)
    EXPECT_EQ(same.views[i].scissor, screen.views[i].scissor);
}

// A camera dollying slowly back and forth over many frames, with the previous frame's steps as
// SceneRenderer keeps them: the sizes change far less often than when each frame chooses
// afresh (which flips them at every crossing of a step boundary); a small motion changes none.
TEST(ReflectionTree, AreaScalingDoesNotFlickerWhileTheCameraMoves) {
  const Scene scene = grazingMirrors();
  TreeSettings s = treeSettings(3);
  s.mapWidth = 64;
  s.mapHeight = 48;
  s.areaScaling = true;
  const View base = scene.cameraView(0);
  const auto countChanges = [&](float amplitude, bool withHistory) {
    ScaleHistory history;
    std::map<NodePath, std::vector<int>> steps;
    for (int frame = 0; frame < 60; ++frame) {
      const float t = 1.5f + amplitude * std::sin(0.3f * static_cast<float>(frame));
      // A dolly: the reflections grow and shrink.
      const glm::vec3 target = base.eye + glm::vec3(1.0f, -0.6f, -2.0f);
      const View view = lookAt(base.eye + t * glm::normalize(base.eye - target), target, base.camera);
      s.scaleHistory = withHistory ? &history : nullptr;
      history = scaleHistoryOf(buildReflectionTree(scene, view, s));
      for (const auto& [path, step] : history) steps[path].push_back(step);
    }
    int changes = 0;
    for (const auto& [path, list] : steps)
      for (std::size_t k = 1; k < list.size(); ++k) changes += list[k] != list[k - 1];
    return changes;
  };
  const int without = countChanges(0.4f, false);
  EXPECT_GT(without, 10);  // the motion does cross step boundaries, back and forth
  EXPECT_LE(3 * countChanges(0.4f, true), without);
  EXPECT_EQ(countChanges(0.1f, true), 0);
}

// A view-dependent sphere map is looked up by direction: with area scaling it gets about two
// texels per screen pixel its ball can cover instead of the whole map, and keeps its step
// while the ball's size wavers.
TEST(ReflectionTree, AreaScalingSizesSphereMapsToTheirBall) {
  Scene s;
  const int floor = test::addMaterial(s, glm::vec3(0.6f));
  const int chrome = test::addMaterial(s, glm::vec3(0.9f), 1.0f, 0.0f);
  test::addQuad(s, 3.0f, 3.0f, floor, test::facing({0, -1, 0}, {0, 1, 0}));
  test::addSphere(s, {0.0f, -0.6f, -2.0f}, 0.3f, chrome, 12, 24);
  test::addDirectionalLight(s, {0, -1, 0}, 1.0f);
  test::addCamera(s, {0.0f, 0.0f, 1.0f}, {0.0f, -0.5f, -2.0f}, 0.9f, 0.05f);
  test::finish(s);
  s.objects[1].reflector = ReflectorClass::Curved;
  TreeSettings settings = treeSettings(2);
  settings.viewDependent = true;
  const ReflectionTree whole = buildReflectionTree(s, s.cameraView(0), settings);
  settings.areaScaling = true;
  const ReflectionTree scaled = buildReflectionTree(s, s.cameraView(0), settings);
  ASSERT_EQ(whole.curvedReflectors.size(), 1u);
  int spheres = 0;
  for (std::size_t i = 1; i < scaled.nodes.size(); ++i) {
    const ReflectionNode& n = scaled.nodes[i];
    if (!n.curved || n.status != NodeStatus::Rendered) continue;
    ++spheres;
    const TreeView& v = scaled.viewOf(static_cast<int>(i));
    EXPECT_EQ(whole.viewOf(static_cast<int>(i)).scissor.area(), 160 * 120);
    EXPECT_GT(n.scaleStep, 0);
    EXPECT_EQ(v.scissor, (PixelRect{0, 0, v.gridWidth, v.gridHeight}));
    EXPECT_GE(static_cast<double>(v.scissor.area()), 2.0 * n.screenArea);  // enough texels
    EXPECT_LT(v.scissor.area(), 160 * 120);
    // One step finer is kept; coarser than needed is not.
    ScaleHistory history = scaleHistoryOf(scaled);
    const NodePath path = scaled.pathOf(static_cast<int>(i));
    history[path] = n.scaleStep - 1;
    settings.scaleHistory = &history;
    const ReflectionTree kept = buildReflectionTree(s, s.cameraView(0), settings);
    EXPECT_EQ(kept.nodes[i].scaleStep, n.scaleStep - 1);
    history[path] = n.scaleStep + 1;
    const ReflectionTree refused = buildReflectionTree(s, s.cameraView(0), settings);
    EXPECT_EQ(refused.nodes[i].scaleStep, n.scaleStep);
    settings.scaleHistory = nullptr;
  }
  EXPECT_EQ(spheres, 1);
}

// What a scaled sphere map sees is drawn at its density: a planar mirror in it at the sphere
// map's grid (not the whole map's), a second ball in it sized by its share of the sphere map
// times the pixels of the ball showing that map. And a rough mirror draws at the grid its lobe
// needs, never finer than a coarse parent's.
TEST(ReflectionTree, AreaScalingDrawsWhatASphereMapSeesAtItsDensity) {
  Scene s;
  const int mirror = test::addMaterial(s, glm::vec3(0.9f), 1.0f, 0.0f);
  const int chrome = test::addMaterial(s, glm::vec3(0.9f), 1.0f, 0.0f);
  test::addQuad(s, 4.0f, 4.0f, mirror, test::facing({0, -1, 0}, {0, 1, 0}));
  test::addSphere(s, {-0.4f, -0.6f, -2.0f}, 0.3f, chrome, 12, 24);
  test::addSphere(s, {0.4f, -0.8f, -2.2f}, 0.15f, chrome, 12, 24);
  test::addDirectionalLight(s, {0, -1, 0}, 1.0f);
  test::addCamera(s, {0.0f, 0.0f, 1.0f}, {0.0f, -0.5f, -2.0f}, 0.9f, 0.05f);
  test::finish(s);
  s.objects[1].reflector = ReflectorClass::Curved;
  s.objects[2].reflector = ReflectorClass::Curved;
  TreeSettings settings = treeSettings(2, true, 640, 480);
  settings.viewDependent = true;
  settings.areaScaling = true;
  const ReflectionTree tree = buildReflectionTree(s, s.cameraView(0), settings);
  int planarInSphere = 0, sphereInSphere = 0;
  for (std::size_t i = 1; i < tree.nodes.size(); ++i) {
    const ReflectionNode& n = tree.nodes[i];
    if (n.status != NodeStatus::Rendered || n.parent <= 0) continue;
    const ReflectionNode& parent = tree.nodes[static_cast<std::size_t>(n.parent)];
    const TreeView& pv = tree.viewOf(n.parent);
    const TreeView& v = tree.viewOf(static_cast<int>(i));
    if (!parent.curved || parent.scaleStep <= 0) continue;
    if (!n.curved) {
      ++planarInSphere;
      EXPECT_GE(n.scaleStep, 0);
      EXPECT_LE(v.gridHeight, pv.gridHeight);  // no finer than the sphere map
      EXPECT_GE(v.gridHeight, pv.gridHeight * 0.84);  // within a step of it
    } else {
      ++sphereInSphere;
      EXPECT_LE(v.scissor.area(), pv.scissor.area() / 4);  // the whole ball drew as much
    }
  }
  EXPECT_GT(planarInSphere, 0);
  EXPECT_GT(sphereInSphere, 0);

  // A rough floor: its far lobe spans many screen texels at 640x480, so it draws coarser.
  s.objects[0].roughness = 0.3f;
  const ReflectionTree rough = buildReflectionTree(s, s.cameraView(0), settings);
  ASSERT_GT(rough.nodes.size(), 1u);
  const ReflectionNode& floor = rough.nodes[rough.nodes[0].children[0]];
  ASSERT_EQ(floor.status, NodeStatus::Rendered);
  EXPECT_GT(floor.scaleStep, 0);
  EXPECT_LT(rough.viewOf(rough.nodes[0].children[0]).gridHeight, 480);
  settings.gloss = false;  // unfiltered, a rough reflector is a mirror: the map's own grid
  const ReflectionTree sharp = buildReflectionTree(s, s.cameraView(0), settings);
  EXPECT_EQ(sharp.nodes[sharp.nodes[0].children[0]].scaleStep, -1);
}

// A view keeps TreeSettings::listedCulled culled children as nodes and counts the rest, so the
// tree's memory per rendered reflection does not grow with the reflectors in the scene (it did:
// a node for every reflector every view did not trace, about 1.2 MB per reflection with 4000
// mirrors).
TEST(ReflectionTree, MemoryPerReflectionDoesNotGrowWithTheReflectors) {
  std::vector<double> perReflection;
  for (int perWall : {100, 600}) {
    SCOPED_TRACE(perWall);
    const Scene scene = test::wallsOfMirrors(perWall);
    TreeSettings settings = treeSettings(2, true, 128, 96);
    settings.maxReflections = 400;
    const ReflectionTree tree = buildReflectionTree(scene, scene.cameraView(0), settings);
    const int rendered = tree.renderedReflections();
    ASSERT_GT(rendered, 100);
    // Nodes: the rendered ones and at most listedCulled culled children of each view.
    EXPECT_LE(tree.nodes.size(), static_cast<std::size_t>(rendered + 1) *
                                     static_cast<std::size_t>(1 + settings.listedCulled));
    // Every culled child is counted, listed or not: each view looked at every reflector.
    for (const ReflectionNode& n : tree.nodes) {
      if (n.status != NodeStatus::Rendered) continue;
      int listed = 0, renderedChildren = 0;
      for (int c : n.children) {
        const ReflectionNode& child = tree.nodes[static_cast<std::size_t>(c)];
        listed += child.status == NodeStatus::Culled;
        renderedChildren += child.status == NodeStatus::Rendered;
      }
      EXPECT_EQ(listed + n.unlistedCulled, n.culledCount());
      EXPECT_LE(listed, settings.listedCulled);
      EXPECT_EQ(renderedChildren + n.culledCount(), 2 * perWall);
    }
    // What is left per reflection: its node, its view and the view's draw list (one int per
    // object it draws), a few kilobytes.
    const double bytes = static_cast<double>(tree.bytes()) / rendered;
    EXPECT_LT(bytes, 12.0 * 1024.0 + 4.0 * static_cast<double>(scene.objects.size()));
    perReflection.push_back(bytes);
  }
  // Six times the reflectors: the draw lists grow, the rest does not.
  EXPECT_LT(perReflection[1], 2.0 * perReflection[0]);
}

TEST(FrameStats, UnlistedCulledChildrenAreCountedInTheText) {
  const Scene scene = test::wallsOfMirrors(100);
  TreeSettings settings = treeSettings(1, true, 128, 96);
  settings.listedCulled = 3;
  const ReflectionTree tree = buildReflectionTree(scene, scene.cameraView(0), settings);
  const FrameStats stats = statsFromTree(scene, tree, ReflectionMethod::ReflectionTracing);
  ASSERT_GT(stats.nodes[0].unlistedCulled, 0);
  int culled = 0;
  for (int c : stats.nodes[0].culled) culled += c;
  EXPECT_EQ(culled + stats.reflections, 200);
  const std::string text = formatStatsText(stats);
  // The counts are the tree's, whatever was listed.
  const int outside = stats.nodes[0].culled[static_cast<std::size_t>(CullReason::OutsideFrustum)];
  ASSERT_GT(outside, 3);
  EXPECT_NE(text.find("culled, outside frustum: " + std::to_string(outside) + " ("),
            std::string::npos)
      << text;
  const auto json = nlohmann::json::parse(formatStatsJson(stats));
  EXPECT_EQ(json["nodes"][0]["unlistedCulled"].get<int>(), stats.nodes[0].unlistedCulled);
}

}  // namespace
}  // namespace specula
