// TracedReflections: the traced method for curved reflectors (RenderSettings::curved = Traced).
// The scene is rasterized as with every other method; on a curved reflector's pixels the forward
// shader's LOOKUP 7 variant (shaders/trace.glsl) traces the mirror ray through the scene and
// shades its hits by core/SHADING.md, through further reflectors of either kind up to the
// remaining depth. This class owns what that shader reads: a two-level BVH (core/trace/bvh.h,
// one tree per mesh in its local space, built once, and a top level over the objects' world
// boxes, refit when only the objects move), the vertices, triangles, materials, decoded-texture
// texels and the per-level ray counters, as buffers (TraceBuffers below) that the shader reads
// through buffer textures (gl::BufferTexture) where it reads them at per-pixel indices.
// Depends on core/trace, core/render, core/gl, core/scene and core/image; includes no GL
// header.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "core/base/result.h"
#include "core/gl/buffer.h"
#include "core/gl/buffer_texture.h"
#include "core/render/passes/forward_pass.h"
#include "core/scene/scene.h"
#include "core/trace/bvh.h"

namespace specula {

// Storage-buffer bindings of shaders/trace.glsl (the light buffer keeps binding 0).
enum TraceBinding : int {
  kTraceCountersBinding = 9,
};
// Image units of its buffer images: what the traversal and the shading of every hit read.
enum TraceImageUnit : int {
  kTraceNodesImage = 0,
  kTraceLeavesImage = 1,
  kTraceInstancesImage = 2,
  kTraceVerticesImage = 3,
  kTraceTrianglesImage = 4,
  kTraceTexelsImage = 5,
};
// Texture units of its buffer textures (units 0 to 4 are the forward shader's own).
enum TraceTextureUnit : int {
  kTraceMaterialsUnit = 5,
  kTraceLevelsUnit = 6,
};
// What the LOOKUP 7 fragment shader needs: 2 storage buffers (the lights and the counters), 7
// texture units and 6 image units. OpenGL 4.5 promises 8, 16 and 8; update() refuses a context
// with fewer.
inline constexpr int kTraceStorageBlocks = 2;
inline constexpr int kTraceTextureUnits = 7;
inline constexpr int kTraceImageUnits = 6;
// Whether the current GL offers the traced method's storage buffers, texture and image units;
// checkTraceLimits says which one falls short.
bool tracingSupported();
Status checkTraceLimits();
// Ray counters per level (trace.glsl TRACE_COUNTED_LEVELS; deeper rays count in the last).
inline constexpr int kTraceCountedLevels = 16;

// A node of the BVH as trace.glsl's walks hold it: first << kTraceCountBits | count of its
// record (BvhNode), so that a leaf's slots are known without fetching it.
inline constexpr std::uint32_t kTraceCountBits = 3;
static_assert(kBvhMaxLeaf < (1 << kTraceCountBits));
inline constexpr std::size_t kTraceMaxNodes = std::size_t{1} << (32 - kTraceCountBits);
std::uint32_t traceNodeRef(std::uint32_t first, std::uint32_t count);

// The std430 records of trace.glsl, field for field.


struct TraceInstanceRecord {
  glm::mat4 world{1.0f};
  glm::mat4 inverseWorld{1.0f};
  glm::mat4 normalMatrix{1.0f};
  glm::vec4 tint{1.0f, 1.0f, 1.0f, 0.0f};  // w: r
  glm::vec4 plane{0.0f};
  std::uint32_t root = 0;  // the mesh's root as a node reference (traceNodeRef)
  std::uint32_t firstTriangle = 0;
  std::uint32_t material = 0;
  std::uint32_t flags = 0;
  float roughness = 0.0f;
  float winding = 1.0f;
  std::uint32_t object = 0;
  std::uint32_t pad = 0;
};
static_assert(sizeof(TraceInstanceRecord) == 256);

struct TraceVertexRecord {
  glm::vec4 position{0.0f};
  glm::vec4 normal{0.0f};
  glm::vec4 uv{0.0f};
  glm::vec4 color{1.0f};
};

struct TraceTextureRecord {
  glm::vec4 row0{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec4 row1{0.0f, 1.0f, 0.0f, 0.0f};
  std::int32_t level = -1;
  std::int32_t levels = 0;
  std::int32_t texCoord = 0;
  std::int32_t wrapS = 0;
  std::int32_t wrapT = 0;
  std::int32_t magFilter = 1;
  std::int32_t minFilter = 1;
  std::int32_t mipmap = 0;
};
static_assert(sizeof(TraceTextureRecord) == 64);

struct TraceMaterialRecord {
  glm::vec4 baseColor{1.0f};
  glm::vec4 emissive{0.0f};
  TraceTextureRecord baseColorTexture;
  TraceTextureRecord emissiveTexture;
};
static_assert(sizeof(TraceMaterialRecord) == 160);

struct TraceLevelRecord {
  std::uint32_t offset = 0;
  std::int32_t width = 0;
  std::int32_t height = 0;
  std::int32_t pad = 0;
};

inline constexpr std::uint32_t kTracePlanar = 1u;
inline constexpr std::uint32_t kTraceCurved = 2u;
inline constexpr std::uint32_t kTraceDoubleSided = 4u;
inline constexpr std::uint32_t kTraceUnlit = 8u;
inline constexpr std::uint32_t kTraceConvex = 16u;  // single-sided and meshConvex()

// Whether every vertex of `mesh` lies on or behind the plane of every one of its triangles (to
// 1e-5 of its size; triangles of area under 1e-7 of its size squared have no plane and are
// left out): a convex surface, open or closed, with its faces outwards. False for a
// mesh of more than `maxWork` vertex-plane tests (the check is O(triangles x vertices)).
bool meshConvex(const Mesh& mesh, std::size_t maxWork = 50'000'000);

// What the traced method holds and did, for FrameStats.
struct TraceCounts {
  int instances = 0;
  int triangles = 0;
  int topNodes = 0;
  int meshNodes = 0;
  std::size_t bytes = 0;  // every buffer
  int builds = 0;         // top-level builds since created (a changed set of objects)
  int refits = 0;         // top-level refits (the objects moved)
};

class TracedReflections {
 public:
  // Makes the buffers for `scene` on first use, and on a change of its state (`sceneHash`,
  // sceneStateHash: world matrices, materials, reflectors) rewrites the instances and materials
  // and refits (same objects) or rebuilds the top level. The meshes' trees are built once: the
  // scene's meshes never change for one renderer. `glossSamples`: paths per fragment where a
  // glossy reflector can be met (core/SHADING.md "Glossy lobe"; RenderSettings::traceSamples);
  // 0: every reflector is a perfect mirror (RenderSettings::gloss off).
  Status update(const Scene& scene, std::uint64_t sceneHash, int glossSamples);
  // Frees every buffer; the next update() builds again.
  void release();
  bool ready() const { return mReady; }

