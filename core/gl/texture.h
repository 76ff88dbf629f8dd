// Texture (2D, immutable storage via glTextureStorage2D) and Sampler objects. Free of GL headers.
// Pixel rows are uploaded in the order given: row 0 of the data lands at t = 0 (the start of
// the texture's T axis), which is what glTF's top-left uv origin wants (core/SHADING.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/base/result.h"
#include "core/gl/types.h"

namespace specula::gl {

struct TextureDesc {
  int width = 1;
  int height = 1;
  int levels = 1;  // mipmap levels allocated; 1 = base level only
  TextureFormat format = TextureFormat::RGBA8;
  std::string label;  // names it in KHR_debug messages and errors
};

// The levels of a full mipmap chain down to 1x1: 1 + floor(log2(max(width, height))).
int fullMipLevels(int width, int height);

class Texture {
 public:
  Texture() = default;

  // Fails (with the label in the message) when the size is outside 1..GL_MAX_TEXTURE_SIZE or
  // levels exceed what the size allows. The texture's own filter is linear with no mipmaps, so
  // it is complete without a Sampler; bind a Sampler to choose wrap and filter per use.
  static Result<Texture> create2D(const TextureDesc& desc);

  // Writes a w x h block at (x, y) of `level`; `data` holds w * h pixels of `type`, rows
  // tightly packed. Precondition: the block lies inside the level.
  void upload(int level, int x, int y, int w, int h, PixelType type, const void* data);
  // Reads a whole level into `dst`, which holds `bytes` (at least levelWidth * levelHeight pixels
  // of `type`). Rows come back in GL order (row 0 = t = 0 = the bottom of a rendered image).
  void download(int level, PixelType type, void* dst, std::size_t bytes) const;
  void generateMipmaps();
  // Copies the whole of `source` (this texture's format) into level 0 at (x, y).
  // Precondition: it fits.
  void copyFrom(const Texture& source, int x, int y);

  bool valid() const { return mName.get() != 0; }
  std::uint32_t id() const { return mName.get(); }
  int width() const { return mWidth; }
  int height() const { return mHeight; }
  int levels() const { return mLevels; }
  TextureFormat format() const { return mFormat; }
  // Storage of every level at bytesPerTexel (what liveObjects() counts for it).
  std::size_t bytes() const { return static_cast<std::size_t>(mName.bytes()); }

 private:
  detail::UniqueName<ObjectKind::Texture, detail::deleteTexture> mName;
  int mWidth = 0;
  int mHeight = 0;
  int mLevels = 0;
  TextureFormat mFormat = TextureFormat::RGBA8;
};

struct SamplerDesc {
  Filter minFilter = Filter::Linear;
  Filter magFilter = Filter::Linear;
  MipmapMode mipmap = MipmapMode::None;
  WrapMode wrapS = WrapMode::Repeat;
  WrapMode wrapT = WrapMode::Repeat;
  WrapMode wrapR = WrapMode::Repeat;
  float maxAnisotropy = 1.0f;  // 1 = off
};

class Sampler {
 public:
  Sampler() = default;
  static Sampler create(const SamplerDesc& desc, std::string_view label = {});

  bool valid() const { return mName.get() != 0; }
  std::uint32_t id() const { return mName.get(); }
  const SamplerDesc& desc() const { return mDesc; }

 private:
  detail::UniqueName<ObjectKind::Sampler, detail::deleteSampler> mName;
  SamplerDesc mDesc;
};

}  // namespace specula::gl
