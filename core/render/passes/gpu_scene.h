// GpuScene: a Scene's meshes, images, samplers and lights uploaded to GL, shared by every pass
// that draws the scene (the main view, mirror views, sphere maps, environment-map faces, the
// plain pass).
// Depends on core/gl and core/scene; includes no GL header.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "core/base/result.h"
#include "core/gl/buffer.h"
#include "core/gl/texture.h"
#include "core/gl/vertex_array.h"
#include "core/scene/mesh_lod.h"
#include "core/scene/scene.h"

namespace specula {

// Vertex attribute locations of every scene-drawing shader.
inline constexpr int kAttribPosition = 0;  // vec3, local space
inline constexpr int kAttribNormal = 1;    // vec3, local space
inline constexpr int kAttribUv0 = 2;       // vec2 (0 when the mesh has none)
inline constexpr int kAttribUv1 = 3;       // vec2 (0 when the mesh has none)
inline constexpr int kAttribColor = 4;     // vec4 linear RGBA (1 when the mesh has none)

// Shader-storage binding of the light array (GpuLight[] in the shaders).
inline constexpr int kLightBufferBinding = 0;

// Where one Mesh lies in the shared vertex and index buffers.
struct GpuMeshRange {
  std::size_t firstIndex = 0;  // the full mesh (LOD level 0)
  int indexCount = 0;
  int baseVertex = 0;
  // The mesh's LOD chain (core/scene/mesh_lod.h), firstIndex into the shared index buffer:
  // levels[0] is the range above; a mesh that is not simplified, or any mesh before
  // GpuScene::buildLod(), has that level only.
  std::vector<LodLevel> levels;
  // Local-space bounding sphere of the positions (the LOD choice's distance).
  glm::vec3 centre{0.0f};
  float radius = 0.0f;
};

// One light as the shaders read it (std430, 64 bytes).
struct GpuLight {
  glm::vec4 position;   // xyz: world position; w: 0 directional, 1 point, 2 spot
  glm::vec4 direction;  // xyz: unit world direction the light travels; w: range (0 = infinite)
  glm::vec4 radiance;   // rgb: colour * intensity; w: unused
  glm::vec4 cone;       // x: cos(outer); y: max(1e-4, cos(inner) - cos(outer)); zw: unused
};
GpuLight toGpuLight(const PlacedLight& light);

class GpuScene {
 public:
  // Uploads every mesh into one vertex and one index buffer and every image as an
  // SRGB8_ALPHA8 texture (row 0 at t = 0): one level, or a full mip chain made by
  // glGenerateTextureMipmap when a material samples it with a mipmap filter. Fails on inconsistent
  // meshes (attribute counts, indices out of range), unusable images (size, byte count) and
  // material texture references to missing images. No LOD chain is built here: buildLod() does,
  // the first time LOD is used. Precondition: a current context.
  static Result<std::unique_ptr<GpuScene>> create(const Scene& scene);

  // Builds every mesh's LOD chain (buildLodChain) and uploads the index buffer again with the
  // levels behind each mesh's indices; nothing the second time. Simplification is most of a
  // dense mesh's load (about nine tenths for 1M triangles, docs/memory.md), and a scene drawn
  // without LOD never needs it. `scene` must be the one given to create() (checkMatches()).
  void buildLod(const Scene& scene);
  bool lodBuilt() const { return mLodBuilt; }
  // Simplified levels over every mesh (levels beyond level 0): 0 before buildLod().
  std::size_t lodLevelCount() const;

  // Checks that `scene` is still the one uploaded (same meshes and images) before a draw.
  Status checkMatches(const Scene& scene) const;

  // Rewrites the light buffer (grows it when needed). No fixed light limit.
  void updateLights(const std::vector<PlacedLight>& lights);

  const gl::VertexArray& vertexArray() const { return mVertexArray; }
  const GpuMeshRange& mesh(int index) const { return mMeshes[static_cast<std::size_t>(index)]; }
  std::size_t meshCount() const { return mMeshes.size(); }
  // The texture of Scene::images[index]; precondition: 0 <= index < imageCount().
  const gl::Texture& image(int index) const { return mImages[static_cast<std::size_t>(index)]; }
  std::size_t imageCount() const { return mImages.size(); }
  // 1x1 white (sRGB 255 = linear 1): bound where a material has no texture.
  const gl::Texture& whiteTexture() const { return mWhite; }
  // The sampler for `ref`'s wrap modes and filters (core/SHADING.md "Texture filtering"). A
  // default TextureRef (no texture) gets linear filtering, no mipmaps, repeat.
  const gl::Sampler& sampler(const TextureRef& ref) const;
  const gl::Buffer& lightBuffer() const { return mLights; }
  int lightCount() const { return mLightCount; }
  // The lights of the last updateLights(), as uploaded.
  const std::vector<GpuLight>& lights() const { return mLightData; }

 private:
  GpuScene() = default;

  gl::Buffer mVertices;
  gl::Buffer mIndices;
  gl::VertexArray mVertexArray;
  std::vector<GpuMeshRange> mMeshes;
  bool mLodBuilt = false;
  std::vector<gl::Texture> mImages;
  gl::Texture mWhite;
  // Every combination, made up front (108 small objects): [samplerIndex(wrapS, wrapT, min,
  // mipmap, mag)] in gpu_scene.cpp.
  std::vector<gl::Sampler> mSamplers;
  gl::Buffer mLights;
  std::vector<GpuLight> mLightData;
  int mLightCount = 0;
};

}  // namespace specula
