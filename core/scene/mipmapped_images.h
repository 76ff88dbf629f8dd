// Which of a Scene's images need a mip chain: one fact that the rasterizer (GpuScene) and the
// reference tracer must agree on. Depends on core/scene/scene.h only.
#pragma once

#include <vector>

#include "core/scene/scene.h"

namespace specula {

// Per image (index = Scene::images): whether some material samples it with a mipmap filter;
// both renderers give exactly those images a mip chain (core/SHADING.md "Texture filtering").
std::vector<bool> mipmappedImages(const Scene& scene);

}  // namespace specula
