// loadScene on small glTF files written by each test (JSON with data: URIs, a few GLBs and
// external files): one test per validation rule, then the values the loader produces.
// Unit test: no GL.
//
// Sections: the glTF builder · validation rules · files and URIs · containers and JSON ·
// loaded values · extras and settings.
#include "core/scene/gltf_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/base/log.h"
#include "core/scene/gltf_files.h"
#include "core/scene/gltf_glb.h"
#include "core/scene/json_guard.h"

namespace specula {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// ---------------------------------------------------------------------------------------------
// The glTF builder

// A folder of its own per test under the test output folder (created, never wiped: every
// test writes the files it reads).
fs::path testDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(SPECULA_TEST_OUTPUT_DIR) / "gltf_loader" /
                       (std::string(info->test_suite_name()) + "." + info->name());
  fs::create_directories(dir);
  return dir;
}

// Builds a glTF document with one data: URI buffer; the tests then break parts of it.
struct Gltf {
  json j = {{"asset", {{"version", "2.0"}}}};
  std::vector<std::uint8_t> bin;

  // Appends raw bytes (4-byte aligned) as a new bufferView; returns its index.
  int view(const void* data, std::size_t bytes, int stride = 0) {
    while (bin.size() % 4) bin.push_back(0);
    const std::size_t at = bin.size();
    bin.resize(at + bytes);
    std::memcpy(bin.data() + at, data, bytes);
    json v = {{"buffer", 0}, {"byteOffset", at}, {"byteLength", bytes}};
    if (stride) v["byteStride"] = stride;
    j["bufferViews"].push_back(v);
    return static_cast<int>(j["bufferViews"].size() - 1);
  }
  int accessor(int bufferView, int componentType, std::size_t count, const char* type,
               json extra = json::object()) {
    json a = {{"componentType", componentType}, {"count", count}, {"type", type}};
    if (bufferView >= 0) a["bufferView"] = bufferView;
    a.update(extra);
    j["accessors"].push_back(a);
    return static_cast<int>(j["accessors"].size() - 1);
  }
  template <typename T>
  int data(const std::vector<T>& values, int componentType, const char* type,
           std::size_t components, json extra = json::object()) {
    const int v = view(values.data(), values.size() * sizeof(T));
    return accessor(v, componentType, values.size() / components, type, extra);
  }
  int floats(const std::vector<float>& v, const char* type, std::size_t components) {
    return data(v, 5126, type, components);
  }
  int indices(const std::vector<std::uint32_t>& v) { return data(v, 5125, "SCALAR", 1); }

  // A mesh with one primitive and a node showing it, listed in scenes[0].
  int mesh(json attributes, int indicesAccessor = -1, json extra = json::object()) {
    json prim = {{"attributes", attributes}};
    if (indicesAccessor >= 0) prim["indices"] = indicesAccessor;
    prim.update(extra);
    j["meshes"].push_back({{"primitives", {prim}}});
    const int m = static_cast<int>(j["meshes"].size() - 1);
    return node({{"mesh", m}});
  }
  int node(json n) {
    j["nodes"].push_back(n);
    const int index = static_cast<int>(j["nodes"].size() - 1);
    if (!j.contains("scenes")) j["scenes"] = {{{"nodes", json::array()}}};
    j["scenes"][0]["nodes"].push_back(index);
    return index;
  }
  // The usual test subject: one triangle in z = 0 facing +Z.
  int triangle(bool indexed = true) {
    const int p = floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);
    return mesh({{"POSITION", p}}, indexed ? indices({0, 1, 2}) : -1);
  }

  std::string write(const fs::path& file) {
    if (!bin.empty()) {
      j["buffers"] = {{{"byteLength", bin.size()},
                       {"uri", "data:application/octet-stream;base64," +
                                   base64Encode(bin.data(), bin.size())}}};
    }
    std::ofstream(file, std::ios::binary) << j.dump();
    return file.string();
  }
  std::string write() { return write(testDir() / "scene.gltf"); }
};

// The error of a load expected to fail, or a test failure naming the loaded scene.
std::string errorOf(const std::string& path, const LoadOptions& options = {}) {
  auto scene = loadScene(path, options);
  EXPECT_FALSE(scene.ok()) << path << " loaded";
  return scene ? std::string() : scene.error().message;
}

Scene load(const std::string& path, const LoadOptions& options = {}) {
  auto scene = loadScene(path, options);
  EXPECT_TRUE(scene.ok()) << scene.error().message;
  return scene ? std::move(scene.value()) : Scene{};
}

// Collects warnings while alive.
struct Warnings {
  std::vector<std::string> lines;
  LogSink previous;
  Warnings() {
    previous = setLogSink([this](LogLevel level, const std::string& m) {
      if (level == LogLevel::Warning) lines.push_back(m);
    });
  }
  ~Warnings() { setLogSink(previous); }
  bool contains(const std::string& text) const {
    for (const std::string& l : lines)
      if (l.find(text) != std::string::npos) return true;
    return false;
  }
};

void writeBytes(const fs::path& file, const std::vector<std::uint8_t>& bytes) {
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << (haystack)

// ---------------------------------------------------------------------------------------------
// Validation rules

TEST(GltfValidation, AccessorCountBeyondItsBufferView) {
  Gltf g;
  g.triangle();
  g.j["accessors"][0]["count"] = 4294967295u;
  const std::string path = g.write();
  EXPECT_EQ(errorOf(path),
            path + ": accessors[0]: count 4294967295 exceeds bufferView 0 (36 bytes)");
}

TEST(GltfValidation, AccessorCountWhoseByteSizeWraps64Bits) {
  Gltf g;
  g.triangle();
  g.j["accessors"][0]["count"] = 1537228672809129302ull;  // * 12 wraps past 2^64
  EXPECT_CONTAINS(errorOf(g.write()),
                  "accessors[0]: count 1537228672809129302 exceeds bufferView 0");
}

TEST(GltfValidation, AccessorOffsetBeyondItsBufferView) {
  Gltf g;
  g.triangle();
  g.j["accessors"][0]["byteOffset"] = 40;
  EXPECT_CONTAINS(errorOf(g.write()), "accessors[0]: byteOffset 40 exceeds bufferView 0");
}

TEST(GltfValidation, BufferViewBeyondItsBuffer) {
  Gltf g;
  g.triangle();
  g.j["bufferViews"][1]["byteLength"] = 100000;
  EXPECT_CONTAINS(errorOf(g.write()),
                  "bufferViews[1]: byteOffset 36 + byteLength 100000 exceeds buffer 0");
}

TEST(GltfValidation, ByteStrideRules) {
  {
    Gltf g;
    g.triangle();
    g.j["bufferViews"][0]["byteStride"] = 6;  // not a multiple of 4
    EXPECT_CONTAINS(errorOf(g.write()),
                    "bufferViews[0].byteStride: 6 is not a multiple of 4 in [4, 252]");
  }
  {
    Gltf g;
    g.triangle();
    g.j["bufferViews"][0]["byteStride"] = 256;
    EXPECT_CONTAINS(errorOf(g.write()), "bufferViews[0].byteStride: 256");
  }
  {
    Gltf g;
    g.triangle();
    g.j["bufferViews"][0]["byteStride"] = 8;  // smaller than one VEC3 FLOAT
    EXPECT_CONTAINS(
        errorOf(g.write()),
        "accessors[0]: bufferView 0 byteStride 8 is smaller than one VEC3 FLOAT (12 bytes)");
  }
}

TEST(GltfValidation, InterleavedStrideLoads) {
  // Position and a padding float per vertex: stride 16.
  Gltf g;
  const std::vector<float> v = {0, 0, 0, 9, 1, 0, 0, 9, 0, 1, 0, 9};
  const int view = g.view(v.data(), v.size() * 4, 16);
  const int p = g.accessor(view, 5126, 3, "VEC3");
  g.mesh({{"POSITION", p}});
  Scene s = load(g.write());
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].positions[1], glm::vec3(1, 0, 0));
  EXPECT_EQ(s.meshes[0].positions[2], glm::vec3(0, 1, 0));
}

