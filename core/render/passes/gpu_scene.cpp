// Uploading a Scene to GL (see gpu_scene.h).
#include "core/render/passes/gpu_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "core/base/check.h"
#include "core/base/message_text.h"
#include "core/scene/mipmapped_images.h"

namespace specula {
namespace {

// The interleaved vertex of the shared vertex buffer (56 bytes).
struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 uv0;
  glm::vec2 uv1;
  glm::vec4 color;
};

gl::WrapMode toWrapMode(Wrap wrap) {
  switch (wrap) {
    case Wrap::Repeat: return gl::WrapMode::Repeat;
    case Wrap::ClampToEdge: return gl::WrapMode::ClampToEdge;
    case Wrap::MirroredRepeat: return gl::WrapMode::MirroredRepeat;
  }
  return gl::WrapMode::Repeat;
}

gl::Filter toFilter(TextureFilter filter) {
  return filter == TextureFilter::Nearest ? gl::Filter::Nearest : gl::Filter::Linear;
}

gl::MipmapMode toMipmapMode(MipmapFilter mipmap) {
  switch (mipmap) {
    case MipmapFilter::None: return gl::MipmapMode::None;
    case MipmapFilter::Nearest: return gl::MipmapMode::Nearest;
    case MipmapFilter::Linear: return gl::MipmapMode::Linear;
  }
  return gl::MipmapMode::None;
}

constexpr Wrap kWraps[3] = {Wrap::Repeat, Wrap::ClampToEdge, Wrap::MirroredRepeat};
constexpr TextureFilter kFilters[2] = {TextureFilter::Nearest, TextureFilter::Linear};
constexpr MipmapFilter kMipmaps[3] = {MipmapFilter::None, MipmapFilter::Nearest, MipmapFilter::Linear};
constexpr std::size_t kSamplerCount = 3 * 3 * 2 * 3 * 2;

// The enums' values are their positions in the tables above.
std::size_t samplerIndex(Wrap s, Wrap t, TextureFilter min, MipmapFilter mipmap, TextureFilter mag) {
  const auto at = [](auto value) { return static_cast<std::size_t>(value); };
  return (((at(s) * 3 + at(t)) * 2 + at(min)) * 3 + at(mipmap)) * 2 + at(mag);
}

std::string meshName(const Mesh& mesh, std::size_t index) {
  return mesh.name.empty() ? "meshes[" + std::to_string(index) + "]"
                           : "mesh '" + printableForMessage(mesh.name) + "'";
}

Status checkMesh(const Mesh& mesh, std::size_t index) {
  const std::size_t n = mesh.positions.size();
  auto sizeError = [&](const char* what, std::size_t count) {
    return makeError(meshName(mesh, index) + ": " + std::to_string(count) + " " + what + " for " +
                     std::to_string(n) + " positions");
  };
  if (mesh.normals.size() != n) return sizeError("normals", mesh.normals.size());
  if (!mesh.uv0.empty() && mesh.uv0.size() != n) return sizeError("uv0", mesh.uv0.size());
  if (!mesh.uv1.empty() && mesh.uv1.size() != n) return sizeError("uv1", mesh.uv1.size());
  if (!mesh.colors.empty() && mesh.colors.size() != n) return sizeError("colors", mesh.colors.size());
  if (mesh.indices.size() % 3 != 0) {
    return makeError(meshName(mesh, index) + ": " + std::to_string(mesh.indices.size()) +
                     " indices is not a whole number of triangles");
  }
  for (std::uint32_t i : mesh.indices) {
    if (i >= n) {
      return makeError(meshName(mesh, index) + ": index " + std::to_string(i) + " out of range (" +
                       std::to_string(n) + " positions)");
    }
  }
  return Ok{};
}

Status checkTextureRef(const Scene& scene, const Material& material, std::size_t index,
                       const TextureRef& ref, const char* slot) {
  if (!ref.valid() || static_cast<std::size_t>(ref.image) < scene.images.size()) return Ok{};
  const std::string name = material.name.empty()
                               ? "materials[" + std::to_string(index) + "]"
                               : "material '" + printableForMessage(material.name) + "'";
  return makeError(name + ": " + slot + " refers to image " + std::to_string(ref.image) + " but the scene has " +
                   std::to_string(scene.images.size()) + " images");
}

}  // namespace

