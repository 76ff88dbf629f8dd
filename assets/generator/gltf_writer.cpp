// Serialisation of GltfDocument. Determinism: ordered_json with a fixed key order, every float
// written as the shortest decimal that reads back as the same float, one buffer laid out in a
// fixed order, PNGs from textures.cpp.
#include "assets/generator/gltf_writer.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <utility>

#include <nlohmann/json.hpp>

#include "assets/generator/det_math.h"
#include "core/base/check.h"

namespace specula::scenegen {

namespace {

using Json = nlohmann::ordered_json;

// The double whose shortest decimal form equals the float's shortest decimal form, so the JSON
// reads "0.3" instead of "0.30000001192092896" and parsing it as float gives `f` back.
double num(float f) {
  if (f == 0.0f) return 0.0;  // no "-0.0" in the files
  char text[32];
  const auto result = std::to_chars(text, text + sizeof(text) - 1, f);
  *result.ptr = '\0';
  return std::strtod(text, nullptr);
}

Json vec(const glm::vec3& v) { return Json::array({num(v.x), num(v.y), num(v.z)}); }
Json vec(const glm::vec4& v) { return Json::array({num(v.x), num(v.y), num(v.z), num(v.w)}); }

const char* reflectorName(Intended c) {
  switch (c) {
    case Intended::Planar: return "planar";
    case Intended::Curved: return "curved";
    case Intended::None: return "none";
  }
  return "none";
}

constexpr int kFloat = 5126;
constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;

// Accumulates the binary buffer and its bufferViews and accessors.
class BufferBuilder {
 public:
  int addFloats(const float* data, std::size_t count, int components, const char* type, bool minMax,
                bool vertexAttribute) {
    const std::size_t elements = count / static_cast<std::size_t>(components);
    const int view = addView(data, count * sizeof(float), vertexAttribute ? kArrayBuffer : 0);
    Json accessor = {{"bufferView", view}, {"componentType", kFloat},
                     {"count", elements}, {"type", type}};
    if (minMax) {
      Json lo = Json::array();
      Json hi = Json::array();
      for (int c = 0; c < components; ++c) {
        float mn = std::numeric_limits<float>::max();
        float mx = -std::numeric_limits<float>::max();
        for (std::size_t e = 0; e < elements; ++e) {
          const float v = data[e * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)];
          mn = std::min(mn, v);
          mx = std::max(mx, v);
        }
        lo.push_back(num(mn));
        hi.push_back(num(mx));
      }
      accessor["min"] = lo;
      accessor["max"] = hi;
    }
    accessors.push_back(std::move(accessor));
    return static_cast<int>(accessors.size() - 1);
  }

  int addIndices(const std::vector<std::uint32_t>& indices, bool wide) {
    int view = 0;
    if (wide) {
      view = addView(indices.data(), indices.size() * sizeof(std::uint32_t), kElementArrayBuffer);
    } else {
      std::vector<std::uint16_t> narrow(indices.begin(), indices.end());
      view = addView(narrow.data(), narrow.size() * sizeof(std::uint16_t), kElementArrayBuffer);
    }
    accessors.push_back({{"bufferView", view},
                         {"componentType", wide ? kUnsignedInt : kUnsignedShort},
                         {"count", indices.size()},
                         {"type", "SCALAR"}});
    return static_cast<int>(accessors.size() - 1);
  }

  Json accessors = Json::array();
  Json views = Json::array();
  std::vector<std::uint8_t> bytes;

 private:
  int addView(const void* data, std::size_t size, int target) {
    while (bytes.size() % 4 != 0) bytes.push_back(0);  // every component type stays aligned
    const std::size_t offset = bytes.size();
    bytes.resize(offset + size);
    if (size > 0) std::memcpy(bytes.data() + offset, data, size);
    Json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}};
    if (target != 0) view["target"] = target;
    views.push_back(std::move(view));
    return static_cast<int>(views.size() - 1);
  }
};

}  // namespace

int GltfDocument::addTexture(const Texture& texture) {
  mImages.push_back(encodePng(texture));
  mImageNames.push_back(texture.name);
  return static_cast<int>(mImages.size() - 1);
}

int GltfDocument::addMaterial(const MaterialDesc& material) {
  mMaterials.push_back(material);
  return static_cast<int>(mMaterials.size() - 1);
}

