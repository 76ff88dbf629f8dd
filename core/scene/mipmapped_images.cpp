// Which images need a mip chain (see mipmapped_images.h).
#include "core/scene/mipmapped_images.h"

namespace specula {

std::vector<bool> mipmappedImages(const Scene& scene) {
  std::vector<bool> mipmapped(scene.images.size(), false);
  for (const Material& m : scene.materials) {
    for (const TextureRef* ref : {&m.baseColorTexture, &m.emissiveTexture}) {
      if (ref->usesMipmaps() && static_cast<std::size_t>(ref->image) < mipmapped.size())
        mipmapped[static_cast<std::size_t>(ref->image)] = true;
    }
  }
  return mipmapped;
}

}  // namespace specula
