// Reference images and reflective-pixel PSNR for tests (see reflective_psnr.h).
#include "tests/support/reflective_psnr.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "core/metrics/metrics.h"
#include "core/reference/reference_tracer.h"
#include "tests/support/gl_test_images.h"

namespace specula::test {

ReferenceImages renderReference(const Scene& scene, const View& view, int width, int height,
                                int depth) {
  auto tracer = ReferenceTracer::create(scene);
  EXPECT_TRUE(tracer.ok()) << tracer.error().message;
  if (!tracer.ok()) return {};
  ReferenceSettings rs;
  rs.width = width;
  rs.height = height;
  rs.depth = depth;
  auto out = (*tracer)->render(view, rs);
  EXPECT_TRUE(out.ok()) << out.error().message;
  if (!out.ok()) return {};
  return {out->image, out->mask.toImage()};
}

double reflectivePsnr(const Image& raster, const ReferenceImages& ref, const std::string& name,
                      double floor) {
  auto c = compareImages(raster, ref.image, &ref.mask);
  EXPECT_TRUE(c.ok());
  if (!c.ok() || !c->masked) return 0.0;
  EXPECT_EQ(c->nonFinite, 0u) << name;
  EXPECT_GT(c->masked->pixels, 0u) << name << ": no reflective pixel";
  std::printf("[ psnr     ] %-36s %6.2f dB on %zu reflective pixels (all %.2f dB)\n", name.c_str(),
              c->masked->psnr, c->masked->pixels, c->all.psnr);
  if (c->masked->psnr < floor) {
    writeTestImage(raster, name + "_raster");
    writeTestImage(ref.image, name + "_reference");
  }
  return c->masked->psnr;
}

}  // namespace specula::test