TEST(GltfValidation, InvalidComponentTypeAndTypeCombinations) {
  {
    Gltf g;
    g.triangle();
    g.j["accessors"][0]["componentType"] = 5130;  // DOUBLE: tinygltf parses it, glTF has none
    EXPECT_CONTAINS(errorOf(g.write()),
                    "accessors[0].componentType: 5130 is not a glTF component type");
  }
  {
    Gltf g;
    g.triangle();
    g.j["accessors"][0]["normalized"] = true;  // normalized FLOAT
    EXPECT_CONTAINS(errorOf(g.write()), "accessors[0]: normalized FLOAT is not allowed");
  }
  {
    Gltf g;
    g.triangle();
    g.j["accessors"][0]["type"] = "VEC2";
    g.j["accessors"][0]["count"] = 4;
    EXPECT_CONTAINS(errorOf(g.write()),
                    "meshes[0].primitives[0].attributes.POSITION: VEC2 FLOAT is not VEC3");
  }
  {
    Gltf g;
    const int p = g.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);
    const int i = g.floats({0, 1, 2}, "SCALAR", 1);
    g.mesh({{"POSITION", p}}, i);
    EXPECT_CONTAINS(errorOf(g.write()),
                    "meshes[0].primitives[0].indices: accessor 1 is SCALAR FLOAT");
  }
}

TEST(GltfValidation, AttributeCountsMustMatch) {
  Gltf g;
  const int p = g.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);
  const int n = g.floats({0, 0, 1, 0, 0, 1}, "VEC3", 3);
  g.mesh({{"POSITION", p}, {"NORMAL", n}});
  EXPECT_CONTAINS(errorOf(g.write()),
                  "meshes[0].primitives[0].attributes.NORMAL: count 2 differs from POSITION's 3");
}

TEST(GltfValidation, IndexValueOutOfRange) {
  Gltf g;
  const int p = g.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);
  g.mesh({{"POSITION", p}}, g.indices({0, 1, 7}));
  EXPECT_CONTAINS(
      errorOf(g.write()),
      "meshes[0].primitives[0].indices: index 7 (entry 2) is not below the vertex count 3");
}

TEST(GltfValidation, NaNPosition) {
  Gltf g;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const int p = g.floats({0, 0, 0, nan, 0, 0, 0, 1, 0}, "VEC3", 3);
  g.mesh({{"POSITION", p}});
  EXPECT_CONTAINS(errorOf(g.write()), "accessors[0]: element 1 component 0 is NaN");
}

TEST(GltfValidation, InfiniteNormal) {
  Gltf g;
  const float inf = std::numeric_limits<float>::infinity();
  const int p = g.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);
  const int n = g.floats({0, 0, 1, 0, 0, 1, 0, 0, inf}, "VEC3", 3);
  g.mesh({{"POSITION", p}, {"NORMAL", n}});
  EXPECT_CONTAINS(errorOf(g.write()), "accessors[1]: element 2 component 2 is infinite");
}

TEST(GltfValidation, NonFiniteTransformAndCamera) {
  // JSON has no NaN literal; a number too large for a double is the way in (nlohmann refuses
  // it), and a node's zero quaternion cannot be normalised.
  {
    Gltf g;
    g.triangle();
    g.j["nodes"][0]["rotation"] = {0, 0, 0, 0};
    EXPECT_CONTAINS(errorOf(g.write()), "nodes[0].rotation: the quaternion has zero length");
  }
  {
    Gltf g;
    g.triangle();
    std::string text = g.j.dump();
    const fs::path file = testDir() / "scene.gltf";
    std::ofstream(file) << text.replace(text.find("\"nodes\":[{"), 10,
                                        "\"nodes\":[{\"translation\":[1e999,0,0],");
    EXPECT_CONTAINS(errorOf(file.string()), "JSON: number overflow");
  }
  {
    Gltf g;
    g.triangle();
    g.j["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0}}}}};
    EXPECT_CONTAINS(errorOf(g.write()), "cameras[0].perspective.znear: 0 must be above 0");
  }
  {
    Gltf g;
    g.triangle();
    g.j["cameras"] = {{{"type", "orthographic"},
                       {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 2}, {"zfar", 1}}}}};
    EXPECT_CONTAINS(errorOf(g.write()),
                    "cameras[0].orthographic.zfar: 1 must be greater than znear 2");
  }
}

TEST(GltfValidation, NodeCycle) {
  Gltf g;
  g.triangle();
  g.j["nodes"][0]["children"] = {1};
  g.j["nodes"].push_back({{"children", {0}}});
  EXPECT_CONTAINS(errorOf(g.write()), "node cycle");
}

TEST(GltfValidation, NodeListingItself) {
  Gltf g;
  g.triangle();
  g.j["nodes"][0]["children"] = {0};
  EXPECT_CONTAINS(errorOf(g.write()), "nodes[0].children: node 0 lists itself as a child");
}

TEST(GltfValidation, NodeWithTwoParents) {
  Gltf g;
  g.triangle();
  g.node({{"children", {0}}});
  g.node({{"children", {0}}});
  g.j["scenes"][0]["nodes"] = {1, 2};
  EXPECT_CONTAINS(errorOf(g.write()), "nodes[0]: has two parents, nodes 1 and 2");
}

TEST(GltfValidation, ReferencesOutOfRange) {
  struct Case {
    const char* pointer;
    json value;
    const char* expected;
  };
  const Case cases[] = {
      {"/nodes/0/mesh", 5, "nodes[0].mesh: 5 is not a valid mesh index (1 meshes)"},
      {"/nodes/0/camera", 0, "nodes[0].camera: 0 is not a valid camera index"},
      {"/meshes/0/primitives/0/material", 3, "meshes[0].primitives[0].material: 3"},
      {"/meshes/0/primitives/0/attributes/NORMAL", 99,
       "meshes[0].primitives[0].attributes.NORMAL: 99 is not a valid accessor index"},
      {"/scenes/0/nodes/0", 7, "scenes[0].nodes: 7 is not a valid node index"},
      {"/scene", 2, "scene: 2 is not a valid scene index (1 scenes)"},
      {"/nodes/0/children", json::array({-2}), "nodes[0].children: -2 is not a valid node index"},
      {"/nodes/0/extensions",
       {{"KHR_lights_punctual", {{"light", 4}}}},
       "nodes[0].extensions.KHR_lights_punctual.light: 4 is not a valid light index"},
  };
  for (const Case& c : cases) {
    Gltf g;
    g.triangle();
    g.j[json::json_pointer(c.pointer)] = c.value;
    EXPECT_CONTAINS(errorOf(g.write()), c.expected);
  }
}