int GltfDocument::addMesh(const std::string& name, std::vector<PrimitiveDesc> primitives) {
  mMeshes.push_back({name, std::move(primitives)});
  return static_cast<int>(mMeshes.size() - 1);
}

int GltfDocument::addCamera(const CameraDesc& camera) {
  mCameras.push_back(camera);
  return static_cast<int>(mCameras.size() - 1);
}

int GltfDocument::addLight(const LightDesc& light) {
  mLights.push_back(light);
  return static_cast<int>(mLights.size() - 1);
}

int GltfDocument::addNode(const NodeDesc& node) {
  mNodes.push_back(node);
  return static_cast<int>(mNodes.size() - 1);
}

void GltfDocument::addChannel(const ChannelDesc& channel) { mChannels.push_back(channel); }

std::vector<int> GltfDocument::roots() const {
  std::vector<bool> isChild(mNodes.size(), false);
  for (const NodeDesc& n : mNodes) {
    for (int c : n.children) isChild[static_cast<std::size_t>(c)] = true;
  }
  std::vector<int> out;
  for (std::size_t i = 0; i < mNodes.size(); ++i) {
    if (!isChild[i]) out.push_back(static_cast<int>(i));
  }
  return out;
}

Intended GltfDocument::classify(const PrimitiveDesc& primitive) const {
  if (primitive.material < 0) return Intended::None;  // glTF default material: metallic 1, rough 1
  const MaterialDesc& m = mMaterials[static_cast<std::size_t>(primitive.material)];
  if (m.reflector) return *m.reflector;
  const float reflectivity = m.reflectivity ? *m.reflectivity : (m.roughness <= 0.5f ? m.metallic : 0.0f);
  if (!(reflectivity > 0.0f)) return Intended::None;
  return primitive.mesh.flat ? Intended::Planar : Intended::Curved;
}

std::vector<DrawnPrimitive> GltfDocument::drawnPrimitives() const {
  std::vector<DrawnPrimitive> out;
  std::vector<int> stack = roots();
  std::reverse(stack.begin(), stack.end());
  while (!stack.empty()) {
    const NodeDesc& n = mNodes[static_cast<std::size_t>(stack.back())];
    stack.pop_back();
    for (auto c = n.children.rbegin(); c != n.children.rend(); ++c) stack.push_back(*c);
    if (n.mesh < 0) continue;
    for (const PrimitiveDesc& p : mMeshes[static_cast<std::size_t>(n.mesh)].primitives) {
      out.push_back({n.name, &p, classify(p)});
    }
  }
  return out;
}

SceneStats GltfDocument::stats() const {
  SceneStats s;
  s.depth = mSettings.depth;
  s.lights = static_cast<int>(mLights.size());
  s.animated = !mChannels.empty();
  for (const DrawnPrimitive& d : drawnPrimitives()) {
    ++s.objects;
    s.triangles += d.primitive->mesh.triangleCount();
    if (d.intended == Intended::Planar) ++s.planar;
    if (d.intended == Intended::Curved) ++s.curved;
  }
  return s;
}

