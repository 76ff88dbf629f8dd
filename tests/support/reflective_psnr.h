// The reference ray tracer's image and reflective-pixel mask for a view, and the rasterizer's
// PSNR on those pixels: how the curved-reflector tests measure accuracy. Test support only.
#pragma once

#include <string>

#include "core/image/image.h"
#include "core/scene/scene.h"

namespace specula::test {

struct ReferenceImages {
  Image image;
  Image mask;  // 1 where the reference's primary hit is a reflector
};

// Traces `scene` from `view` at width x height with `depth` bounces (fails the test on error).
ReferenceImages renderReference(const Scene& scene, const View& view, int width, int height,
                                int depth);

// PSNR of `raster` against the reference on its reflective pixels, printed as
// "[ psnr     ] name ..."; expects finite pixels and at least one reflective pixel. Writes
// both images (name_raster, name_reference) when the PSNR is below `floor`.
double reflectivePsnr(const Image& raster, const ReferenceImages& ref, const std::string& name,
                      double floor);

}  // namespace specula::test
