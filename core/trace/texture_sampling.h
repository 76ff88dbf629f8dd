// Texture sampling as both tracers do it: what GL does with an SRGB8_ALPHA8 texture under a
// glTF sampler's wrap modes and filters, mip chain included (core/SHADING.md "Texture
// filtering"). The reference tracer samples with it; the GPU tracer (core/render's traced
// reflections) uploads its decoded levels. Depends on core/scene and core/image only; never on GL.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/scene/scene.h"

namespace specula {

// One mip level decoded to linear light (sRGB RGB, linear alpha), row 0 at t = 0.
struct LinearImage {
  int width = 0;
  int height = 0;
  std::vector<glm::vec4> texels;
};

// The 8-bit value GL stores for `value` (clamped to [0, 1], rounded).
std::uint8_t quantiseUnorm8(float value);
// srgbToLinear(i / 255) for every byte i: how an SRGB8_ALPHA8 texel's colour decodes, the table
// both tracers read.
const std::array<float, 256>& srgbDecodeTable();

// A texture as the tracer samples it: levels[0] is the image; with mipmaps, every further level
// down to 1x1 as glGenerateMipmap makes it for SRGB8_ALPHA8 (see makeTracedTexture).
struct TracedTexture {
  std::vector<LinearImage> levels;  // empty when the image is unusable (sampling gives white)
};

// Decodes `image`; with `mipmaps`, adds the mip chain: each level is its parent filtered in
// linear space (a 2x2 box for even sizes: the bilinear blit Mesa's glGenerateMipmap runs, which
// also decides odd sizes) and stored back as 8-bit sRGB, as the GL texture stores it.
TracedTexture makeTracedTexture(const ImageData& image, bool mipmaps);

// The filtered texel at texture coordinate `uv` (after KHR_texture_transform; texel centres at
// (i + 0.5) / size) under `ref`'s wraps and filters. `lambda` is GL's level of detail, log2 of
// the footprint in level-0 texels: <= 0 (or NaN) magnifies with ref.magFilter, > 0 minifies
// with ref.minFilter and ref.mipmap by GL's level selection.
glm::vec4 sampleTexture(const TracedTexture& texture, const TextureRef& ref, glm::vec2 uv,
                        float lambda);

}  // namespace specula
