// CubeTexture: a cube map with immutable storage (glTextureStorage2D on GL_TEXTURE_CUBE_MAP),
// filled face by face by copying from a 2D texture of the same size and format, for the
// environment maps of curved reflectors (core/render/curved/cube_reflections.h). Free of GL
// headers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/base/result.h"
#include "core/gl/texture.h"
#include "core/gl/types.h"

namespace specula::gl {

// Faces in GL order: +X, -X, +Y, -Y, +Z, -Z (GL_TEXTURE_CUBE_MAP_POSITIVE_X + face).
inline constexpr int kCubeFaces = 6;

class CubeTexture {
 public:
  CubeTexture() = default;

  // A size x size cube map, one mipmap level, linear filtering. Also turns on seamless cube
  // filtering for the context (GL_TEXTURE_CUBE_MAP_SEAMLESS): without it bilinear lookups near
  // a face edge clamp inside the face and show the seams. Fails outside 1..max texture size.
  // levels > 1 allocates a mipmap chain (trilinear filtering; generateMipmaps() fills it),
  // at most 1 + log2(size).
  static Result<CubeTexture> create(int size, TextureFormat format, const std::string& label,
                                    int levels = 1);

  // Copies the whole of `source` (size x size, this texture's format) into face `face`.
  void copyFace(int face, const Texture& source);
  // Box-filters level 0 down the chain, face by face (glGenerateTextureMipmap).
  void generateMipmaps();
  // Fills every face with one colour (RGBA float; any colour format).
  void clear(const float rgba[4]);
  // Reads face `face` (size x size texels, row 0 at the bottom as GL stores it) into `dst`,
  // which holds at least `bytes` bytes, as `type`. For tests and tools.
  void downloadFace(int face, PixelType type, void* dst, std::size_t bytes) const;

  bool valid() const { return mName.get() != 0; }
  std::uint32_t id() const { return mName.get(); }
  int size() const { return mSize; }
  int levels() const { return mLevels; }
  TextureFormat format() const { return mFormat; }
  std::size_t bytes() const {  // every level
    std::size_t texels = 0;
    for (int l = 0, s = mSize; l < mLevels; ++l, s = s > 1 ? s / 2 : 1)
      texels += static_cast<std::size_t>(s) * static_cast<std::size_t>(s);
    return static_cast<std::size_t>(kCubeFaces) * texels *
           static_cast<std::size_t>(bytesPerTexel(mFormat));
  }

 private:
  detail::UniqueName<ObjectKind::CubeTexture, detail::deleteTexture> mName;
  int mSize = 0;
  int mLevels = 1;
  TextureFormat mFormat = TextureFormat::RGBA16F;
};

// Binds `texture` to texture unit `unit` (its cube target).
void bindCubeTexture(int unit, const CubeTexture& texture);

}  // namespace specula::gl
