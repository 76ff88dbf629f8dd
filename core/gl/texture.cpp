// Texture and Sampler objects (see texture.h).
#include "core/gl/texture.h"

#include <algorithm>

#include <epoxy/gl.h>

#include "core/base/check.h"
#include "core/gl/gl_enums.h"
#include "core/gl/out_of_memory.h"
#include "core/gl/pipeline.h"

namespace specula::gl {

void detail::deleteTexture(std::uint32_t name) { glDeleteTextures(1, &name); }
void detail::deleteSampler(std::uint32_t name) { glDeleteSamplers(1, &name); }

int fullMipLevels(int width, int height) {
  int levels = 1;
  for (int size = std::max(width, height); size > 1; size /= 2) ++levels;
  return levels;
}

namespace {

// Every level of the mipmap chain at the format's nominal texel size.
std::size_t storageBytes(const TextureDesc& desc) {
  std::size_t total = 0;
  for (int level = 0; level < desc.levels; ++level) {
    total += static_cast<std::size_t>(std::max(1, desc.width >> level)) *
             static_cast<std::size_t>(std::max(1, desc.height >> level)) *
             static_cast<std::size_t>(bytesPerTexel(desc.format));
  }
  return total;
}

}  // namespace

Result<Texture> Texture::create2D(const TextureDesc& desc) {
  const int maxSize = maxTextureSize();
  const std::string name = desc.label.empty() ? "texture" : "texture '" + desc.label + "'";
  if (desc.width < 1 || desc.height < 1 || desc.width > maxSize || desc.height > maxSize) {
    return makeError(name + ": size " + std::to_string(desc.width) + "x" +
                     std::to_string(desc.height) + " is outside 1.." + std::to_string(maxSize));
  }
  if (desc.levels < 1 || desc.levels > fullMipLevels(desc.width, desc.height)) {
    return makeError(name + ": " + std::to_string(desc.levels) + " mipmap levels do not fit " +
                     std::to_string(desc.width) + "x" + std::to_string(desc.height));
  }
  GLuint id = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &id);
  beginAllocation();
  glTextureStorage2D(id, desc.levels, toGL(desc.format), desc.width, desc.height);
  if (takeOutOfMemory()) {
    glDeleteTextures(1, &id);
    return makeError(name + ": out of GPU memory for " + std::to_string(desc.width) + "x" +
                     std::to_string(desc.height) + " texels");
  }
  // Complete on its own, whatever sampler (if any) is bound with it.
  glTextureParameteri(id, GL_TEXTURE_MIN_FILTER,
                      desc.levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
  glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(id, GL_TEXTURE_MAX_LEVEL, desc.levels - 1);
  if (!desc.label.empty()) {
    glObjectLabel(GL_TEXTURE, id, static_cast<GLsizei>(desc.label.size()), desc.label.data());
  }
  Texture texture;
  texture.mName = detail::UniqueName<ObjectKind::Texture, detail::deleteTexture>(
      id, static_cast<std::int64_t>(storageBytes(desc)));
  texture.mWidth = desc.width;
  texture.mHeight = desc.height;
  texture.mLevels = desc.levels;
  texture.mFormat = desc.format;
  return texture;
}

void Texture::upload(int level, int x, int y, int w, int h, PixelType type, const void* data) {
  SPECULA_CHECK(valid() && level >= 0 && level < mLevels);
  SPECULA_CHECK(x >= 0 && y >= 0 && x + w <= std::max(1, mWidth >> level) &&
                y + h <= std::max(1, mHeight >> level));
  // Rows are tightly packed whatever their width (RGBA8 rows are always 4-aligned, R32F too).
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glTextureSubImage2D(mName.get(), level, x, y, w, h, pixelFormatOf(type), pixelTypeOf(type), data);
}

void Texture::download(int level, PixelType type, void* dst, std::size_t bytes) const {
  SPECULA_CHECK(valid() && level >= 0 && level < mLevels);
  const std::size_t w = static_cast<std::size_t>(std::max(1, mWidth >> level));
  const std::size_t h = static_cast<std::size_t>(std::max(1, mHeight >> level));
  SPECULA_CHECK(bytes >= w * h * static_cast<std::size_t>(bytesPerPixel(type)));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glGetTextureImage(mName.get(), level, pixelFormatOf(type), pixelTypeOf(type),
                    static_cast<GLsizei>(bytes), dst);
}

void Texture::copyFrom(const Texture& source, int x, int y) {
  SPECULA_CHECK(valid() && source.valid() && source.format() == mFormat);
  SPECULA_CHECK(x >= 0 && y >= 0 && x + source.width() <= mWidth && y + source.height() <= mHeight);
  glCopyImageSubData(source.id(), GL_TEXTURE_2D, 0, 0, 0, 0, mName.get(), GL_TEXTURE_2D, 0, x, y, 0,
                     source.width(), source.height(), 1);
}

void Texture::generateMipmaps() {
  SPECULA_CHECK(valid());
  glGenerateTextureMipmap(mName.get());
}

Sampler Sampler::create(const SamplerDesc& desc, std::string_view label) {
  GLuint id = 0;
  glCreateSamplers(1, &id);
  glSamplerParameteri(id, GL_TEXTURE_MIN_FILTER,
                      static_cast<GLint>(toGLMinFilter(desc.minFilter, desc.mipmap)));
  glSamplerParameteri(id, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(toGL(desc.magFilter)));
  glSamplerParameteri(id, GL_TEXTURE_WRAP_S, static_cast<GLint>(toGL(desc.wrapS)));
  glSamplerParameteri(id, GL_TEXTURE_WRAP_T, static_cast<GLint>(toGL(desc.wrapT)));
  glSamplerParameteri(id, GL_TEXTURE_WRAP_R, static_cast<GLint>(toGL(desc.wrapR)));
  if (desc.maxAnisotropy > 1.0f) {
    glSamplerParameterf(id, GL_TEXTURE_MAX_ANISOTROPY, desc.maxAnisotropy);
  }
  if (!label.empty()) {
    glObjectLabel(GL_SAMPLER, id, static_cast<GLsizei>(label.size()), label.data());
  }
  Sampler sampler;
  sampler.mName = detail::UniqueName<ObjectKind::Sampler, detail::deleteSampler>(id);
  sampler.mDesc = desc;
  return sampler;
}

}  // namespace specula::gl
