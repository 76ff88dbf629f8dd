// The traced method's buffers (see traced_reflections.h).
#include "core/render/curved/traced_reflections.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <string_view>
#include <tuple>

#include "core/gl/pipeline.h"
#include "core/render/planar/reflection_tree.h"
#include "core/scene/mipmapped_images.h"
#include "core/scene/world_box.h"
#include "core/trace/texture_sampling.h"

namespace specula {
namespace {

// A buffer holding `data` (at least one element's room, so that it can be bound).
template <typename T>
gl::Buffer storageBuffer(const std::vector<T>& data, std::string_view label,
                         gl::BufferUsage usage = gl::BufferUsage::Static) {
  return gl::Buffer::create(data.size() * sizeof(T), data.empty() ? nullptr : data.data(), usage,
                            label);
}

// The 16-bit unsigned normalised value nearest `linear` (in [0, 1]): within 2^-17 of it.
std::uint16_t quantiseUnorm16(float linear) {
  return static_cast<std::uint16_t>(std::lround(std::clamp(linear, 0.0f, 1.0f) * 65535.0f));
}

// One level's texels decoded, as the reference samples them: RGBA16 unorm in linear light, so
// that a hit fetches each texel once instead of decoding its sRGB bytes through a table (three
// more loads a texel, about a tenth of paper (b)'s traced frame on llvmpipe). Alpha is exact (a / 255 is
// 257 a / 65535); the colours are within 2^-17 of the reference's decoded values.
void appendLevel(const LinearImage& level, std::vector<std::uint16_t>& texels) {
  for (const glm::vec4& t : level.texels) {
    for (int c = 0; c < 4; ++c) texels.push_back(quantiseUnorm16(t[c]));
  }
}

TraceTextureRecord textureRecord(const TextureRef& ref, const std::vector<int>& firstLevel,
                                 const std::vector<int>& levelCount) {
  TraceTextureRecord t;
  if (!ref.valid() || ref.image >= static_cast<int>(firstLevel.size()) ||
      levelCount[static_cast<std::size_t>(ref.image)] == 0)
    return t;  // white, as the reference samples a missing or unusable image
  const glm::mat3 m = ref.transform.matrix();
  t.row0 = glm::vec4(m[0][0], m[1][0], m[2][0], 0.0f);
  t.row1 = glm::vec4(m[0][1], m[1][1], m[2][1], 0.0f);
  t.level = firstLevel[static_cast<std::size_t>(ref.image)];
  t.levels = levelCount[static_cast<std::size_t>(ref.image)];
  t.texCoord = ref.transform.texCoord >= 0 ? ref.transform.texCoord : ref.texCoord;
  t.wrapS = static_cast<int>(ref.wrapS);
  t.wrapT = static_cast<int>(ref.wrapT);
  t.magFilter = static_cast<int>(ref.magFilter);
  t.minFilter = static_cast<int>(ref.minFilter);
  t.mipmap = static_cast<int>(ref.mipmap);
  return t;
}

bool needsLod(const TextureRef& ref) {
  return ref.valid() && (ref.magFilter != ref.minFilter || ref.mipmap != MipmapFilter::None);
}

// Room for the top level at the front of the node array, so that the meshes' trees stay where
// they are when it is rebuilt: n objects make at most 2n - 1 nodes.
std::size_t topNodeCapacity(const Scene& scene) { return std::max<std::size_t>(1, 2 * scene.objects.size()); }

// The top level's nodes as trace.glsl reads them: a leaf holds one instance (buildBvh with
// leaves of 1), and its `first` is that instance's index rather than a slot of `order`.
std::vector<BvhNode> topLevelNodes(const Bvh& top) {
  std::vector<BvhNode> nodes = top.nodes;
  for (BvhNode& node : nodes) {
    if (node.count > 0) node.first = top.order[node.first];
  }
  return nodes;
}

}  // namespace

bool meshConvex(const Mesh& mesh, std::size_t maxWork) {
  const std::size_t triangles = mesh.triangleCount();
  if (triangles == 0 || triangles * mesh.positions.size() > maxWork) return false;
  glm::vec3 lo(3.4e38f), hi(-3.4e38f);
  for (const glm::vec3& p : mesh.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const float size = glm::length(hi - lo);
  const float tolerance = 1e-5f * size;
  for (std::size_t t = 0; t < triangles; ++t) {
    const glm::vec3& a = mesh.positions[mesh.indices[3 * t]];
    const glm::vec3 n = glm::cross(mesh.positions[mesh.indices[3 * t + 1]] - a,
                                   mesh.positions[mesh.indices[3 * t + 2]] - a);
    // A triangle of (nearly) no area has no plane to be behind, only a rounding-noise normal
    // (a UV sphere's pole row, whose corners differ by sin(pi) in float).
    const float length = glm::length(n);
    if (!(length > 1e-7f * size * size)) continue;
    const glm::vec3 unit = n / length;
    for (const glm::vec3& p : mesh.positions)
      if (glm::dot(unit, p - a) > tolerance) return false;
  }
  return true;
}

void TracedReflections::release() { *this = TracedReflections{}; }

int TracedReflections::instanceOf(int object) const {
  if (object < 0 || object >= static_cast<int>(mObjectInstance.size())) return -1;
  return mObjectInstance[static_cast<std::size_t>(object)];
}

// Vertices, triangles and one tree per mesh, in local space: the same for the renderer's life.
void TracedReflections::buildMeshes(const Scene& scene) {
  std::vector<TraceVertexRecord> vertices;
  std::vector<glm::uvec4> triangles;
  mMeshTrees.clear();
  mMeshRoot.clear();
  mMeshFirstTriangle.clear();
  mMeshConvex.clear();
  for (const Mesh& mesh : scene.meshes) {
    mMeshConvex.push_back(meshConvex(mesh));
    const auto base = static_cast<std::uint32_t>(vertices.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      TraceVertexRecord v;
      v.position = glm::vec4(mesh.positions[i], 1.0f);
      v.normal = glm::vec4(i < mesh.normals.size() ? mesh.normals[i] : glm::vec3(0.0f), 0.0f);
      const glm::vec2 uv0 = i < mesh.uv0.size() ? mesh.uv0[i] : glm::vec2(0.0f);
      const glm::vec2 uv1 = i < mesh.uv1.size() ? mesh.uv1[i] : glm::vec2(0.0f);
      v.uv = glm::vec4(uv0, uv1);
      v.color = i < mesh.colors.size() ? mesh.colors[i] : glm::vec4(1.0f);
      vertices.push_back(v);
    }
    mMeshFirstTriangle.push_back(static_cast<std::uint32_t>(triangles.size()));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
      triangles.emplace_back(base + mesh.indices[t], base + mesh.indices[t + 1],
                             base + mesh.indices[t + 2], 0u);
    mMeshTrees.push_back(buildTriangleBvh(mesh.positions, mesh.indices));
  }
  mCounts.triangles = static_cast<int>(triangles.size());
  mVertices = storageBuffer(vertices, "trace vertices");
  mTriangles = storageBuffer(triangles, "trace triangles");
}

// Every image decoded as the reference decodes it (mip chains where sampled so), in linear
// light (appendLevel).
void TracedReflections::buildTextures(const Scene& scene) {
  const std::vector<bool> mipmapped = mipmappedImages(scene);
  std::vector<TraceLevelRecord> levels;
  std::vector<std::uint16_t> texels;
  std::vector<int> firstLevel(scene.images.size(), 0), levelCount(scene.images.size(), 0);
  for (std::size_t i = 0; i < scene.images.size(); ++i) {
    const TracedTexture decoded = makeTracedTexture(scene.images[i], mipmapped[i]);
    firstLevel[i] = static_cast<int>(levels.size());
    levelCount[i] = static_cast<int>(decoded.levels.size());
    for (const LinearImage& level : decoded.levels) {
      levels.push_back({static_cast<std::uint32_t>(texels.size() / 4), level.width, level.height, 0});
      appendLevel(level, texels);
    }
  }
  std::vector<TraceMaterialRecord> materials;
  mCones = false;
  auto record = [&](const Material& m) {
    TraceMaterialRecord r;
    r.baseColor = m.baseColorFactor;
    r.emissive = glm::vec4(m.emissiveFactor * m.emissiveStrength, 0.0f);
    r.baseColorTexture = textureRecord(m.baseColorTexture, firstLevel, levelCount);
    r.emissiveTexture = textureRecord(m.emissiveTexture, firstLevel, levelCount);
    mCones = mCones || needsLod(m.baseColorTexture) || needsLod(m.emissiveTexture);
    return r;
  };
  for (const Material& m : scene.materials) materials.push_back(record(m));
  materials.push_back(record(Material{}));  // Mesh::material -1: Scene::materialOf's default
  mLevels = storageBuffer(levels, "trace texture levels");
  mTexels = storageBuffer(texels, "trace texels");
  mMaterials = storageBuffer(materials, "trace materials");
}

// The instances of the scene's current state, the top level over them, and the node array: the
// top level first (at most 2n - 1 nodes for n objects, so the meshes' trees behind it stay
// where they are when it is rebuilt). Its leaves hold one instance each, whose box is its
// leaf's: a walk tests an instance's box with its sibling's, and reads no slot array.
Status TracedReflections::updateObjects(const Scene& scene) {
  std::vector<TraceInstanceRecord> instances;
  std::vector<Aabb> boxes;
  std::vector<int> objects;
  mObjectInstance.assign(scene.objects.size(), -1);
  mGlossyScene = false;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    if (o.mesh < 0 || o.mesh >= static_cast<int>(scene.meshes.size())) continue;
    const float det = glm::determinant(glm::mat3(o.world));
    if (!std::isfinite(det) || det == 0.0f) continue;  // not drawn (core/SHADING.md)
    const Mesh& mesh = scene.meshes[static_cast<std::size_t>(o.mesh)];
    const Material& material = scene.materialOf(mesh);
    TraceInstanceRecord r;
    r.world = o.world;
    r.inverseWorld = glm::inverse(o.world);
    r.normalMatrix = glm::mat4(glm::transpose(glm::inverse(glm::mat3(o.world))));
    const float reflectivity = o.reflector == ReflectorClass::None ? 0.0f : o.reflectivity;
    r.tint = glm::vec4(o.tint, reflectivity);
    r.plane = glm::vec4(o.planeNormal, o.planeDistance);
    r.root = mMeshRoot[static_cast<std::size_t>(o.mesh)];
    r.firstTriangle = mMeshFirstTriangle[static_cast<std::size_t>(o.mesh)];
    r.material = mesh.material >= 0 ? static_cast<std::uint32_t>(mesh.material)
                                    : static_cast<std::uint32_t>(scene.materials.size());
    r.flags = (o.reflector == ReflectorClass::Planar ? kTracePlanar : 0u) |
              (o.reflector == ReflectorClass::Curved ? kTraceCurved : 0u) |
              (material.doubleSided ? kTraceDoubleSided : 0u) | (material.unlit ? kTraceUnlit : 0u) |
              (mMeshConvex[static_cast<std::size_t>(o.mesh)] && !material.doubleSided ? kTraceConvex : 0u);
    r.roughness = o.roughness;
    r.winding = det > 0.0f ? 1.0f : -1.0f;
    r.object = static_cast<std::uint32_t>(i);
    if (reflectivity > 0.0f && o.roughness > 0.0f && !material.unlit) mGlossyScene = true;
    mObjectInstance[i] = static_cast<int>(instances.size());
    objects.push_back(static_cast<int>(i));
    instances.push_back(r);
    boxes.push_back(worldBox(mesh, o.world));  // the instance's top-level leaf
  }
  const bool sameObjects = objects == mInstanceObjects && !mTop.nodes.empty();
  if (sameObjects) {
    refitBvh(mTop, boxes);
    ++mCounts.refits;
  } else {
    mTop = buildBvh(boxes, 1);
    ++mCounts.builds;
  }
  mInstanceObjects = std::move(objects);
  mInstances = storageBuffer(instances, "trace instances");
  if (Status made = makeView(mInstancesView, mInstances, gl::BufferTexelFormat::RGBA32UI,
                             "trace instances");
      !made)
    return made;
  mCounts.instances = static_cast<int>(instances.size());
  mCounts.topNodes = static_cast<int>(mTop.nodes.size());

  mTopNodes = static_cast<std::uint32_t>(mTop.nodes.size());
  const std::vector<BvhNode> top = topLevelNodes(mTop);
  if (sameObjects && mNodes.valid()) {
    mNodes.update(0, top.size() * sizeof(BvhNode), top.data());
  } else {
    std::vector<BvhNode> nodes(topNodeCapacity(scene));
    std::copy(top.begin(), top.end(), nodes.begin());
    nodes.insert(nodes.end(), mMeshNodes.begin(), mMeshNodes.end());
    mNodes = storageBuffer(nodes, "trace nodes", gl::BufferUsage::Dynamic);
    if (Status made = makeView(mNodesView, mNodes, gl::BufferTexelFormat::RGBA32UI, "trace nodes");
        !made)
      return made;
  }

  mInputs.assign(scene.objects.size(), ReflectionInput{});
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (mObjectInstance[i] < 0 || !traceableCurved(scene, scene.objects[i])) continue;
    mInputs[i].lookup = ReflectionLookup::Traced;
    mInputs[i].traced = this;
  }
  return Ok{};
}

