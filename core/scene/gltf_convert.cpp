// tinygltf::Model -> specula::Scene (see gltf_convert.h).
//
// Sections: helpers · extras · images · materials · meshes · nodes, cameras, lights ·
// animations · convertModel().
#include "core/scene/gltf_convert.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "core/base/limits.h"
#include "core/scene/gltf_images.h"

namespace specula::gltf {
namespace {

// ---------------------------------------------------------------------------------------------
// Helpers

float f(double v) { return static_cast<float>(v); }

bool finiteNumber(const tinygltf::Value& v) {
  return v.IsNumber() && std::isfinite(v.GetNumberAsDouble());
}

// A colour component: 0 to kMaxRadiance. Larger ones are refused rather than clamped: a
// background or ambient radiance beyond it can only be stored as Inf, and clamping would
// change the image without saying so.
bool colorComponent(const tinygltf::Value& c) {
  return finiteNumber(c) && c.GetNumberAsDouble() >= 0.0 && c.GetNumberAsDouble() <= kMaxRadiance;
}

// What colorComponent takes, for errors.
const std::string kColorText =
    "3 numbers from 0 to " + std::to_string(static_cast<int>(kMaxRadiance));

// [r, g, b] with three colorComponent()s.
bool readColor(const tinygltf::Value& v, glm::vec3& out) {
  if (!v.IsArray() || v.ArrayLen() != 3) return false;
  for (int i = 0; i < 3; ++i) {
    const tinygltf::Value& c = v.Get(i);
    if (!colorComponent(c)) return false;
    out[i] = f(c.GetNumberAsDouble());
  }
  return true;
}

// [x, y, z] with 3 finite numbers.
bool readPoint(const tinygltf::Value& v, glm::vec3& out) {
  if (!v.IsArray() || v.ArrayLen() != 3) return false;
  for (int i = 0; i < 3; ++i) {
    const tinygltf::Value& c = v.Get(i);
    if (!finiteNumber(c)) return false;
    out[i] = f(c.GetNumberAsDouble());
  }
  return std::isfinite(out.x) && std::isfinite(out.y) && std::isfinite(out.z);
}

// extras.specula.proxyBox = {"min": [x, y, z], "max": [x, y, z]}, min < max on every axis.
Status readProxyBox(const tinygltf::Value& v, const std::string& name, Aabb& out) {
  if (!v.IsObject()) return makeError(name + ": expected {\"min\": [x, y, z], \"max\": [x, y, z]}");
  for (const std::string& key : v.Keys()) {
    if (key != "min" && key != "max")
      return makeError(name + ": unknown key " + quote(key) + " (expected 'min' and 'max')");
  }
  for (const char* key : {"min", "max"}) {
    glm::vec3& p = std::string(key) == "min" ? out.min : out.max;
    if (!v.Has(key)) return makeError(name + ": missing " + quote(key));
    if (!readPoint(v.Get(key), p))
      return makeError(name + "." + key + ": expected [x, y, z] with 3 finite numbers");
  }
  for (int i = 0; i < 3; ++i) {
    if (!(out.min[i] < out.max[i])) {
      std::ostringstream what;
      what << name << ": min must be less than max on every axis (" << "xyz"[i] << ": "
           << out.min[i] << " >= " << out.max[i] << ")";
      return makeError(what.str());
    }
  }
  return Ok{};
}

// The parts of a glTF scene that Specula draws: the roots and everything below them.
std::vector<bool> reachableNodes(const tinygltf::Model& model, const std::vector<int>& roots) {
  std::vector<bool> seen(model.nodes.size(), false);
  std::vector<int> stack(roots.begin(), roots.end());
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    if (seen[static_cast<std::size_t>(n)]) continue;
    seen[static_cast<std::size_t>(n)] = true;
    for (int c : model.nodes[static_cast<std::size_t>(n)].children) stack.push_back(c);
  }
  return seen;
}

// The node that places camera/light `index`: the first reachable user, else the first user.
int placingNode(const std::vector<int>& users, const std::vector<bool>& reachable) {
  for (int n : users)
    if (reachable[static_cast<std::size_t>(n)]) return n;
  return users.empty() ? -1 : users.front();
}

// ---------------------------------------------------------------------------------------------
// Extras

struct SceneSettings {
  std::optional<glm::vec3> background;
  std::optional<glm::vec3> ambient;
  std::optional<int> depth;
};

constexpr int kMaxDepthSetting = 32;

Status parseSceneSettings(const tinygltf::Value& extras, const std::string& where,
                          SceneSettings& out, const Diagnostics& diag) {
  if (!extras.IsObject() || !extras.Has("specula")) return Ok{};
  const tinygltf::Value& spec = extras.Get("specula");
  const std::string base = where + ".specula";
  if (!spec.IsObject()) return makeError(base + ": expected an object");
  for (const std::string& key : spec.Keys()) {
    const tinygltf::Value& v = spec.Get(key);
    const std::string name = base + "." + key;
    if (key == "background") {
      glm::vec3 c(0.0f);
      if (!readColor(v, c)) return makeError(name + ": expected [r, g, b] with " + kColorText);
      out.background = c;
    } else if (key == "ambient") {
      glm::vec3 c(0.0f);
      if (colorComponent(v)) {
        out.ambient = glm::vec3(f(v.GetNumberAsDouble()));
      } else if (readColor(v, c)) {
        out.ambient = c;
      } else {
        return makeError(name + ": expected a number from 0 to " +
                         std::to_string(static_cast<int>(kMaxRadiance)) + " or [r, g, b] with " +
                         kColorText);
      }
    } else if (key == "depth") {
      const double d = v.IsNumber() ? v.GetNumberAsDouble() : -1.0;
      if (!v.IsNumber() || d != std::floor(d) || d < 0.0 || d > kMaxDepthSetting) {
        return makeError(name + ": expected an integer in [0, " + std::to_string(kMaxDepthSetting) +
                         "]");
      }
      out.depth = static_cast<int>(d);
    } else if (key == "checks") {
      // Documentation for people (assets/scenes/README.md): what a stiff scene checks.
      if (!v.IsString()) return makeError(name + ": expected a string");
    } else {
      diag.warn(base, "ignoring unknown key " + quote(key));
    }
  }
  return Ok{};
}

// ---------------------------------------------------------------------------------------------
// Images

// Which glTF images the renderers sample: base colour and emissive textures' sources.
std::vector<bool> usedImages(const tinygltf::Model& model) {
  std::vector<bool> used(model.images.size(), false);
  auto mark = [&](int texture) {
    if (texture < 0) return;
    const int source = model.textures[static_cast<std::size_t>(texture)].source;
    if (source >= 0) used[static_cast<std::size_t>(source)] = true;
  };
  for (const tinygltf::Material& m : model.materials) {
    mark(m.pbrMetallicRoughness.baseColorTexture.index);
    mark(m.emissiveTexture.index);
  }
  return used;
}

// Every image is decoded (corrupt data is an error even where unused); only the used ones
// are kept. Returns, per glTF image, its index in Scene::images or -1.
Result<std::vector<int>> convertImages(const tinygltf::Model& model, const Preflight& plan,
                                       SceneFiles& files, const LoadOptions& options,
                                       const Diagnostics& diag, Scene& scene) {
  const std::vector<bool> used = usedImages(model);
  const ImageLimits limits{options.maxImageDimension, options.maxImagePixels};
  std::vector<int> map(model.images.size(), -1);
  for (std::size_t i = 0; i < model.images.size(); ++i) {
    const ImagePlan& p = plan.images[i];
    const std::string name = elem("images", i);
    const std::uint8_t* bytes = nullptr;
    std::size_t size = 0;
    if (p.missing) {
      diag.warn(name, "its bufferView lies in a buffer that has no uri and so no data; ignored");
      continue;
    }
    if (p.file) {
      bytes = p.file->data();
      size = p.file->size();
    } else if (p.bufferView >= 0) {
      // Taken from the validated bufferView ourselves: tinygltf 2.7.0 forms this pointer
      // without any range check.
      const tinygltf::BufferView& v = model.bufferViews[static_cast<std::size_t>(p.bufferView)];
      const std::vector<unsigned char>& data =
          model.buffers[static_cast<std::size_t>(v.buffer)].data;
      if (v.byteOffset > data.size() || v.byteLength > data.size() - v.byteOffset) {
        return makeError(name + ": bufferView " + std::to_string(p.bufferView) +
                         " exceeds its buffer");
      }
      bytes = data.data() + v.byteOffset;
      size = v.byteLength;
    } else {
      bytes = p.data.data();
      size = p.data.size();
    }
    const std::string source = p.file ? " " + quote(p.label) : std::string();
    const ImageFormat format = sniffImageFormat(bytes, size);
    if (format != ImageFormat::Other && !p.mimeType.empty()) {
      const char* actual = format == ImageFormat::Png ? "image/png" : "image/jpeg";
      const bool jpegAlias = format == ImageFormat::Jpeg && p.mimeType == "image/jpg";
      if (p.mimeType != actual && !jpegAlias) {
        return makeError(name + ": declared " + quote(p.mimeType) + " but holds " +
                         (format == ImageFormat::Png ? "PNG" : "JPEG") + " data");
      }
    }
    if (format == ImageFormat::Other) {
      const std::string what = "holds no PNG or JPEG data" +
                               (p.mimeType.empty() ? std::string() : " (" + p.mimeType + ")");
      if (used[i]) return makeError(name + ": " + what);
      diag.warn(name, what + "; unused by any base colour or emissive texture, ignored");
      continue;
    }
    auto image = decodeImage(bytes, size, limits);
    if (!image) return makeError(name + ": cannot decode" + source + ": " + image.error().message);
    if (!used[i]) continue;
    if (auto c = files.charge(image->rgba.size()); !c)
      return makeError(name + ": " + c.error().message);
    image->name = p.label;
    map[i] = static_cast<int>(scene.images.size());
    scene.images.push_back(std::move(image.value()));
  }
  return map;
}

// ---------------------------------------------------------------------------------------------
// Materials

Wrap toWrap(int mode) {
  switch (mode) {
    case 33071: return Wrap::ClampToEdge;
    case 33648: return Wrap::MirroredRepeat;
    default: return Wrap::Repeat;
  }
}

// Validated already (gltf_validate.cpp): -1 (undefined) or a glTF filter enum.
void setFilters(const tinygltf::Sampler& s, TextureRef& ref) {
  if (s.magFilter == 9728) ref.magFilter = TextureFilter::Nearest;
  switch (s.minFilter) {
    case 9728: ref.minFilter = TextureFilter::Nearest; break;  // NEAREST
    case 9984: ref.minFilter = TextureFilter::Nearest; ref.mipmap = MipmapFilter::Nearest; break;
    case 9985: ref.mipmap = MipmapFilter::Nearest; break;        // LINEAR_MIPMAP_NEAREST
    case 9986: ref.minFilter = TextureFilter::Nearest; ref.mipmap = MipmapFilter::Linear; break;
    case 9987: ref.mipmap = MipmapFilter::Linear; break;         // LINEAR_MIPMAP_LINEAR
    default: break;                                            // LINEAR or undefined
  }
}

TextureRef convertTexture(const tinygltf::Model& model, const tinygltf::TextureInfo& info,
                          const std::vector<int>& imageMap, const std::string& where,
                          const Diagnostics& diag) {
  TextureRef ref;
  if (info.index < 0) return ref;
  const tinygltf::Texture& t = model.textures[static_cast<std::size_t>(info.index)];
  if (t.source < 0 || imageMap[static_cast<std::size_t>(t.source)] < 0) {
    diag.warn(where, "texture " + std::to_string(info.index) +
                         " has no decodable PNG or JPEG source; drawn without it");
    return ref;
  }
  ref.texCoord = info.texCoord;
  if (const auto it = info.extensions.find("KHR_texture_transform"); it != info.extensions.end()) {
    const tinygltf::Value& x = it->second;  // validated: numbers are finite
    TextureTransform& tt = ref.transform;
    if (x.Has("offset")) {
      tt.offset = {f(x.Get("offset").Get(0).GetNumberAsDouble()),
                   f(x.Get("offset").Get(1).GetNumberAsDouble())};
    }
    if (x.Has("scale")) {
      tt.scale = {f(x.Get("scale").Get(0).GetNumberAsDouble()),
                  f(x.Get("scale").Get(1).GetNumberAsDouble())};
    }
    if (x.Has("rotation")) tt.rotation = f(x.Get("rotation").GetNumberAsDouble());
    if (x.Has("texCoord")) tt.texCoord = x.Get("texCoord").GetNumberAsInt();
  }
  const int set = ref.transform.texCoord >= 0 ? ref.transform.texCoord : ref.texCoord;
  if (set > 1) {
    diag.warn(where, "uses TEXCOORD_" + std::to_string(set) +
                         "; only TEXCOORD_0 and TEXCOORD_1 are read, drawn without the texture");
    return TextureRef{};
  }
  ref.image = imageMap[static_cast<std::size_t>(t.source)];
  if (t.sampler >= 0) {
    const tinygltf::Sampler& s = model.samplers[static_cast<std::size_t>(t.sampler)];
    ref.wrapS = toWrap(s.wrapS);
    ref.wrapT = toWrap(s.wrapT);
    setFilters(s, ref);
  }
  return ref;
}

Result<Material> convertMaterial(const tinygltf::Model& model, std::size_t index,
                                 const std::vector<int>& imageMap, const Diagnostics& diag) {
  const tinygltf::Material& m = model.materials[index];
  const std::string name = elem("materials", index);
  Material out;
  out.name = m.name.empty() ? name : m.name;
  const auto& pbr = m.pbrMetallicRoughness;
  for (int c = 0; c < 4; ++c) {
    out.baseColorFactor[c] =
        std::clamp(f(pbr.baseColorFactor[static_cast<std::size_t>(c)]), 0.0f, 1.0f);
  }
  for (int c = 0; c < 3; ++c) {
    out.emissiveFactor[c] = std::max(f(m.emissiveFactor[static_cast<std::size_t>(c)]), 0.0f);
  }
  out.metallic = std::clamp(f(pbr.metallicFactor), 0.0f, 1.0f);
  out.roughness = std::clamp(f(pbr.roughnessFactor), 0.0f, 1.0f);
  out.doubleSided = m.doubleSided;
  out.baseColorTexture = convertTexture(model, pbr.baseColorTexture, imageMap,
                                        name + ".pbrMetallicRoughness.baseColorTexture", diag);
  out.emissiveTexture =
      convertTexture(model, m.emissiveTexture, imageMap, name + ".emissiveTexture", diag);
  out.unlit = m.extensions.count("KHR_materials_unlit") != 0;
  if (const auto it = m.extensions.find("KHR_materials_emissive_strength");
      it != m.extensions.end() && it->second.Has("emissiveStrength")) {
    out.emissiveStrength = f(it->second.Get("emissiveStrength").GetNumberAsDouble());
  }
  if (auto s = parseReflectorOverride(m.extras, name + ".extras", out.override_, diag); !s)
    return s.error();
  if (out.override_.proxyBox) {  // world units: only a node places it
    diag.warn(name + ".extras.specula.proxyBox", "is read from node extras only; ignored");
    out.override_.proxyBox.reset();
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Meshes

std::vector<glm::vec3> toVec3(const std::vector<float>& v) {
  std::vector<glm::vec3> out(v.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
  return out;
}

std::vector<glm::vec2> toVec2(const std::vector<float>& v) {
  std::vector<glm::vec2> out(v.size() / 2);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {v[2 * i], v[2 * i + 1]};
  return out;
}

// Area-weighted vertex normals: each triangle adds its unnormalised cross product, whose
// length is twice its area, to its three corners.
std::vector<glm::vec3> computeNormals(const std::vector<glm::vec3>& p,
                                      const std::vector<std::uint32_t>& indices) {
  std::vector<glm::vec3> n(p.size(), glm::vec3(0.0f));
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const std::uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
    const glm::vec3 w = glm::cross(p[b] - p[a], p[c] - p[a]);
    n[a] += w;
    n[b] += w;
    n[c] += w;
  }
  for (glm::vec3& v : n) {
    const float len = glm::length(v);
    v = len > 0.0f && std::isfinite(len) ? v / len : glm::vec3(0.0f, 0.0f, 1.0f);
  }
  return n;
}

// Triangle list from TRIANGLES, TRIANGLE_STRIP or TRIANGLE_FAN vertex order.
std::vector<std::uint32_t> triangulate(const std::vector<std::uint32_t>& v, int mode,
                                       const std::string& where, const Diagnostics& diag) {
  std::vector<std::uint32_t> out;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    out.assign(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 3 * 3));
    if (v.size() % 3 != 0) {
      diag.warn(where, "ignoring " + std::to_string(v.size() % 3) + " trailing indices");
    }
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    for (std::size_t i = 0; i + 2 < v.size(); ++i) {
      // Every other strip triangle is flipped so all keep the first one's winding.
      const std::size_t odd = i % 2;
      out.insert(out.end(), {v[i], v[i + 1 + odd], v[i + 2 - odd]});
    }
  } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
    for (std::size_t i = 1; i + 1 < v.size(); ++i) out.insert(out.end(), {v[i], v[i + 1], v[0]});
  }
  return out;
}