GpuLight toGpuLight(const PlacedLight& placed) {
  const Light& light = placed.light;
  GpuLight gpu{};
  float type = 1.0f;
  if (light.type == LightType::Directional) type = 0.0f;
  if (light.type == LightType::Spot) type = 2.0f;
  gpu.position = glm::vec4(placed.position, type);
  gpu.direction = glm::vec4(placed.direction, light.range);
  gpu.radiance = glm::vec4(light.color * light.intensity, 0.0f);
  const float cosOuter = std::cos(light.outerConeAngle);
  const float cosInner = std::cos(light.innerConeAngle);
  gpu.cone = glm::vec4(cosOuter, std::max(1e-4f, cosInner - cosOuter), 0.0f, 0.0f);
  return gpu;
}

Result<std::unique_ptr<GpuScene>> GpuScene::create(const Scene& scene) {
  std::unique_ptr<GpuScene> gpu(new GpuScene());

  // Meshes: validate, then interleave into one vertex and one index buffer.
  std::size_t vertexCount = 0;
  std::size_t indexCount = 0;
  for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
    Status status = checkMesh(scene.meshes[i], i);
    if (!status) return status.error();
    vertexCount += scene.meshes[i].positions.size();
  }
  for (const Mesh& mesh : scene.meshes) indexCount += mesh.indices.size();
  if (vertexCount > static_cast<std::size_t>(INT32_MAX) || indexCount > static_cast<std::size_t>(INT32_MAX)) {
    return makeError("scene too large: " + std::to_string(vertexCount) + " vertices, " +
                     std::to_string(indexCount) + " indices (at most 2^31 - 1 of each)");
  }
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
  vertices.reserve(vertexCount);
  indices.reserve(indexCount);
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const Mesh& mesh = scene.meshes[m];
    GpuMeshRange range;
    range.firstIndex = indices.size();
    range.indexCount = static_cast<int>(mesh.indices.size());
    range.baseVertex = static_cast<int>(vertices.size());
    range.levels = {LodLevel{range.firstIndex, mesh.indices.size(), 0.0f}};
    // From the positions themselves: meshes built in memory may leave boundsMin/Max unset.
    glm::vec3 lo = mesh.positions.empty() ? glm::vec3(0.0f) : mesh.positions[0], hi = lo;
    for (const glm::vec3& p : mesh.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    range.centre = 0.5f * (lo + hi);
    for (const glm::vec3& p : mesh.positions)
      range.radius = std::max(range.radius, glm::length(p - range.centre));
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      Vertex vertex;
      vertex.position = mesh.positions[v];
      vertex.normal = mesh.normals[v];
      vertex.uv0 = mesh.uv0.empty() ? glm::vec2(0.0f) : mesh.uv0[v];
      vertex.uv1 = mesh.uv1.empty() ? glm::vec2(0.0f) : mesh.uv1[v];
      vertex.color = mesh.colors.empty() ? glm::vec4(1.0f) : mesh.colors[v];
      vertices.push_back(vertex);
    }
    indices.insert(indices.end(), mesh.indices.begin(), mesh.indices.end());
    gpu->mMeshes.push_back(std::move(range));
  }
  gpu->mVertices = gl::Buffer::create(vertices.size() * sizeof(Vertex), vertices.data(),
                                      gl::BufferUsage::Static, "scene vertices");
  gpu->mIndices = gl::Buffer::create(indices.size() * sizeof(std::uint32_t), indices.data(),
                                     gl::BufferUsage::Static, "scene indices");
  gpu->mVertexArray = gl::VertexArray::create("scene vertex array");
  gl::VertexArray& vao = gpu->mVertexArray;
  vao.setVertexBuffer(0, gpu->mVertices, 0, static_cast<int>(sizeof(Vertex)));
  vao.setAttribute(kAttribPosition, 0, gl::VertexFormat::Float3, offsetof(Vertex, position));
  vao.setAttribute(kAttribNormal, 0, gl::VertexFormat::Float3, offsetof(Vertex, normal));
  vao.setAttribute(kAttribUv0, 0, gl::VertexFormat::Float2, offsetof(Vertex, uv0));
  vao.setAttribute(kAttribUv1, 0, gl::VertexFormat::Float2, offsetof(Vertex, uv1));
  vao.setAttribute(kAttribColor, 0, gl::VertexFormat::Float4, offsetof(Vertex, color));
  vao.setIndexBuffer(gpu->mIndices);

  // Images: sRGB-encoded 8-bit colour, decoded to linear by the sampler before filtering.
  // Mipmaps come from glGenerateTextureMipmap, which filters in linear space for sRGB formats
  // (the reference tracer builds the same chain: core/trace/texture_sampling.h).
  const std::vector<bool> mipmapped = mipmappedImages(scene);
  for (std::size_t i = 0; i < scene.images.size(); ++i) {
    const ImageData& data = scene.images[i];
    const std::string label =
        data.name.empty() ? "images[" + std::to_string(i) + "]" : printableForMessage(data.name);
    const std::size_t expected =
        static_cast<std::size_t>(std::max(data.width, 0)) * static_cast<std::size_t>(std::max(data.height, 0)) * 4;
    if (data.rgba.size() != expected || expected == 0) {
      return makeError("image '" + label + "': " + std::to_string(data.rgba.size()) + " bytes for " +
                       std::to_string(data.width) + "x" + std::to_string(data.height) + " RGBA pixels");
    }
    const int levels = mipmapped[i] ? gl::fullMipLevels(data.width, data.height) : 1;
    Result<gl::Texture> texture = gl::Texture::create2D(
        {data.width, data.height, levels, gl::TextureFormat::SRGB8_ALPHA8, label});
    if (!texture) return texture.error();
    texture->upload(0, 0, 0, data.width, data.height, gl::PixelType::RGBA8, data.rgba.data());
    if (levels > 1) texture->generateMipmaps();
    gpu->mImages.push_back(std::move(texture).value());
  }
  Result<gl::Texture> white =
      gl::Texture::create2D({1, 1, 1, gl::TextureFormat::SRGB8_ALPHA8, "white"});
  if (!white) return white.error();
  const std::uint8_t whitePixel[4] = {255, 255, 255, 255};
  white->upload(0, 0, 0, 1, 1, gl::PixelType::RGBA8, whitePixel);
  gpu->mWhite = std::move(white).value();

  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i];
    Status status = checkTextureRef(scene, m, i, m.baseColorTexture, "baseColorTexture");
    if (status) status = checkTextureRef(scene, m, i, m.emissiveTexture, "emissiveTexture");
    if (!status) return status.error();
  }

  gpu->mSamplers.resize(kSamplerCount);
  for (Wrap s : kWraps)
    for (Wrap t : kWraps)
      for (TextureFilter min : kFilters)
        for (MipmapFilter mipmap : kMipmaps)
          for (TextureFilter mag : kFilters) {
            gl::SamplerDesc desc;
            desc.wrapS = toWrapMode(s);
            desc.wrapT = toWrapMode(t);
            desc.minFilter = toFilter(min);
            desc.mipmap = toMipmapMode(mipmap);
            desc.magFilter = toFilter(mag);
            gpu->mSamplers[samplerIndex(s, t, min, mipmap, mag)] = gl::Sampler::create(desc);
          }
  gpu->updateLights({});
  return gpu;
}

