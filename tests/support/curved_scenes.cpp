// Shared scenes and measurements of the curved-reflector tests (see curved_scenes.h).
#include "tests/support/curved_scenes.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "core/metrics/metrics.h"
#include "core/reference/reference_tracer.h"
#include "tests/support/gl_test_images.h"
#include "tests/support/scene_builder.h"

namespace specula::test {

Reference renderReference(const Scene& scene, const View& view, int width, int height, int depth) {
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

double reflectivePsnr(const Image& raster, const Reference& ref, const std::string& name,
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

void addFarEnvironment(Scene& s) {
  s.ambient = glm::vec3(0.05f);
  s.background = glm::vec3(0.2f, 0.3f, 0.45f);
  const int sky = addMaterial(s, glm::vec3(0.7f, 0.7f, 0.75f));
  const int red = addMaterial(s, glm::vec3(0.9f, 0.25f, 0.1f));
  const int green = addMaterial(s, glm::vec3(0.2f, 0.8f, 0.3f));
  const int blue = addMaterial(s, glm::vec3(0.2f, 0.3f, 0.9f));
  addSphere(s, {0, 0, 0}, 40.0f, sky, 48, 96, true);
  addSphere(s, {12.0f, 2.0f, -10.0f}, 5.0f, red);
  addSphere(s, {-14.0f, -3.0f, -6.0f}, 6.0f, green);
  addSphere(s, {2.0f, 9.0f, 12.0f}, 5.0f, blue);
  addDirectionalLight(s, {-0.3f, -1.0f, -0.4f}, 2.0f, glm::vec3(1.0f, 0.9f, 0.8f));
  addDirectionalLight(s, {0.6f, 0.4f, 0.5f}, 1.0f, glm::vec3(0.5f, 0.6f, 1.0f));
}

Scene farSphereScene() {
  Scene s;
  addFarEnvironment(s);
  const int mirror = addMaterial(s, glm::vec3(0.95f), 1.0f, 0.0f);
  addSphere(s, {0, 0, 0}, 0.5f, mirror, 64, 128);
  addCamera(s, {0.3f, 0.4f, 2.2f}, {0, 0, 0}, 0.6f, 0.01f);
  finish(s);
  return s;
}

Scene twoSpheresScene() {
  Scene s;
  addFarEnvironment(s);
  const int mirror = addMaterial(s, glm::vec3(0.95f), 1.0f, 0.0f);
  addSphere(s, {-0.6f, 0, 0}, 0.5f, mirror, 64, 128);
  addSphere(s, {0.6f, 0, 0}, 0.5f, mirror, 64, 128);
  addCamera(s, {0.0f, 0.5f, 2.6f}, {0, 0, 0}, 0.7f, 0.01f);
  finish(s);
  return s;
}

int curvedReflectorCount(const Scene& s) {
  int n = 0;
  for (const Object& o : s.objects) n += o.reflector == ReflectorClass::Curved;
  return n;
}

}  // namespace specula::test