TEST(GltfValidation, MaterialAndTextureReferences) {
  Gltf g;
  g.triangle();
  g.j["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 2}}}}}}};
  g.j["meshes"][0]["primitives"][0]["material"] = 0;
  EXPECT_CONTAINS(
      errorOf(g.write()),
      "materials[0].pbrMetallicRoughness.baseColorTexture.index: 2 is not a valid texture index");
  Gltf h;
  h.triangle();
  h.j["textures"] = {{{"source", 3}}};
  EXPECT_CONTAINS(errorOf(h.write()), "textures[0].source: 3 is not a valid image index");
}

TEST(GltfValidation, SparseAccessor) {
  // Base positions zero (no bufferView); sparse values set vertices 1 and 2.
  Gltf g;
  const std::vector<std::uint16_t> idx = {1, 2};
  const std::vector<float> val = {1, 0, 0, 0, 1, 0};
  const int iv = g.view(idx.data(), 4);
  const int vv = g.view(val.data(), 24);
  const json sparse = {{"count", 2},
                       {"indices", {{"bufferView", iv}, {"componentType", 5123}}},
                       {"values", {{"bufferView", vv}}}};
  const int p = g.accessor(-1, 5126, 3, "VEC3", {{"sparse", sparse}});
  g.mesh({{"POSITION", p}});
  const std::string path = g.write();
  Scene s = load(path);
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].positions[0], glm::vec3(0, 0, 0));
  EXPECT_EQ(s.meshes[0].positions[1], glm::vec3(1, 0, 0));
  EXPECT_EQ(s.meshes[0].positions[2], glm::vec3(0, 1, 0));

  g.j["accessors"][0]["sparse"]["count"] = 4;  // more entries than the accessor has
  EXPECT_CONTAINS(errorOf(g.write()), "accessors[0].sparse.count: 4 is not in [1, 3]");
  g.j["accessors"][0]["sparse"]["count"] = 2;
  g.j["accessors"][0]["sparse"]["values"]["byteOffset"] = 16;  // 24 bytes from 16 > 24
  EXPECT_CONTAINS(errorOf(g.write()),
                  "accessors[0].sparse.values: 2 entries at byteOffset 16 exceed bufferView 1");
}

TEST(GltfValidation, SparseIndexBeyondCount) {
  Gltf g;
  const std::vector<std::uint16_t> idx = {1, 5};
  const std::vector<float> val = {1, 0, 0, 0, 1, 0};
  const int iv = g.view(idx.data(), 4);
  const int vv = g.view(val.data(), 24);
  const json sparse = {{"count", 2},
                       {"indices", {{"bufferView", iv}, {"componentType", 5123}}},
                       {"values", {{"bufferView", vv}}}};
  g.mesh({{"POSITION", g.accessor(-1, 5126, 3, "VEC3", {{"sparse", sparse}})}});
  EXPECT_CONTAINS(errorOf(g.write()),
                  "accessors[0].sparse.indices: index 5 is not below the accessor's count 3");
}

TEST(GltfValidation, AnimationTimesStrictlyIncreasing) {
  Gltf g;
  g.triangle();
  const int t = g.floats({0, 1, 1}, "SCALAR", 1);
  const int v = g.floats({0, 0, 0, 1, 0, 0, 2, 0, 0}, "VEC3", 3);
  g.j["animations"] = {
      {{"samplers", {{{"input", t}, {"output", v}}}},
       {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}}};
  EXPECT_CONTAINS(
      errorOf(g.write()),
      "animations[0].samplers[0].input: key times not strictly increasing at key 2 (1, 1)");
}

TEST(GltfValidation, ZeroRotationKey) {
  Gltf g;
  g.triangle();
  const int t = g.floats({0, 1}, "SCALAR", 1);
  const int v = g.floats({0, 0, 0, 1, 0, 0, 0, 0}, "VEC4", 4);
  g.j["animations"] = {
      {{"samplers", {{{"input", t}, {"output", v}}}},
       {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "rotation"}}}}}}}};
  EXPECT_CONTAINS(errorOf(g.write()),
                  "animations[0].channels[0]: rotation key 1 is a zero quaternion");
}

TEST(GltfValidation, AnimationOutputCount) {
  Gltf g;
  g.triangle();
  const int t = g.floats({0, 1}, "SCALAR", 1);
  const int v = g.floats({0, 0, 0, 1, 0, 0}, "VEC3", 3);
  g.j["animations"] = {
      {{"samplers", {{{"input", t}, {"output", v}, {"interpolation", "CUBICSPLINE"}}}},
       {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "scale"}}}}}}}};
  EXPECT_CONTAINS(errorOf(g.write()),
                  "animations[0].channels[0]: output accessor 3 has 2 elements, CUBICSPLINE with 2 "
                  "keys needs 6");
}

// ---------------------------------------------------------------------------------------------
// Files and URIs

TEST(GltfFiles, TraversalOutsideTheSceneFolderIsRefused) {
  const fs::path dir = testDir();
  fs::create_directories(dir / "scene");
  const std::vector<std::uint8_t> secret(36, 0);
  writeBytes(dir / "outside.bin", secret);
  for (const char* uri : {"../outside.bin", "%2E%2E/outside.bin", "sub/../../outside.bin"}) {
    Gltf g;
    g.triangle();
    g.j["buffers"] = {{{"byteLength", 36}, {"uri", uri}}};
    g.bin.clear();
    const std::string path = g.write(dir / "scene" / "scene.gltf");
    EXPECT_EQ(errorOf(path),
              path + ": buffers[0]: cannot read '" + uri + "': outside the scene's folder");
  }
  // A symlink inside the folder that points outside is outside too.
  fs::remove(dir / "scene" / "link.bin");
  fs::create_symlink(dir / "outside.bin", dir / "scene" / "link.bin");
  Gltf g;
  g.triangle();
  g.j["buffers"] = {{{"byteLength", 36}, {"uri", "link.bin"}}};
  g.bin.clear();
  EXPECT_CONTAINS(errorOf(g.write(dir / "scene" / "scene.gltf")), "outside the scene's folder");
  // Absolute paths and other schemes are not relative file paths.
  g.j["buffers"][0]["uri"] = (dir / "outside.bin").string();
  EXPECT_CONTAINS(errorOf(g.write(dir / "scene" / "scene.gltf")), "absolute paths are not allowed");
  g.j["buffers"][0]["uri"] = "file:///etc/passwd";
  EXPECT_CONTAINS(errorOf(g.write(dir / "scene" / "scene.gltf")),
                  "only relative file paths are supported");
}

TEST(GltfFiles, ExternalFilesWithEscapesLoad) {
  const fs::path dir = testDir();
  Gltf g;
  g.triangle();
  fs::create_directories(dir / "data dir");
  writeBytes(dir / "data dir" / "tri angle.bin", g.bin);
  g.j["buffers"] = {{{"byteLength", g.bin.size()}, {"uri", "data%20dir/tri%20angle.bin"}}};
  g.bin.clear();
  Scene s = load(g.write(dir / "scene.gltf"));
  EXPECT_EQ(s.triangleCount(), 1u);
}

TEST(GltfFiles, PlusIsNotASpaceAndPlainDataUrisDecode) {
  // RFC 3986 paths keep '+' (tinygltf's own decoder would make it a space).
  const fs::path dir = testDir();
  Gltf g;
  g.triangle();
  writeBytes(dir / "a+b.bin", g.bin);
  std::string percent;
  for (std::uint8_t byte : g.bin) {
    static const char* kHex = "0123456789ABCDEF";
    percent += {'%', kHex[byte >> 4], kHex[byte & 15]};
  }
  g.j["buffers"] = {
      {{"byteLength", g.bin.size()}, {"uri", "a+b.bin"}},
      {{"byteLength", g.bin.size()}, {"uri", "data:application/gltf-buffer," + percent}}};
  g.bin.clear();
  g.j["bufferViews"][1]["buffer"] = 1;  // the indices come from the percent-encoded copy
  EXPECT_EQ(load(g.write(dir / "scene.gltf")).triangleCount(), 1u);
  g.j["buffers"][1]["uri"] = "data:application/gltf-buffer;;base64,AA==";
  EXPECT_CONTAINS(errorOf(g.write(dir / "scene.gltf")),
                  "buffers[1].uri: malformed data URI header");
}