void GpuScene::buildLod(const Scene& scene) {
  if (mLodBuilt) return;
  mLodBuilt = true;
  // Every level's indices behind the mesh's own (level 0, unchanged), in one new buffer.
  std::vector<std::uint32_t> indices;
  for (std::size_t m = 0; m < mMeshes.size() && m < scene.meshes.size(); ++m) {
    const Mesh& mesh = scene.meshes[m];
    MeshLodChain chain = buildLodChain(mesh.positions, mesh.indices);
    // Draw offsets are 32-bit: a chain that would not fit leaves its mesh at full detail.
    if (indices.size() + chain.indices.size() > static_cast<std::size_t>(INT32_MAX))
      chain = MeshLodChain{mesh.indices, {LodLevel{0, mesh.indices.size(), 0.0f}}};
    GpuMeshRange& range = mMeshes[m];
    range.firstIndex = indices.size();
    range.levels = std::move(chain.levels);
    for (LodLevel& level : range.levels) level.firstIndex += range.firstIndex;
    indices.insert(indices.end(), chain.indices.begin(), chain.indices.end());
  }
  mIndices = gl::Buffer::create(indices.size() * sizeof(std::uint32_t), indices.data(),
                                gl::BufferUsage::Static, "scene indices with LOD levels");
  mVertexArray.setIndexBuffer(mIndices);
}

