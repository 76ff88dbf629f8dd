// Cube map textures (see cube_texture.h).
#include "core/gl/cube_texture.h"

#include <epoxy/gl.h>

#include "core/base/check.h"
#include "core/gl/gl_enums.h"
#include "core/gl/out_of_memory.h"
#include "core/gl/pipeline.h"

namespace specula::gl {

Result<CubeTexture> CubeTexture::create(int size, TextureFormat format, const std::string& label,
                                        int levels) {
  const int maxSize = maxTextureSize();
  if (size < 1 || size > maxSize) {
    return makeError("cube map '" + label + "': size " + std::to_string(size) + " is outside 1.." +
                     std::to_string(maxSize));
  }
  int maxLevels = 1;
  while ((size >> maxLevels) > 0) ++maxLevels;
  if (levels < 1 || levels > maxLevels) {
    return makeError("cube map '" + label + "': " + std::to_string(levels) +
                     " mipmap levels is outside 1.." + std::to_string(maxLevels));
  }
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
  GLuint id = 0;
  glCreateTextures(GL_TEXTURE_CUBE_MAP, 1, &id);
  beginAllocation();
  glTextureStorage2D(id, levels, toGL(format), size, size);
  if (takeOutOfMemory()) {
    glDeleteTextures(1, &id);
    return makeError("cube map '" + label + "': out of GPU memory for 6 faces of " +
                     std::to_string(size) + "x" + std::to_string(size) + " texels");
  }
  glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
  glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(id, GL_TEXTURE_MAX_LEVEL, levels - 1);
  glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTextureParameteri(id, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  if (!label.empty()) glObjectLabel(GL_TEXTURE, id, static_cast<GLsizei>(label.size()), label.data());
  CubeTexture texture;
  texture.mSize = size;
  texture.mLevels = levels;
  texture.mFormat = format;
  texture.mName = detail::UniqueName<ObjectKind::CubeTexture, detail::deleteTexture>(
      id, static_cast<std::int64_t>(texture.bytes()));
  return texture;
}

void CubeTexture::copyFace(int face, const Texture& source) {
  SPECULA_CHECK(valid() && face >= 0 && face < kCubeFaces);
  SPECULA_CHECK(source.width() == mSize && source.height() == mSize && source.format() == mFormat);
  // A cube map's faces are the layers 0..5 of its image (GL 4.3 glCopyImageSubData).
  glCopyImageSubData(source.id(), GL_TEXTURE_2D, 0, 0, 0, 0, id(), GL_TEXTURE_CUBE_MAP, 0, 0, 0,
                     face, mSize, mSize, 1);
}

void CubeTexture::generateMipmaps() {
  SPECULA_CHECK(valid());
  if (mLevels > 1) glGenerateTextureMipmap(id());
}

void CubeTexture::clear(const float rgba[4]) {
  SPECULA_CHECK(valid());
  glClearTexImage(id(), 0, GL_RGBA, GL_FLOAT, rgba);
}

void CubeTexture::downloadFace(int face, PixelType type, void* dst, std::size_t bytes) const {
  SPECULA_CHECK(valid() && face >= 0 && face < kCubeFaces);
  const std::size_t texels = static_cast<std::size_t>(mSize) * static_cast<std::size_t>(mSize);
  SPECULA_CHECK(bytes >= texels * static_cast<std::size_t>(bytesPerPixel(type)));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  // A cube map's faces are the layers (z) of its image.
  glGetTextureSubImage(id(), 0, 0, 0, face, mSize, mSize, 1, pixelFormatOf(type), pixelTypeOf(type),
                       static_cast<GLsizei>(bytes), dst);
}

void bindCubeTexture(int unit, const CubeTexture& texture) {
  SPECULA_CHECK(texture.valid() && unit >= 0);
  glBindTextureUnit(static_cast<GLuint>(unit), texture.id());
}

}  // namespace specula::gl
