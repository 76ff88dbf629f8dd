// Validation of a loaded tinygltf::Model (see gltf_validate.h).
//
// Sections: helpers · buffers and buffer views · accessors · meshes · nodes and scenes ·
// cameras and lights · materials, textures, samplers, skins · animations · validateModel().
#include "core/scene/gltf_validate.h"

#include <cmath>
#include <numbers>

#include "core/base/limits.h"
#include "core/base/message_text.h"

namespace specula::gltf {
namespace {

// ---------------------------------------------------------------------------------------------
// Helpers

std::string num(double v) { return numberText(v); }

// `index` must be -1 (absent, when allowed) or a valid index into a list of `size`.
Status checkRef(int index, std::size_t size, const std::string& element, const char* what,
                bool optional = true) {
  if (optional && index == -1) return Ok{};
  if (index < 0 || static_cast<std::size_t>(index) >= size) {
    const std::string plural = std::string(what) + (std::string_view(what) == "mesh" ? "es" : "s");
    return makeError(element + ": " + std::to_string(index) + " is not a valid " + what +
                     " index (" + std::to_string(size) + " " + plural + ")");
  }
  return Ok{};
}

Status checkFiniteArray(const std::vector<double>& values, const std::string& element) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      return makeError(element + ": component " + std::to_string(i) + " is not finite");
    }
  }
  return Ok{};
}

Status checkFinite(double v, const std::string& element) {
  if (!std::isfinite(v)) return makeError(element + ": " + num(v) + " is not finite");
  return Ok{};
}

// ---------------------------------------------------------------------------------------------
// Buffers and buffer views

Status checkBuffers(const tinygltf::Model& model, const Preflight& plan) {
  if (model.buffers.size() != plan.buffers.size()) {
    return makeError("buffers: tinygltf read " + std::to_string(model.buffers.size()) +
                     " buffers, the JSON declares " + std::to_string(plan.buffers.size()));
  }
  for (std::size_t i = 0; i < model.buffers.size(); ++i) {
    const BufferPlan& p = plan.buffers[i];
    if (!p.isPlaceholder() && model.buffers[i].data.size() < p.byteLength) {
      return makeError(elem("buffers", i) + ": holds " +
                       std::to_string(model.buffers[i].data.size()) + " bytes, byteLength says " +
                       std::to_string(p.byteLength));
    }
  }
  return Ok{};
}

Status checkBufferViews(const tinygltf::Model& model, const Preflight& plan) {
  for (std::size_t i = 0; i < model.bufferViews.size(); ++i) {
    const tinygltf::BufferView& v = model.bufferViews[i];
    const std::string name = elem("bufferViews", i);
    if (auto s = checkRef(v.buffer, model.buffers.size(), name + ".buffer", "buffer", false); !s)
      return s;
    if (v.byteLength == 0) return makeError(name + ".byteLength: must be at least 1");
    const std::uint64_t bufferLength = plan.buffers[static_cast<std::size_t>(v.buffer)].byteLength;
    std::uint64_t end = 0;
    if (__builtin_add_overflow(v.byteOffset, v.byteLength, &end) || end > bufferLength) {
      return makeError(name + ": byteOffset " + std::to_string(v.byteOffset) + " + byteLength " +
                       std::to_string(v.byteLength) + " exceeds buffer " +
                       std::to_string(v.buffer) + " (" + std::to_string(bufferLength) + " bytes)");
    }
    if (v.byteStride != 0 && (v.byteStride < 4 || v.byteStride > 252 || v.byteStride % 4 != 0)) {
      return makeError(name + ".byteStride: " + std::to_string(v.byteStride) +
                       " is not a multiple of 4 in [4, 252]");
    }
    if (v.byteStride > v.byteLength) {
      return makeError(name + ".byteStride: " + std::to_string(v.byteStride) +
                       " exceeds byteLength " + std::to_string(v.byteLength));
    }
  }
  return Ok{};
}

// ---------------------------------------------------------------------------------------------
// Accessors