std::string GltfDocument::serialize() const {
  BufferBuilder buffer;
  Json doc;
  doc["asset"] = {{"version", "2.0"}, {"generator", "specula_scenegen (assets/generator)"}};
  if (!mLights.empty()) doc["extensionsUsed"] = Json::array({"KHR_lights_punctual"});
  doc["scene"] = 0;

  Json scene = {{"name", mName}, {"nodes", roots()}};
  Json specula;
  if (mSettings.depth >= 0) specula["depth"] = mSettings.depth;
  specula["background"] = vec(mSettings.background);
  specula["ambient"] = vec(mSettings.ambient);
  if (!mSettings.checks.empty()) specula["checks"] = mSettings.checks;
  scene["extras"] = {{"specula", specula}};
  doc["scenes"] = Json::array({scene});

  Json nodes = Json::array();
  for (const NodeDesc& n : mNodes) {
    Json j;
    j["name"] = n.name;
    if (!n.children.empty()) j["children"] = n.children;
    if (n.translation != glm::vec3(0.0f)) j["translation"] = vec(n.translation);
    if (n.rotation != glm::quat(1.0f, 0.0f, 0.0f, 0.0f)) {
      j["rotation"] = vec(glm::vec4(n.rotation.x, n.rotation.y, n.rotation.z, n.rotation.w));
    }
    if (n.scale != glm::vec3(1.0f)) j["scale"] = vec(n.scale);
    if (n.mesh >= 0) j["mesh"] = n.mesh;
    if (n.camera >= 0) j["camera"] = n.camera;
    if (n.light >= 0) j["extensions"] = {{"KHR_lights_punctual", {{"light", n.light}}}};
    if (n.proxyBox) {
      j["extras"] = {{"specula", {{"proxyBox", {{"min", vec(n.proxyBox->first)},
                                                {"max", vec(n.proxyBox->second)}}}}}};
    }
    nodes.push_back(std::move(j));
  }
  doc["nodes"] = std::move(nodes);

  Json meshes = Json::array();
  for (const MeshEntry& m : mMeshes) {
    Json primitives = Json::array();
    for (const PrimitiveDesc& p : m.primitives) {
      const MeshData& d = p.mesh;
      SPECULA_CHECK_MSG(!d.indices.empty() && d.normals.size() == d.positions.size() &&
                            d.uvs.size() == d.positions.size(),
                        m.name.c_str());
      Json attributes;
      attributes["POSITION"] = buffer.addFloats(&d.positions[0].x, d.positions.size() * 3, 3, "VEC3", true, true);
      attributes["NORMAL"] = buffer.addFloats(&d.normals[0].x, d.normals.size() * 3, 3, "VEC3", false, true);
      attributes["TEXCOORD_0"] = buffer.addFloats(&d.uvs[0].x, d.uvs.size() * 2, 2, "VEC2", false, true);
      const bool wide = p.wideIndices || d.positions.size() > 65535;
      Json prim = {{"attributes", attributes}, {"indices", buffer.addIndices(d.indices, wide)}, {"mode", 4}};
      if (p.material >= 0) prim["material"] = p.material;
      primitives.push_back(std::move(prim));
    }
    meshes.push_back({{"name", m.name}, {"primitives", primitives}});
  }
  doc["meshes"] = std::move(meshes);

  Json materials = Json::array();
  for (const MaterialDesc& m : mMaterials) {
    Json pbr;
    pbr["baseColorFactor"] = vec(m.baseColor);
    if (m.texture >= 0) pbr["baseColorTexture"] = {{"index", m.texture}};
    pbr["metallicFactor"] = num(m.metallic);
    pbr["roughnessFactor"] = num(m.roughness);
    Json j = {{"name", m.name}, {"pbrMetallicRoughness", pbr}};
    if (m.emissive != glm::vec3(0.0f)) j["emissiveFactor"] = vec(m.emissive);
    if (m.doubleSided) j["doubleSided"] = true;
    Json over;
    if (m.reflector) over["reflector"] = reflectorName(*m.reflector);
    if (m.reflectivity) over["reflectivity"] = num(*m.reflectivity);
    if (m.glossRoughness) over["roughness"] = num(*m.glossRoughness);
    if (m.tint) over["tint"] = vec(*m.tint);
    if (!over.is_null()) j["extras"] = {{"specula", over}};
    materials.push_back(std::move(j));
  }
  doc["materials"] = std::move(materials);

  if (!mImages.empty()) {
    Json textures = Json::array();
    Json images = Json::array();
    for (std::size_t i = 0; i < mImages.size(); ++i) {
      textures.push_back({{"sampler", 0}, {"source", i}});
      images.push_back({{"name", mImageNames[i]}, {"uri", "data:image/png;base64," + base64(mImages[i])}});
    }
    doc["textures"] = std::move(textures);
    doc["images"] = std::move(images);
    // Linear magnification and minification without mipmaps, repeat: the look the golden
    // images were approved with. Trilinear minification (9987) softens the distant floors and
    // would need new golden images (core/SHADING.md "Texture filtering").
    doc["samplers"] = Json::array({{{"magFilter", 9729}, {"minFilter", 9729}, {"wrapS", 10497}, {"wrapT", 10497}}});
  }

  if (!mCameras.empty()) {
    Json cameras = Json::array();
    for (const CameraDesc& c : mCameras) {
      Json p = {{"yfov", num(c.yfov)}, {"znear", num(c.znear)}};
      if (c.zfar > 0.0f) p["zfar"] = num(c.zfar);
      if (c.aspectRatio > 0.0f) p["aspectRatio"] = num(c.aspectRatio);
      cameras.push_back({{"name", c.name}, {"type", "perspective"}, {"perspective", p}});
    }
    doc["cameras"] = std::move(cameras);
  }

  if (!mLights.empty()) {
    Json lights = Json::array();
    for (const LightDesc& l : mLights) {
      Json j = {{"name", l.name}};
      j["type"] = l.kind == LightKind::Point ? "point" : l.kind == LightKind::Spot ? "spot" : "directional";
      j["color"] = vec(l.color);
      j["intensity"] = num(l.intensity);
      if (l.range > 0.0f) j["range"] = num(l.range);
      if (l.kind == LightKind::Spot) {
        j["spot"] = {{"innerConeAngle", num(l.innerConeAngle)}, {"outerConeAngle", num(l.outerConeAngle)}};
      }
      lights.push_back(std::move(j));
    }
    doc["extensions"] = {{"KHR_lights_punctual", {{"lights", lights}}}};
  }

  if (!mChannels.empty()) {
    Json samplers = Json::array();
    Json channels = Json::array();
    for (const ChannelDesc& c : mChannels) {
      const int input = buffer.addFloats(c.times.data(), c.times.size(), 1, "SCALAR", true, false);
      std::vector<float> flat;
      const bool rotation = c.path == ChannelPath::Rotation;
      for (const glm::vec4& v : c.values) {
        flat.push_back(v.x);
        flat.push_back(v.y);
        flat.push_back(v.z);
        if (rotation) flat.push_back(v.w);
      }
      const int output = buffer.addFloats(flat.data(), flat.size(), rotation ? 4 : 3,
                                          rotation ? "VEC4" : "VEC3", false, false);
      samplers.push_back({{"input", input}, {"interpolation", "LINEAR"}, {"output", output}});
      channels.push_back({{"sampler", samplers.size() - 1},
                          {"target", {{"node", c.node}, {"path", rotation ? "rotation" : "translation"}}}});
    }
    doc["animations"] = Json::array({{{"name", mName + "_motion"}, {"channels", channels}, {"samplers", samplers}}});
  }

  // Images go into their own data: URIs above; the buffer holds geometry and animation keys.
  doc["accessors"] = std::move(buffer.accessors);
  doc["bufferViews"] = std::move(buffer.views);
  doc["buffers"] = Json::array({{{"byteLength", buffer.bytes.size()},
                                 {"uri", "data:application/octet-stream;base64," + base64(buffer.bytes)}}});
  return doc.dump(1) + "\n";
}