TEST(GltfFiles, MissingDirectoryAndOversizedFiles) {
  const fs::path dir = testDir();
  Gltf g;
  g.triangle();
  g.j["images"] = {{{"uri", "x.png"}}};
  std::string path = g.write(dir / "scene.gltf");
  EXPECT_EQ(errorOf(path), path + ": images[0]: cannot read 'x.png': no such file");

  g.j["images"] = {{{"uri", "."}}};
  EXPECT_CONTAINS(errorOf(g.write(dir / "scene.gltf")),
                  "images[0]: cannot read '.': is a directory");

  const std::vector<std::uint8_t> big(2000, 0);
  writeBytes(dir / "big.bin", big);
  Gltf h;
  h.triangle();
  h.j["buffers"] = {{{"byteLength", 2000}, {"uri", "big.bin"}}};
  h.bin.clear();
  LoadOptions small;
  small.maxFileBytes = 1500;
  path = h.write(dir / "scene.gltf");
  EXPECT_CONTAINS(errorOf(path, small),
                  "buffers[0]: cannot read 'big.bin': 2000 bytes exceeds the 1500-byte file limit");
  small.maxFileBytes = 1 << 20;
  small.maxTotalBytes = 1000;
  EXPECT_CONTAINS(errorOf(path, small), "limit");

  EXPECT_CONTAINS(errorOf((dir / "nothing.gltf").string()), "nothing.gltf: file: no such file");
  EXPECT_CONTAINS(errorOf(dir.string()), ": file: is a directory");
}

TEST(GltfFiles, BufferSizeMustMatchByteLength) {
  Gltf g;
  g.triangle();
  g.write();
  g.j["buffers"][0]["byteLength"] = g.bin.size() + 4;
  const std::string text = g.j.dump();
  std::ofstream(testDir() / "scene.gltf") << text;
  EXPECT_CONTAINS(errorOf((testDir() / "scene.gltf").string()),
                  "buffers[0]: data URI holds 48 bytes, byteLength says 52");
}

TEST(GltfFiles, UnusedPlaceholderBufferLoadsAndUsedOneIsSkipped) {
  Gltf g;
  g.triangle();
  g.write();
  g.j["buffers"].push_back({{"byteLength", 64}});  // no uri: declared, no data
  std::ofstream(testDir() / "scene.gltf") << g.j.dump();
  const std::string path = (testDir() / "scene.gltf").string();
  EXPECT_EQ(load(path).triangleCount(), 1u);

  g.j["bufferViews"].push_back({{"buffer", 1}, {"byteLength", 36}});
  g.j["accessors"][0]["bufferView"] = 2;
  std::ofstream(path) << g.j.dump();
  Warnings w;
  Scene s = load(path);
  EXPECT_EQ(s.triangleCount(), 0u);
  EXPECT_TRUE(w.contains("meshes[0].primitives[0]: reads a buffer that has no uri"));
}

TEST(GltfFiles, ImageFromOutOfRangeBufferViewIsRefused) {
  Gltf g;
  g.triangle();
  g.write();
  g.j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 65536}, {"byteLength", 64}});
  g.j["images"] = {{{"bufferView", 2}, {"mimeType", "image/png"}}};
  std::ofstream(testDir() / "scene.gltf") << g.j.dump();
  EXPECT_CONTAINS(
      errorOf((testDir() / "scene.gltf").string()),
      "images[0]: bufferView 2 (byteOffset 65536, byteLength 64) exceeds buffers[0] (48 bytes)");
}

// ---------------------------------------------------------------------------------------------
// Containers and JSON

TEST(GltfJson, DeepNestingIsRefusedBeforeParsing) {
  Gltf g;
  g.triangle();
  std::string text = g.j.dump();
  std::string deep = std::string(200, '[') + std::string(200, ']');
  text.insert(text.size() - 1, ",\"extras\":" + deep);
  std::ofstream(testDir() / "scene.gltf") << text;
  EXPECT_CONTAINS(errorOf((testDir() / "scene.gltf").string()),
                  "JSON: nesting deeper than 64 levels at byte");
}