Status TracedReflections::makeView(gl::BufferTexture& view, const gl::Buffer& buffer,
                                   gl::BufferTexelFormat format, std::string_view label) {
  auto made = gl::BufferTexture::create(buffer, format, label);
  if (!made) return makeError("--curved traced: " + made.error().message);
  view = std::move(made).value();
  return Ok{};
}

// The meshes' trees with absolute indices, behind the top level's fixed room, and their leaf
// slots in the order of the trees' `order`, behind slot 0 (zeros: a degenerate triangle): three
// texels a slot, the triangle's local corners, the first with the triangle's absolute index.
std::vector<glm::uvec4> TracedReflections::placeMeshTrees(const Scene& scene) {
  mMeshNodes.clear();
  mCounts.meshNodes = 0;
  std::vector<glm::uvec4> leaves(3, glm::uvec4(0u));
  auto corner = [](const glm::vec3& p, std::uint32_t w) {
    return glm::uvec4(glm::floatBitsToUint(p), w);
  };
  for (std::size_t m = 0; m < mMeshTrees.size(); ++m) {
    const Bvh& tree = mMeshTrees[m];
    const auto nodeBase = static_cast<std::uint32_t>(topNodeCapacity(scene) + mMeshNodes.size());
    const auto slotBase = static_cast<std::uint32_t>(leaves.size() / 3);
    if (tree.nodes.empty()) {
      // No triangles: an empty box (lo > hi) that no ray enters, and as the root a leaf of the
      // degenerate triangle in slot 0, which never hits.
      BvhNode empty;
      empty.lo = glm::vec3(1e30f);
      empty.hi = glm::vec3(-1e30f);
      mMeshNodes.push_back(empty);
      mMeshRoot.push_back(traceNodeRef(0u, 1u));
      continue;
    }
    for (BvhNode node : tree.nodes) {
      node.first += node.count > 0 ? slotBase : nodeBase;
      mMeshNodes.push_back(node);
    }
    const BvhNode& root = mMeshNodes[nodeBase - topNodeCapacity(scene)];
    mMeshRoot.push_back(traceNodeRef(root.first, root.count));
    const Mesh& mesh = scene.meshes[m];
    for (std::uint32_t prim : tree.order) {
      const std::uint32_t* idx = &mesh.indices[3 * static_cast<std::size_t>(prim)];
      leaves.push_back(corner(mesh.positions[idx[0]], mMeshFirstTriangle[m] + prim));
      leaves.push_back(corner(mesh.positions[idx[1]], 0u));
      leaves.push_back(corner(mesh.positions[idx[2]], 0u));
    }
    mCounts.meshNodes += static_cast<int>(tree.nodes.size());
  }
  return leaves;
}

