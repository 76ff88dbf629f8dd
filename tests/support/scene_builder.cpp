// In-memory test scenes (see scene_builder.h).
#include "tests/support/scene_builder.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "core/scene/gltf_loader.h"

namespace specula::test {

Scene committedScene(const std::string& name) {
  auto loaded = loadScene(std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/" + name + ".gltf");
  EXPECT_TRUE(loaded.ok()) << name << ": " << loaded.error().message;
  return loaded.ok() ? std::move(loaded).value() : Scene{};
}

int addMaterial(Scene& scene, glm::vec3 color, float metallic, float roughness, bool unlit) {
  Material m;
  m.name = "material " + std::to_string(scene.materials.size());
  m.baseColorFactor = glm::vec4(color, 1.0f);
  m.metallic = metallic;
  m.roughness = roughness;
  m.unlit = unlit;
  scene.materials.push_back(m);
  return static_cast<int>(scene.materials.size()) - 1;
}

static int addMeshNode(Scene& scene, Mesh mesh, const glm::mat4& world) {
  mesh.boundsMin = glm::vec3(1e30f);
  mesh.boundsMax = glm::vec3(-1e30f);
  for (const glm::vec3& p : mesh.positions) {
    mesh.boundsMin = glm::min(mesh.boundsMin, p);
    mesh.boundsMax = glm::max(mesh.boundsMax, p);
  }
  scene.meshes.push_back(std::move(mesh));
  Node node;
  node.name = "node " + std::to_string(scene.nodes.size());
  node.hasMatrix = true;
  node.matrix = world;
  node.meshes = {static_cast<int>(scene.meshes.size()) - 1};
  scene.nodes.push_back(node);
  scene.roots.push_back(static_cast<int>(scene.nodes.size()) - 1);
  return static_cast<int>(scene.nodes.size()) - 1;
}

int addQuad(Scene& scene, float halfX, float halfY, int material, const glm::mat4& world) {
  Mesh m;
  m.name = "quad " + std::to_string(scene.meshes.size());
  m.positions = {{-halfX, halfY, 0}, {-halfX, -halfY, 0}, {halfX, -halfY, 0}, {halfX, halfY, 0}};
  m.normals.assign(4, glm::vec3(0, 0, 1));
  m.uv0 = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  m.indices = {0, 1, 2, 0, 2, 3};
  m.material = material;
  return addMeshNode(scene, std::move(m), world);
}

int addSphere(Scene& scene, glm::vec3 centre, float radius, int material, int rings, int segments,
              bool inward) {
  Mesh m;
  m.name = "sphere " + std::to_string(scene.meshes.size());
  m.material = material;
  const float pi = 3.14159265358979f;
  for (int r = 0; r <= rings; ++r) {
    const float theta = pi * static_cast<float>(r) / static_cast<float>(rings);
    for (int s = 0; s <= segments; ++s) {
      const float phi = 2.0f * pi * static_cast<float>(s) / static_cast<float>(segments);
      const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                        -std::sin(theta) * std::sin(phi));
      m.positions.push_back(radius * n);
      m.normals.push_back(inward ? -n : n);
      m.uv0.push_back({static_cast<float>(s) / static_cast<float>(segments), static_cast<float>(r) / static_cast<float>(rings)});
    }
  }
  const auto at = [segments](int r, int s) { return static_cast<std::uint32_t>(r * (segments + 1) + s); };
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      // Counter-clockwise seen from outside.
      std::uint32_t a = at(r, s), b = at(r + 1, s), c = at(r + 1, s + 1), d = at(r, s + 1);
      if (inward) std::swap(b, d);
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  }
  return addMeshNode(scene, std::move(m), glm::translate(glm::mat4(1.0f), centre));
}

int addCamera(Scene& scene, glm::vec3 eye, glm::vec3 target, float yfov, float znear) {
  Camera c;
  c.name = "camera " + std::to_string(scene.cameras.size());
  c.yfov = yfov;
  c.znear = znear;
  c.node = static_cast<int>(scene.nodes.size());
  scene.cameras.push_back(c);
  Node node;
  node.name = c.name;
  node.hasMatrix = true;
  const glm::vec3 up = std::abs(glm::normalize(target - eye).y) > 0.999f ? glm::vec3(0, 0, -1)
                                                                         : glm::vec3(0, 1, 0);
  node.matrix = glm::inverse(glm::lookAt(eye, target, up));
  node.camera = static_cast<int>(scene.cameras.size()) - 1;
  scene.nodes.push_back(node);
  scene.roots.push_back(static_cast<int>(scene.nodes.size()) - 1);
  return node.camera;
}

int addDirectionalLight(Scene& scene, glm::vec3 direction, float intensity, glm::vec3 color) {
  Light l;
  l.name = "sun";
  l.type = LightType::Directional;
  l.intensity = intensity;
  l.color = color;
  l.node = static_cast<int>(scene.nodes.size());
  scene.lights.push_back(l);
  Node node;
  node.name = "sun";
  node.hasMatrix = true;
  // The light travels along the node's -Z axis.
  node.matrix = facing(glm::vec3(0.0f), -glm::normalize(direction));
  node.light = static_cast<int>(scene.lights.size()) - 1;
  scene.nodes.push_back(node);
  scene.roots.push_back(static_cast<int>(scene.nodes.size()) - 1);
  return static_cast<int>(scene.nodes.size()) - 1;
}

void finish(Scene& scene) {
  scene.buildObjects();
  scene.setTime(0.0f);
}

glm::mat4 facing(glm::vec3 centre, glm::vec3 normal) {
  const glm::vec3 z = glm::normalize(normal);
  const glm::vec3 helper = std::abs(z.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  const glm::vec3 x = glm::normalize(glm::cross(helper, z));
  const glm::vec3 y = glm::cross(z, x);
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(x, 0.0f);
  m[1] = glm::vec4(y, 0.0f);
  m[2] = glm::vec4(z, 0.0f);
  m[3] = glm::vec4(centre, 1.0f);
  return m;
}

Scene wallsOfMirrors(int perWall) {
  Scene s;
  const int mirror = addMaterial(s, glm::vec3(0.9f), 1.0f, 0.0f);
  const int card = addMaterial(s, glm::vec3(0.7f, 0.1f, 0.1f));
  constexpr int kColumns = 50;
  const int rows = (perWall + kColumns - 1) / kColumns;
  for (int wall = 0; wall < 2; ++wall) {
    const float z = wall == 0 ? -5.0f : 5.0f;
    for (int k = 0; k < perWall; ++k) {
      // Centred on the camera's height, so that the first wall's mirrors see the second's.
      const glm::vec3 centre(-5.0f + 0.2f * static_cast<float>(k % kColumns),
                             0.2f * static_cast<float>(k / kColumns - rows / 2), z);
      addQuad(s, 0.09f, 0.09f, mirror, facing(centre, {0.0f, 0.0f, wall == 0 ? 1.0f : -1.0f}));
    }
  }
  addQuad(s, 0.5f, 0.5f, card, facing({0, 0, 0}, {0, 0, 1}));
  addDirectionalLight(s, {0, -1, -1}, 1.0f);
  addCamera(s, {0, 0, 4}, {0, 0, -5}, 0.9f, 0.05f);
  finish(s);
  return s;
}

}  // namespace specula::test