TEST(GltfJson, BracketsInsideStringsDoNotCount) {
  EXPECT_TRUE(checkJsonText(R"({"a": "[[[[[[[[[[\"[[[[[[\\", "b": [1]})", 3).ok());
  EXPECT_FALSE(checkJsonText(R"({"a": [[[1]]]})", 3).ok());
  EXPECT_FALSE(checkJsonText("\xEF\xBB\xBF{}", 3).ok());
  // Closers never drive the depth negative to hide openers.
  EXPECT_FALSE(checkJsonText("]]]][[[[", 3).ok());
}

TEST(GltfJson, SyntaxErrorsAndVersions) {
  const fs::path dir = testDir();
  std::ofstream(dir / "bad.gltf") << "{\"asset\": {\"version\": \"2.0\"},}";
  EXPECT_CONTAINS(errorOf((dir / "bad.gltf").string()), "bad.gltf: JSON: parse error at line 1");
  for (auto [version, expected] :
       {std::pair{"1.0", "asset.version: glTF 1.0 is not supported"},
        std::pair{"2.0.1", "asset.version: '2.0.1' is not of the form major.minor"}}) {
    Gltf g;
    g.triangle();
    g.j["asset"]["version"] = version;
    EXPECT_CONTAINS(errorOf(g.write()), expected);
  }
  Gltf g;
  g.triangle();
  g.j["asset"]["minVersion"] = "2.1";
  g.j["asset"]["version"] = "2.1";
  EXPECT_CONTAINS(errorOf(g.write()), "asset.minVersion: glTF 2.1 is required");
  g.j["asset"] = {{"version", "2.3"}};  // a newer minor version without minVersion loads
  EXPECT_EQ(load(g.write()).triangleCount(), 1u);
}

TEST(GltfJson, UnsupportedRequiredExtension) {
  Gltf g;
  g.triangle();
  g.j["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  g.j["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  const std::string path = g.write();
  EXPECT_EQ(errorOf(path),
            path + ": extensionsRequired: unsupported extension KHR_draco_mesh_compression");

  g.j.erase("extensionsRequired");  // only used: a warning, and it loads
  Warnings w;
  EXPECT_EQ(load(g.write()).triangleCount(), 1u);
  EXPECT_TRUE(w.contains("ignoring unsupported optional extension KHR_draco_mesh_compression"));
}

TEST(GltfJson, IntegersWrittenAsFloatsLoad) {
  Gltf g;
  g.triangle();
  g.write();
  std::string text = g.j.dump();
  const std::string from = "\"count\":3,";
  text.replace(text.find(from), from.size(), "\"count\":3.0,");
  std::ofstream(testDir() / "scene.gltf") << text;
  EXPECT_EQ(load((testDir() / "scene.gltf").string()).triangleCount(), 1u);
}

TEST(GltfGlb, BinaryContainerLoadsAndTruncationIsRefused) {
  Gltf g;
  g.triangle();
  json j = g.j;
  j["buffers"] = {{{"byteLength", g.bin.size()}}};
  const std::string text = j.dump();
  const std::vector<std::uint8_t> glb = buildGlb(text, g.bin.data(), g.bin.size());
  const fs::path dir = testDir();
  writeBytes(dir / "scene.glb", glb);
  Scene s = load((dir / "scene.glb").string());
  EXPECT_EQ(s.triangleCount(), 1u);

  std::vector<std::uint8_t> cut(glb.begin(), glb.end() - 8);
  for (int i = 0; i < 4; ++i) {  // the header's length: the cut file's size, little-endian
    cut[static_cast<std::size_t>(8 + i)] = static_cast<std::uint8_t>(cut.size() >> (8 * i));
  }
  writeBytes(dir / "cut.glb", cut);
  EXPECT_CONTAINS(errorOf((dir / "cut.glb").string()),
                  "cut.glb: GLB chunk 1: length 48 runs past the end");

  std::vector<std::uint8_t> wrongMagic = glb;
  wrongMagic[0] = 'x';
  writeBytes(dir / "magic.glb", wrongMagic);
  EXPECT_CONTAINS(errorOf((dir / "magic.glb").string()), "GLB header: magic is not 'glTF'");

  writeBytes(dir / "short.glb", {'g', 'l', 'T', 'F'});
  EXPECT_CONTAINS(errorOf((dir / "short.glb").string()), "GLB header: file has 4 bytes");
}

// ---------------------------------------------------------------------------------------------
// Loaded values

TEST(GltfValues, MissingNormalsAreAreaWeighted) {
  // Vertex 0 is shared by a 2x2 right triangle facing +Z (area 2) and a 1x1 one facing +X
  // (area 0.5): its normal is (0.5, 0, 2) normalised.
  Gltf g;
  const int p = g.floats({0, 0, 0, 2, 0, 0, 0, 2, 0, 0, 0, -1, 0, 1, 0}, "VEC3", 3);
  g.mesh({{"POSITION", p}}, g.indices({0, 1, 2, 0, 3, 4}));
  Scene s = load(g.write());
  ASSERT_EQ(s.meshes.size(), 1u);
  const Mesh& m = s.meshes[0];
  ASSERT_EQ(m.normals.size(), 5u);
  const glm::vec3 expected = glm::normalize(glm::vec3(0.5f, 0, 2));
  EXPECT_NEAR(glm::distance(m.normals[0], expected), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::distance(m.normals[1], glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(m.normals[3], glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
  EXPECT_EQ(m.boundsMin, glm::vec3(0, 0, -1));
  EXPECT_EQ(m.boundsMax, glm::vec3(2, 2, 0));
}

TEST(GltfValues, NonIndexedMeshGetsIndicesAndStripsAndFansBecomeLists) {
  Gltf g;
  const int p = g.floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, "VEC3", 3);
  g.mesh({{"POSITION", p}});
  g.j["accessors"][0]["count"] = 3;
  Scene s = load(g.write());
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].indices, (std::vector<std::uint32_t>{0, 1, 2}));

  g.j["accessors"][0]["count"] = 4;
  g.j["meshes"][0]["primitives"][0]["mode"] = 5;  // TRIANGLE_STRIP
  s = load(g.write());
  EXPECT_EQ(s.meshes[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2}));
  g.j["meshes"][0]["primitives"][0]["mode"] = 6;  // TRIANGLE_FAN
  s = load(g.write());
  EXPECT_EQ(s.meshes[0].indices, (std::vector<std::uint32_t>{1, 2, 0, 2, 3, 0}));

  g.j["meshes"][0]["primitives"][0]["mode"] = 1;  // LINES: skipped with a warning
  Warnings w;
  s = load(g.write());
  EXPECT_TRUE(s.meshes.empty());
  EXPECT_TRUE(w.contains("meshes[0].primitives[0]: LINES primitives are not drawn; skipped"));
}

TEST(GltfValues, QuantizedAttributesAndColours) {
  Gltf g;
  const int p = g.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);
  const std::vector<std::uint8_t> uv = {0, 0, 255, 0, 0, 255};
  const int t = g.data(uv, 5121, "VEC2", 2, {{"normalized", true}});
  const std::vector<std::uint16_t> color = {65535, 0, 0, 0, 65535, 0, 0, 0, 65535};
  const int c = g.data(color, 5123, "VEC3", 3, {{"normalized", true}});
  const std::vector<std::int8_t> normal = {0, 0, 127, 0, 0, 127, 0, 0, -128};
  const int n = g.data(normal, 5120, "VEC3", 3, {{"normalized", true}});
  g.mesh({{"POSITION", p}, {"TEXCOORD_1", t}, {"COLOR_0", c}, {"NORMAL", n}});
  Scene s = load(g.write());
  ASSERT_EQ(s.meshes.size(), 1u);
  const Mesh& m = s.meshes[0];
  EXPECT_TRUE(m.uv0.empty());
  ASSERT_EQ(m.uv1.size(), 3u);
  EXPECT_EQ(m.uv1[1], glm::vec2(1, 0));
  ASSERT_EQ(m.colors.size(), 3u);
  EXPECT_EQ(m.colors[0], glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(m.colors[2], glm::vec4(0, 0, 1, 1));
  EXPECT_EQ(m.normals[0], glm::vec3(0, 0, 1));
  EXPECT_EQ(m.normals[2], glm::vec3(0, 0, -1));  // -128 clamps to -1
}

TEST(GltfValues, TrsAndMatrixNodes) {
  Gltf g;
  g.triangle();
  g.j["nodes"][0]["translation"] = {1, 2, 3};
  g.j["nodes"][0]["rotation"] = {0, 0.7071068, 0, 0.7071068};  // 90 degrees about +Y
  g.j["nodes"][0]["scale"] = {2, 2, 2};
  g.j["nodes"][0]["children"] = {1};
  g.j["nodes"].push_back(
      {{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1}}, {"mesh", 0}});
  Scene s = load(g.write());
  ASSERT_EQ(s.nodes.size(), 2u);
  const Node& a = s.nodes[0];
  EXPECT_FALSE(a.hasMatrix);
  EXPECT_EQ(a.translation, glm::vec3(1, 2, 3));
  EXPECT_NEAR(a.rotation.w, 0.7071068f, 1e-6f);
  EXPECT_NEAR(a.rotation.y, 0.7071068f, 1e-6f);
  EXPECT_EQ(a.scale, glm::vec3(2));
  EXPECT_EQ(a.children, (std::vector<int>{1}));
  const Node& b = s.nodes[1];
  EXPECT_TRUE(b.hasMatrix);
  EXPECT_EQ(b.parent, 0);
  EXPECT_EQ(glm::vec3(b.matrix[3]), glm::vec3(5, 6, 7));
  // The child's world origin: parent T * R * S applied to (5, 6, 7).
  const glm::vec3 origin = glm::vec3(s.nodeWorld()[1][3]);
  EXPECT_NEAR(origin.x, 1 + 2 * 7, 1e-4f);  // R maps +Z to +X
  EXPECT_NEAR(origin.y, 2 + 2 * 6, 1e-4f);
  EXPECT_NEAR(origin.z, 3 - 2 * 5, 1e-4f);
  EXPECT_EQ(s.roots, (std::vector<int>{0}));
  EXPECT_EQ(s.objects.size(), 2u);
}

TEST(GltfValues, RootsWithoutScenesAreTheParentlessNodes) {
  Gltf g;
  g.triangle();
  g.j["nodes"].push_back({{"children", {0}}});
  g.j["nodes"].push_back(json::object());
  g.j.erase("scenes");
  Scene s = load(g.write());
  EXPECT_EQ(s.roots, (std::vector<int>{1, 2}));
  EXPECT_EQ(s.nodes[0].parent, 1);
}

TEST(GltfValues, LightsPunctual) {
  Gltf g;
  g.triangle();
  g.j["extensionsUsed"] = {"KHR_lights_punctual"};
  g.j["extensions"]["KHR_lights_punctual"]["lights"] = {
      {{"type", "spot"},
       {"name", "lamp"},
       {"color", {1, 0.5, 0.25}},
       {"intensity", 40},
       {"range", 12},
       {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.6}}}},
      {{"type", "directional"}},  // never placed by a node: dropped
  };
  g.node({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}, {"translation", {0, 4, 0}}});
  Scene s = load(g.write());
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_FALSE(s.hasDefaultLight);
  const Light& l = s.lights[0];
  EXPECT_EQ(l.name, "lamp");
  EXPECT_EQ(l.type, LightType::Spot);
  EXPECT_EQ(l.color, glm::vec3(1, 0.5f, 0.25f));
  EXPECT_EQ(l.intensity, 40.0f);
  EXPECT_EQ(l.range, 12.0f);
  EXPECT_NEAR(l.innerConeAngle, 0.2f, 1e-7f);
  EXPECT_NEAR(l.outerConeAngle, 0.6f, 1e-7f);
  EXPECT_EQ(l.node, 1);
  EXPECT_EQ(s.nodes[1].light, 0);
  const auto placed = s.placedLights();
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_EQ(placed[0].position, glm::vec3(0, 4, 0));

  g.j["extensions"]["KHR_lights_punctual"]["lights"][0]["spot"]["innerConeAngle"] = 0.7;
  EXPECT_CONTAINS(errorOf(g.write()),
                  "KHR_lights_punctual.lights[0].spot: cone angles 0.7 and 0.6");
}

TEST(GltfValues, NoLightsGetTheDefaultLight) {
  Gltf g;
  g.triangle();
  Scene s = load(g.write());
  EXPECT_TRUE(s.hasDefaultLight);
  EXPECT_EQ(s.lights.size(), 1u);
}

TEST(GltfValues, Cameras) {
  Gltf g;
  g.triangle();
  g.j["cameras"] = {
      {{"type", "perspective"},
       {"name", "main"},
       {"perspective", {{"yfov", 0.5}, {"aspectRatio", 1.5}, {"znear", 0.1}, {"zfar", 100}}}},
      {{"type", "orthographic"},
       {"orthographic", {{"xmag", 2}, {"ymag", 3}, {"znear", 0.5}, {"zfar", 50}}}},
      {{"type", "perspective"}, {"perspective", {{"yfov", 0.9}, {"znear", 0.2}}}}};
  g.node({{"camera", 1}, {"translation", {0, 0, 10}}});
  Scene s = load(g.write());
  ASSERT_EQ(s.cameras.size(), 3u);
  const Camera& p = s.cameras[0];
  EXPECT_EQ(p.name, "main");
  EXPECT_TRUE(p.perspective);
  EXPECT_EQ(p.yfov, 0.5f);
  EXPECT_EQ(p.aspectRatio, 1.5f);
  EXPECT_NEAR(p.znear, 0.1f, 1e-7f);
  EXPECT_EQ(p.zfar, 100.0f);
  EXPECT_EQ(p.node, -1);
  const Camera& o = s.cameras[1];
  EXPECT_FALSE(o.perspective);
  EXPECT_EQ(o.xmag, 2.0f);
  EXPECT_EQ(o.ymag, 3.0f);
  EXPECT_EQ(o.znear, 0.5f);
  EXPECT_EQ(o.zfar, 50.0f);
  EXPECT_EQ(o.node, 1);
  EXPECT_EQ(s.cameras[2].zfar, 0.0f);  // infinite
  EXPECT_EQ(s.cameraView(1).eye, glm::vec3(0, 0, 10));
}

// A 1x1 PNG (from the glTF-Validator test assets).
constexpr const char* kPng =
    "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAIAAACQd1PeAAAADElEQVQYV2P4z/AfAAQAAf+I0P3MAAAAAElFTkSuQmCC";

TEST(GltfValues, MaterialsTexturesAndTextureTransform) {
  Gltf g;
  g.triangle();
  g.j["images"] = {{{"uri", std::string("data:image/png;base64,") + kPng}}};
  g.j["samplers"] = {{{"wrapS", 33071}, {"wrapT", 33648}}};
  g.j["textures"] = {{{"source", 0}, {"sampler", 0}}};
  g.j["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_unlit",
                           "KHR_materials_emissive_strength"};
  g.j["materials"] = {{{"name", "tiles"},
                       {"pbrMetallicRoughness",
                        {{"baseColorFactor", {0.5, 0.25, 1, 1}},
                         {"metallicFactor", 0.3},
                         {"roughnessFactor", 0.2},
                         {"baseColorTexture",
                          {{"index", 0},
                           {"extensions",
                            {{"KHR_texture_transform",
                              {{"offset", {0.5, 0.25}},
                               {"rotation", 1.5},
                               {"scale", {2, 3}},
                               {"texCoord", 1}}}}}}}}},
                       {"emissiveFactor", {1, 0.5, 0}},
                       {"emissiveTexture", {{"index", 0}}},
                       {"doubleSided", true},
                       {"extensions",
                        {{"KHR_materials_unlit", json::object()},
                         {"KHR_materials_emissive_strength", {{"emissiveStrength", 4}}}}}}};
  g.j["meshes"][0]["primitives"][0]["material"] = 0;
  Scene s = load(g.write());
  ASSERT_EQ(s.images.size(), 1u);
  EXPECT_EQ(s.images[0].width, 1);
  EXPECT_EQ(s.images[0].height, 1);
  EXPECT_EQ(s.images[0].rgba.size(), 4u);
  ASSERT_EQ(s.materials.size(), 1u);
  const Material& m = s.materials[0];
  EXPECT_EQ(m.name, "tiles");
  EXPECT_EQ(m.baseColorFactor, glm::vec4(0.5f, 0.25f, 1, 1));
  EXPECT_NEAR(m.metallic, 0.3f, 1e-7f);
  EXPECT_NEAR(m.roughness, 0.2f, 1e-7f);
  EXPECT_TRUE(m.unlit);
  EXPECT_TRUE(m.doubleSided);
  EXPECT_EQ(m.emissiveStrength, 4.0f);
  EXPECT_EQ(m.emissiveFactor, glm::vec3(1, 0.5f, 0));
  const TextureRef& t = m.baseColorTexture;
  EXPECT_EQ(t.image, 0);
  EXPECT_EQ(t.wrapS, Wrap::ClampToEdge);
  EXPECT_EQ(t.wrapT, Wrap::MirroredRepeat);
  EXPECT_EQ(t.transform.offset, glm::vec2(0.5f, 0.25f));
  EXPECT_EQ(t.transform.rotation, 1.5f);
  EXPECT_EQ(t.transform.scale, glm::vec2(2, 3));
  EXPECT_EQ(t.transform.texCoord, 1);
  EXPECT_EQ(m.emissiveTexture.image, 0);
  EXPECT_TRUE(m.emissiveTexture.transform.isIdentity());
}

TEST(GltfValues, SamplerFiltersAreParsedAndUndefinedOnesStayLinear) {
  Gltf g;
  g.triangle();
  g.j["images"] = {{{"uri", std::string("data:image/png;base64,") + kPng}}};
  // One sampler per glTF minFilter, with magFilter NEAREST on the even ones; the last sets none.
  const int mins[] = {9728, 9729, 9984, 9985, 9986, 9987};
  json samplers = json::array(), textures = json::array(), materials = json::array();
  for (std::size_t i = 0; i < 6; ++i) {
    samplers.push_back({{"minFilter", mins[i]}, {"magFilter", i % 2 == 0 ? 9728 : 9729}});
    textures.push_back({{"source", 0}, {"sampler", i}});
    materials.push_back({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", i}}}}}});
  }
  samplers.push_back(json::object());
  textures.push_back({{"source", 0}, {"sampler", 6}});
  materials.push_back({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 6}}}}}});
  textures.push_back({{"source", 0}});  // no sampler at all
  materials.push_back({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 7}}}}}});
  g.j["samplers"] = samplers;
  g.j["textures"] = textures;
  g.j["materials"] = materials;
  Scene s = load(g.write());
  ASSERT_EQ(s.materials.size(), 8u);
  using F = TextureFilter;
  using M = MipmapFilter;
  const struct {
    F min;
    M mipmap;
    F mag;
  } expected[] = {{F::Nearest, M::None, F::Nearest},   {F::Linear, M::None, F::Linear},
                  {F::Nearest, M::Nearest, F::Nearest}, {F::Linear, M::Nearest, F::Linear},
                  {F::Nearest, M::Linear, F::Nearest},  {F::Linear, M::Linear, F::Linear},
                  {F::Linear, M::None, F::Linear},      {F::Linear, M::None, F::Linear}};
  for (std::size_t i = 0; i < 8; ++i) {
    SCOPED_TRACE(i);
    const TextureRef& t = s.materials[i].baseColorTexture;
    EXPECT_EQ(t.minFilter, expected[i].min);
    EXPECT_EQ(t.mipmap, expected[i].mipmap);
    EXPECT_EQ(t.magFilter, expected[i].mag);
  }
}

