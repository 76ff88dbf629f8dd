// Builds Scenes in memory for tests (no files): quads, boxes and UV spheres with simple
// materials, a camera and lights. Test support only.
#pragma once

#include <string>

#include "core/scene/scene.h"

namespace specula::test {

// A committed scene, assets/scenes/NAME.gltf, loaded; a load failure is a test failure (and an
// empty scene).
Scene committedScene(const std::string& name);

// Adds a material and returns its index.
int addMaterial(Scene& scene, glm::vec3 color, float metallic = 0.0f, float roughness = 1.0f,
                bool unlit = false);

// A quad of size 2*halfX by 2*halfY in its local XY plane facing +Z, UVs (0,0) at the top-left
// corner (-halfX, +halfY); placed by `world` (local -> world). Returns the node index.
int addQuad(Scene& scene, float halfX, float halfY, int material, const glm::mat4& world);

// A UV sphere of `radius` at `centre` with smooth outward normals (inward when `inward`).
int addSphere(Scene& scene, glm::vec3 centre, float radius, int material, int rings = 48,
              int segments = 96, bool inward = false);

// Adds a perspective camera at `eye` looking at `target` and returns its index.
int addCamera(Scene& scene, glm::vec3 eye, glm::vec3 target, float yfov = 0.8f,
              float znear = 0.01f);

// Adds a directional light travelling along `direction` (lux) and returns its node.
int addDirectionalLight(Scene& scene, glm::vec3 direction, float intensity, glm::vec3 color = glm::vec3(1.0f));

// Finishes the scene: buildObjects() and setTime(0).
void finish(Scene& scene);

// A world matrix placing the local XY plane with its +Z normal along `normal` at `centre`.
glm::mat4 facing(glm::vec3 centre, glm::vec3 normal);

// Two facing walls of `perWall` small mirrors each (rows of 50 centred at y = 0, 0.18 m squares 0.2 m apart),
// 10 m apart, a card between them and camera 0 looking at the first wall: every mirror of the
// first wall sees a few of the second, and each view sees hundreds or thousands of reflectors
// it does not trace (back-facing, outside, depth limit). For what a reflection costs.
Scene wallsOfMirrors(int perWall);

}  // namespace specula::test