// The views of the buffers made once per scene.
Status TracedReflections::makeStaticViews() {
  using gl::BufferTexelFormat;
  for (auto [view, buffer, format, label] :
       {std::tuple{&mVerticesView, &mVertices, BufferTexelFormat::RGBA32UI, "trace vertices"},
        std::tuple{&mTrianglesView, &mTriangles, BufferTexelFormat::RGBA32UI, "trace triangles"},
        std::tuple{&mLeavesView, &mLeaves, BufferTexelFormat::RGBA32UI, "trace leaves"},
        std::tuple{&mTexelsView, &mTexels, BufferTexelFormat::RGBA16, "trace texels"},
        std::tuple{&mMaterialsView, &mMaterials, BufferTexelFormat::RGBA32UI, "trace materials"},
        std::tuple{&mLevelsView, &mLevels, BufferTexelFormat::RGBA32UI, "trace texture levels"}}) {
    if (Status made = makeView(*view, *buffer, format, label); !made) return made;
  }
  return Ok{};
}

std::uint32_t traceNodeRef(std::uint32_t first, std::uint32_t count) {
  return (first << kTraceCountBits) | count;
}

// What the current GL offers a fragment shader against what trace.glsl needs: the first
// shortfall as one line.
Status checkTraceLimits() {
  const struct {
    int need, have;
    const char* what;
  } limits[] = {{kTraceStorageBlocks, gl::maxFragmentStorageBlocks(), "storage buffers"},
                {kTraceTextureUnits, gl::maxFragmentTextureUnits(), "texture units"},
                {kTraceImageUnits, gl::maxFragmentImageUnits(), "image units"}};
  for (const auto& limit : limits) {
    if (limit.have < limit.need)
      return makeError("--curved traced needs " + std::to_string(limit.need) +
                       " fragment-shader " + limit.what + "; this GL has " +
                       std::to_string(limit.have));
  }
  return Ok{};
}