TEST(GltfValidation, SamplerFiltersMustBeGlFilterEnums) {
  Gltf g;
  g.triangle();
  g.j["samplers"] = {{{"magFilter", 9984}}};  // a mipmap mode is no magnification filter
  std::string path = g.write();
  EXPECT_EQ(errorOf(path), path + ": samplers[0].magFilter: 9984 is not a filter");
  g.j["samplers"] = {{{"minFilter", 9988}}};
  path = g.write();
  EXPECT_EQ(errorOf(path), path + ": samplers[0].minFilter: 9988 is not a filter");
}

TEST(GltfValues, ImageCapsAndCorruptImages) {
  Gltf g;
  g.triangle();
  g.j["images"] = {{{"uri", std::string("data:image/png;base64,") + kPng}}};
  LoadOptions tiny;
  tiny.maxImagePixels = 0;
  EXPECT_CONTAINS(errorOf(g.write(), tiny),
                  "images[0]: cannot decode: 1x1 exceeds the 0-pixel limit");
  // A PNG signature followed by garbage.
  g.j["images"][0]["uri"] = "data:image/png;base64,iVBORw0KGgoAAAAAAAAAAAAAAAA=";
  EXPECT_CONTAINS(errorOf(g.write()), "images[0]: cannot decode: corrupt PNG");
  // Unknown formats are fine when nothing samples them, an error when a material does.
  g.j["images"][0]["uri"] = "data:image/webp;base64,UklGRhwAAABXRUJQ";
  Warnings w;
  EXPECT_EQ(load(g.write()).images.size(), 0u);
  EXPECT_TRUE(w.contains("images[0]: holds no PNG or JPEG data (image/webp)"));
  g.j["textures"] = {{{"source", 0}}};
  g.j["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  EXPECT_CONTAINS(errorOf(g.write()), "images[0]: holds no PNG or JPEG data (image/webp)");
}

TEST(GltfValues, AnimationsParse) {
  Gltf g;
  g.triangle();
  const int t = g.floats({0, 1, 2}, "SCALAR", 1);
  const int tr = g.floats({0, 0, 0, 1, 0, 0, 2, 0, 0}, "VEC3", 3);
  const std::vector<std::int16_t> rot = {0, 0, 0, 32767, 0, 32767, 0, 0, 0, 0, 0, 32767};
  const int r = g.data(rot, 5122, "VEC4", 4, {{"normalized", true}});
  const int t2 = g.floats({0, 4}, "SCALAR", 1);
  const int sc = g.floats({0, 0, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 3, 3, 3, 0, 0, 0}, "VEC3", 3);
  g.j["animations"] = {{{"name", "move"},
                        {"samplers",
                         {{{"input", t}, {"output", tr}},
                          {{"input", t}, {"output", r}, {"interpolation", "STEP"}},
                          {{"input", t2}, {"output", sc}, {"interpolation", "CUBICSPLINE"}}}},
                        {"channels",
                         {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}},
                          {{"sampler", 1}, {"target", {{"node", 0}, {"path", "rotation"}}}},
                          {{"sampler", 2}, {"target", {{"node", 0}, {"path", "scale"}}}}}}}};
  Scene s = load(g.write());
  ASSERT_EQ(s.animations.size(), 1u);
  const Animation& a = s.animations[0];
  EXPECT_EQ(a.name, "move");
  EXPECT_EQ(a.duration, 4.0f);
  ASSERT_EQ(a.channels.size(), 3u);
  EXPECT_EQ(a.channels[0].path, AnimationPath::Translation);
  EXPECT_EQ(a.channels[0].interpolation, Interpolation::Linear);
  EXPECT_EQ(a.channels[0].times, (std::vector<float>{0, 1, 2}));
  EXPECT_EQ(a.channels[0].values[2], glm::vec4(2, 0, 0, 0));
  EXPECT_EQ(a.channels[1].path, AnimationPath::Rotation);
  EXPECT_EQ(a.channels[1].interpolation, Interpolation::Step);
  EXPECT_EQ(a.channels[1].values[1], glm::vec4(0, 1, 0, 0));  // normalized SHORT, x y z w
  EXPECT_EQ(a.channels[2].interpolation, Interpolation::CubicSpline);
  EXPECT_EQ(a.channels[2].values.size(), 6u);
  EXPECT_EQ(a.channels[2].values[4], glm::vec4(3, 3, 3, 0));
  EXPECT_TRUE(s.objects[0].animated);
  s.setTime(1.5f);
  EXPECT_NEAR(s.nodes[0].translation.x, 1.5f, 1e-5f);
}