std::size_t GpuScene::lodLevelCount() const {
  std::size_t count = 0;
  for (const GpuMeshRange& range : mMeshes) count += range.levels.size() - 1;
  return count;
}

Status GpuScene::checkMatches(const Scene& scene) const {
  if (scene.meshes.size() != mMeshes.size() || scene.images.size() != mImages.size()) {
    return makeError("the scene changed since its upload (" + std::to_string(scene.meshes.size()) +
                     " meshes and " + std::to_string(scene.images.size()) + " images now, " +
                     std::to_string(mMeshes.size()) + " and " + std::to_string(mImages.size()) +
                     " uploaded): create a new SceneRenderer");
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& object = scene.objects[i];
    if (object.mesh < 0 || static_cast<std::size_t>(object.mesh) >= mMeshes.size()) {
      return makeError("objects[" + std::to_string(i) + "]: mesh " + std::to_string(object.mesh) +
                       " does not exist (" + std::to_string(mMeshes.size()) + " meshes)");
    }
  }
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i];
    Status status = checkTextureRef(scene, m, i, m.baseColorTexture, "baseColorTexture");
    if (status) status = checkTextureRef(scene, m, i, m.emissiveTexture, "emissiveTexture");
    if (!status) return status;
  }
  return Ok{};
}

void GpuScene::updateLights(const std::vector<PlacedLight>& lights) {
  std::vector<GpuLight> data;
  data.reserve(lights.size());
  for (const PlacedLight& light : lights) data.push_back(toGpuLight(light));
  if (mLights.valid() && data.size() == mLightData.size() &&
      std::equal(data.begin(), data.end(), mLightData.begin(), [](const GpuLight& a, const GpuLight& b) {
        return a.position == b.position && a.direction == b.direction &&
               a.radiance == b.radiance && a.cone == b.cone;
      })) {
    return;  // unchanged (static lights): no upload, so no wait for passes still reading it
  }
  const std::size_t bytes = data.size() * sizeof(GpuLight);
  if (!mLights.valid() || mLights.size() < bytes) {
    // Grow geometrically so animated light counts do not reallocate every frame.
    const std::size_t capacity = std::max<std::size_t>(bytes, 2 * mLights.size());
    mLights = gl::Buffer::create(std::max<std::size_t>(capacity, sizeof(GpuLight)), nullptr,
                                 gl::BufferUsage::Dynamic, "scene lights");
  }
  mLights.update(0, bytes, data.data());
  mLightCount = static_cast<int>(data.size());
  mLightData = std::move(data);
}

const gl::Sampler& GpuScene::sampler(const TextureRef& ref) const {
  return mSamplers[samplerIndex(ref.wrapS, ref.wrapT, ref.minFilter, ref.mipmap, ref.magFilter)];
}

}  // namespace specula