bool tracingSupported() { return checkTraceLimits().ok(); }

Status TracedReflections::update(const Scene& scene, std::uint64_t sceneHash, int glossSamples) {
  mGlossSamples = std::max(0, glossSamples);
  if (mReady && sceneHash == mSceneHash) return Ok{};
  if (!mReady) {
    if (Status limits = checkTraceLimits(); !limits) return limits;
    buildMeshes(scene);
    buildTextures(scene);
    const std::vector<glm::uvec4> leaves = placeMeshTrees(scene);
    const std::size_t indices =
        std::max(topNodeCapacity(scene) + mMeshNodes.size(), leaves.size() / 3);
    if (indices > kTraceMaxNodes)
      return makeError("--curved traced: the scene's BVH needs " + std::to_string(indices) +
                       " nodes or leaf slots, more than the " + std::to_string(kTraceMaxNodes) +
                       " a node reference holds");
    mLeaves = storageBuffer(leaves, "trace leaves");
    if (Status made = makeStaticViews(); !made) return made;
    mCounters = gl::Buffer::create(kTraceCountedLevels * sizeof(std::uint32_t), nullptr,
                                   gl::BufferUsage::Dynamic, "trace ray counters");
    glm::vec3 lo, hi;
    scene.worldBounds(lo, hi);
    mSceneRadius = std::max(0.5f * glm::length(hi - lo), 1e-30f);
  }
  if (Status updated = updateObjects(scene); !updated) return updated;
  mCounts.bytes = mVertices.size() + mTriangles.size() + mNodes.size() +
                  mLeaves.size() + mInstances.size() + mMaterials.size() + mLevels.size() +
                  mTexels.size() + mCounters.size();
  mSceneHash = sceneHash;
  mReady = true;
  return Ok{};
}