// ---------------------------------------------------------------------------------------------
// Extras and settings

TEST(GltfExtras, ReflectorOverridesOnMaterialsAndNodes) {
  Gltf g;
  g.triangle();
  g.j["materials"] = {{{"extras",
                        {{"specula",
                          {{"reflector", "planar"},
                           {"reflectivity", 0.8},
                           {"roughness", 0.1},
                           {"tint", {1, 0.5, 0.5}}}}}}}};
  g.j["meshes"][0]["primitives"][0]["material"] = 0;
  g.j["nodes"][0]["extras"] = {{"specula", {{"reflector", "none"}}}, {"other", 1}};
  Scene s = load(g.write());
  const ReflectorOverride& m = s.materials[0].override_;
  ASSERT_TRUE(m.reflector.has_value());
  EXPECT_EQ(*m.reflector, ReflectorClass::Planar);
  EXPECT_NEAR(*m.reflectivity, 0.8f, 1e-7f);
  EXPECT_NEAR(*m.roughness, 0.1f, 1e-7f);
  EXPECT_EQ(*m.tint, glm::vec3(1, 0.5f, 0.5f));
  ASSERT_TRUE(s.nodes[0].override_.reflector.has_value());
  EXPECT_EQ(*s.nodes[0].override_.reflector, ReflectorClass::None);
  EXPECT_FALSE(s.nodes[0].override_.reflectivity.has_value());
}

TEST(GltfExtras, BadTypesAreErrors) {
  struct Case {
    json specula;
    const char* expected;
  };
  const Case cases[] = {
      {{{"reflectivity", "high"}},
       "materials[0].extras.specula.reflectivity: expected a number in [0,1]"},
      {{{"reflectivity", 1.5}},
       "materials[0].extras.specula.reflectivity: expected a number in [0,1]"},
      {{{"roughness", -0.5}}, "materials[0].extras.specula.roughness: expected a number in [0,1]"},
      {{{"reflector", "shiny"}},
       "materials[0].extras.specula.reflector: expected \"planar\", \"curved\" or \"none\""},
      {{{"tint", {1, 2}}},
       "materials[0].extras.specula.tint: expected [r, g, b] with 3 numbers from 0 to 65504"},
      {"planar", "materials[0].extras.specula: expected an object"},
  };
  for (const Case& c : cases) {
    Gltf g;
    g.triangle();
    g.j["materials"] = {{{"extras", {{"specula", c.specula}}}}};
    const std::string path = g.write();
    EXPECT_EQ(errorOf(path), path + ": " + c.expected);
  }
  Gltf g;
  g.triangle();
  g.j["nodes"][0]["extras"] = {{"specula", {{"tint", "red"}}}};
  EXPECT_CONTAINS(errorOf(g.write()), "nodes[0].extras.specula.tint: expected [r, g, b]");
}

