// The stiff and extreme suite (stiff_*.gltf): small scenes that each push one thing to its limit
// (recursion, grazing angles, eye-on-mirror, scale, depth range, contact, concavity, facet count,
// near-planarity, degenerate triangles, culling). Each states what it checks in
// scenes[0].extras.specula.checks, repeated in assets/scenes/README.md.
//
// Sections: kit · recursion and viewing angles · scale and depth range · curved stress ·
// classification stress · culling · the list.
#include <cmath>
#include <utility>

#include "assets/generator/det_math.h"
#include "assets/generator/scene_defs.h"
#include "assets/generator/scene_kit.h"

namespace specula::scenegen {

namespace {

// ---------------------------------------------------------------------------------------------
// Kit: the materials every stiff scene uses, a checker floor and three props.

struct Kit {
  int floor = -1;
  int red = -1;
  int green = -1;
  int blue = -1;
  int yellow = -1;
  int mirror = -1;
  int backing = -1;
};

Kit makeKit(GltfDocument& doc, const glm::vec3& mirrorTint = glm::vec3(1.0f)) {
  Kit k;
  const int checker = doc.addTexture(
      checkerTexture("checker", kSmallTextureSize, 2, {0.85f, 0.85f, 0.82f}, {0.2f, 0.22f, 0.26f}));
  k.floor = diffuseMaterial(doc, "checker_floor", glm::vec3(1.0f), checker);
  k.red = diffuseMaterial(doc, "red", {0.7f, 0.08f, 0.06f});
  k.green = diffuseMaterial(doc, "green", {0.1f, 0.5f, 0.12f});
  k.blue = diffuseMaterial(doc, "blue", {0.07f, 0.15f, 0.6f});
  k.yellow = diffuseMaterial(doc, "yellow", {0.8f, 0.6f, 0.05f});
  k.mirror = mirrorMaterial(doc, "mirror", mirrorTint);
  k.backing = diffuseMaterial(doc, "backing", {0.25f, 0.25f, 0.27f});
  return k;
}

// A checker floor facing +Y centred on `centre`, one checker square per metre (times uvPerMetre).
int addFloor(GltfDocument& doc, const Kit& k, const glm::vec3& centre, const glm::vec2& size,
             float uvPerMetre = 1.0f) {
  return addObject(doc, "floor",
                   makeQuad({-0.5f * size.x, 0.0f, 0.5f * size.y}, {size.x, 0.0f, 0.0f}, {0.0f, 0.0f, -size.y}, 1, 1,
                            size * (0.5f * uvPerMetre)),
                   k.floor, centre);
}

// A red box, a green cylinder and a blue ball standing on y = 0 around `centre`, scaled by s.
void addProps(GltfDocument& doc, const Kit& k, const glm::vec3& centre, float s = 1.0f) {
  addObject(doc, "red_box", makeBox(glm::vec3(0.5f * s)), k.red, centre + glm::vec3(-0.5f, 0.25f, 0.2f) * s,
            yawRotation(25.0f));
  addObject(doc, "green_cylinder", makeCylinder(0.2f * s, 0.9f * s, 16), k.green,
            centre + glm::vec3(0.6f, 0.0f, -0.4f) * s);
  addObject(doc, "blue_ball", makeSphere(0.25f * s, 16, 8), k.blue, centre + glm::vec3(0.3f, 0.25f, 0.7f) * s);
}

// A single-sided mirror quad (width x height) facing +Z in its node, centred on the node.
MeshData mirrorQuad(float width, float height) {
  return makeQuad({-0.5f * width, -0.5f * height, 0.0f}, {width, 0.0f, 0.0f}, {0.0f, height, 0.0f});
}

SceneSettings stiffSettings(int depth, const std::string& checks) {
  SceneSettings s;
  s.depth = depth;
  s.background = glm::vec3(0.32f, 0.42f, 0.58f);
  s.ambient = glm::vec3(0.08f);
  s.checks = checks;
  return s;
}

BuiltScene finish(GltfDocument doc, const std::string& fileName, const SceneSettings& settings) {
  doc.setSettings(settings);
  return {fileName, settings.checks, std::move(doc)};
}

// ---------------------------------------------------------------------------------------------
// Recursion and viewing angles

// The corridor: two parallel framed mirrors (tint 0.9) 3 m apart along x and props between them,
// shared by stiff_corridor (an oblique camera) and stiff_corridor_axis (a camera on the axis).
void corridorLayout(GltfDocument& doc) {
  const Kit k = makeKit(doc, glm::vec3(0.9f));
  addFloor(doc, k, glm::vec3(0.0f), {3.0f, 10.0f});
  addObject(doc, "end_wall", makeBox({3.0f, 2.8f, 0.1f}), k.blue, {0.0f, 1.4f, -5.05f});
  FramedMirror m;
  m.width = 10.0f;
  m.height = 2.5f;
  m.frameMaterial = k.backing;
  m.mirrorMaterial = k.mirror;
  addFramedMirror(doc, "mirror_left", m, {-1.5f, 1.35f, 0.0f}, 90.0f);
  addFramedMirror(doc, "mirror_right", m, {1.5f, 1.35f, 0.0f}, -90.0f);
  addObject(doc, "red_box", makeBox(glm::vec3(0.5f)), k.red, {0.0f, 0.25f, 0.0f}, yawRotation(30.0f));
  addObject(doc, "blue_ball", makeSphere(0.25f, 16, 8), k.blue, {0.5f, 0.25f, 1.2f});
  addObject(doc, "green_cylinder", makeCylinder(0.2f, 0.9f, 16), k.green, {-0.6f, 0.0f, -1.2f});
}

// The corridor's light, added after its camera (the committed stiff_corridor's order).
void addCorridorLight(GltfDocument& doc) { addPointLight(doc, "light", {0.0f, 2.5f, 0.5f}, 8.0f); }

BuiltScene corridor() {
  GltfDocument doc("stiff_corridor");
  corridorLayout(doc);
  // Oblique: each deeper image lies further to the side, so culling prunes the tree after a
  // few levels whatever the depth (stiff_corridor_axis keeps them all in view).
  addCamera(doc, "camera", {0.6f, 1.5f, 3.0f}, {-1.5f, 1.2f, -0.5f}, 0.9f);
  addCorridorLight(doc);
  return finish(std::move(doc), "stiff_corridor.gltf",
                stiffSettings(10, "two parallel facing mirrors 3 m apart (tint 0.9), depth 10: the corridor of "
                                  "images recedes without cracks, each level 0.9x dimmer; map memory grows "
                                  "linearly with depth and culling prunes the reflection tree"));
}

BuiltScene corridorAxis() {
  GltfDocument doc("stiff_corridor_axis");
  corridorLayout(doc);
  // Midway between the mirrors, looking at the left one along its normal: the images of the two
  // mirrors nest inside one another around the view's centre, so every level stays in view. A
  // slight tilt keeps the nested frames off pixel centres.
  addCamera(doc, "camera", {0.0f, 1.45f, 0.0f}, {-1.5f, 1.5f, 0.03f}, 0.9f);
  addCorridorLight(doc);
  return finish(std::move(doc), "stiff_corridor_axis.gltf",
                stiffSettings(16, "stiff_corridor's mirrors seen along their common normal, depth 16: "
                                  "each level is one nested image, all in view, so every depth up to "
                                  "16 renders one more reflection (0.9x dimmer) than the one before; "
                                  "no crack or seam between the nested images"));
}

// Three mirrors (tint 0.9) standing on the sides of an equilateral triangle, facing its centre:
// a closed kaleidoscope whose images tile the floor in every direction, so every recursion level
// has images in view and the tree branches at each of them.
BuiltScene kaleidoscope() {
  GltfDocument doc("stiff_kaleidoscope");
  const Kit k = makeKit(doc, glm::vec3(0.9f));
  addFloor(doc, k, glm::vec3(0.0f), {6.0f, 6.0f});
  const float inradius = 1.2f;
  const float height = 2.5f;
  // The side of the triangle, 2 sqrt(3) r, and 2 cm more so the mirrors overlap at the edges
  // (the overlap lies behind the neighbouring mirror) and no crack opens there.
  const float side = 2.0f * 1.7320508f * inradius + 0.02f;
  const char* names[3] = {"mirror_back", "mirror_left", "mirror_right"};
  for (int i = 0; i < 3; ++i) {
    const double yaw = 120.0 * i;  // +Z turned by yaw: the mirror's normal
    const double radians = yaw * kPiD / 180.0;
    const glm::vec3 normal(static_cast<float>(detSin(radians)), 0.0f, static_cast<float>(detCos(radians)));
    addObject(doc, names[i], mirrorQuad(side, height), k.mirror,
              -inradius * normal + glm::vec3(0.0f, 0.5f * height, 0.0f), yawRotation(static_cast<float>(yaw)));
  }
  addProps(doc, k, {0.0f, 0.0f, -0.1f}, 0.8f);
  addPointLight(doc, "light", {0.0f, 2.3f, 0.3f}, 6.0f);
  // Near the front corner, looking at the back mirror past the props.
  addCamera(doc, "camera", {0.1f, 1.4f, 1.7f}, {0.0f, 0.8f, -1.2f}, 0.9f);
  return finish(std::move(doc), "stiff_kaleidoscope.gltf",
                stiffSettings(16, "three mirrors (tint 0.9) on the sides of an equilateral triangle, "
                                  "facing in, depth 16: a closed kaleidoscope, every level has images "
                                  "in view and the tree branches at each; the images must meet at the "
                                  "mirrors' edges without cracks, and deeper levels add reflections "
                                  "up to depth 16"));
}

BuiltScene grazing() {
  GltfDocument doc("stiff_grazing");
  const Kit k = makeKit(doc);
  // A 20 m x 40 m mirror lake reaching under and behind the camera, so the lower half of the
  // image is mirror and its centre meets the view at 89.9 degrees from the normal.
  addObject(doc, "mirror_lake", makeQuad({-10.0f, 0.0f, 7.0f}, {20.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -40.0f}), k.mirror,
            glm::vec3(0.0f));
  addObject(doc, "red_box", makeBox({2.0f, 2.0f, 2.0f}), k.red, {-3.0f, 1.0f, -14.0f}, yawRotation(20.0f));
  addObject(doc, "green_cylinder", makeCylinder(0.8f, 4.0f, 24), k.green, {2.5f, 0.0f, -18.0f});
  addObject(doc, "yellow_box", makeBox({6.0f, 1.0f, 1.0f}), k.yellow, {0.0f, 0.5f, -24.0f});
  addObject(doc, "backdrop", makeQuad({-15.0f, 0.0f, -34.0f}, {30.0f, 0.0f, 0.0f}, {0.0f, 10.0f, 0.0f}, 1, 1,
                                      {15.0f, 5.0f}),
            k.floor, glm::vec3(0.0f));
  const double elevation = 0.1 * kPiD / 180.0;
  const float distance = 6.0f;
  const glm::vec3 eye(0.0f, distance * static_cast<float>(detSin(elevation)),
                      distance * static_cast<float>(detCos(elevation)));
  addCamera(doc, "camera", eye, glm::vec3(0.0f), 0.6f, 0.01f, 200.0f);
  addSunLight(doc, "sun", glm::normalize(glm::vec3(0.3f, -1.0f, -0.4f)), 3.0f);
  return finish(std::move(doc), "stiff_grazing.gltf",
                stiffSettings(2, "the central view ray meets a mirror lake at 89.9 degrees from its normal "
                                 "(0.1 degrees above the plane): reflected rays skim the surface; the "
                                 "reflection must not tear, alias into stripes or z-fight with the mirror"));
}

// The layout shared by the two eye-at-the-mirror scenes: a 6 x 3 m mirror in the plane z = 0
// facing +Z, a floor and props in front of it and a few behind it.
GltfDocument eyeAtMirrorLayout(const std::string& name) {
  GltfDocument doc(name);
  const Kit k = makeKit(doc);
  addFloor(doc, k, glm::vec3(0.0f, 0.0f, 4.0f), {8.0f, 8.0f});
  addFloor(doc, k, glm::vec3(0.0f, 0.0f, -4.0f), {8.0f, 8.0f});
  addObject(doc, "mirror", mirrorQuad(6.0f, 3.0f), k.mirror, {0.0f, 1.5f, 0.0f});
  addProps(doc, k, {-1.5f, 0.0f, 2.0f});
  addObject(doc, "yellow_box_behind", makeBox({0.8f, 1.6f, 0.8f}), k.yellow, {-2.0f, 0.8f, -2.5f});
  addPointLight(doc, "light_front", {0.0f, 2.8f, 2.5f}, 10.0f);
  addPointLight(doc, "light_behind", {0.0f, 2.8f, -2.5f}, 6.0f);
  return doc;
}

BuiltScene cameraNearMirror() {
  GltfDocument doc = eyeAtMirrorLayout("stiff_camera_near_mirror");
  const glm::vec3 eye(0.8f, 1.4f, 1e-4f);
  addCamera(doc, "camera", eye, eye + glm::vec3(-1.0f, -0.2f, -1.0f), 0.9f, 1e-5f, 100.0f);
  return finish(std::move(doc), "stiff_camera_near_mirror.gltf",
                stiffSettings(2, "the eye is 1e-4 in front of the mirror plane, looking at it at 45 degrees: "
                                 "nearly the whole image is reflection; the mirrored eye is 2e-4 away and the "
                                 "mirror 1e-4..1e-3 from the eye (znear 1e-5): no clipping of the reflected "
                                 "scene by the oblique near plane, no depth speckle"));
}

BuiltScene cameraOnMirror() {
  GltfDocument doc = eyeAtMirrorLayout("stiff_camera_on_mirror");
  const glm::vec3 eye(0.8f, 1.4f, 0.0f);
  addCamera(doc, "camera", eye, {-3.0f, 1.2f, -0.5f}, 0.9f, 1e-3f, 100.0f);
  return finish(std::move(doc), "stiff_camera_on_mirror.gltf",
                stiffSettings(2, "the eye lies exactly in the mirror plane, inside the mirror: the mirror is "
                                 "edge-on and covers no pixel, the mirrored eye equals the eye; no division by "
                                 "zero, no NaN, no reflection drawn; the image equals the scene without the "
                                 "mirror"));
}

BuiltScene mirrorBehind() {
  GltfDocument doc("stiff_mirror_behind");
  const Kit k = makeKit(doc);
  addFloor(doc, k, glm::vec3(0.0f), {8.0f, 12.0f});
  addObject(doc, "mirror", mirrorQuad(3.0f, 2.0f), k.mirror, {0.0f, 1.2f, 0.0f});
  addProps(doc, k, {0.0f, 0.0f, 1.5f});
  addObject(doc, "yellow_box_behind", makeBox({0.6f, 0.6f, 0.6f}), k.yellow, {1.4f, 0.3f, -1.5f});
  addCamera(doc, "camera", {0.8f, 1.5f, -4.0f}, {0.0f, 1.1f, 0.5f}, 0.9f);
  addPointLight(doc, "light", {0.0f, 3.0f, 0.0f}, 12.0f);
  return finish(std::move(doc), "stiff_mirror_behind.gltf",
                stiffSettings(2, "the camera is behind a single-sided mirror that faces away from it: no "
                                 "reflection may be generated and nothing is mirrored; the back face is culled, "
                                 "so the props beyond it show through"));
}

// ---------------------------------------------------------------------------------------------
// Scale and depth range

// A 1-unit layout scaled by s with everything scaled: geometry (baked into the vertices, so
// precision is really tested), node positions, camera clip range; the point light's intensity
// scales with s^2 so irradiance, and therefore the image, stays the same.
BuiltScene scaled(const std::string& name, float s, const std::string& checks) {
  GltfDocument doc(name);
  const Kit k = makeKit(doc);
  addObject(doc, "floor",
            makeQuad(glm::vec3(-0.5f, 0.0f, 0.5f) * s, glm::vec3(1.0f, 0.0f, 0.0f) * s,
                     glm::vec3(0.0f, 0.0f, -1.0f) * s, 1, 1, glm::vec2(4.0f)),
            k.floor, glm::vec3(0.0f));
  addObject(doc, "mirror", mirrorQuad(0.8f * s, 0.4f * s), k.mirror, glm::vec3(0.0f, 0.25f, -0.4f) * s);
  addObject(doc, "mirror_sphere", makeSphere(0.12f * s, 32, 16), k.mirror, glm::vec3(0.15f, 0.12f, -0.05f) * s);
  addObject(doc, "red_box", makeBox(glm::vec3(0.12f * s)), k.red, glm::vec3(-0.2f, 0.06f, 0.05f) * s,
            yawRotation(25.0f));
  addObject(doc, "blue_ball", makeSphere(0.06f * s, 16, 8), k.blue, glm::vec3(0.05f, 0.06f, 0.2f) * s);
  addCamera(doc, "camera", glm::vec3(0.35f, 0.3f, 0.7f) * s, glm::vec3(-0.05f, 0.15f, -0.2f) * s, 0.9f, 0.01f * s,
            10.0f * s);
  addPointLight(doc, "light", glm::vec3(0.0f, 0.6f, 0.2f) * s, 0.4f * s * s);
  return finish(std::move(doc), name + ".gltf", stiffSettings(3, checks));
}

BuiltScene depthRange() {
  GltfDocument doc("stiff_depth_range");
  const Kit k = makeKit(doc);
  // Ground 160 km across (to the mountains), one checker square per 4 m.
  addFloor(doc, k, glm::vec3(0.0f), {1.6e5f, 1.6e5f}, 0.25f);
  const glm::vec3 eye(0.0f, 1.6f, 0.0f);
  // 0.6 mm box 5 mm in front of the eye, low and to the right in the view.
  addObject(doc, "near_box", makeBox(glm::vec3(6e-4f)), k.yellow, eye + glm::vec3(2.6e-3f, -1.5e-3f, -5e-3f),
            yawRotation(30.0f));
  addObject(doc, "mirror_sphere", makeSphere(1.0f, 32, 16), k.mirror, {-1.5f, 1.0f, -8.0f});
  FramedMirror m;
  m.width = 6.0f;
  m.height = 3.0f;
  m.frameMaterial = k.backing;
  m.mirrorMaterial = k.mirror;
  addFramedMirror(doc, "mirror_far_wall", m, {2.5f, 1.7f, -20.0f}, -10.0f);
  addProps(doc, k, {1.0f, 0.0f, -6.0f});
  // Mountains 80 km away in four directions, so the mirror reflects some behind the camera.
  const glm::vec3 mountainSize(2.0e4f, 6.0e3f, 2.0e4f);
  addObject(doc, "mountain_north", makeBox(mountainSize), k.green, {0.0f, 3.0e3f, -8.0e4f});
  addObject(doc, "mountain_south", makeBox(mountainSize), k.red, {1.0e4f, 3.0e3f, 8.0e4f});
  addObject(doc, "mountain_east", makeBox(mountainSize), k.blue, {8.0e4f, 3.0e3f, 0.0f});
  addObject(doc, "mountain_west", makeBox(mountainSize), k.yellow, {-8.0e4f, 3.0e3f, -1.0e4f});
  addCamera(doc, "camera", eye, {0.3f, 1.3f, -10.0f}, 0.9f, 1e-3f, 1e5f);
  addSunLight(doc, "sun", glm::normalize(glm::vec3(0.4f, -1.0f, -0.3f)), 3.0f);
  return finish(std::move(doc), "stiff_depth_range.gltf",
                stiffSettings(2, "znear 1e-3, zfar 1e5 (ratio 1e8): a 0.6 mm box 5 mm from the eye, mirrors at "
                                 "8-20 m and mountains 80 km away all render without z-fighting; the mirror "
                                 "reflects mountains behind the camera through its own clip range"));
}

// ---------------------------------------------------------------------------------------------
// Curved stress

BuiltScene sphereTouchingWall() {
  GltfDocument doc("stiff_sphere_touching_wall");
  const Kit k = makeKit(doc);
  addFloor(doc, k, glm::vec3(0.0f, 0.0f, 2.0f), {6.0f, 6.0f});
  addObject(doc, "mirror_wall", mirrorQuad(4.0f, 2.5f), k.mirror, {0.0f, 1.25f, 0.0f});
  addObject(doc, "wall_backing", makeBox({4.2f, 2.6f, 0.05f}), k.backing, {0.0f, 1.3f, -0.03f});
  addObject(doc, "mirror_sphere", makeSphere(0.5f, 48, 24), k.mirror, {0.0f, 0.8f, 0.5f});
  addProps(doc, k, {1.2f, 0.0f, 1.5f}, 0.6f);
  addCamera(doc, "camera", {1.8f, 1.4f, 2.6f}, {0.0f, 0.8f, 0.3f}, 0.9f);
  addPointLight(doc, "light", {-1.0f, 2.6f, 2.0f}, 10.0f);
  return finish(std::move(doc), "stiff_sphere_touching_wall.gltf",
                stiffSettings(4, "a mirror sphere (r 0.5) touching a mirror wall at one point: the sphere and "
                                 "its image meet with no gap, seam or double image; the sphere's environment "
                                 "map is centred 0.5 m from the wall, so the wall near the contact is where "
                                 "it errs most"));
}

BuiltScene insideSphere() {
  GltfDocument doc("stiff_inside_sphere");
  const Kit k = makeKit(doc, glm::vec3(0.85f));
  addObject(doc, "mirror_sphere_inside", makeSphere(3.0f, 48, 24, true), k.mirror, glm::vec3(0.0f));
  addFloor(doc, k, {0.0f, -1.2f, 0.0f}, {3.6f, 3.6f});
  addProps(doc, k, {0.0f, -1.2f, -0.3f});
  addCamera(doc, "camera", {0.6f, 0.4f, 1.5f}, {-0.5f, -0.6f, -2.0f}, 0.9f);
  addPointLight(doc, "light", {0.0f, 1.5f, 0.0f}, 6.0f);
  return finish(std::move(doc), "stiff_inside_sphere.gltf",
                stiffSettings(3, "concave mirror: the camera is inside a mirror sphere (r 3, inward normals, "
                                 "tint 0.85); every pixel not on the props is a reflection; the sphere must "
                                 "classify curved with inward normals; an environment map from the centre is "
                                 "exact only there, so compare with the ray tracer"));
}

BuiltScene closeToCurved() {
  GltfDocument doc("stiff_close_to_curved");
  const Kit k = makeKit(doc);
  addFloor(doc, k, glm::vec3(0.0f), {3.0f, 3.0f});
  const glm::vec3 centre(0.0f, 0.4f, 0.0f);
  const float radius = 0.15f;
  addObject(doc, "mirror_ball", makeSphere(radius, 48, 24), k.mirror, centre);
  addObject(doc, "stand", makeCylinder(0.03f, 0.25f, 12), k.backing, glm::vec3(0.0f));
  // A 0.1 m box whose face is 1 mm from the ball, and a ball 1 mm from it on another side.
  addObject(doc, "red_box", makeBox(glm::vec3(0.1f)), k.red, centre + glm::vec3(radius + 0.001f + 0.05f, 0.0f, 0.0f));
  const glm::vec3 dir = glm::normalize(glm::vec3(-0.5f, 0.3f, 0.8f));
  addObject(doc, "green_ball", makeSphere(0.04f, 16, 8), k.green, centre + dir * (radius + 0.001f + 0.04f));
  addCamera(doc, "camera", {0.35f, 0.55f, 0.6f}, {0.02f, 0.4f, 0.0f}, 0.9f, 0.01f, 50.0f);
  addPointLight(doc, "light", {0.3f, 1.2f, 0.6f}, 2.0f);
  return finish(std::move(doc), "stiff_close_to_curved.gltf",
                stiffSettings(2, "strong curvature and near contact: a 0.15 m mirror ball with a box and a "
                                 "ball 1 mm from its surface; an environment map centred on the ball misplaces "
                                 "their reflections (the paper's admitted failure case); the ray tracer shows "
                                 "each reflection touching its object"));
}

BuiltScene ballInRoom() {
  GltfDocument doc("stiff_ball_in_room");
  const Kit k = makeKit(doc);
  RoomDesc room;
  room.size = {3.0f, 2.4f, 3.0f};
  room.floorMaterial = k.floor;
  const int wallChecker = doc.addTexture(
      checkerTexture("wall_checker", kSmallTextureSize, 4, {0.8f, 0.55f, 0.3f}, {0.15f, 0.3f, 0.45f}));
  room.wallMaterial = diffuseMaterial(doc, "wall_checker", glm::vec3(1.0f), wallChecker);
  room.ceilingMaterial = diffuseMaterial(doc, "ceiling", glm::vec3(0.6f));
  room.floorCells = 4;
  room.wallCellsU = 4;
  room.wallCellsV = 3;
  room.floorUvPerMetre = 1.0f;
  room.wallUvPerMetre = 1.0f;
  addRoom(doc, "room", room);
  // A large ball off the room's centre: the walls are 0.6 to 2 m from its centre, so a map
  // from the centre misplaces them; the room's own box is the proxy.
  const int ball = addObject(doc, "mirror_ball", makeSphere(0.45f, 48, 24), k.mirror, {0.45f, 0.85f, -0.35f});
  doc.node(ball).proxyBox = std::make_pair(glm::vec3(-1.5f, 0.0f, -1.5f), glm::vec3(1.5f, 2.4f, 1.5f));
  addObject(doc, "red_box", makeBox(glm::vec3(0.3f)), k.red, {1.3f, 0.15f, -1.1f}, yawRotation(20.0f));
  addCamera(doc, "camera", {-1.0f, 1.35f, 1.2f}, {0.4f, 0.8f, -0.35f}, 0.9f, 0.01f, 20.0f);
  addPointLight(doc, "light", {-0.3f, 2.1f, 0.3f}, 3.0f);
  return finish(std::move(doc), "stiff_ball_in_room.gltf",
                stiffSettings(2, "a 0.45 m mirror ball off the centre of a 3 x 2.4 x 3 m checkered room whose "
                                 "box is the ball's extras.specula.proxyBox: a cube map from the ball's centre "
                                 "misplaces the walls; box-projected lookups (--distance-correction box) put "
                                 "them back, distance impostors nearly so"));
}

// ---------------------------------------------------------------------------------------------
// Classification stress

BuiltScene facetedBall() {
  GltfDocument doc("stiff_faceted_ball");
  const Kit k = makeKit(doc);
  addFloor(doc, k, glm::vec3(0.0f), {6.0f, 6.0f});
  std::vector<PrimitiveDesc> facets;
  for (MeshData& f : makeFacetedSphere(0.8f, 10, 10)) facets.push_back({std::move(f), k.mirror});
  NodeDesc ball;
  ball.name = "faceted_ball";
  ball.translation = {0.0f, 1.0f, 0.0f};
  ball.mesh = doc.addMesh("faceted_ball", std::move(facets));
  doc.addNode(ball);
  addProps(doc, k, {-1.4f, 0.0f, 0.6f}, 0.7f);
  addObject(doc, "yellow_box", makeBox(glm::vec3(0.5f)), k.yellow, {1.3f, 0.25f, -0.6f}, yawRotation(10.0f));
  addCamera(doc, "camera", {0.9f, 1.5f, 2.6f}, {0.0f, 1.0f, 0.0f}, 0.9f);
  addPointLight(doc, "light", {1.0f, 3.0f, 1.5f}, 12.0f);
  return finish(std::move(doc), "stiff_faceted_ball.gltf",
                stiffSettings(2, "a mirror ball of 100 flat facets (10 x 10, one primitive each): all 100 "
                                 "classify planar; the ball is convex, so no facet sees another and every "
                                 "level-2 reflection must be culled; 100 planar maps stress map reuse"));
}

// A checker wall behind the camera of the mirror-shape scenes: straight lines show every bend.
void addBackdrop(GltfDocument& doc, const Kit& k) {
  addObject(doc, "backdrop", makeQuad({3.0f, 0.0f, 5.0f}, {-6.0f, 0.0f, 0.0f}, {0.0f, 3.0f, 0.0f}, 1, 1, {6.0f, 3.0f}),
            k.floor, glm::vec3(0.0f));
}

BuiltScene bent(const std::string& name, float fraction, bool planar, const std::string& checks) {
  GltfDocument doc(name);
  const Kit k = makeKit(doc);
  addFloor(doc, k, glm::vec3(0.0f, 0.0f, 1.5f), {6.0f, 5.0f});
  const float size = 2.0f;
  MeshData panel = makeBentPanel(size, fraction * size, 16, 16);
  panel.flat = planar;  // what plane_fit should decide: within 0.2% of the diagonal or not
  addObject(doc, "bent_mirror", panel, k.mirror, {0.0f, 1.2f, 0.0f});
  addObject(doc, "backing", makeBox({2.1f, 2.1f, 0.04f}), k.backing, {0.0f, 1.2f, -0.05f});
  addProps(doc, k, {0.0f, 0.0f, 1.6f}, 0.8f);
  addBackdrop(doc, k);
  addCamera(doc, "camera", {0.8f, 1.4f, 3.2f}, {0.0f, 1.0f, 0.0f}, 0.9f);
  addPointLight(doc, "light", {0.5f, 2.8f, 2.0f}, 10.0f);
  return finish(std::move(doc), name + ".gltf", stiffSettings(2, checks));
}

BuiltScene degenerateTriangles() {
  GltfDocument doc("stiff_degenerate_triangles");
  const Kit k = makeKit(doc);
  addFloor(doc, k, glm::vec3(0.0f, 0.0f, 1.5f), {6.0f, 5.0f});
  // 3 x 3 cells (vertices 0..15, row-major from the bottom left), then zero-area triangles.
  MeshData m = makeQuad({-1.5f, -1.0f, 0.0f}, {3.0f, 0.0f, 0.0f}, {0.0f, 2.0f, 0.0f}, 3, 3);
  const auto dup = static_cast<std::uint32_t>(m.positions.size());
  for (int i = 0; i < 2; ++i) {  // two coincident copies of vertex 5
    m.positions.push_back(m.positions[5]);
    m.normals.push_back(m.normals[5]);
    m.uvs.push_back(m.uvs[5]);
  }
  const std::uint32_t degenerate[] = {0, 0, 1,         // repeated index
                                      0, 1, 2,         // three collinear vertices on the bottom edge
                                      5, dup, dup + 1, // three coincident vertices
                                      3, 3, 3,         // one vertex three times
                                      4, 8, 12};       // collinear up the left edge
  m.indices.insert(m.indices.end(), std::begin(degenerate), std::end(degenerate));
  NodeDesc node;
  node.name = "degenerate_mirror";
  node.translation = {0.0f, 1.2f, 0.0f};
  node.mesh = doc.addMesh("degenerate_mirror", {{m, k.mirror, true}});
  doc.addNode(node);
  addProps(doc, k, {0.0f, 0.0f, 1.6f}, 0.8f);
  addBackdrop(doc, k);
  addCamera(doc, "camera", {0.8f, 1.4f, 3.2f}, {0.0f, 1.0f, 0.0f}, 0.9f);
  addPointLight(doc, "light", {0.5f, 2.8f, 2.0f}, 10.0f);
  return finish(std::move(doc), "stiff_degenerate_triangles.gltf",
                stiffSettings(2, "a mirror whose uint32 index buffer holds 5 zero-area triangles (repeated "
                                 "indices, collinear and coincident vertices) among 18 good ones: it still "
                                 "classifies planar with a finite plane, the degenerate triangles draw "
                                 "nothing, no NaN normals"));
}

// ---------------------------------------------------------------------------------------------
// Culling

BuiltScene reflectorsOutsideView() {
  GltfDocument doc("stiff_reflectors_outside_view");
  const Kit k = makeKit(doc);
  addFloor(doc, k, glm::vec3(0.0f), {20.0f, 16.0f});
  addProps(doc, k, {0.0f, 0.0f, -1.5f});
  addObject(doc, "back_wall", makeBox({6.0f, 2.5f, 0.2f}), k.backing, {0.0f, 1.25f, -3.5f});
  // Behind the camera (z > 2) and far beyond the left edge of the view.
  addObject(doc, "mirror_behind", mirrorQuad(3.0f, 2.0f), k.mirror, {0.0f, 1.2f, 4.0f}, yawRotation(180.0f));
  addObject(doc, "mirror_sphere_behind", makeSphere(0.5f, 24, 12), k.mirror, {1.5f, 0.5f, 3.5f});
  addObject(doc, "mirror_side", mirrorQuad(2.0f, 2.0f), k.mirror, {-8.0f, 1.0f, -1.0f}, yawRotation(90.0f));
  addCamera(doc, "camera", {0.0f, 1.4f, 2.0f}, {0.0f, 0.8f, -2.0f}, 0.8f);
  addPointLight(doc, "light", {0.0f, 3.0f, 0.0f}, 12.0f);
  return finish(std::move(doc), "stiff_reflectors_outside_view.gltf",
                stiffSettings(2, "three reflectors (two planar, one curved), all outside the view frustum "
                                 "(behind the camera or far to its left): culling skips them, no reflection "
                                 "map is drawn, and the image equals the scene with the reflectors removed"));
}

BuiltScene noReflectors() {
  GltfDocument doc("stiff_no_reflectors");
  const Kit k = makeKit(doc);
  addFloor(doc, k, glm::vec3(0.0f), {8.0f, 8.0f});
  addProps(doc, k, glm::vec3(0.0f));
  MaterialDesc roughMetal;
  roughMetal.name = "rough_metal";
  roughMetal.baseColor = glm::vec4(0.8f, 0.8f, 0.82f, 1.0f);
  roughMetal.metallic = 1.0f;
  roughMetal.roughness = 0.8f;
  addObject(doc, "rough_metal_box", makeBox(glm::vec3(0.6f)), doc.addMaterial(roughMetal), {-1.4f, 0.3f, -0.8f},
            yawRotation(-20.0f));
  addObject(doc, "back_wall", makeBox({6.0f, 2.5f, 0.2f}), k.backing, {0.0f, 1.25f, -2.5f});
  addCamera(doc, "camera", {1.2f, 1.6f, 3.2f}, {0.0f, 0.6f, 0.0f}, 0.9f);
  addPointLight(doc, "light", {0.5f, 3.0f, 1.0f}, 12.0f);
  return finish(std::move(doc), "stiff_no_reflectors.gltf",
                stiffSettings(2, "no reflectors at all (diffuse props and a rough metal box, metallic 1 but "
                                 "roughness 0.8 > 0.5, which must not count as a reflector): zero reflection "
                                 "maps, the plain shading path, the ray tracer's direct lighting"));
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The list

std::vector<BuiltScene> buildStiffScenes() {
  std::vector<BuiltScene> out;
  out.push_back(corridor());
  out.push_back(corridorAxis());
  out.push_back(kaleidoscope());
  out.push_back(grazing());
  out.push_back(cameraNearMirror());
  out.push_back(cameraOnMirror());
  out.push_back(mirrorBehind());
  out.push_back(scaled("stiff_scale_1mm", 1e-3f,
                       "the stiff_scale_10km layout at 1e-3 (1 mm across; camera, clip range and positions "
                       "scaled, point light x 1e-6): the image must equal stiff_scale_10km's; scale-dependent "
                       "epsilons (plane offsets, clip bias, ray tmin) show up as differences"));
  out.push_back(scaled("stiff_scale_10km", 1e4f,
                       "the stiff_scale_1mm layout at 1e4 (10 km across; point light x 1e8): the image must "
                       "equal stiff_scale_1mm's; float precision at 5 km from the origin"));
  out.push_back(depthRange());
  out.push_back(sphereTouchingWall());
  out.push_back(insideSphere());
  out.push_back(closeToCurved());
  out.push_back(ballInRoom());
  out.push_back(facetedBall());
  out.push_back(bent("stiff_bent_0p1", 0.001f, true,
                     "an almost planar mirror: 2 m square bent into an arc 2 mm deep (0.1% of its size); it "
                     "classifies planar (about 0.05% of its diagonal off the fitted plane, under plane_fit's "
                     "0.2%) and renders like a flat mirror within the ray tracer's tolerance"));
  out.push_back(bent("stiff_bent_5", 0.05f, false,
                     "the same mirror bent 10 cm deep (5% of its size): it classifies curved; a planar map "
                     "would misplace the reflection visibly, so compare with the ray tracer"));
  out.push_back(degenerateTriangles());
  out.push_back(reflectorsOutsideView());
  out.push_back(noReflectors());
  return out;
}

}  // namespace specula::scenegen