Status checkSparse(const tinygltf::Model& model, const tinygltf::Accessor& a,
                   const std::string& name) {
  const auto& s = a.sparse;
  if (s.count < 1 || static_cast<std::uint64_t>(s.count) > a.count) {
    return makeError(name + ".sparse.count: " + std::to_string(s.count) + " is not in [1, " +
                     std::to_string(a.count) + "]");
  }
  const int it = s.indices.componentType;
  if (it != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && it != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      it != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
    return makeError(name + ".sparse.indices.componentType: " + std::to_string(it) +
                     " is not UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  }
  struct Part {
    const char* label;
    int view;
    int offset;
    std::uint64_t bytes;
  };
  const Part parts[] = {
      {"indices", s.indices.bufferView, s.indices.byteOffset,
       static_cast<std::uint64_t>(s.count) * static_cast<std::uint64_t>(componentSize(it))},
      {"values", s.values.bufferView, s.values.byteOffset,
       static_cast<std::uint64_t>(s.count - 1) * elementSize(a.componentType, a.type) +
           elementExtent(a.componentType, a.type)}};
  for (const Part& p : parts) {
    const std::string where = name + ".sparse." + p.label;
    if (auto r =
            checkRef(p.view, model.bufferViews.size(), where + ".bufferView", "bufferView", false);
        !r)
      return r;
    if (p.offset < 0) return makeError(where + ".byteOffset: negative");
    const std::uint64_t length = model.bufferViews[static_cast<std::size_t>(p.view)].byteLength;
    std::uint64_t end = 0;
    if (__builtin_add_overflow(static_cast<std::uint64_t>(p.offset), p.bytes, &end) ||
        end > length) {
      return makeError(where + ": " + std::to_string(s.count) + " entries at byteOffset " +
                       std::to_string(p.offset) + " exceed bufferView " + std::to_string(p.view) +
                       " (" + std::to_string(length) + " bytes)");
    }
  }
  return Ok{};
}

Status checkAccessor(const tinygltf::Model& model, std::size_t i, std::uint64_t maxUnbacked) {
  const tinygltf::Accessor& a = model.accessors[i];
  const std::string name = elem("accessors", i);
  if (componentSize(a.componentType) == 0) {
    return makeError(name + ".componentType: " + std::to_string(a.componentType) +
                     " is not a glTF component type");
  }
  if (componentCount(a.type) == 0) return makeError(name + ".type: not a glTF accessor type");
  if (a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                       a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
    return makeError(name + ": normalized " + componentTypeName(a.componentType) +
                     " is not allowed");
  }
  if (a.count == 0) return makeError(name + ".count: must be at least 1");
  const std::uint64_t elemBytes = elementSize(a.componentType, a.type);
  if (a.bufferView == -1) {
    std::uint64_t bytes = 0;
    if (!mulAdd(a.count, static_cast<std::uint64_t>(componentCount(a.type)) * 4, 0, bytes) ||
        bytes > maxUnbacked) {
      return makeError(name + ": count " + std::to_string(a.count) +
                       " without a bufferView exceeds the " + std::to_string(maxUnbacked) +
                       "-byte limit");
    }
  } else {
    if (auto s = checkRef(a.bufferView, model.bufferViews.size(), name + ".bufferView",
                          "bufferView", false);
        !s)
      return s;
    const tinygltf::BufferView& v = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
    if (v.byteStride != 0 && v.byteStride < elemBytes) {
      return makeError(name + ": bufferView " + std::to_string(a.bufferView) + " byteStride " +
                       std::to_string(v.byteStride) + " is smaller than one " + typeName(a.type) +
                       " " + componentTypeName(a.componentType) + " (" + std::to_string(elemBytes) +
                       " bytes)");
    }
    const std::uint64_t stride = v.byteStride != 0 ? v.byteStride : elemBytes;
    if (a.byteOffset >= v.byteLength) {
      return makeError(name + ": byteOffset " + std::to_string(a.byteOffset) +
                       " exceeds bufferView " + std::to_string(a.bufferView) + " (" +
                       std::to_string(v.byteLength) + " bytes)");
    }
    // offset + stride * (count - 1) + elementSize <= byteLength, without wrapping.
    std::uint64_t span = 0, end = 0;
    if (!mulAdd(stride, a.count - 1, elementExtent(a.componentType, a.type), span) ||
        __builtin_add_overflow(span, a.byteOffset, &end) || end > v.byteLength) {
      return makeError(name + ": count " + std::to_string(a.count) + " exceeds bufferView " +
                       std::to_string(a.bufferView) + " (" + std::to_string(v.byteLength) +
                       " bytes)");
    }
  }
  if (a.sparse.isSparse) {
    if (auto s = checkSparse(model, a, name); !s) return s;
  }
  return Ok{};
}

// True when reading the accessor would touch a buffer that has no data (a placeholder).
bool readsPlaceholder(const tinygltf::Model& model, const Preflight& plan,
                      const tinygltf::Accessor& a) {
  auto viewInPlaceholder = [&](int view) {
    if (view < 0) return false;
    const int b = model.bufferViews[static_cast<std::size_t>(view)].buffer;
    return plan.buffers[static_cast<std::size_t>(b)].isPlaceholder();
  };
  if (viewInPlaceholder(a.bufferView)) return true;
  return a.sparse.isSparse && (viewInPlaceholder(a.sparse.indices.bufferView) ||
                               viewInPlaceholder(a.sparse.values.bufferView));
}

// NaN or infinity anywhere in a FLOAT accessor: positions, normals, animation keys, matrices.
Status checkFloatData(const tinygltf::Model& model, const Preflight& plan,
                      const AccessorReader& reader) {
  for (std::size_t i = 0; i < model.accessors.size(); ++i) {
    const tinygltf::Accessor& a = model.accessors[i];
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) continue;
    if (readsPlaceholder(model, plan, a)) continue;  // fails later only if something uses it
    auto values = reader.readFloats(static_cast<int>(i));
    if (!values) return values.error();
    const std::size_t comps = static_cast<std::size_t>(componentCount(a.type));
    for (std::size_t k = 0; k < values->size(); ++k) {
      if (!std::isfinite((*values)[k])) {
        return makeError(elem("accessors", i) + ": element " + std::to_string(k / comps) +
                         " component " + std::to_string(k % comps) + " is " +
                         (std::isnan((*values)[k]) ? "NaN" : "infinite"));
      }
    }
  }
  return Ok{};
}

// ---------------------------------------------------------------------------------------------
// Meshes

// What the loader can read for each attribute it uses (core glTF plus KHR_mesh_quantization).
Status checkAttributeFormat(const tinygltf::Accessor& a, const std::string& attribute,
                            const std::string& where) {
  const int ct = a.componentType;
  const bool isFloat = ct == TINYGLTF_COMPONENT_TYPE_FLOAT;
  const bool small =
      ct == TINYGLTF_COMPONENT_TYPE_BYTE || ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
      ct == TINYGLTF_COMPONENT_TYPE_SHORT || ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  const bool unsignedNormalized = a.normalized && (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                                   ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  bool ok = true;
  const char* expected = "";
  if (attribute == "POSITION") {
    ok = a.type == TINYGLTF_TYPE_VEC3 && (isFloat || small);
    expected = "VEC3 FLOAT (or a KHR_mesh_quantization integer type)";
  } else if (attribute == "NORMAL") {
    ok = a.type == TINYGLTF_TYPE_VEC3 &&
         (isFloat || (a.normalized &&
                      (ct == TINYGLTF_COMPONENT_TYPE_BYTE || ct == TINYGLTF_COMPONENT_TYPE_SHORT)));
    expected = "VEC3 FLOAT (or normalized BYTE/SHORT)";
  } else if (attribute == "TEXCOORD_0" || attribute == "TEXCOORD_1") {
    ok = a.type == TINYGLTF_TYPE_VEC2 && (isFloat || small);
    expected = "VEC2 FLOAT, UNSIGNED_BYTE or UNSIGNED_SHORT";
  } else if (attribute == "COLOR_0") {
    ok = (a.type == TINYGLTF_TYPE_VEC3 || a.type == TINYGLTF_TYPE_VEC4) &&
         (isFloat || unsignedNormalized);
    expected = "VEC3/VEC4 FLOAT or normalized UNSIGNED_BYTE/UNSIGNED_SHORT";
  }
  if (!ok) {
    return makeError(where + ": " + typeName(a.type) + " " + componentTypeName(a.componentType) +
                     (a.normalized ? " normalized" : "") + " is not " + expected);
  }
  return Ok{};
}

Status checkMeshes(const tinygltf::Model& model, const Preflight& plan) {
  const std::size_t accessors = model.accessors.size();
  for (std::size_t m = 0; m < model.meshes.size(); ++m) {
    const auto& primitives = model.meshes[m].primitives;
    for (std::size_t p = 0; p < primitives.size(); ++p) {
      const tinygltf::Primitive& prim = primitives[p];
      const std::string name = elem("meshes", m) + "." + elem("primitives", p);
      if (prim.mode < 0 || prim.mode > 6) {
        return makeError(name + ".mode: " + std::to_string(prim.mode) +
                         " is not a glTF primitive mode");
      }
      const int indices = plan.primitiveIndices(m, p, prim.indices);
      if (auto s = checkRef(indices, accessors, name + ".indices", "accessor"); !s) return s;
      if (auto s = checkRef(prim.material, model.materials.size(), name + ".material", "material");
          !s)
        return s;
      const auto position = prim.attributes.find("POSITION");
      for (const auto& [attribute, index] : prim.attributes) {
        const std::string where = name + ".attributes." + attribute;
        if (auto s = checkRef(index, accessors, where, "accessor", false); !s) return s;
        const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
        if (auto s = checkAttributeFormat(a, attribute, where); !s) return s;
        if (position != prim.attributes.end() && position->second >= 0 &&
            static_cast<std::size_t>(position->second) < accessors) {
          const std::size_t vertices =
              model.accessors[static_cast<std::size_t>(position->second)].count;
          if (a.count != vertices) {
            return makeError(where + ": count " + std::to_string(a.count) +
                             " differs from POSITION's " + std::to_string(vertices));
          }
        }
      }
      if (indices >= 0) {
        const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(indices)];
        if (a.type != TINYGLTF_TYPE_SCALAR ||
            (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
             a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
             a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
          return makeError(name + ".indices: accessor " + std::to_string(indices) + " is " +
                           typeName(a.type) + " " + componentTypeName(a.componentType) +
                           ", not SCALAR UNSIGNED_BYTE/UNSIGNED_SHORT/UNSIGNED_INT");
        }
      }
      for (std::size_t t = 0; t < prim.targets.size(); ++t) {
        for (const auto& [attribute, index] : prim.targets[t]) {
          if (auto s = checkRef(index, accessors, name + "." + elem("targets", t) + "." + attribute,
                                "accessor", false);
              !s)
            return s;
        }
      }
    }
  }
  return Ok{};
}

// ---------------------------------------------------------------------------------------------
// Nodes and scenes

Status checkNodeTransform(const tinygltf::Node& n, const std::string& name) {
  struct Part {
    const char* label;
    const std::vector<double>& values;
    std::size_t size;
  };
  const Part parts[] = {{"matrix", n.matrix, 16},
                        {"translation", n.translation, 3},
                        {"rotation", n.rotation, 4},
                        {"scale", n.scale, 3}};
  for (const Part& p : parts) {
    const std::string where = name + "." + p.label;
    if (!p.values.empty() && p.values.size() != p.size) {
      return makeError(where + ": has " + std::to_string(p.values.size()) + " numbers, expected " +
                       std::to_string(p.size));
    }
    if (auto s = checkFiniteArray(p.values, where); !s) return s;
  }
  if (n.rotation.size() == 4) {
    const double len2 = n.rotation[0] * n.rotation[0] + n.rotation[1] * n.rotation[1] +
                        n.rotation[2] * n.rotation[2] + n.rotation[3] * n.rotation[3];
    if (!(len2 > 1e-12) || !std::isfinite(len2)) {
      return makeError(name + ".rotation: the quaternion has zero length");
    }
  }
  return Ok{};
}

Result<std::vector<int>> checkNodes(const tinygltf::Model& model) {
  const std::size_t count = model.nodes.size();
  std::vector<int> parent(count, -1);
  for (std::size_t i = 0; i < count; ++i) {
    const tinygltf::Node& n = model.nodes[i];
    const std::string name = elem("nodes", i);
    if (auto s = checkRef(n.mesh, model.meshes.size(), name + ".mesh", "mesh"); !s)
      return s.error();
    if (auto s = checkRef(n.camera, model.cameras.size(), name + ".camera", "camera"); !s)
      return s.error();
    if (auto s = checkRef(n.skin, model.skins.size(), name + ".skin", "skin"); !s) return s.error();
    auto light = nodeLightIndex(n);
    if (!light)
      return makeError(name + ".extensions.KHR_lights_punctual.light: " + light.error().message);
    if (auto s = checkRef(*light, model.lights.size(),
                          name + ".extensions.KHR_lights_punctual.light", "light");
        !s)
      return s.error();
    if (auto s = checkNodeTransform(n, name); !s) return s.error();
    for (int c : n.children) {
      if (auto s = checkRef(c, count, name + ".children", "node", false); !s) return s.error();
      const std::size_t child = static_cast<std::size_t>(c);
      if (child == i)
        return makeError(name + ".children: node " + std::to_string(i) +
                         " lists itself as a child");
      if (parent[child] == static_cast<int>(i)) {
        return makeError(name + ".children: lists node " + std::to_string(c) + " twice");
      }
      if (parent[child] != -1) {
        return makeError(elem("nodes", child) + ": has two parents, nodes " +
                         std::to_string(parent[child]) + " and " + std::to_string(i));
      }
      parent[child] = static_cast<int>(i);
    }
  }
  // With one parent each, a cycle is a parent chain that comes back to itself. Walk every chain
  // once (0 = unseen, 1 = on the chain being walked, 2 = known to end at a root).
  std::vector<std::uint8_t> state(count, 0);
  std::vector<std::size_t> chain;
  for (std::size_t start = 0; start < count; ++start) {
    chain.clear();
    int cur = static_cast<int>(start);
    while (cur != -1 && state[static_cast<std::size_t>(cur)] == 0) {
      state[static_cast<std::size_t>(cur)] = 1;
      chain.push_back(static_cast<std::size_t>(cur));
      cur = parent[static_cast<std::size_t>(cur)];
    }
    if (cur != -1 && state[static_cast<std::size_t>(cur)] == 1) {
      std::string loop = std::to_string(cur);
      for (int n = parent[static_cast<std::size_t>(cur)]; n != cur && loop.size() < 120;
           n = parent[static_cast<std::size_t>(n)]) {
        loop = std::to_string(n) + " -> " + loop;
      }
      return makeError(elem("nodes", cur) + ": node cycle " + std::to_string(cur) + " -> " + loop);
    }
    for (std::size_t n : chain) state[n] = 2;
  }
  return parent;
}

Status checkScenes(const tinygltf::Model& model, const std::vector<int>& parent) {
  if (model.defaultScene < -1 ||
      (model.defaultScene >= 0 &&
       static_cast<std::size_t>(model.defaultScene) >= model.scenes.size())) {
    return makeError("scene: " + std::to_string(model.defaultScene) +
                     " is not a valid scene index (" + std::to_string(model.scenes.size()) +
                     " scenes)");
  }
  for (std::size_t s = 0; s < model.scenes.size(); ++s) {
    const std::string name = elem("scenes", s) + ".nodes";
    for (int n : model.scenes[s].nodes) {
      if (auto r = checkRef(n, model.nodes.size(), name, "node", false); !r) return r;
      const int p = parent[static_cast<std::size_t>(n)];
      if (p != -1) {
        return makeError(name + ": node " + std::to_string(n) + " is a child of node " +
                         std::to_string(p) + ", not a root");
      }
    }
  }
  return Ok{};
}

// ---------------------------------------------------------------------------------------------
// Cameras and lights

Status checkCameras(const tinygltf::Model& model) {
  for (std::size_t i = 0; i < model.cameras.size(); ++i) {
    const tinygltf::Camera& c = model.cameras[i];
    const std::string name = elem("cameras", i);
    if (c.type == "perspective") {
      const auto& p = c.perspective;
      const std::string where = name + ".perspective";
      for (auto [label, v] : {std::pair{"yfov", p.yfov}, std::pair{"znear", p.znear},
                              std::pair{"zfar", p.zfar}, std::pair{"aspectRatio", p.aspectRatio}}) {
        if (auto s = checkFinite(v, where + "." + label); !s) return s;
      }
      if (!(p.yfov > 0.0)) return makeError(where + ".yfov: " + num(p.yfov) + " must be above 0");
      if (!(p.znear > 0.0)) {
        return makeError(where + ".znear: " + num(p.znear) + " must be above 0");
      }
      if (p.zfar != 0.0 && !(p.zfar > p.znear)) {
        return makeError(where + ".zfar: " + num(p.zfar) + " must be greater than znear " +
                         num(p.znear));
      }
      if (p.aspectRatio < 0.0) {
        return makeError(where + ".aspectRatio: " + num(p.aspectRatio) + " must be above 0");
      }
    } else if (c.type == "orthographic") {
      const auto& o = c.orthographic;
      const std::string where = name + ".orthographic";
      for (auto [label, v] : {std::pair{"xmag", o.xmag}, std::pair{"ymag", o.ymag},
                              std::pair{"znear", o.znear}, std::pair{"zfar", o.zfar}}) {
        if (auto s = checkFinite(v, where + "." + label); !s) return s;
      }
      if (o.xmag == 0.0 || o.ymag == 0.0) return makeError(where + ": xmag and ymag must not be 0");
      if (o.znear < 0.0) return makeError(where + ".znear: " + num(o.znear) + " is negative");
      if (!(o.zfar > o.znear)) {
        return makeError(where + ".zfar: " + num(o.zfar) + " must be greater than znear " +
                         num(o.znear));
      }
    } else {
      return makeError(name + ".type: " + quote(c.type) + " is not perspective or orthographic");
    }
  }
  return Ok{};
}

Status checkLights(const tinygltf::Model& model) {
  for (std::size_t i = 0; i < model.lights.size(); ++i) {
    const tinygltf::Light& l = model.lights[i];
    const std::string name = "KHR_lights_punctual." + elem("lights", i);
    if (!l.color.empty() && l.color.size() != 3) {
      return makeError(name + ".color: has " + std::to_string(l.color.size()) +
                       " numbers, expected 3");
    }
    if (auto s = checkFiniteArray(l.color, name + ".color"); !s) return s;
    for (double c : l.color) {
      if (c < 0.0) return makeError(name + ".color: " + num(c) + " is negative");
    }
    if (auto s = checkFinite(l.intensity, name + ".intensity"); !s) return s;
    if (l.intensity < 0.0)
      return makeError(name + ".intensity: " + num(l.intensity) + " is negative");
    if (auto s = checkFinite(l.range, name + ".range"); !s) return s;
    if (l.range < 0.0) return makeError(name + ".range: " + num(l.range) + " is negative");
    if (l.type == "spot") {
      const double inner = l.spot.innerConeAngle, outer = l.spot.outerConeAngle;
      if (auto s = checkFinite(inner, name + ".spot.innerConeAngle"); !s) return s;
      if (auto s = checkFinite(outer, name + ".spot.outerConeAngle"); !s) return s;
      if (!(inner >= 0.0 && inner < outer && outer <= std::numbers::pi / 2 + 1e-6)) {
        return makeError(name + ".spot: cone angles " + num(inner) + " and " + num(outer) +
                         " must satisfy 0 <= inner < outer <= pi/2");
      }
    }
  }
  return Ok{};
}

// ---------------------------------------------------------------------------------------------
// Materials, textures, samplers, skins

Status checkTextureTransform(const tinygltf::ExtensionMap& extensions, const std::string& name) {
  const auto it = extensions.find("KHR_texture_transform");
  if (it == extensions.end()) return Ok{};
  const tinygltf::Value& t = it->second;
  const std::string where = name + ".extensions.KHR_texture_transform";
  if (!t.IsObject()) return makeError(where + ": expected an object");
  for (const char* key : {"offset", "scale"}) {
    if (!t.Has(key)) continue;
    const tinygltf::Value& v = t.Get(key);
    if (!v.IsArray() || v.ArrayLen() != 2 || !v.Get(0).IsNumber() || !v.Get(1).IsNumber() ||
        !std::isfinite(v.Get(0).GetNumberAsDouble()) ||
        !std::isfinite(v.Get(1).GetNumberAsDouble())) {
      return makeError(where + "." + key + ": expected two finite numbers");
    }
  }
  if (t.Has("rotation")) {
    const tinygltf::Value& v = t.Get("rotation");
    if (!v.IsNumber() || !std::isfinite(v.GetNumberAsDouble())) {
      return makeError(where + ".rotation: expected a finite number");
    }
  }
  if (t.Has("texCoord")) {
    const tinygltf::Value& v = t.Get("texCoord");
    if (!v.IsInt() || v.GetNumberAsInt() < 0) {
      return makeError(where + ".texCoord: expected a non-negative integer");
    }
  }
  return Ok{};
}

Status checkTextureInfo(const tinygltf::Model& model, int index, int texCoord,
                        const tinygltf::ExtensionMap& extensions, const std::string& name) {
  if (index == -1) return Ok{};
  if (auto s = checkRef(index, model.textures.size(), name + ".index", "texture", false); !s)
    return s;
  if (texCoord < 0)
    return makeError(name + ".texCoord: " + std::to_string(texCoord) + " is negative");
  return checkTextureTransform(extensions, name);
}

// The emitted radiance, emissiveFactor times KHR_materials_emissive_strength, is a pixel's
// value wherever the surface is seen: above kMaxRadiance the half-float render targets hold
// Inf, so it is refused (clamping would change the image silently). Call after both are
// checked finite.
Status checkEmittedRadiance(const tinygltf::Material& m, const std::string& name) {
  double strength = 1.0;
  if (const auto it = m.extensions.find("KHR_materials_emissive_strength");
      it != m.extensions.end() && it->second.Has("emissiveStrength"))
    strength = it->second.Get("emissiveStrength").GetNumberAsDouble();
  for (std::size_t c = 0; c < m.emissiveFactor.size(); ++c) {
    const double radiance = m.emissiveFactor[c] * strength;
    if (radiance > kMaxRadiance)
      return makeError(name + ".emissiveFactor: component " + std::to_string(c) + " " +
                       num(m.emissiveFactor[c]) + " times emissiveStrength " + num(strength) +
                       " emits " + num(radiance) + ", above " + num(kMaxRadiance) +
                       " (the largest value of the half-float render targets)");
  }
  return Ok{};
}

Status checkMaterials(const tinygltf::Model& model) {
  for (std::size_t i = 0; i < model.materials.size(); ++i) {
    const tinygltf::Material& m = model.materials[i];
    const std::string name = elem("materials", i);
    const auto& pbr = m.pbrMetallicRoughness;
    const std::string pbrName = name + ".pbrMetallicRoughness";
    if (pbr.baseColorFactor.size() != 4) {
      return makeError(pbrName + ".baseColorFactor: expected 4 numbers");
    }
    if (auto s = checkFiniteArray(pbr.baseColorFactor, pbrName + ".baseColorFactor"); !s) return s;
    if (auto s = checkFinite(pbr.metallicFactor, pbrName + ".metallicFactor"); !s) return s;
    if (auto s = checkFinite(pbr.roughnessFactor, pbrName + ".roughnessFactor"); !s) return s;
    if (m.emissiveFactor.size() != 3)
      return makeError(name + ".emissiveFactor: expected 3 numbers");
    if (auto s = checkFiniteArray(m.emissiveFactor, name + ".emissiveFactor"); !s) return s;
    struct Slot {
      const char* label;
      int index;
      int texCoord;
      const tinygltf::ExtensionMap& extensions;
    };
    const Slot slots[] = {
        {".pbrMetallicRoughness.baseColorTexture", pbr.baseColorTexture.index,
         pbr.baseColorTexture.texCoord, pbr.baseColorTexture.extensions},
        {".pbrMetallicRoughness.metallicRoughnessTexture", pbr.metallicRoughnessTexture.index,
         pbr.metallicRoughnessTexture.texCoord, pbr.metallicRoughnessTexture.extensions},
        {".normalTexture", m.normalTexture.index, m.normalTexture.texCoord,
         m.normalTexture.extensions},
        {".occlusionTexture", m.occlusionTexture.index, m.occlusionTexture.texCoord,
         m.occlusionTexture.extensions},
        {".emissiveTexture", m.emissiveTexture.index, m.emissiveTexture.texCoord,
         m.emissiveTexture.extensions}};
    for (const Slot& slot : slots) {
      if (auto s = checkTextureInfo(model, slot.index, slot.texCoord, slot.extensions,
                                    name + slot.label);
          !s)
        return s;
    }
    if (const auto it = m.extensions.find("KHR_materials_emissive_strength");
        it != m.extensions.end()) {
      const std::string where = name + ".extensions.KHR_materials_emissive_strength";
      if (!it->second.IsObject()) return makeError(where + ": expected an object");
      if (it->second.Has("emissiveStrength")) {
        const tinygltf::Value& v = it->second.Get("emissiveStrength");
        if (!v.IsNumber() || !std::isfinite(v.GetNumberAsDouble()) || v.GetNumberAsDouble() < 0) {
          return makeError(where + ".emissiveStrength: expected a finite number >= 0");
        }
      }
    }
    if (auto s = checkEmittedRadiance(m, name); !s) return s;
  }
  return Ok{};
}

Status checkTexturesAndSamplers(const tinygltf::Model& model) {
  for (std::size_t i = 0; i < model.textures.size(); ++i) {
    const tinygltf::Texture& t = model.textures[i];
    const std::string name = elem("textures", i);
    if (auto s = checkRef(t.source, model.images.size(), name + ".source", "image"); !s) return s;
    if (auto s = checkRef(t.sampler, model.samplers.size(), name + ".sampler", "sampler"); !s)
      return s;
  }
  auto isWrap = [](int w) { return w == 33071 || w == 33648 || w == 10497; };
  auto isMag = [](int f) { return f == -1 || f == 9728 || f == 9729; };
  auto isMin = [](int f) { return f == -1 || (f >= 9984 && f <= 9987) || f == 9728 || f == 9729; };
  for (std::size_t i = 0; i < model.samplers.size(); ++i) {
    const tinygltf::Sampler& s = model.samplers[i];
    const std::string name = elem("samplers", i);
    if (!isWrap(s.wrapS))
      return makeError(name + ".wrapS: " + std::to_string(s.wrapS) + " is not a wrap mode");
    if (!isWrap(s.wrapT))
      return makeError(name + ".wrapT: " + std::to_string(s.wrapT) + " is not a wrap mode");
    if (!isMag(s.magFilter))
      return makeError(name + ".magFilter: " + std::to_string(s.magFilter) + " is not a filter");
    if (!isMin(s.minFilter))
      return makeError(name + ".minFilter: " + std::to_string(s.minFilter) + " is not a filter");
  }
  return Ok{};
}

Status checkSkins(const tinygltf::Model& model) {
  for (std::size_t i = 0; i < model.skins.size(); ++i) {
    const tinygltf::Skin& s = model.skins[i];
    const std::string name = elem("skins", i);
    if (auto r = checkRef(s.inverseBindMatrices, model.accessors.size(),
                          name + ".inverseBindMatrices", "accessor");
        !r)
      return r;
    if (auto r = checkRef(s.skeleton, model.nodes.size(), name + ".skeleton", "node"); !r) return r;
    for (int j : s.joints) {
      if (auto r = checkRef(j, model.nodes.size(), name + ".joints", "node", false); !r) return r;
    }
  }
  return Ok{};
}

// ---------------------------------------------------------------------------------------------
// Animations

Status checkAnimations(const tinygltf::Model& model, const AccessorReader& reader) {
  const std::size_t accessors = model.accessors.size();
  for (std::size_t ai = 0; ai < model.animations.size(); ++ai) {
    const tinygltf::Animation& anim = model.animations[ai];
    const std::string name = elem("animations", ai);
    for (std::size_t si = 0; si < anim.samplers.size(); ++si) {
      const tinygltf::AnimationSampler& s = anim.samplers[si];
      const std::string where = name + "." + elem("samplers", si);
      if (auto r = checkRef(s.input, accessors, where + ".input", "accessor", false); !r) return r;
      if (auto r = checkRef(s.output, accessors, where + ".output", "accessor", false); !r)
        return r;
      if (s.interpolation != "LINEAR" && s.interpolation != "STEP" &&
          s.interpolation != "CUBICSPLINE") {
        return makeError(where + ".interpolation: " + quote(s.interpolation) +
                         " is not LINEAR, STEP or CUBICSPLINE");
      }
      const tinygltf::Accessor& in = model.accessors[static_cast<std::size_t>(s.input)];
      if (in.type != TINYGLTF_TYPE_SCALAR || in.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
        return makeError(where + ".input: accessor " + std::to_string(s.input) + " is " +
                         typeName(in.type) + " " + componentTypeName(in.componentType) +
                         ", not SCALAR FLOAT");
      }
      // No data to check: a placeholder buffer, or no bufferView (all zeros). Channels using
      // such a sampler are skipped with a warning at conversion.
      if (reader.readsMissingData(s.input) || reader.isAllZeros(s.input)) continue;
      auto times = reader.readFloats(s.input);
      if (!times) return times.error();
      for (std::size_t k = 1; k < times->size(); ++k) {
        if (!((*times)[k] > (*times)[k - 1])) {
          return makeError(where + ".input: key times not strictly increasing at key " +
                           std::to_string(k) + " (" + num((*times)[k - 1]) + ", " +
                           num((*times)[k]) + ")");
        }
      }
    }
    for (std::size_t ci = 0; ci < anim.channels.size(); ++ci) {
      const tinygltf::AnimationChannel& c = anim.channels[ci];
      const std::string where = name + "." + elem("channels", ci);
      if (auto r = checkRef(c.sampler, anim.samplers.size(), where + ".sampler", "sampler", false);
          !r)
        return r;
      if (auto r = checkRef(c.target_node, model.nodes.size(), where + ".target.node", "node"); !r)
        return r;
      const std::string& path = c.target_path;
      if (path != "translation" && path != "rotation" && path != "scale" && path != "weights" &&
          path != "pointer") {
        return makeError(where + ".target.path: " + quote(path) +
                         " is not translation, rotation, scale or weights");
      }
      if (path == "weights" || path == "pointer") continue;  // not animated by Specula
      const tinygltf::AnimationSampler& s = anim.samplers[static_cast<std::size_t>(c.sampler)];
      const tinygltf::Accessor& in = model.accessors[static_cast<std::size_t>(s.input)];
      const tinygltf::Accessor& out = model.accessors[static_cast<std::size_t>(s.output)];
      const bool rotation = path == "rotation";
      const int ct = out.componentType;
      const bool formatOk =
          rotation ? out.type == TINYGLTF_TYPE_VEC4 &&
                         (ct == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                          (out.normalized && ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
                   : out.type == TINYGLTF_TYPE_VEC3 && ct == TINYGLTF_COMPONENT_TYPE_FLOAT;
      if (!formatOk) {
        return makeError(where + ": output accessor " + std::to_string(s.output) + " is " +
                         typeName(out.type) + " " + componentTypeName(ct) + ", not " +
                         (rotation ? "VEC4 FLOAT or normalized integers" : "VEC3 FLOAT") + " for " +
                         path);
      }
      const std::uint64_t expected = s.interpolation == "CUBICSPLINE" ? 3 * in.count : in.count;
      if (out.count != expected) {
        return makeError(where + ": output accessor " + std::to_string(s.output) + " has " +
                         std::to_string(out.count) + " elements, " + s.interpolation + " with " +
                         std::to_string(in.count) + " keys needs " + std::to_string(expected));
      }
    }
  }
  return Ok{};
}

}  // namespace

Result<int> nodeLightIndex(const tinygltf::Node& node) {
  const auto it = node.extensions.find("KHR_lights_punctual");
  if (it == node.extensions.end()) return -1;
  const tinygltf::Value& ext = it->second;
  if (!ext.IsObject() || !ext.Has("light")) return makeError("missing light index");
  const tinygltf::Value& v = ext.Get("light");
  if (!v.IsInt()) return makeError("expected an integer light index");
  if (v.GetNumberAsInt() < 0) return makeError(std::to_string(v.GetNumberAsInt()) + " is negative");
  return v.GetNumberAsInt();
}

Result<ValidatedModel> validateModel(const tinygltf::Model& model, const Preflight& plan,
                                     const AccessorReader& reader, std::uint64_t maxUnbackedBytes) {
  if (model.images.size() != plan.images.size()) {
    return makeError("images: tinygltf read " + std::to_string(model.images.size()) +
                     " images, the JSON declares " + std::to_string(plan.images.size()));
  }
  if (auto s = checkBuffers(model, plan); !s) return s.error();
  if (auto s = checkBufferViews(model, plan); !s) return s.error();
  for (std::size_t i = 0; i < model.accessors.size(); ++i) {
    if (auto s = checkAccessor(model, i, maxUnbackedBytes); !s) return s.error();
  }
  if (auto s = checkMeshes(model, plan); !s) return s.error();
  auto parent = checkNodes(model);
  if (!parent) return parent.error();
  if (auto s = checkScenes(model, *parent); !s) return s.error();
  if (auto s = checkCameras(model); !s) return s.error();
  if (auto s = checkLights(model); !s) return s.error();
  if (auto s = checkMaterials(model); !s) return s.error();
  if (auto s = checkTexturesAndSamplers(model); !s) return s.error();
  if (auto s = checkSkins(model); !s) return s.error();
  if (auto s = checkFloatData(model, plan, reader); !s) return s.error();
  if (auto s = checkAnimations(model, reader); !s) return s.error();
  ValidatedModel out;
  out.parent = std::move(parent.value());
  return out;
}

}  // namespace specula::gltf