void TracedReflections::bind() const {
  gl::bindStorageBuffer(kTraceCountersBinding, mCounters);
  gl::bindImageBuffer(kTraceNodesImage, mNodesView);
  gl::bindImageBuffer(kTraceLeavesImage, mLeavesView);
  gl::bindImageBuffer(kTraceInstancesImage, mInstancesView);
  gl::bindImageBuffer(kTraceVerticesImage, mVerticesView);
  gl::bindImageBuffer(kTraceTrianglesImage, mTrianglesView);
  gl::bindImageBuffer(kTraceTexelsImage, mTexelsView);
  gl::bindBufferTexture(kTraceMaterialsUnit, mMaterialsView);
  gl::bindBufferTexture(kTraceLevelsUnit, mLevelsView);
}

void TracedReflections::clearCounters() {
  if (!mCounters.valid()) return;
  const std::array<std::uint32_t, kTraceCountedLevels> zeros{};
  mCounters.update(0, sizeof zeros, zeros.data());
}

std::array<std::uint64_t, kTraceCountedLevels> TracedReflections::readCounters() const {
  std::array<std::uint64_t, kTraceCountedLevels> out{};
  if (!mCounters.valid()) return out;
  std::array<std::uint32_t, kTraceCountedLevels> raw{};
  mCounters.read(0, sizeof raw, raw.data());
  for (int i = 0; i < kTraceCountedLevels; ++i) out[static_cast<std::size_t>(i)] = raw[static_cast<std::size_t>(i)];
  return out;
}

}  // namespace specula