glm::quat lookRotation(const glm::vec3& eye, const glm::vec3& target) {
  const glm::vec3 forward = glm::normalize(target - eye);
  glm::vec3 up(0.0f, 1.0f, 0.0f);
  if (std::abs(glm::dot(forward, up)) > 0.9999f) up = glm::vec3(0.0f, 0.0f, -1.0f);
  const glm::vec3 right = glm::normalize(glm::cross(forward, up));
  const glm::vec3 trueUp = glm::cross(right, forward);
  glm::mat3 basis(right, trueUp, -forward);
  glm::quat q = glm::normalize(glm::quat_cast(basis));
  if (q.w < 0.0f) q = -q;  // one canonical sign, so the file does not depend on quat_cast's branch
  return q;
}

glm::quat yawRotation(float degrees) { return axisRotation(glm::vec3(0.0f, 1.0f, 0.0f), degrees); }

glm::quat axisRotation(const glm::vec3& axis, float degrees) {
  const double half = 0.5 * static_cast<double>(degrees) * kPiD / 180.0;
  const float s = static_cast<float>(detSin(half));
  const float c = static_cast<float>(detCos(half));
  const glm::vec3 a = glm::normalize(axis);
  return glm::quat(c, s * a.x, s * a.y, s * a.z);
}

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (std::uint32_t{bytes[i]} << 16) | (std::uint32_t{bytes[i + 1]} << 8) | bytes[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i < bytes.size()) {
    std::uint32_t v = std::uint32_t{bytes[i]} << 16;
    if (i + 1 < bytes.size()) v |= std::uint32_t{bytes[i + 1]} << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

}  // namespace specula::scenegen
