// Writes small glTF files for tests: quads and boxes with plain materials, an optional camera
// and light, all buffers inline as data: URIs. Test support only.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace specula::test {

struct TestMesh {
  std::string name = "mesh";
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<std::uint32_t> indices;
  glm::vec4 baseColor{1.0f};
  float metallic = 0.0f;
  float roughness = 1.0f;
  glm::vec3 translation{0.0f};
};

// A square of side 2*half in the plane z = 0 facing +Z, centred on the origin.
TestMesh quadFacingZ(float half, glm::vec4 color);

struct TestScene {
  std::vector<TestMesh> meshes;
  std::optional<glm::vec3> cameraEye;   // camera at eye looking down -Z, yfov 0.8
  float cameraZnear = 0.01f;
  std::optional<glm::vec3> pointLight;  // a point light of intensity `lightIntensity` here
  float lightIntensity = 10.0f;
  std::string sceneExtras;              // raw JSON for scenes[0].extras, "" = none
};

// Writes `scene` to `path` as .gltf and returns path.
std::string writeTestGltf(const std::string& path, const TestScene& scene);

// A white quad lit by a point light of 1e38 in front of it, seen by its camera: every pixel a
// renderer draws of it is beyond a half float (the last guard before an image is written).
std::string writeSaturatingQuad(const std::string& path);

}  // namespace specula::test