TEST(GltfExtras, ProxyBoxOnANodeReachesItsObject) {
  Gltf g;
  g.triangle();
  g.j["nodes"][0]["extras"] = {
      {"specula", {{"reflector", "curved"}, {"proxyBox", {{"min", {-1, -2, -3}}, {"max", {1, 2, 3.5}}}}}}};
  // A material's box is ignored: world units mean nothing for a material shared by nodes.
  g.j["materials"] = {{{"extras", {{"specula", {{"proxyBox", {{"min", {0, 0, 0}}, {"max", {1, 1, 1}}}}}}}}}};
  g.j["meshes"][0]["primitives"][0]["material"] = 0;
  Warnings warnings;
  Scene s = load(g.write());
  ASSERT_TRUE(s.nodes[0].override_.proxyBox.has_value());
  ASSERT_EQ(s.objects.size(), 1u);
  ASSERT_TRUE(s.objects[0].proxyBox.has_value());
  EXPECT_EQ(s.objects[0].proxyBox->min, glm::vec3(-1, -2, -3));
  EXPECT_EQ(s.objects[0].proxyBox->max, glm::vec3(1, 2, 3.5f));
  EXPECT_FALSE(s.materials[0].override_.proxyBox.has_value());
  EXPECT_TRUE(warnings.contains("materials[0].extras.specula.proxyBox: is read from node extras only"));

  g.j["nodes"][0]["extras"]["specula"].erase("proxyBox");
  s = load(g.write());
  EXPECT_FALSE(s.objects[0].proxyBox.has_value());

  // An ancestor's box reaches the objects below it, as the other node overrides do.
  g.j["nodes"].push_back({{"children", {0}},
                          {"extras", {{"specula", {{"proxyBox", {{"min", {0, 0, 0}}, {"max", {4, 3, 4}}}}}}}}});
  g.j["scenes"][0]["nodes"] = {1};
  s = load(g.write());
  ASSERT_EQ(s.objects.size(), 1u);
  ASSERT_TRUE(s.objects[0].proxyBox.has_value());
  EXPECT_EQ(s.objects[0].proxyBox->max, glm::vec3(4, 3, 4));
}

TEST(GltfExtras, BadProxyBoxesAreErrors) {
  struct Case {
    json box;
    const char* expected;
  };
  const Case cases[] = {
      {"room", "nodes[0].extras.specula.proxyBox: expected {\"min\": [x, y, z], \"max\": [x, y, z]}"},
      {{{"min", {0, 0, 0}}}, "nodes[0].extras.specula.proxyBox: missing 'max'"},
      {{{"min", {0, 0}}, {"max", {1, 1, 1}}},
       "nodes[0].extras.specula.proxyBox.min: expected [x, y, z] with 3 finite numbers"},
      {{{"min", {0, 0, 0}}, {"max", {1, "1", 1}}},
       "nodes[0].extras.specula.proxyBox.max: expected [x, y, z] with 3 finite numbers"},
      {{{"min", {0, 0, 0}}, {"max", {1, 0, 1}}},
       "nodes[0].extras.specula.proxyBox: min must be less than max on every axis (y: 0 >= 0)"},
      {{{"min", {0, 0, 2.5}}, {"max", {1, 1, 1}}},
       "nodes[0].extras.specula.proxyBox: min must be less than max on every axis (z: 2.5 >= 1)"},
      {{{"min", {0, 0, 0}}, {"max", {1, 1, 1}}, {"centre", {0, 0, 0}}},
       "nodes[0].extras.specula.proxyBox: unknown key 'centre' (expected 'min' and 'max')"},
  };
  for (const Case& c : cases) {
    Gltf g;
    g.triangle();
    g.j["nodes"][0]["extras"] = {{"specula", {{"proxyBox", c.box}}}};
    const std::string path = g.write();
    EXPECT_EQ(errorOf(path), path + ": " + c.expected);
  }
}

// A radiance above the half-float maximum 65504 would be Inf in the render targets: refused
// with the file and the element, never clamped.
TEST(GltfExtras, RadiancesBeyondTheRenderTargetsAreRefused) {
  {
    Gltf g;
    g.triangle();
    g.j["scenes"][0]["extras"] = {{"specula", {{"ambient", 1e38}}}};
    const std::string error = errorOf(g.write());
    EXPECT_CONTAINS(error, "scene.gltf");
    EXPECT_CONTAINS(error, "scenes[0].extras.specula.ambient: expected a number from 0 to 65504");
    g.j["scenes"][0]["extras"] = {{"specula", {{"ambient", {0, 1e5, 0}}}}};
    EXPECT_CONTAINS(errorOf(g.write()), "scenes[0].extras.specula.ambient: expected");
    g.j["scenes"][0]["extras"] = {{"specula", {{"background", {65505, 0, 0}}}}};
    EXPECT_CONTAINS(errorOf(g.write()),
                    "scenes[0].extras.specula.background: expected [r, g, b] with 3 numbers "
                    "from 0 to 65504");
    g.j["scenes"][0]["extras"] = {{"specula", {{"background", {65504, 0, 0}}, {"ambient", 65504}}}};
    EXPECT_EQ(load(g.write()).ambient, glm::vec3(65504.0f));
  }
  Gltf g;
  g.triangle();
  g.j["extensionsUsed"] = {"KHR_materials_emissive_strength"};
  g.j["meshes"][0]["primitives"][0]["material"] = 0;
  g.j["materials"] = {{{"emissiveFactor", {1e30, 0, 0}}}};
  const std::string error = errorOf(g.write());
  EXPECT_CONTAINS(error, "scene.gltf");
  EXPECT_CONTAINS(error, "materials[0].emissiveFactor: component 0 1e+30 times emissiveStrength 1 "
                         "emits 1e+30, above 65504");
  // The product counts: each factor alone is in range.
  g.j["materials"] = {{{"emissiveFactor", {0, 0, 1}},
                       {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 1e30}}}}}}};
  EXPECT_CONTAINS(errorOf(g.write()),
                  "materials[0].emissiveFactor: component 2 1 times emissiveStrength 1e+30");
  g.j["materials"] = {{{"emissiveFactor", {1, 0.5, 0}},
                       {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 1000}}}}}}};
  EXPECT_EQ(load(g.write()).materials[0].emissiveStrength, 1000.0f);
}

TEST(GltfExtras, SceneSettings) {
  Gltf g;
  g.triangle();
  Scene s = load(g.write());
  EXPECT_EQ(s.ambient, glm::vec3(0.1f));  // default
  EXPECT_EQ(s.background, glm::vec3(0.0f));
  EXPECT_EQ(s.defaultDepth, -1);

  g.j["asset"]["extras"] = {
      {"specula", {{"background", {0.2, 0.3, 0.4}}, {"ambient", 0.5}, {"depth", 2}}}};
  g.j["scenes"][0]["extras"] = {{"specula", {{"ambient", {0.1, 0.2, 0.3}}, {"depth", 4}}}};
  s = load(g.write());
  EXPECT_EQ(s.background, glm::vec3(0.2f, 0.3f, 0.4f));  // from asset
  EXPECT_EQ(s.ambient, glm::vec3(0.1f, 0.2f, 0.3f));     // the scene's wins
  EXPECT_EQ(s.defaultDepth, 4);

  g.j["scenes"][0]["extras"]["specula"]["depth"] = 2.5;
  EXPECT_CONTAINS(errorOf(g.write()),
                  "scenes[0].extras.specula.depth: expected an integer in [0, 32]");
  g.j["scenes"][0]["extras"]["specula"]["depth"] = 3;
  g.j["asset"]["extras"]["specula"]["background"] = "black";
  EXPECT_CONTAINS(errorOf(g.write()), "asset.extras.specula.background: expected [r, g, b]");
}

}  // namespace
}  // namespace specula