// One Mesh per triangle primitive; skipped primitives (points, lines, no POSITION) give none.
// Bytes the converted primitive will take, charged before anything is read: quantized
// attributes grow up to 12 times when expanded to floats.
std::uint64_t meshBytes(const tinygltf::Model& model, const tinygltf::Primitive& prim,
                        int indexAccessor, std::size_t vertices) {
  std::uint64_t perVertex = 12 + 12;  // positions, normals (given or computed)
  if (prim.attributes.count("TEXCOORD_0")) perVertex += 8;
  if (prim.attributes.count("TEXCOORD_1")) perVertex += 8;
  if (prim.attributes.count("COLOR_0")) perVertex += 16;
  const std::uint64_t order = indexAccessor >= 0
                                  ? model.accessors[static_cast<std::size_t>(indexAccessor)].count
                                  : vertices;
  // A strip or fan of n vertices gives 3 (n - 2) indices; a list keeps n. Plus the read copy.
  const std::uint64_t indexBytes = 4 * order * (prim.mode == TINYGLTF_MODE_TRIANGLES ? 2 : 4);
  return perVertex * vertices + indexBytes;
}

Result<std::vector<int>> convertMesh(const tinygltf::Model& model, std::size_t index,
                                     const Preflight& plan, const AccessorReader& reader,
                                     SceneFiles& files, const Diagnostics& diag, Scene& scene) {
  const tinygltf::Mesh& mesh = model.meshes[index];
  std::vector<int> out;
  for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
    const tinygltf::Primitive& prim = mesh.primitives[p];
    const std::string name = elem("meshes", index) + "." + elem("primitives", p);
    if (prim.mode < TINYGLTF_MODE_TRIANGLES) {
      static const char* const kModes[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP"};
      diag.warn(name, std::string(kModes[prim.mode]) + " primitives are not drawn; skipped");
      continue;
    }
    const auto attribute = [&](const char* key) {
      const auto it = prim.attributes.find(key);
      return it == prim.attributes.end() ? -1 : it->second;
    };
    const int position = attribute("POSITION");
    if (position < 0) {
      diag.warn(name, "has no POSITION attribute; skipped");
      continue;
    }
    const int indexAccessor = plan.primitiveIndices(index, p, prim.indices);
    // A uri-less buffer declares that its data is not here (the spec allows it); such a
    // primitive has nothing to draw.
    bool missing = indexAccessor >= 0 && reader.readsMissingData(indexAccessor);
    for (const char* key : {"POSITION", "NORMAL", "TEXCOORD_0", "TEXCOORD_1", "COLOR_0"}) {
      const int a = attribute(key);
      missing = missing || (a >= 0 && reader.readsMissingData(a));
    }
    if (missing) {
      diag.warn(name, "reads a buffer that has no uri and so no data; skipped");
      continue;
    }
    const std::size_t count = model.accessors[static_cast<std::size_t>(position)].count;
    if (auto c = files.charge(meshBytes(model, prim, indexAccessor, count)); !c) {
      return makeError(name + ": " + c.error().message);
    }
    Mesh m;
    m.name =
        mesh.name.empty()
            ? name
            : (mesh.primitives.size() > 1 ? mesh.name + "[" + std::to_string(p) + "]" : mesh.name);
    m.material = prim.material;

    auto positions = reader.readFloats(position);
    if (!positions) return makeError(name + ".attributes.POSITION: " + positions.error().message);
    m.positions = toVec3(*positions);
    const std::size_t vertices = m.positions.size();

    std::vector<std::uint32_t> order;
    if (indexAccessor >= 0) {
      auto indices = reader.readIndices(indexAccessor);
      if (!indices) return makeError(name + ".indices: " + indices.error().message);
      order = std::move(indices.value());
      for (std::size_t k = 0; k < order.size(); ++k) {
        if (order[k] >= vertices) {
          return makeError(name + ".indices: index " + std::to_string(order[k]) + " (entry " +
                           std::to_string(k) + ") is not below the vertex count " +
                           std::to_string(vertices));
        }
      }
    } else {
      order.resize(vertices);
      std::iota(order.begin(), order.end(), 0u);
    }
    m.indices = triangulate(order, prim.mode, name, diag);

    if (const int normal = attribute("NORMAL"); normal >= 0) {
      auto normals = reader.readFloats(normal);
      if (!normals) return makeError(name + ".attributes.NORMAL: " + normals.error().message);
      m.normals = toVec3(*normals);
      std::vector<glm::vec3> computed;
      for (std::size_t v = 0; v < m.normals.size(); ++v) {
        const float len = glm::length(m.normals[v]);
        if (len > 1e-20f) {
          m.normals[v] /= len;
        } else {
          // A zero normal cannot be normalised; use the surface's own there.
          if (computed.empty()) computed = computeNormals(m.positions, m.indices);
          m.normals[v] = computed[v];
        }
      }
    } else {
      m.normals = computeNormals(m.positions, m.indices);
    }
    for (int set = 0; set < 2; ++set) {
      const std::string key = "TEXCOORD_" + std::to_string(set);
      const int uv = attribute(key.c_str());
      if (uv < 0) continue;
      auto values = reader.readFloats(uv);
      if (!values) return makeError(name + ".attributes." + key + ": " + values.error().message);
      (set == 0 ? m.uv0 : m.uv1) = toVec2(*values);
    }
    if (const int color = attribute("COLOR_0"); color >= 0) {
      auto values = reader.readFloats(color);
      if (!values) return makeError(name + ".attributes.COLOR_0: " + values.error().message);
      const bool rgba = model.accessors[static_cast<std::size_t>(color)].type == TINYGLTF_TYPE_VEC4;
      const std::size_t comps = rgba ? 4 : 3;
      m.colors.resize(values->size() / comps);
      for (std::size_t v = 0; v < m.colors.size(); ++v) {
        const float* c = values->data() + v * comps;
        m.colors[v] = glm::vec4(c[0], c[1], c[2], rgba ? c[3] : 1.0f);
      }
    }
    m.boundsMin = m.boundsMax = vertices > 0 ? m.positions[0] : glm::vec3(0.0f);
    for (const glm::vec3& q : m.positions) {
      m.boundsMin = glm::min(m.boundsMin, q);
      m.boundsMax = glm::max(m.boundsMax, q);
    }
    out.push_back(static_cast<int>(scene.meshes.size()));
    scene.meshes.push_back(std::move(m));
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Nodes, cameras, lights

Camera convertCamera(const tinygltf::Camera& c, const std::string& name, const Diagnostics& diag) {
  Camera out;
  out.name = c.name.empty() ? name : c.name;
  if (c.type == "perspective") {
    out.perspective = true;
    constexpr double kMaxFov = 3.1;  // tan(yfov / 2) must stay finite and positive
    double yfov = c.perspective.yfov;
    if (yfov > kMaxFov) {
      diag.warn(name, "yfov " + std::to_string(yfov) + " is not below pi; clamped to 3.1");
      yfov = kMaxFov;
    }
    out.yfov = f(yfov);
    out.aspectRatio = f(c.perspective.aspectRatio);
    out.znear = f(c.perspective.znear);
    out.zfar = f(c.perspective.zfar);
  } else {
    out.perspective = false;
    out.xmag = f(c.orthographic.xmag);
    out.ymag = f(c.orthographic.ymag);
    out.znear = f(c.orthographic.znear);
    out.zfar = f(c.orthographic.zfar);
  }
  return out;
}

Result<Node> convertNode(const tinygltf::Model& model, std::size_t index,
                         const std::vector<int>& parent,
                         const std::vector<std::vector<int>>& meshMap, const Diagnostics& diag) {
  const tinygltf::Node& n = model.nodes[index];
  Node out;
  out.name = n.name.empty() ? elem("nodes", index) : n.name;
  out.parent = parent[index];
  out.children = n.children;
  if (n.matrix.size() == 16) {
    out.hasMatrix = true;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        out.matrix[c][r] = f(n.matrix[static_cast<std::size_t>(4 * c + r)]);
  }
  if (n.translation.size() == 3) {
    out.translation = {f(n.translation[0]), f(n.translation[1]), f(n.translation[2])};
  }
  if (n.rotation.size() == 4) {
    // glTF stores x, y, z, w; validation refused zero length, so normalising is safe.
    out.rotation = glm::normalize(
        glm::quat(f(n.rotation[3]), f(n.rotation[0]), f(n.rotation[1]), f(n.rotation[2])));
  }
  if (n.scale.size() == 3) out.scale = {f(n.scale[0]), f(n.scale[1]), f(n.scale[2])};
  if (n.mesh >= 0) out.meshes = meshMap[static_cast<std::size_t>(n.mesh)];
  out.camera = n.camera;
  if (auto s =
          parseReflectorOverride(n.extras, elem("nodes", index) + ".extras", out.override_, diag);
      !s)
    return s.error();
  return out;
}

// ---------------------------------------------------------------------------------------------
// Animations

Result<std::vector<Animation>> convertAnimations(const tinygltf::Model& model,
                                                 const AccessorReader& reader,
                                                 const Diagnostics& diag) {
  std::vector<Animation> out;
  for (std::size_t ai = 0; ai < model.animations.size(); ++ai) {
    const tinygltf::Animation& anim = model.animations[ai];
    Animation a;
    a.name = anim.name.empty() ? elem("animations", ai) : anim.name;
    for (std::size_t ci = 0; ci < anim.channels.size(); ++ci) {
      const tinygltf::AnimationChannel& c = anim.channels[ci];
      const std::string where = elem("animations", ai) + "." + elem("channels", ci);
      AnimationChannel ch;
      if (c.target_path == "translation") {
        ch.path = AnimationPath::Translation;
      } else if (c.target_path == "rotation") {
        ch.path = AnimationPath::Rotation;
      } else if (c.target_path == "scale") {
        ch.path = AnimationPath::Scale;
      } else {
        diag.warn(where, "target path " + quote(c.target_path) + " is not animated; skipped");
        continue;
      }
      if (c.target_node < 0) {
        diag.warn(where, "has no target node; skipped");
        continue;
      }
      if (model.nodes[static_cast<std::size_t>(c.target_node)].matrix.size() == 16) {
        diag.warn(where, "targets node " + std::to_string(c.target_node) +
                             ", which has a matrix; skipped");
        continue;
      }
      const tinygltf::AnimationSampler& s = anim.samplers[static_cast<std::size_t>(c.sampler)];
      if (reader.readsMissingData(s.input) || reader.readsMissingData(s.output) ||
          reader.isAllZeros(s.input) || reader.isAllZeros(s.output)) {
        diag.warn(where, "its sampler's key times or values have no data; skipped");
        continue;
      }
      ch.node = c.target_node;
      ch.interpolation = s.interpolation == "STEP"          ? Interpolation::Step
                         : s.interpolation == "CUBICSPLINE" ? Interpolation::CubicSpline
                                                            : Interpolation::Linear;
      auto times = reader.readFloats(s.input);
      if (!times) return makeError(where + ": " + times.error().message);
      auto values = reader.readFloats(s.output);
      if (!values) return makeError(where + ": " + values.error().message);
      ch.times = std::move(times.value());
      const std::size_t comps = ch.path == AnimationPath::Rotation ? 4 : 3;
      ch.values.resize(values->size() / comps);
      for (std::size_t k = 0; k < ch.values.size(); ++k) {
        const float* v = values->data() + k * comps;
        ch.values[k] = glm::vec4(v[0], v[1], v[2], comps == 4 ? v[3] : 0.0f);
      }
      if (ch.path == AnimationPath::Rotation) {
        // Scene::setTime normalises each sampled quaternion; a zero key would give NaN.
        const bool cubic = ch.interpolation == Interpolation::CubicSpline;
        for (std::size_t k = cubic ? 1 : 0; k < ch.values.size(); k += cubic ? 3 : 1) {
          if (!(glm::dot(ch.values[k], ch.values[k]) > 1e-12f)) {
            return makeError(where + ": rotation key " + std::to_string(cubic ? k / 3 : k) +
                             " is a zero quaternion");
          }
        }
      }
      if (!ch.times.empty()) a.duration = std::max(a.duration, ch.times.back());
      a.channels.push_back(std::move(ch));
    }
    if (!a.channels.empty()) out.push_back(std::move(a));
  }
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Extras (public)

Status parseReflectorOverride(const tinygltf::Value& extras, const std::string& where,
                              ReflectorOverride& out, const Diagnostics& diag) {
  if (!extras.IsObject() || !extras.Has("specula")) return Ok{};
  const tinygltf::Value& spec = extras.Get("specula");
  const std::string base = where + ".specula";
  if (!spec.IsObject()) return makeError(base + ": expected an object");
  for (const std::string& key : spec.Keys()) {
    const tinygltf::Value& v = spec.Get(key);
    const std::string name = base + "." + key;
    if (key == "reflector") {
      const std::string s = v.IsString() ? v.Get<std::string>() : std::string();
      if (s == "planar") {
        out.reflector = ReflectorClass::Planar;
      } else if (s == "curved") {
        out.reflector = ReflectorClass::Curved;
      } else if (s == "none") {
        out.reflector = ReflectorClass::None;
      } else {
        return makeError(name + ": expected \"planar\", \"curved\" or \"none\"");
      }
    } else if (key == "reflectivity" || key == "roughness") {
      const double d = v.IsNumber() ? v.GetNumberAsDouble() : -1.0;
      if (!v.IsNumber() || !(d >= 0.0 && d <= 1.0)) {
        return makeError(name + ": expected a number in [0,1]");
      }
      (key == "reflectivity" ? out.reflectivity : out.roughness) = f(d);
    } else if (key == "tint") {
      glm::vec3 c(0.0f);
      if (!readColor(v, c)) return makeError(name + ": expected [r, g, b] with " + kColorText);
      out.tint = c;
    } else if (key == "proxyBox") {
      Aabb box;
      if (Status st = readProxyBox(v, name, box); !st) return st;
      out.proxyBox = box;
    } else {
      diag.warn(base, "ignoring unknown key " + quote(key));
    }
  }
  return Ok{};
}

// ---------------------------------------------------------------------------------------------
// convertModel()

Result<Scene> convertModel(const tinygltf::Model& model, const ValidatedModel& validated,
                           const Preflight& plan, const AccessorReader& reader, SceneFiles& files,
                           const LoadOptions& options, const Diagnostics& diag) {
  Scene scene;

  // Roots: the default scene, else the first, else every parentless node.
  std::vector<int> roots;
  int displayed = model.defaultScene >= 0 ? model.defaultScene : (model.scenes.empty() ? -1 : 0);
  if (displayed >= 0) {
    roots = model.scenes[static_cast<std::size_t>(displayed)].nodes;
  } else {
    for (std::size_t n = 0; n < model.nodes.size(); ++n)
      if (validated.parent[n] == -1) roots.push_back(static_cast<int>(n));
  }
  {
    std::vector<bool> seen(model.nodes.size(), false);
    std::vector<int> unique;
    for (int r : roots) {
      if (!seen[static_cast<std::size_t>(r)]) unique.push_back(r);
      seen[static_cast<std::size_t>(r)] = true;
    }
    scene.roots = std::move(unique);
  }
  const std::vector<bool> reachable = reachableNodes(model, scene.roots);

  auto imageMap = convertImages(model, plan, files, options, diag, scene);
  if (!imageMap) return imageMap.error();

  for (std::size_t i = 0; i < model.materials.size(); ++i) {
    auto m = convertMaterial(model, i, *imageMap, diag);
    if (!m) return m.error();
    scene.materials.push_back(std::move(m.value()));
  }

  std::vector<std::vector<int>> meshMap(model.meshes.size());
  for (std::size_t i = 0; i < model.meshes.size(); ++i) {
    auto m = convertMesh(model, i, plan, reader, files, diag, scene);
    if (!m) return m.error();
    meshMap[i] = std::move(m.value());
  }

  std::vector<std::vector<int>> cameraUsers(model.cameras.size());
  std::vector<std::vector<int>> lightUsers(model.lights.size());
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    auto node = convertNode(model, i, validated.parent, meshMap, diag);
    if (!node) return node.error();
    if (node->camera >= 0)
      cameraUsers[static_cast<std::size_t>(node->camera)].push_back(static_cast<int>(i));
    auto light = nodeLightIndex(model.nodes[i]);
    if (light && *light >= 0)
      lightUsers[static_cast<std::size_t>(*light)].push_back(static_cast<int>(i));
    scene.nodes.push_back(std::move(node.value()));
  }

  for (std::size_t i = 0; i < model.cameras.size(); ++i) {
    Camera c = convertCamera(model.cameras[i], elem("cameras", i), diag);
    c.node = placingNode(cameraUsers[i], reachable);
    scene.cameras.push_back(std::move(c));
  }

  // Only lights that some node places: an unplaced Light (node -1) would read as the
  // synthesized default light.
  for (std::size_t i = 0; i < model.lights.size(); ++i) {
    const tinygltf::Light& l = model.lights[i];
    const std::string name = "KHR_lights_punctual." + elem("lights", i);
    if (lightUsers[i].empty()) continue;
    Light out;
    if (l.type == "directional") {
      out.type = LightType::Directional;
    } else if (l.type == "point") {
      out.type = LightType::Point;
    } else if (l.type == "spot") {
      out.type = LightType::Spot;
      out.innerConeAngle = f(l.spot.innerConeAngle);
      out.outerConeAngle = f(l.spot.outerConeAngle);
    } else {
      diag.warn(name, "type " + quote(l.type) + " is not directional, point or spot; ignored");
      continue;
    }
    out.name = l.name.empty() ? name : l.name;
    if (l.color.size() == 3) out.color = {f(l.color[0]), f(l.color[1]), f(l.color[2])};
    out.intensity = f(l.intensity);
    out.range = f(l.range);
    out.node = placingNode(lightUsers[i], reachable);
    const int index = static_cast<int>(scene.lights.size());
    for (int n : lightUsers[i]) scene.nodes[static_cast<std::size_t>(n)].light = index;
    scene.lights.push_back(std::move(out));
  }

  auto animations = convertAnimations(model, reader, diag);
  if (!animations) return animations.error();
  scene.animations = std::move(animations.value());

  // Scene settings: asset.extras.specula, then the displayed scene's, which wins.
  SceneSettings settings;
  if (auto s = parseSceneSettings(model.asset.extras, "asset.extras", settings, diag); !s)
    return s.error();
  if (displayed >= 0) {
    if (auto s = parseSceneSettings(model.scenes[static_cast<std::size_t>(displayed)].extras,
                                    elem("scenes", displayed) + ".extras", settings, diag);
        !s)
      return s.error();
  }
  scene.background = settings.background.value_or(glm::vec3(0.0f));
  scene.ambient = settings.ambient.value_or(glm::vec3(0.1f));
  scene.defaultDepth = settings.depth.value_or(-1);
  return scene;
}

}  // namespace specula::gltf
