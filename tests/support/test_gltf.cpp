// Small glTF writer for tests (see test_gltf.h).
#include "tests/support/test_gltf.h"

#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

namespace specula::test {
namespace {

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* kTable =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t b0 = bytes[i];
    const std::uint32_t b1 = i + 1 < bytes.size() ? bytes[i + 1] : 0;
    const std::uint32_t b2 = i + 2 < bytes.size() ? bytes[i + 2] : 0;
    const std::uint32_t v = (b0 << 16) | (b1 << 8) | b2;
    out += kTable[(v >> 18) & 63];
    out += kTable[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kTable[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kTable[v & 63] : '=';
  }
  return out;
}

template <typename T>
void append(std::vector<std::uint8_t>& bytes, const std::vector<T>& values) {
  const std::size_t at = bytes.size();
  bytes.resize(at + values.size() * sizeof(T));
  if (!values.empty()) std::memcpy(bytes.data() + at, values.data(), values.size() * sizeof(T));
}

}  // namespace

TestMesh quadFacingZ(float half, glm::vec4 color) {
  TestMesh m;
  m.name = "quad";
  m.positions = {{-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0}};
  m.normals.assign(4, glm::vec3(0, 0, 1));
  m.indices = {0, 1, 2, 0, 2, 3};
  m.baseColor = color;
  return m;
}

std::string writeTestGltf(const std::string& path, const TestScene& scene) {
  using nlohmann::json;
  json j;
  j["asset"] = {{"version", "2.0"}, {"generator", "specula tests"}};
  j["buffers"] = json::array();
  j["bufferViews"] = json::array();
  j["accessors"] = json::array();
  j["meshes"] = json::array();
  j["materials"] = json::array();
  j["nodes"] = json::array();
  json rootNodes = json::array();

  std::vector<std::uint8_t> bytes;
  auto addView = [&](std::size_t offset, std::size_t length, int target) {
    j["bufferViews"].push_back(
        {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}, {"target", target}});
    return j["bufferViews"].size() - 1;
  };
  for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
    const TestMesh& m = scene.meshes[i];
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& p : m.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    std::vector<float> pos, nrm;
    for (const glm::vec3& p : m.positions) pos.insert(pos.end(), {p.x, p.y, p.z});
    for (const glm::vec3& n : m.normals) nrm.insert(nrm.end(), {n.x, n.y, n.z});
    const std::size_t posAt = bytes.size();
    append(bytes, pos);
    const std::size_t nrmAt = bytes.size();
    append(bytes, nrm);
    const std::size_t idxAt = bytes.size();
    append(bytes, m.indices);
    const auto posView = addView(posAt, pos.size() * 4, 34962);
    const auto nrmView = addView(nrmAt, nrm.size() * 4, 34962);
    const auto idxView = addView(idxAt, m.indices.size() * 4, 34963);
    const std::size_t a = j["accessors"].size();
    j["accessors"].push_back({{"bufferView", posView}, {"componentType", 5126},
                              {"count", m.positions.size()}, {"type", "VEC3"},
                              {"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}});
    j["accessors"].push_back({{"bufferView", nrmView}, {"componentType", 5126},
                              {"count", m.normals.size()}, {"type", "VEC3"}});
    j["accessors"].push_back({{"bufferView", idxView}, {"componentType", 5125},
                              {"count", m.indices.size()}, {"type", "SCALAR"}});
    j["materials"].push_back(
        {{"name", m.name + " material"},
         {"pbrMetallicRoughness",
          {{"baseColorFactor", {m.baseColor.r, m.baseColor.g, m.baseColor.b, m.baseColor.a}},
           {"metallicFactor", m.metallic}, {"roughnessFactor", m.roughness}}}});
    json attributes = {{"POSITION", a}};
    if (!m.normals.empty()) attributes["NORMAL"] = a + 1;
    j["meshes"].push_back(
        {{"name", m.name},
         {"primitives", {{{"attributes", attributes}, {"indices", a + 2}, {"material", i}}}}});
    j["nodes"].push_back({{"name", m.name}, {"mesh", i},
                          {"translation", {m.translation.x, m.translation.y, m.translation.z}}});
    rootNodes.push_back(j["nodes"].size() - 1);
  }
  j["buffers"].push_back({{"byteLength", bytes.size()},
                          {"uri", "data:application/octet-stream;base64," + base64(bytes)}});
  if (scene.cameraEye) {
    j["cameras"] = {{{"type", "perspective"},
                     {"perspective", {{"yfov", 0.8}, {"znear", scene.cameraZnear}}}}};
    const glm::vec3 e = *scene.cameraEye;
    j["nodes"].push_back({{"name", "camera"}, {"camera", 0}, {"translation", {e.x, e.y, e.z}}});
    rootNodes.push_back(j["nodes"].size() - 1);
  }
  if (scene.pointLight) {
    j["extensionsUsed"] = {"KHR_lights_punctual"};
    j["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"type", "point"}, {"intensity", scene.lightIntensity}}};
    const glm::vec3 p = *scene.pointLight;
    j["nodes"].push_back({{"name", "light"},
                          {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}},
                          {"translation", {p.x, p.y, p.z}}});
    rootNodes.push_back(j["nodes"].size() - 1);
  }
  json s = {{"nodes", rootNodes}};
  if (!scene.sceneExtras.empty()) s["extras"] = json::parse(scene.sceneExtras);
  j["scenes"] = {s};
  j["scene"] = 0;
  std::ofstream(path) << j.dump(1);
  return path;
}

std::string writeSaturatingQuad(const std::string& path) {
  TestScene scene;
  scene.meshes = {quadFacingZ(1.0f, glm::vec4(1.0f))};
  scene.cameraEye = glm::vec3(0, 0, 3);
  scene.pointLight = glm::vec3(0, 0, 1);
  scene.lightIntensity = 1e38f;
  return writeTestGltf(path, scene);
}

}  // namespace specula::test
