// Scenes and measurements shared by the curved-reflector tests: a reference render with its
// reflective-pixel mask, PSNR on those pixels (writing both images when under a floor), and
// mirror spheres in a smooth, distant environment. Test support only.
#pragma once

#include <string>

#include "core/image/image.h"
#include "core/scene/scene.h"

namespace specula::test {

struct Reference {
  Image image;
  Image mask;  // ReferenceOutput::mask as an image (B > 0.5: a reflective pixel)
};

// The reference ray tracer's image of `scene` from `view` at width x height and `depth`.
Reference renderReference(const Scene& scene, const View& view, int width, int height, int depth);

// PSNR of `raster` against the reference on its reflective pixels; fails the test on NaN/Inf or
// an empty mask; writes both images (as <name>_raster/_reference) when under `floor`.
double reflectivePsnr(const Image& raster, const Reference& ref, const std::string& name,
                      double floor);

// An environment of smooth, distant radiance around the origin: a large inward sphere lit by
// two coloured lights and three big coloured balls far away (nothing within ~8 m of it).
void addFarEnvironment(Scene& scene);

// A 0.5 m mirror sphere at the origin in the far environment, camera 2.2 m away.
Scene farSphereScene();
// Two 0.5 m mirror spheres 1.2 m apart in the far environment.
Scene twoSpheresScene();

int curvedReflectorCount(const Scene& scene);

}  // namespace specula::test