  // Per Scene::objects index: the Traced lookup for curved reflectors, None otherwise.
  const std::vector<ReflectionInput>& inputs() const { return mInputs; }
  // Binds the buffers (as images, textures and a storage buffer) for a LOOKUP 7 draw.
  void bind() const;
  // Zeroes the ray counters (once per frame, before the first traced draw).
  void clearCounters();
  // Rays traced since clearCounters(), per level (index 0 = rays of level-1 reflections).
  std::array<std::uint64_t, kTraceCountedLevels> readCounters() const;

  // Shader inputs: the top level's node count (0: nothing to hit), the scene's bounding radius
  // (ray offsets), each object's instance (-1 when it is not drawn), the paths per fragment.
  std::uint32_t topNodes() const { return mTopNodes; }
  float sceneRadius() const { return mSceneRadius; }
  int instanceOf(int object) const;
  // The first triangle of Scene::meshes[mesh] in the triangle buffer.
  std::uint32_t firstTriangleOf(int mesh) const {
    return mMeshFirstTriangle[static_cast<std::size_t>(mesh)];
  }
  int samples() const { return glossy() ? mGlossSamples : 1; }
  // Variant bits: a glossy reflector exists (paths sample lobes), a texture needs a level of
  // detail (rays carry cones).
  bool glossy() const { return mGlossyScene && mGlossSamples > 0; }
  bool cones() const { return mCones; }
  const TraceCounts& counts() const { return mCounts; }

 private:
  void buildMeshes(const Scene& scene);
  void buildTextures(const Scene& scene);
  Status updateObjects(const Scene& scene);
  std::vector<glm::uvec4> placeMeshTrees(const Scene& scene);
  Status makeStaticViews();
  // (Re)makes the buffer-texture view of `buffer` in `view`.
  static Status makeView(gl::BufferTexture& view, const gl::Buffer& buffer,
                         gl::BufferTexelFormat format, std::string_view label);

  bool mReady = false;
  std::uint64_t mSceneHash = 0;
  // CPU copies: mesh trees (local space) and their place in the node array.
  std::vector<Bvh> mMeshTrees;
  std::vector<std::uint32_t> mMeshRoot;           // per mesh, its root as a node reference
  std::vector<std::uint32_t> mMeshFirstTriangle;  // per mesh, into the triangle array
  std::vector<bool> mMeshConvex;                  // meshConvex, per mesh
  std::vector<BvhNode> mMeshNodes;                // every mesh tree, absolute indices
  Bvh mTop;
  std::vector<int> mInstanceObjects;  // instance -> Scene::objects index
  std::vector<int> mObjectInstance;   // Scene::objects index -> instance or -1
  std::vector<ReflectionInput> mInputs;
  std::uint32_t mTopNodes = 0;
  float mSceneRadius = 1.0f;
  bool mGlossyScene = false;  // a reflecting instance has roughness > 0
  bool mCones = false;
  int mGlossSamples = 16;     // 0: gloss off
  TraceCounts mCounts;

  gl::Buffer mNodes, mInstances, mVertices, mTriangles, mMaterials, mLevels, mTexels;
  gl::Buffer mCounters;
  gl::Buffer mLeaves;  // per leaf slot of the meshes' trees: its triangle's corners (trace.glsl)
  gl::BufferTexture mNodesView, mInstancesView, mVerticesView, mTrianglesView,
      mLeavesView, mTexelsView, mMaterialsView, mLevelsView;
};

}  // namespace specula
